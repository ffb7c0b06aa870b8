"""Depth/stencil over a span of one row, without branches, so LLVM can vectorise it.

The state is uniform over a span, so every stencil op is turned once per draw into the
parameters of one arithmetic form,

    op(s) = clamp(((s & mask) ^ flip) + add, lo, hi) & smax

(KEEP: mask all ones; ZERO: mask 0; REPLACE: mask 0, add ref; INCR/DECR: add +-1 clamped to
[0, smax]; the WRAP forms: add +-1 unclamped, wrapped by & smax; INVERT: flip smax), and
the three outcomes' results are selected per pixel. This is the fast twin of
fragment.depth_stencil_update, which tests compare over every state combination.
"""
import numpy as np
from numba import njit

from . import codes as C
from . import state as S
from .fragment import quantise_depth
from .profiles import FAST

_BIG = np.int64(1) << 40
# The fast profile's depth: the plane's value times 2^bits - 1, in 64-bit fixed point with
# FIX_BITS fraction bits, stepped by integer adds along the span. Used while every value
# of the span stays below FIX_LIMIT in magnitude, which planes of up to 24 bits do.
FIX_BITS = 32
FIX_ONE = float(np.int64(1) << FIX_BITS)
FIX_LIMIT = 2.0 ** 61
MAX_F32_DEPTH = 16777215.0


@njit(cache=True)
def op_params(op, ref, smax):
    """(and-mask, flip, add, lo, hi) of a stencil op for the arithmetic form above (the
    multiplier is 0 or 1, applied as a mask: AVX2 has no 64-bit multiply)."""
    if op == C.ZERO:
        return 0, 0, 0, -_BIG, _BIG
    if op == C.REPLACE:
        return 0, 0, ref, -_BIG, _BIG
    if op == C.INCR_SAT:
        return -1, 0, 1, 0, smax
    if op == C.DECR_SAT:
        return -1, 0, -1, 0, smax
    if op == C.INVERT:
        return -1, smax, 0, -_BIG, _BIG
    if op == C.INCR_WRAP:
        return -1, 0, 1, -_BIG, _BIG
    if op == C.DECR_WRAP:
        return -1, 0, -1, -_BIG, _BIG
    return -1, 0, 0, -_BIG, _BIG  # KEEP


@njit(cache=True, inline='always')
def apply_op(s, p, smax):
    v = ((s & p[0]) ^ p[1]) + p[2]
    return min(max(v, p[3]), p[4]) & smax


@njit(cache=True, inline='always')
def cmp_bits(func, a, b):
    """`a FUNC b` as 0/1 without branches (core's codes: LESS=1 | EQUAL=2 | GREATER=4)."""
    return (func & np.int64(a < b)) | ((func >> 1) & np.int64(a == b)) | ((func >> 2) & np.int64(a > b))


@njit(cache=True)
def face_params(ist, back):
    """Everything the span needs about one face: (func, ref & mask, mask, write mask,
    sfail params, zfail params, zpass params, single, (on sfail, on zfail, on zpass),
    single op params). With the test off: ALWAYS and KEEP.

    `single` is 1 when the ops that change the stencil are all one op (the seed's passes:
    KEEP, KEEP, INCR; REPLACE thrice; KEEP, INCR, KEEP), which the span then evaluates
    once per pixel, under the outcome flags, instead of three times."""
    sbits = ist[S.I_STENCIL_BITS]
    smax = (np.int64(1) << sbits) - 1
    face = S.STENCIL_BACK if back else 0
    on = ist[S.I_STENCIL_TEST] != 0 and sbits > 0
    ref = ist[S.I_STENCIL_REF + face]
    vmask = ist[S.I_STENCIL_VALUE_MASK + face] & smax
    keep = op_params(C.KEEP, 0, smax)
    if not on:
        return (np.int64(C.ALWAYS), np.int64(0), np.int64(0), np.int64(0), keep, keep, keep,
                np.int64(1), (np.int64(0), np.int64(0), np.int64(0)), keep)
    wm = ist[S.I_STENCIL_WRITE_MASK + face] & smax
    sf, zf, zp = ist[S.I_STENCIL_SFAIL + face], ist[S.I_STENCIL_ZFAIL + face], ist[S.I_STENCIL_ZPASS + face]
    op = C.KEEP
    single = 1
    for o in (sf, zf, zp):
        if o != C.KEEP:
            if op != C.KEEP and o != op:
                single = 0
            op = o
    if wm == 0:
        op = C.KEEP
        single = 1
    cond = (np.int64(sf == op and op != C.KEEP), np.int64(zf == op and op != C.KEEP),
            np.int64(zp == op and op != C.KEEP))
    return (ist[S.I_STENCIL_FUNC + face], ref & vmask, vmask, wm,
            op_params(sf, ref, smax), op_params(zf, ref, smax), op_params(zp, ref, smax),
            np.int64(single), cond, op_params(op, ref, smax))


@njit(cache=True, inline='always')
def _pixel(word, zq, sshift, smax, dshift, dmax_i, keep_bits, sfunc, refm, vmask, wm,
           psf, pzf, pzp, dfunc, dwe):
    """One pixel, any three ops: (new word, 1 if the fragment survives)."""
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


@njit(cache=True, inline='always')
def _pixel_single(word, zq, sshift, smax, dshift, dmax_i, keep_bits, sfunc, refm, vmask, wm,
                  cond, pone, dfunc, dwe):
    """One pixel when one op serves every outcome that changes the stencil."""
    s = (word >> sshift) & smax
    d = (word >> dshift) & dmax_i
    spass = cmp_bits(sfunc, refm, s & vmask)
    zp = cmp_bits(dfunc, zq, d)
    ok = spass & zp
    hit = (cond[0] & (spass ^ 1)) | (cond[1] & spass & (zp ^ 1)) | (cond[2] & ok)
    v = apply_op(s, pone, smax)
    ns = ((s & ~wm) | (v & wm)) if hit else s
    nd = zq if (ok & dwe) else d
    return (word & keep_bits) | (ns << sshift) | (nd << dshift), ok


@njit(cache=True, error_model='numpy')
def depth_stencil_span(row, lo, hi, xs, zrow, pzx, zlo, zhi, fp, dfunc, dwrite, ist, alive):
    """Stencil test, depth test and the chosen stencil op for pixels lo..hi of one row.

    row: the plane's row (any unsigned dtype); zrow + pzx * i the depth at pixel i; fp from
    face_params; dfunc ALWAYS and dwrite 0 when depth testing is off. alive[i - lo] gets 1
    where the fragment survives (an array of at least hi - lo + 1 entries). xs[k] is
    float(lo + k) (AVX2 cannot convert 64-bit integers to floats in vectors).

    Exact profile: depth is zrow + pzx * i exactly as on the per-fragment path, so the same
    polygon gets the same depths whatever state is on (invariance, spec appendix A). The
    clamp to the depth range is left out when both ends of the span are inside it: the
    float sum and product are monotonic in i, so then every pixel is. Fast profile: the
    fixed-point steps of the module's header, clamped in fixed point.

    Written for LLVM's vectoriser: the loops index a slice from 0 (a possibly negative
    index would add Numba's wraparound select to every access), take no branch per pixel
    that the state decides, and convert depth through int32 (AVX2 converts floats to
    32-bit integers only).
    """
    sshift = ist[S.I_STENCIL_SHIFT]
    smax = (np.int64(1) << ist[S.I_STENCIL_BITS]) - 1
    dshift = ist[S.I_DEPTH_SHIFT]
    dmax_i = (np.int64(1) << ist[S.I_DEPTH_BITS]) - 1
    dmax = float(dmax_i)
    keep_bits = ~((smax << sshift) | (dmax_i << dshift))
    sfunc, refm, vmask, wm, psf, pzf, pzp, single, cond, pone = fp
    dwe = np.int64(dwrite)
    n = hi - lo + 1
    if n <= 0:
        return
    seg = row[lo:hi + 1]
    out = alive[:n]
    z_a = zrow + pzx * lo
    z_b = zrow + pzx * hi
    if single == 0:
        for k in range(n):
            zq = quantise_depth(min(max(zrow + pzx * xs[k], zlo), zhi), dmax)
            seg[k], out[k] = _pixel(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                                    sfunc, refm, vmask, wm, psf, pzf, pzp, dfunc, dwe)
        return
    if ist[S.I_PROFILE] == FAST and dmax <= MAX_F32_DEPTH:
        fa = (z_a * dmax + 0.5) * FIX_ONE
        fb = (z_b * dmax + 0.5) * FIX_ONE
        if abs(fa) < FIX_LIMIT and abs(fb) < FIX_LIMIT:
            z0 = np.int64(fa)
            dz = np.int64(pzx * dmax * FIX_ONE)
            zmin = np.int64((zlo * dmax + 0.5) * FIX_ONE)
            zmax = np.int64((zhi * dmax + 0.5) * FIX_ONE)
            # z0 + dz * k by steps: AVX2 has no 64-bit multiply, and an induction vectorises.
            zf = z0
            for k in range(n):
                zq = min(max(zf, zmin), zmax) >> FIX_BITS
                seg[k], out[k] = _pixel_single(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                                               sfunc, refm, vmask, wm, cond, pone, dfunc, dwe)
                zf += dz
            return
    if dmax <= MAX_F32_DEPTH and zlo <= min(z_a, z_b) and max(z_a, z_b) <= zhi:
        dmax32 = np.float32(dmax)
        for k in range(n):
            zq = np.int64(np.int32(np.rint(np.float32(zrow + pzx * xs[k]) * dmax32)))
            seg[k], out[k] = _pixel_single(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                                           sfunc, refm, vmask, wm, cond, pone, dfunc, dwe)
        return
    for k in range(n):
        zq = quantise_depth(min(max(zrow + pzx * xs[k], zlo), zhi), dmax)
        seg[k], out[k] = _pixel_single(np.int64(seg[k]), zq, sshift, smax, dshift, dmax_i, keep_bits,
                                       sfunc, refm, vmask, wm, cond, pone, dfunc, dwe)
