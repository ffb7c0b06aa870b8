"""Slivers a thousandth of a pixel thin and fans of 10^4 triangles around one vertex:
parity (INVERT) and counting (INCR) exact, every covered pixel hit exactly once.

Vertices snap to 1/256 pixel (core/triangles.py), so a sliver thinner than that either
collapses (and is dropped: zero area) or is at least one grid step thick; either way a
tiling must stay a tiling, which is what is asserted.
"""
import numpy as np
import pytest

import glemu as gl
from xhelp import H, W, clear_all, counting, gl_context, ortho_window, stencil

N_FAN = 10_000


def draw_arrays(mode, verts):
    v = np.ascontiguousarray(verts, np.float64)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_DOUBLE, 0, v)
    gl.glDrawArrays(mode, 0, len(v))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def incr_and_invert(c, draw):
    """Stencil after draw() with INCR, and with INVERT (8 bits: 0 or 255 per pixel)."""
    out = []
    for op in ("GL_INCR", "GL_INVERT"):
        clear_all(gl)
        counting(gl, op)
        draw()
        out.append(stencil(c))
    return out


FAN_CENTRES = {"pixel_centre": (32.5, 24.5), "pixel_corner": (32.0, 24.0),
               "off_grid": (31.0 + 1 / 3, 23.0 + 2 ** -0.5)}


@pytest.mark.parametrize("mode", ["GL_TRIANGLE_FAN", "GL_TRIANGLES"])
@pytest.mark.parametrize("where", FAN_CENTRES)
def test_fan_of_ten_thousand_triangles(profile, mode, where):
    """10^4 triangles around one vertex (each 0.0126 px wide at the rim, radius 20 px), as a
    fan and as separate triangles: inside, every pixel exactly once; the centre too."""
    c = gl_context(profile)
    ortho_window(gl)
    cx, cy = FAN_CENTRES[where]
    R = 20.0
    a = np.linspace(0.0, 2 * np.pi, N_FAN + 1)
    a[-1] = 0.0                                  # the last rim vertex is the first, exactly
    rim = np.stack([cx + R * np.cos(a), cy + R * np.sin(a)], axis=1)
    if mode == "GL_TRIANGLE_FAN":
        verts = np.vstack([[(cx, cy)], rim])
    else:
        verts = np.empty((3 * N_FAN, 2))
        verts[0::3] = (cx, cy)
        verts[1::3] = rim[:-1]
        verts[2::3] = rim[1:]
    incr, inv = incr_and_invert(c, lambda: draw_arrays(getattr(gl, mode), verts))
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    r = np.hypot(xs - cx, ys - cy)
    assert incr.max() == 1, f"a pixel hit {incr.max()} times"
    assert (incr[r < R - 0.01] == 1).all(), f"{int((incr[r < R - 0.01] != 1).sum())} inner pixels missed"
    assert (incr[r > R] == 0).all()
    assert ((inv == 255) == (incr == 1)).all() and np.isin(inv, (0, 255)).all()


@pytest.mark.parametrize("delta", [1e-3, 1.0 / 256, 0.37])
@pytest.mark.parametrize("slant", [0.0, 29.3])
def test_slivers_tile_a_parallelogram(profile, delta, slant):
    """A triangle strip of slivers `delta` pixels wide (55 000 of them at 1/1000) between two
    horizontal lines, the top one shifted by `slant`: each pixel inside exactly once."""
    c = gl_context(profile)
    ortho_window(gl)
    x0, x1, yb, yt = 2.3, 33.7, 3.1, 44.9
    xs_ = np.arange(x0, x1, delta)
    xs_ = np.append(xs_, x1)
    strip = np.empty((2 * len(xs_), 2))
    strip[0::2] = np.stack([xs_, np.full(len(xs_), yb)], axis=1)
    strip[1::2] = np.stack([xs_ + slant, np.full(len(xs_), yt)], axis=1)
    incr, inv = incr_and_invert(c, lambda: draw_arrays(gl.GL_TRIANGLE_STRIP, strip))
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    u = xs - slant * (ys - yb) / (yt - yb)          # x back along the slant
    inside = (u > x0) & (u < x1) & (ys > yb) & (ys < yt)
    near = (np.abs(u - x0) < 0.02) | (np.abs(u - x1) < 0.02)
    assert incr.max() == 1, f"a pixel hit {incr.max()} times"
    assert (incr[inside & ~near] == 1).all(), f"{int((incr[inside & ~near] != 1).sum())} pixels missed"
    assert (incr[~inside & ~near] == 0).all()
    assert ((inv == 255) == (incr == 1)).all()


def test_one_grid_step_slivers_on_a_row_of_centres(profile):
    """Two slivers 1/256 pixel thick on either side of the line y = 10.5, which runs through
    the centres of row 10: the one above owns the line (its bottom edge, inclusive), the one
    below does not (its top edge): row 10 counted once, by the upper sliver alone."""
    c = gl_context(profile)
    ortho_window(gl)
    e = 1.0 / 256
    above = [(2.25, 10.5), (60.75, 10.5), (60.75, 10.5 + e)]
    below = [(2.25, 10.5), (60.75, 10.5 - e), (60.75, 10.5)]
    expect = np.zeros((H, W), np.int64)
    expect[10, 2:61] = 1
    for tris, want in ((above, expect), (below, 0 * expect), (above + below, expect)):
        clear_all(gl)
        counting(gl)
        draw_arrays(gl.GL_TRIANGLES, tris)
        s = stencil(c)
        assert (s == want).all(), f"row 10: {s[10].tolist()}"


def test_sub_grid_slivers_alone_cover_nothing_twice(profile):
    """300 random triangles 1/1000 pixel thin in one batch: most collapse when snapped, the
    rest cover only pixels whose centre lies on their segment (within snapping), and a
    pixel counts at most the slivers through its centre."""
    c = gl_context(profile)
    ortho_window(gl)
    rng = np.random.default_rng(7)
    tris = []
    for _ in range(300):
        p = rng.uniform((0, 0), (W, H))
        q = rng.uniform((0, 0), (W, H))
        n = np.array([q[1] - p[1], p[0] - q[0]])
        n /= np.hypot(*n)
        tris += [p, q, q + 1e-3 * n]
    clear_all(gl)
    counting(gl)
    draw_arrays(gl.GL_TRIANGLES, np.array(tris))
    s = stencil(c)
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    # every hit pixel's centre lies within a grid step (snapping) of some sliver's segment
    hit = np.argwhere(s > 0)
    tri = np.array(tris).reshape(-1, 3, 2)
    for y, x in hit:
        pc = np.array([x + 0.5, y + 0.5])
        p, q = tri[:, 0], tri[:, 1]
        t = np.clip(((pc - p) * (q - p)).sum(1) / ((q - p) ** 2).sum(1), 0, 1)
        dist = np.hypot(*(p + t[:, None] * (q - p) - pc).T)
        assert dist.min() < 0.01, f"pixel ({x}, {y}) hit {dist.min():.3f} px from every sliver"
        assert s[y, x] <= (dist < 0.01).sum()
    assert len(hit) > 0, "no sliver covered a centre: the test would prove nothing"
