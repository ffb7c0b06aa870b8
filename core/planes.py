"""Pictures of the planes nobody sees: stencil in one colour per value, depth in grey.

API-agnostic: the façades hand over integer planes, rows top first (as on the screen),
and say which depth value the last clear wrote.
"""
import colorsys
import os
import sys

import numpy as np

from .frames import write_png

# Distinct colours for stencil values 1..255 (0 is black): hues spaced by the golden
# angle, so neighbouring values never look alike, at three brightness levels.
_GOLDEN = 0.6180339887498949


def _palette():
    pal = np.zeros((256, 3), np.uint8)
    seen = {(0, 0, 0)}
    for v in range(1, 256):
        h = (v * _GOLDEN) % 1.0
        s = (0.95, 0.6, 0.8)[v % 3]
        val = (1.0, 0.85, 0.65)[(v // 3) % 3]
        rgb = tuple(int(round(255 * c)) for c in colorsys.hsv_to_rgb(h, s, val))
        while rgb in seen:      # never two values in one colour
            rgb = (rgb[0], rgb[1], (rgb[2] + 1) % 256)
        seen.add(rgb)
        pal[v] = rgb
    return pal


PALETTE = _palette()
CLEARED_DEPTH_COLOR = (0, 0, 96)      # depth pixels still holding the clear value


def stencil_color(value):
    """The colour of a stencil value; values above 255 (16- and 32-bit planes) reuse the
    palette by value mod 255, never black."""
    v = int(value)
    return tuple(int(c) for c in PALETTE[v if v < 256 else 1 + (v - 1) % 255])


def stencil_picture(stencil):
    """(rgb (h, w, 3) uint8, legend [(value, (r, g, b), pixel count)]) of a stencil plane."""
    s = np.asarray(stencil).astype(np.int64)
    values, counts = np.unique(s, return_counts=True)
    rgb = np.zeros(s.shape + (3,), np.uint8)
    legend = []
    for v, n in zip(values, counts):
        c = stencil_color(v)
        rgb[s == v] = c
        legend.append((int(v), c, int(n)))
    return rgb, legend


def depth_picture(depth, depth_max, cleared=None):
    """Grey picture of a depth plane (integers 0..depth_max): near bright, far dark; pixels
    equal to `cleared` (the value the last clear wrote) in CLEARED_DEPTH_COLOR."""
    d = np.asarray(depth).astype(np.float64)
    grey = np.rint(255.0 * (1.0 - d / max(depth_max, 1))).astype(np.uint8)
    rgb = np.repeat(grey[..., None], 3, axis=2)
    if cleared is not None:
        rgb[np.asarray(depth) == cleared] = CLEARED_DEPTH_COLOR
    return rgb


def legend_text(legend):
    return ", ".join(f"{v}: #{c[0]:02x}{c[1]:02x}{c[2]:02x} x{n}" for v, c, n in legend)


def write_planes(frame_png, which, stencil=None, depth=None, depth_max=0, cleared=None, quiet=False,
                 prefix="glemu"):
    """Beside frame_png (`out/x.png`): `out/x_stencil.png` + `.npy`, `out/x_depth.png` + `.npy`
    for the planes named in `which` that exist. The stencil legend goes to stderr."""
    root, _ = os.path.splitext(frame_png)
    written = []
    if "stencil" in which and stencil is not None:
        rgb, legend = stencil_picture(stencil)
        write_png(root + "_stencil.png", rgb)
        np.save(root + "_stencil.npy", np.asarray(stencil))
        written.append(root + "_stencil.png")
        if not quiet:
            sys.stderr.write(f"{prefix}: {root}_stencil.png: {legend_text(legend)}\n")
    if "depth" in which and depth is not None:
        write_png(root + "_depth.png", depth_picture(depth, depth_max, cleared))
        np.save(root + "_depth.npy", np.asarray(depth))
        written.append(root + "_depth.png")
    return written


def parse_planes(text):
    """GLEMU_PLANES: a comma-separated list of `stencil`, `depth`; unknown words are an error."""
    if text is None:
        return ()
    if isinstance(text, str):
        text = [w.strip() for w in text.split(",") if w.strip()]
    words = tuple(w.lower() for w in text)
    bad = [w for w in words if w not in ("stencil", "depth")]
    if bad:
        raise ValueError(f"unknown planes {bad}: use stencil, depth")
    return words
