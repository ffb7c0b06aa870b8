"""Python-side entry points: a batch of primitives in, buffers written. No per-pixel Python.

A batch is clip-space positions (n, 4) float64, per-vertex attributes (n, k) float64 whose
first four columns are RGBA, and index arrays naming the primitives.
"""
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np

from . import state as S
from .fragment import to_unorm8
from .points_lines import draw_points, draw_lines
from .triangles import bounding_pixels, raster_rows, setup_triangles

# Below this many covered pixels (estimated from bounding boxes) threads cost more than they save.
PARALLEL_MIN_PIXELS = 1 << 16


def bind_framebuffer(state, fb):
    """Copy the plane's format into the state vector (the kernels take bits and shifts as data)."""
    f = fb.ds_format
    i = state.i
    i[S.I_DEPTH_BITS] = f.depth_bits
    i[S.I_DEPTH_SHIFT] = f.depth_shift
    i[S.I_STENCIL_BITS] = f.stencil_bits
    i[S.I_STENCIL_SHIFT] = f.stencil_shift


def _indices(a):
    """Index arrays as int32, C-ordered and writable (a façade's cached arrays are read-only):
    Numba compiles and caches one kernel per argument type, read-only flag included, and a
    second full compile of a kernel costs more than a copy of indices ever will."""
    a = np.ascontiguousarray(a, np.int32)
    return a if a.flags.writeable else a.copy()


def _texture_or_none(state):
    """None for a point or line draw without texturing and fog: its kernel's version
    without those paths (core/points_lines.py), which a scene that never uses them then
    never waits to compile."""
    return state.tex if state.i[S.I_TEXTURE] or state.i[S.I_FOG] else None


def _empty_rect(state):
    i = state.i
    return i[S.I_RECT_X0] >= i[S.I_RECT_X1] or i[S.I_RECT_Y0] >= i[S.I_RECT_Y1]


def draw_triangles(fb, state, color, clip, attrs, tris, provoking):
    if len(tris) == 0 or _empty_rect(state):
        return
    bind_framebuffer(state, fb)
    tri_i, tri_f, count = setup_triangles(clip, attrs, _indices(tris), _indices(provoking), state.i, state.f)
    if count == 0:
        return
    k = attrs.shape[1]
    # None: the kernel version without texturing, fog and one-fragment-at-a-time paths.
    i = state.i
    uses = i[S.I_TEXTURE] or i[S.I_FOG] or i[S.I_ALPHA_TEST] or i[S.I_POLY_STIPPLE]
    tex = state.tex if uses else None
    args = (tri_i, tri_f, count, k, i, state.f, color, fb.depth_stencil, tex, state.tex_levels,
            _stipple_rows(i))
    y0, y1 = int(i[S.I_RECT_Y0]), int(i[S.I_RECT_Y1])
    threads = numba.get_num_threads()
    if threads > 1 and bounding_pixels(tri_i, count, i[S.I_SUBPIXEL_BITS]) >= PARALLEL_MIN_PIXELS:
        # Bands of rows on threads (the kernel releases the GIL); each band walks every
        # record in order and no two share a pixel. More bands than threads even out the
        # work, as triangles rarely cover the rectangle evenly.
        n = threads * 4
        cuts = [y0 + (y1 - y0) * b // n for b in range(n + 1)]
        list(_pool(threads).map(lambda b: raster_rows(*args, cuts[b], cuts[b + 1]), range(n)))
        return
    raster_rows(*args, y0, y1)


_POOLS = {}


def _pool(threads):
    """Threads for the row bands: Python's, around a kernel compiled without the GIL, which
    costs nothing to compile beside the serial kernel (Numba's parallel version of it was
    a second compile of several seconds, on every first run)."""
    pool = _POOLS.get(threads)
    if pool is None:
        pool = _POOLS[threads] = ThreadPoolExecutor(threads, thread_name_prefix="stencilemu-raster")
    return pool


# The alpha test alone sends fragments one at a time with every stipple bit set.
_NO_STIPPLE = np.full(32, 0xFFFFFFFF, np.int64)


def _stipple_rows(i):
    """The polygon stipple's 32 rows when fragments go one at a time (the polygon stipple
    or the alpha test is on: core/triangles.py raster_rows), else None."""
    if i[S.I_POLY_STIPPLE]:
        return np.array(i[S.I_POLY_STIPPLE_ROWS:S.I_POLY_STIPPLE_ROWS + 32], np.int64)
    if i[S.I_ALPHA_TEST]:
        return _NO_STIPPLE
    return None


def draw_lines_batch(fb, state, color, clip, attrs, segs, provoking, restarts=None):
    """restarts: optional per-segment flags, set where the line stipple counter restarts;
    by default it restarts wherever a segment does not begin at the previous one's end
    index (the separate segments of GL_LINES, a new strip or loop)."""
    if len(segs) == 0 or _empty_rect(state):
        return
    bind_framebuffer(state, fb)
    r = _NO_RESTARTS if restarts is None else np.ascontiguousarray(restarts, np.int8)
    if len(r) not in (0, len(segs)):
        raise ValueError("restarts must have one flag per segment")
    draw_lines(clip, attrs, _indices(segs), _indices(provoking), state.i, state.f, color, fb.depth_stencil,
               _texture_or_none(state), state.tex_levels, r)


_NO_RESTARTS = np.zeros(0, np.int8)


def draw_points_batch(fb, state, color, clip, attrs, idx):
    if len(idx) == 0 or _empty_rect(state):
        return
    bind_framebuffer(state, fb)
    draw_points(clip, attrs, _indices(idx), state.i, state.f, color, fb.depth_stencil, _texture_or_none(state),
                state.tex_levels)


def clear(fb, color, rect, *, rgba=None, color_write=15, depth=None, stencil=None, stencil_write_mask=-1):
    """Clear the named planes inside rect = (x0, y0, x1, y1) (half-open, storage pixels).

    rgba: four floats in [0, 1] or None. depth: float in [0, 1] or None. stencil: int or None.
    Colour honours color_write (WRITE_* bits); stencil honours stencil_write_mask, as GL's
    glClear does. A façade that clears every stencil bit passes -1.
    """
    x0, y0, x1, y1 = (int(v) for v in rect)
    x0, y0 = max(x0, 0), max(y0, 0)
    x1, y1 = min(x1, fb.width), min(y1, fb.height)
    if x0 >= x1 or y0 >= y1:
        return
    if rgba is not None and color is not None:
        for c in range(4):
            if color_write & (1 << c) and not (c == 3 and fb.alpha_bits == 0):
                v = min(max(float(rgba[c]), 0.0), 1.0)
                color[y0:y1, x0:x1, c] = to_unorm8(v)
    f = fb.ds_format
    mask = 0
    value = 0
    if depth is not None and f.depth_bits:
        d = min(max(float(depth), 0.0), 1.0)
        mask |= f.depth_mask
        # Nearest representable value (spec 2.11.1), as Mesa's full-surface clear; fragments
        # instead follow llvmpipe's float32 conversion (fragment.quantise_depth).
        value |= int(np.rint(d * f.depth_max)) << f.depth_shift
    if stencil is not None and f.stencil_bits:
        smask = (int(stencil_write_mask) & f.stencil_max) << f.stencil_shift
        mask |= smask
        value |= ((int(stencil) & f.stencil_max) << f.stencil_shift) & smask
    if mask:
        plane = fb.depth_stencil[y0:y1, x0:x1]
        dt = plane.dtype.type
        if mask == f.depth_mask | f.stencil_mask:
            plane[...] = dt(value)
        else:
            plane &= dt(~mask & ((1 << f.word_bits) - 1))
            plane |= dt(value)
