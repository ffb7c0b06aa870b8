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


@njit(cache=True, inline='always')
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


@njit(cache=True, inline='always')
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


@njit(cache=True, inline='always')
def masked(old, new, mask):
    """Write through a bit mask: bits set in mask come from new, the others stay."""
    return (old & ~mask) | (new & mask)


@njit(cache=True)
def blend_factor(f, s, d, c, sa, da, ca, is_alpha):
    """One blend factor for one colour component: s, d, c are that component of the
    source, destination and constant colour; sa, da, ca their alphas."""
    if f == C.BF_ZERO:
        return 0.0
    if f == C.BF_ONE:
        return 1.0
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
        return 1.0 if is_alpha else min(sa, 1.0 - da)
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
def blend_component(s, d, c, sa, da, ca, sf, df, is_alpha):
    """s * sfactor + d * dfactor for one component."""
    return (s * blend_factor(sf, s, d, c, sa, da, ca, is_alpha)
            + d * blend_factor(df, s, d, c, sa, da, ca, is_alpha))


@njit(cache=True, inline='always')
def quantise_depth(z, dmax):
    """Window depth in [0, 1] to the plane's integer, as llvmpipe converts it: the product
    z * (2^bits - 1) computed in float32 and rounded to nearest even (measured on Mesa 22:
    this matches its draws and clears at z = 0.1, 1/3, 0.37, 0.5, ...). Planes wider than
    float32's mantissa round in float64."""
    if dmax <= 16777215.0:
        # Through int32: AVX2 converts floats to 32-bit integers only, and the value fits.
        return np.int64(np.int32(np.rint(np.float32(np.float32(z) * np.float32(dmax)))))
    return np.int64(np.rint(z * dmax))


@njit(cache=True, inline='always')
def to_unorm8(c):
    """Colour in [0, 1] to 8 bits as llvmpipe converts: the product c * 255 in float32,
    rounded to nearest even (measured: 0.3 gives 76, where c * 255 + 0.5 gives 77)."""
    if c <= 0.0:
        return 0
    if c >= 1.0:
        return 255
    return int(np.rint(np.float32(np.float32(c) * np.float32(255.0))))


@njit(cache=True, inline='always')
def clamp01(c):
    if c < 0.0:
        return 0.0
    if c > 1.0:
        return 1.0
    return c


@njit(cache=True, inline='always')
def depth_stencil_update(word, zq, stencil_on, depth_on, sfunc, ref, vmask, sfail, zfail, zpass,
                         wmask, smax, sshift, dfunc, dwrite, dmax, dshift):
    """Stencil test, then depth test, the stencil op chosen by the outcome; pure on scalars.

    word is the packed depth/stencil word; vmask and wmask are already cut to the stencil
    bits, wmask shifted into place. Returns (new_word, alive).
    """
    s = (word >> sshift) & smax
    if stencil_on:
        # Stencil test: (ref & mask) FUNC (stored & mask); on failure apply sfail and kill.
        if not compare(sfunc, ref & vmask, s & vmask):
            return masked(word, stencil_op(sfail, s, ref, smax) << sshift, wmask), False
    new_word = word
    # Depth test: incoming FUNC stored; without depth testing the fragment passes.
    zpassed = True
    if depth_on:
        zpassed = compare(dfunc, zq, (word >> dshift) & dmax)
        if zpassed and dwrite:
            new_word = masked(new_word, zq << dshift, dmax << dshift)
    if stencil_on:
        op = zpass if zpassed else zfail
        new_word = masked(new_word, stencil_op(op, s, ref, smax) << sshift, wmask)
    return new_word, zpassed


@njit(cache=True, inline='always')
def logic_op(op, s, d):
    """The logic op `op` (a truth table, codes.py) on 8-bit source s and destination d."""
    v = 0
    if op & 1:
        v |= s & d
    if op & 2:
        v |= s & ~d
    if op & 4:
        v |= ~s & d
    if op & 8:
        v |= ~s & ~d
    return v & 255


@njit(cache=True)
def color_update(color, j, i, r, g, b, a, cmask, blend, srgb, drgb, sal, dal, cr, cg, cb, ca, logic):
    """Blending or the logic op (logic >= 0; it replaces blending, GL 1.1 4.1.7), then the
    colour write mask, for one fragment that passed every test."""
    if logic >= 0:
        # On the framebuffer's 8-bit values, converted as every colour write is.
        if cmask & C.WRITE_R:
            color[j, i, 0] = logic_op(logic, to_unorm8(r), np.int64(color[j, i, 0]))
        if cmask & C.WRITE_G:
            color[j, i, 1] = logic_op(logic, to_unorm8(g), np.int64(color[j, i, 1]))
        if cmask & C.WRITE_B:
            color[j, i, 2] = logic_op(logic, to_unorm8(b), np.int64(color[j, i, 2]))
        if cmask & C.WRITE_A:
            color[j, i, 3] = logic_op(logic, to_unorm8(a), np.int64(color[j, i, 3]))
        return
    if blend:
        # The fragment colour is first converted to the framebuffer's 8-bit precision
        # (GL 1.5 2.14.9), then blended; llvmpipe agrees within one step this way.
        r = to_unorm8(r) / 255.0
        g = to_unorm8(g) / 255.0
        b = to_unorm8(b) / 255.0
        a = to_unorm8(a) / 255.0
        dr = color[j, i, 0] / 255.0
        dg = color[j, i, 1] / 255.0
        db = color[j, i, 2] / 255.0
        da = color[j, i, 3] / 255.0
        nr = blend_component(r, dr, cr, a, da, ca, srgb, drgb, False)
        ng = blend_component(g, dg, cg, a, da, ca, srgb, drgb, False)
        nb = blend_component(b, db, cb, a, da, ca, srgb, drgb, False)
        na = blend_component(a, da, ca, a, da, ca, sal, dal, True)
        r, g, b, a = nr, ng, nb, na
    if cmask & C.WRITE_R:
        color[j, i, 0] = to_unorm8(r)
    if cmask & C.WRITE_G:
        color[j, i, 1] = to_unorm8(g)
    if cmask & C.WRITE_B:
        color[j, i, 2] = to_unorm8(b)
    if cmask & C.WRITE_A:
        color[j, i, 3] = to_unorm8(a)


@njit(cache=True)
def stencil_face_state(ist, back):
    """(func, ref, value mask, sfail, zfail, zpass, shifted write mask) of one face, cut to the bits."""
    sbits = ist[S.I_STENCIL_BITS]
    smax = (1 << sbits) - 1
    face = S.STENCIL_BACK if back else 0
    return (ist[S.I_STENCIL_FUNC + face], ist[S.I_STENCIL_REF + face],
            ist[S.I_STENCIL_VALUE_MASK + face] & smax, ist[S.I_STENCIL_SFAIL + face],
            ist[S.I_STENCIL_ZFAIL + face], ist[S.I_STENCIL_ZPASS + face],
            (ist[S.I_STENCIL_WRITE_MASK + face] & smax) << ist[S.I_STENCIL_SHIFT])


@njit(cache=True)
def shade_fragment(i, j, zq, r, g, b, a, back, ist, fst, color, ds):
    """One fragment through every per-fragment operation, state read from the vectors.

    The triangle rasterizer inlines the same steps with the state hoisted out of its
    loops; points and lines use this. zq is the window depth already quantised.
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
        sfunc, ref, vmask, sfail, zfail, zpass, wmask = stencil_face_state(ist, back)
        word = np.int64(ds[j, i])
        new_word, alive = depth_stencil_update(
            word, zq, stencil_on, depth_on, sfunc, ref, vmask, sfail, zfail, zpass, wmask,
            (1 << sbits) - 1, ist[S.I_STENCIL_SHIFT], ist[S.I_DEPTH_FUNC], ist[S.I_DEPTH_WRITE] != 0,
            (np.int64(1) << dbits) - 1, ist[S.I_DEPTH_SHIFT])
        if new_word != word:
            ds[j, i] = new_word
        if not alive:
            return False
    cmask = ist[S.I_COLOR_WRITE]
    if cmask != 0:
        color_update(color, j, i, r, g, b, a, cmask, ist[S.I_BLEND] != 0,
                     ist[S.I_BLEND_SRC_RGB], ist[S.I_BLEND_DST_RGB], ist[S.I_BLEND_SRC_A],
                     ist[S.I_BLEND_DST_A], fst[S.F_BLEND_COLOR], fst[S.F_BLEND_COLOR + 1],
                     fst[S.F_BLEND_COLOR + 2], fst[S.F_BLEND_COLOR + 3], ist[S.I_LOGIC_OP])
    return True
