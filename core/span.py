"""Depth/stencil over a span of one row, without branches, so LLVM can vectorise it.

The state is uniform over a span, so every stencil op is turned once per draw into the
parameters of one arithmetic form,

    op(s) = clamp(((s * mul) ^ flip) + add, lo, hi) & smax

(KEEP: mul 1; ZERO: mul 0; REPLACE: mul 0, add ref; INCR/DECR: add +-1 clamped to
[0, smax]; the WRAP forms: add +-1 unclamped, wrapped by & smax; INVERT: flip smax), and
the three outcomes' results are selected per pixel. This is the fast twin of
fragment.depth_stencil_update, which tests compare over every state combination.
"""
import numpy as np
from numba import njit

from . import codes as C
from . import state as S
from .fragment import quantise_depth

_BIG = np.int64(1) << 40


@njit(cache=True)
def op_params(op, ref, smax):
    """(mul, flip, add, lo, hi) of a stencil op for the arithmetic form above."""
    if op == C.ZERO:
        return 0, 0, 0, -_BIG, _BIG
    if op == C.REPLACE:
        return 0, 0, ref, -_BIG, _BIG
    if op == C.INCR_SAT:
        return 1, 0, 1, 0, smax
    if op == C.DECR_SAT:
        return 1, 0, -1, 0, smax
    if op == C.INVERT:
        return 1, smax, 0, -_BIG, _BIG
    if op == C.INCR_WRAP:
        return 1, 0, 1, -_BIG, _BIG
    if op == C.DECR_WRAP:
        return 1, 0, -1, -_BIG, _BIG
    return 1, 0, 0, -_BIG, _BIG  # KEEP


@njit(cache=True, inline='always')
def apply_op(s, p, smax):
    v = ((s * p[0]) ^ p[1]) + p[2]
    return min(max(v, p[3]), p[4]) & smax


@njit(cache=True, inline='always')
def cmp_bits(func, a, b):
    """`a FUNC b` as 0/1 without branches (core's codes: LESS=1 | EQUAL=2 | GREATER=4)."""
    return (func & np.int64(a < b)) | ((func >> 1) & np.int64(a == b)) | ((func >> 2) & np.int64(a > b))


@njit(cache=True)
def face_params(ist, back):
    """Everything the span needs about one face: (func, ref & mask, mask, write mask,
    sfail params, zfail params, zpass params). With the test off: ALWAYS and KEEP."""
    sbits = ist[S.I_STENCIL_BITS]
    smax = (np.int64(1) << sbits) - 1
    face = S.STENCIL_BACK if back else 0
    on = ist[S.I_STENCIL_TEST] != 0 and sbits > 0
    ref = ist[S.I_STENCIL_REF + face]
    vmask = ist[S.I_STENCIL_VALUE_MASK + face] & smax
    if not on:
        keep = op_params(C.KEEP, 0, smax)
        return np.int64(C.ALWAYS), np.int64(0), np.int64(0), np.int64(0), keep, keep, keep
    return (ist[S.I_STENCIL_FUNC + face], ref & vmask, vmask, ist[S.I_STENCIL_WRITE_MASK + face] & smax,
            op_params(ist[S.I_STENCIL_SFAIL + face], ref, smax),
            op_params(ist[S.I_STENCIL_ZFAIL + face], ref, smax),
            op_params(ist[S.I_STENCIL_ZPASS + face], ref, smax))


@njit(cache=True, inline='always')
def _pixel(word, zq, sshift, smax, dshift, dmax_i, keep_bits, sfunc, refm, vmask, wm,
           psf, pzf, pzp, dfunc, dwe):
    """One pixel of the span: (new word, 1 if the fragment survives)."""
    s = (word >> sshift) & smax
    d = (word >> dshift) & dmax_i
    spass = cmp_bits(sfunc, refm, s & vmask)
    zp = cmp_bits(dfunc, zq, d)
    v_sf = apply_op(s, psf, smax)
    v_zf = apply_op(s, pzf, smax)
    v_zp = apply_op(s, pzp, smax)
    v = v_zp if zp else v_zf
    v = v if spass else v_sf
    ns = (s & ~wm) | (v & wm)
    ok = spass & zp
    nd = zq if (ok & dwe) else d
    return (word & keep_bits) | (ns << sshift) | (nd << dshift), ok


@njit(cache=True)
def depth_stencil_span(row, lo, hi, zrow, pzx, zlo, zhi, fp, dfunc, dwrite, ist, alive):
    """Stencil test, depth test and the chosen stencil op for pixels lo..hi of one row.

    row: the plane's row (any unsigned dtype); zrow + pzx * i the depth at pixel i; fp from
    face_params; dfunc ALWAYS and dwrite 0 when depth testing is off. alive[i - lo] gets 1
    where the fragment survives (an array of at least hi - lo + 1 entries, or empty).

    Depth is zrow + pzx * i exactly as on the per-fragment path, so the same polygon gets
    the same depths whatever state is on (invariance, spec appendix A).

    Written for LLVM's vectoriser: the loops index a slice from 0 (a possibly negative
    index would add Numba's wraparound select to every access) and recording `alive` is a
    loop of its own (a conditional store inside the loop also stops it).
    """
    sshift = ist[S.I_STENCIL_SHIFT]
    smax = (np.int64(1) << ist[S.I_STENCIL_BITS]) - 1
    dshift = ist[S.I_DEPTH_SHIFT]
    dmax_i = (np.int64(1) << ist[S.I_DEPTH_BITS]) - 1
    dmax = float(dmax_i)
    keep_bits = ~((smax << sshift) | (dmax_i << dshift))
    sfunc, refm, vmask, wm, psf, pzf, pzp = fp
    dwe = np.int64(dwrite)
    seg = row[lo:hi + 1]
    if alive.shape[0] > 0:
        for k in range(seg.shape[0]):
            zq = quantise_depth(min(max(zrow + pzx * (lo + k), zlo), zhi), dmax)
            seg[k], alive[k] = _pixel(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                                      sfunc, refm, vmask, wm, psf, pzf, pzp, dfunc, dwe)
    else:
        for k in range(seg.shape[0]):
            zq = quantise_depth(min(max(zrow + pzx * (lo + k), zlo), zhi), dmax)
            seg[k], _ = _pixel(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                               sfunc, refm, vmask, wm, psf, pzf, pzp, dfunc, dwe)
