"""Per-fragment operations, in the order the GL specification gives them.

`shade_fragment` runs one fragment at storage pixel (i, j) through alpha test, stencil
test, depth test (the stencil op chosen by the outcome), blending and the write masks.
Scissor and pixel ownership are handled by the rasterizers, which never emit a fragment
outside the raster rectangle.

All word arithmetic is in int64: the plane may be uint8/16/32, and mixing unsigned 64-bit
with signed values would make Numba fall back to floats.
"""
import numpy as np
from numba import njit

from . import codes as C
from . import state as S


@njit(cache=True)
def compare(func, a, b):
    """`a FUNC b`. Stencil: a = ref & mask, b = stored & mask. Depth: a = incoming, b = stored."""
    if func == C.LESS:
        return a < b
    if func == C.LEQUAL:
        return a <= b
    if func == C.EQUAL:
        return a == b
    if func == C.GREATER:
        return a > b
    if func == C.GEQUAL:
        return a >= b
    if func == C.NOTEQUAL:
        return a != b
    if func == C.ALWAYS:
        return True
    return False


@njit(cache=True)
def stencil_op(op, s, ref, smax):
    """The new stencil value for stored value s, before the write mask. smax = 2^bits - 1."""
    if op == C.KEEP:
        return s
    if op == C.ZERO:
        return 0
    if op == C.REPLACE:
        return ref
    if op == C.INCR_SAT:
        return s + 1 if s < smax else smax
    if op == C.DECR_SAT:
        return s - 1 if s > 0 else 0
    if op == C.INVERT:
        return ~s & smax
    if op == C.INCR_WRAP:
        return (s + 1) & smax
    if op == C.DECR_WRAP:
        return (s - 1) & smax
    return s


@njit(cache=True)
def masked(old, new, mask):
    """Write through a bit mask: bits set in mask come from new, the others stay."""
    return (old & ~mask) | (new & mask)


@njit(cache=True)
def blend_factor(f, sr, sg, sb, sa, dr, dg, db, da, cr, cg, cb, ca, comp, is_alpha):
    """One blend factor for colour component comp (0..3)."""
    if f == C.BF_ZERO:
        return 0.0
    if f == C.BF_ONE:
        return 1.0
    s = (sr, sg, sb, sa)[comp]
    d = (dr, dg, db, da)[comp]
    c = (cr, cg, cb, ca)[comp]
    if f == C.BF_SRC_COLOR:
        return s
    if f == C.BF_ONE_MINUS_SRC_COLOR:
        return 1.0 - s
    if f == C.BF_DST_COLOR:
        return d
    if f == C.BF_ONE_MINUS_DST_COLOR:
        return 1.0 - d
    if f == C.BF_SRC_ALPHA:
        return sa
    if f == C.BF_ONE_MINUS_SRC_ALPHA:
        return 1.0 - sa
    if f == C.BF_DST_ALPHA:
        return da
    if f == C.BF_ONE_MINUS_DST_ALPHA:
        return 1.0 - da
    if f == C.BF_SRC_ALPHA_SATURATE:
        if is_alpha:
            return 1.0
        return min(sa, 1.0 - da)
    if f == C.BF_CONSTANT_COLOR:
        return c
    if f == C.BF_ONE_MINUS_CONSTANT_COLOR:
        return 1.0 - c
    if f == C.BF_CONSTANT_ALPHA:
        return ca
    if f == C.BF_ONE_MINUS_CONSTANT_ALPHA:
        return 1.0 - ca
    return 0.0


@njit(cache=True)
def quantise_depth(z, dmax):
    """Window depth in [0, 1] to the plane's integer. Truncation, as llvmpipe converts
    (measured against it: rounding to nearest left us one unit high on half the pixels)."""
    return np.int64(z * dmax)


@njit(cache=True)
def to_unorm8(c):
    if c <= 0.0:
        return 0
    if c >= 1.0:
        return 255
    return int(c * 255.0 + 0.5)


@njit(cache=True)
def clamp01(c):
    if c < 0.0:
        return 0.0
    if c > 1.0:
        return 1.0
    return c


@njit(cache=True)
def shade_fragment(i, j, zq, r, g, b, a, back, ist, fst, color, ds):
    """Run one fragment through the per-fragment operations and write what survives.

    zq is the window depth already quantised to the plane's depth bits. back selects the
    back-face stencil state. Returns True if the fragment reached the colour buffer stage.
    """
    # Alpha test: fragment alpha FUNC reference (both clamped to [0, 1]).
    if ist[S.I_ALPHA_TEST]:
        if not compare(ist[S.I_ALPHA_FUNC], clamp01(a), fst[S.F_ALPHA_REF]):
            return False

    sbits = ist[S.I_STENCIL_BITS]
    dbits = ist[S.I_DEPTH_BITS]
    stencil_on = ist[S.I_STENCIL_TEST] != 0 and sbits > 0
    depth_on = ist[S.I_DEPTH_TEST] != 0 and dbits > 0
    if stencil_on or depth_on:
        word = int(ds[j, i])
        new_word = word
        sshift = ist[S.I_STENCIL_SHIFT]
        smax = (1 << sbits) - 1
        face = S.STENCIL_BACK if back else 0
        s = 0
        ref = 0
        wmask = 0
        if stencil_on:
            s = (word >> sshift) & smax
            ref = ist[S.I_STENCIL_REF + face]
            vmask = ist[S.I_STENCIL_VALUE_MASK + face] & smax
            wmask = (ist[S.I_STENCIL_WRITE_MASK + face] & smax) << sshift
            # Stencil test: (ref & mask) FUNC (stored & mask); on failure apply sfail and kill.
            if not compare(ist[S.I_STENCIL_FUNC + face], ref & vmask, s & vmask):
                ns = stencil_op(ist[S.I_STENCIL_SFAIL + face], s, ref, smax)
                ds[j, i] = masked(word, ns << sshift, wmask)
                return False
        # Depth test: incoming FUNC stored; without depth testing the fragment passes.
        zpass = True
        if depth_on:
            dshift = ist[S.I_DEPTH_SHIFT]
            dmax = (1 << dbits) - 1
            d = (word >> dshift) & dmax
            zpass = compare(ist[S.I_DEPTH_FUNC], zq, d)
            if zpass and ist[S.I_DEPTH_WRITE]:
                new_word = masked(new_word, zq << dshift, dmax << dshift)
        if stencil_on:
            op = ist[S.I_STENCIL_ZPASS + face] if zpass else ist[S.I_STENCIL_ZFAIL + face]
            ns = stencil_op(op, s, ref, smax)
            new_word = masked(new_word, ns << sshift, wmask)
        if new_word != word:
            ds[j, i] = new_word
        if not zpass:
            return False

    cmask = ist[S.I_COLOR_WRITE]
    if cmask == 0:
        return True
    r = clamp01(r)
    g = clamp01(g)
    b = clamp01(b)
    a = clamp01(a)
    if ist[S.I_BLEND]:
        dr = color[j, i, 0] / 255.0
        dg = color[j, i, 1] / 255.0
        db = color[j, i, 2] / 255.0
        da = color[j, i, 3] / 255.0
        cr = fst[S.F_BLEND_COLOR]
        cg = fst[S.F_BLEND_COLOR + 1]
        cb = fst[S.F_BLEND_COLOR + 2]
        ca = fst[S.F_BLEND_COLOR + 3]
        srgb = ist[S.I_BLEND_SRC_RGB]
        drgb = ist[S.I_BLEND_DST_RGB]
        sal = ist[S.I_BLEND_SRC_A]
        dal = ist[S.I_BLEND_DST_A]
        nr = r * blend_factor(srgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 0, False) \
            + dr * blend_factor(drgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 0, False)
        ng = g * blend_factor(srgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 1, False) \
            + dg * blend_factor(drgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 1, False)
        nb = b * blend_factor(srgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 2, False) \
            + db * blend_factor(drgb, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 2, False)
        na = a * blend_factor(sal, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 3, True) \
            + da * blend_factor(dal, r, g, b, a, dr, dg, db, da, cr, cg, cb, ca, 3, True)
        r, g, b, a = nr, ng, nb, na
    # Colour write mask.
    if cmask & C.WRITE_R:
        color[j, i, 0] = to_unorm8(r)
    if cmask & C.WRITE_G:
        color[j, i, 1] = to_unorm8(g)
    if cmask & C.WRITE_B:
        color[j, i, 2] = to_unorm8(b)
    if cmask & C.WRITE_A:
        color[j, i, 3] = to_unorm8(a)
    return True
