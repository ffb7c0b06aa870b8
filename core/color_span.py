"""Colour writes over a span of one row, for the common case: no logic op, no texturing
or fog, every colour channel written (alpha where the buffer has it), blending off or
with factors other than SRC_ALPHA_SATURATE.

Each pixel's colour is what raster_rows computes one fragment at a time, in the same
order of operations (perspective-correct attribute over 1/w, then fragment.to_unorm8's
float32 conversion; for blending, fragment.color_update's 8-bit source and destination
and blend_component's s * sfactor + d * dfactor), so the two paths give the same bytes.
The loops are written so that LLVM can vectorise them: the clamps of to_unorm8 as
min/max instead of branches, the survivors of the depth/stencil span selected rather
than skipped, and each blend factor as base + weight * input with one nonzero weight
(1 - s is 1 + (-1) * s and s is 0 + 1 * s, exactly), chosen once per draw.
"""
import sys

import numpy as np
from numba import njit

from . import codes as C
from . import state as S

# Where byte c of a pixel sits in its 32-bit word (constants to Numba).
_LITTLE = sys.byteorder == "little"
SH_R, SH_G, SH_B, SH_A = (0, 8, 16, 24) if _LITTLE else (24, 16, 8, 0)

# Columns of a blend factor's weights: base, then the inputs s, d, c, sa, da, ca of
# fragment.blend_factor.
N_WEIGHTS = 7


@njit(cache=True)
def _factor_weights(f, out, row):
    """Weights of factor f into out[row]; False for SRC_ALPHA_SATURATE (a min, not a sum)."""
    for q in range(N_WEIGHTS):
        out[row, q] = 0.0
    if f == C.BF_SRC_ALPHA_SATURATE:
        return False
    if f == C.BF_ONE:
        out[row, 0] = 1.0
    elif f == C.BF_SRC_COLOR or f == C.BF_ONE_MINUS_SRC_COLOR:
        out[row, 1] = 1.0
    elif f == C.BF_DST_COLOR or f == C.BF_ONE_MINUS_DST_COLOR:
        out[row, 2] = 1.0
    elif f == C.BF_CONSTANT_COLOR or f == C.BF_ONE_MINUS_CONSTANT_COLOR:
        out[row, 3] = 1.0
    elif f == C.BF_SRC_ALPHA or f == C.BF_ONE_MINUS_SRC_ALPHA:
        out[row, 4] = 1.0
    elif f == C.BF_DST_ALPHA or f == C.BF_ONE_MINUS_DST_ALPHA:
        out[row, 5] = 1.0
    elif f == C.BF_CONSTANT_ALPHA or f == C.BF_ONE_MINUS_CONSTANT_ALPHA:
        out[row, 6] = 1.0
    if (f == C.BF_ONE_MINUS_SRC_COLOR or f == C.BF_ONE_MINUS_DST_COLOR or f == C.BF_ONE_MINUS_CONSTANT_COLOR
            or f == C.BF_ONE_MINUS_SRC_ALPHA or f == C.BF_ONE_MINUS_DST_ALPHA or f == C.BF_ONE_MINUS_CONSTANT_ALPHA):
        out[row, 0] = 1.0
        for q in range(1, N_WEIGHTS):
            out[row, q] = -out[row, q]
    return True


@njit(cache=True)
def blend_weights(ist):
    """(ok, weights): the four factors (source rgb, destination rgb, source alpha,
    destination alpha) as rows of weights; ok False where a factor has no such form."""
    w = np.zeros((4, N_WEIGHTS))
    ok = True
    for row, slot in enumerate((S.I_BLEND_SRC_RGB, S.I_BLEND_DST_RGB, S.I_BLEND_SRC_A, S.I_BLEND_DST_A)):
        ok = _factor_weights(ist[slot], w, row) and ok
    return ok, w


@njit(cache=True, inline='always')
def _unorm8(c):
    """fragment.to_unorm8 without branches (c clamped first: 0 and 1 convert to 0 and 255)."""
    return np.int32(np.rint(np.float32(min(max(c, 0.0), 1.0)) * np.float32(255.0)))


@njit(cache=True, inline='always')
def _row(w, r):
    """Row r of the weights as a tuple: held in registers across the loop (a load from the
    array inside it may alias the colour row's stores and would stop vectorisation)."""
    return w[r, 0], w[r, 1], w[r, 2], w[r, 3], w[r, 4], w[r, 5], w[r, 6]


@njit(cache=True, inline='always')
def _factor(f, s, d, c, sa, da, ca):
    return f[0] + f[1] * s + f[2] * d + f[3] * c + f[4] * sa + f[5] * da + f[6] * ca


@njit(cache=True, inline='always')
def _blend(fs, fd, s, d, c, sa, da, ca):
    """blend_component's s * sfactor + d * dfactor."""
    return s * _factor(fs, s, d, c, sa, da, ca) + d * _factor(fd, s, d, c, sa, da, ca)


@njit(cache=True, error_model='numpy')
def color_span(crow, lo, hi, xs, j, plane, wrow, pwx, alive, use_alive, with_alpha, blend, bw, const):
    """Write pixels lo..hi of one colour row (crow: (width, 4) uint8).

    plane: the triangle's record (triangles.setup_triangles' tri_f row): RGBA planes of
    a/w from column 6, three values each. wrow + pwx * i is 1/w at pixel i. alive[i - lo]:
    the depth/stencil span's survivors, read when use_alive. xs[k] is float(lo + k): AVX2
    has no vector conversion of 64-bit integers to floats, so the row's pixel positions
    come as floats. blend: blend with the weights bw (blend_weights) and the constant
    colour const (4 floats). error_model numpy: a division by zero gives inf, as in C,
    where Python's model would check each division and stop the loop from vectorising."""
    n = hi - lo + 1
    if n <= 0:
        return
    # The row as one word per pixel (bytes R, G, B, A at SH_R..SH_A): unit-stride loads and
    # stores, which LLVM vectorises, where four byte columns would not be.
    seg = crow.reshape(crow.shape[0] * 4).view(np.uint32)[lo:hi + 1]
    r0, rx, ry = plane[6], plane[7], plane[8] * j
    g0, gx, gy = plane[9], plane[10], plane[11] * j
    b0, bx, by = plane[12], plane[13], plane[14] * j
    a0, ax, ay = plane[15], plane[16], plane[17] * j
    # Flags as integers and the alpha write as a mask: branches in the loop would stop
    # LLVM from vectorising it.
    ua = np.int64(use_alive)
    keep_a = np.int64(0) if with_alpha else np.int64(255) << SH_A
    if not blend:
        for k in range(n):
            i = xs[k]
            w_ = 1.0 / (wrow + pwx * i)
            old = np.int64(seg[k])
            v = ((np.int64(_unorm8((r0 + rx * i + ry) * w_)) << SH_R)
                 | (np.int64(_unorm8((g0 + gx * i + gy) * w_)) << SH_G)
                 | (np.int64(_unorm8((b0 + bx * i + by) * w_)) << SH_B)
                 | (np.int64(_unorm8((a0 + ax * i + ay) * w_)) << SH_A))
            v = (v & ~keep_a) | (old & keep_a)
            seg[k] = old if ua & (alive[k] ^ 1) else v
        return
    cr, cg, cb, ca = const[0], const[1], const[2], const[3]
    fs, fd, fsa, fda = _row(bw, 0), _row(bw, 1), _row(bw, 2), _row(bw, 3)
    for k in range(n):
        i = xs[k]
        w_ = 1.0 / (wrow + pwx * i)
        old = np.int64(seg[k])
        # The fragment in the framebuffer's 8-bit precision, then blended (color_update).
        sr = _unorm8((r0 + rx * i + ry) * w_) / 255.0
        sg = _unorm8((g0 + gx * i + gy) * w_) / 255.0
        sb = _unorm8((b0 + bx * i + by) * w_) / 255.0
        sa = _unorm8((a0 + ax * i + ay) * w_) / 255.0
        dr = ((old >> SH_R) & 255) / 255.0
        dg = ((old >> SH_G) & 255) / 255.0
        db = ((old >> SH_B) & 255) / 255.0
        da = ((old >> SH_A) & 255) / 255.0
        v = ((np.int64(_unorm8(_blend(fs, fd, sr, dr, cr, sa, da, ca))) << SH_R)
             | (np.int64(_unorm8(_blend(fs, fd, sg, dg, cg, sa, da, ca))) << SH_G)
             | (np.int64(_unorm8(_blend(fs, fd, sb, db, cb, sa, da, ca))) << SH_B)
             | (np.int64(_unorm8(_blend(fsa, fda, sa, da, ca, sa, da, ca))) << SH_A))
        v = (v & ~keep_a) | (old & keep_a)
        seg[k] = old if ua & (alive[k] ^ 1) else v
