"""Colour writes over a span of one row, for the common case: no blending, no logic op, no
texturing or fog, every colour channel written (alpha where the buffer has it).

Each pixel's colour is what raster_rows computes one fragment at a time, in the same
order of operations (perspective-correct attribute over 1/w, then fragment.to_unorm8's
float32 conversion), so the two paths give the same bytes; the loop is written so that
LLVM can vectorise it: the clamps of to_unorm8 as min/max instead of branches, the
survivors of the depth/stencil span selected rather than skipped.
"""
import numpy as np
from numba import njit


@njit(cache=True, inline='always')
def _unorm8(c):
    """fragment.to_unorm8 without branches (c clamped first: 0 and 1 convert to 0 and 255)."""
    return np.int32(np.rint(np.float32(min(max(c, 0.0), 1.0)) * np.float32(255.0)))


@njit(cache=True, error_model='numpy')
def color_span(crow, lo, hi, xs, j, plane, wrow, pwx, alive, use_alive, with_alpha):
    """Write pixels lo..hi of one colour row (crow: (width, 4) uint8).

    plane: the triangle's record (triangles.setup_triangles' tri_f row): RGBA planes of
    a/w from column 6, three values each. wrow + pwx * i is 1/w at pixel i. alive[i - lo]:
    the depth/stencil span's survivors, read when use_alive. xs[k] is float(lo + k): AVX2
    has no vector conversion of 64-bit integers to floats, so the row's pixel positions
    come as floats. error_model numpy: a division by zero gives inf, as in C, where
    Python's model would check each division and stop the loop from vectorising."""
    n = hi - lo + 1
    if n <= 0:
        return
    seg = crow[lo:hi + 1]
    r0, rx, ry = plane[6], plane[7], plane[8] * j
    g0, gx, gy = plane[9], plane[10], plane[11] * j
    b0, bx, by = plane[12], plane[13], plane[14] * j
    a0, ax, ay = plane[15], plane[16], plane[17] * j
    for k in range(n):
        i = xs[k]
        w_ = 1.0 / (wrow + pwx * i)
        keep = use_alive and alive[k] == 0
        r = _unorm8((r0 + rx * i + ry) * w_)
        g = _unorm8((g0 + gx * i + gy) * w_)
        b = _unorm8((b0 + bx * i + by) * w_)
        seg[k, 0] = seg[k, 0] if keep else r
        seg[k, 1] = seg[k, 1] if keep else g
        seg[k, 2] = seg[k, 2] if keep else b
        if with_alpha:
            a = _unorm8((a0 + ax * i + ay) * w_)
            seg[k, 3] = seg[k, 3] if keep else a
