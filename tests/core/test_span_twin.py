"""The vectorisable depth/stencil span against its plain per-fragment twin, over every
comparison function and stencil op, at 1, 4 and 8 stencil bits, masks included; and the
fast profile's fixed-point depth against the exact plane."""
import itertools

import numpy as np
import pytest

from core import codes as C
from core import formats, profiles
from core import state as S
from core.fragment import depth_stencil_update
from core.span import depth_stencil_span, face_params

FORMATS = [formats.D15S1, formats.D24X4S4, formats.D24S8]


def _state(fmt, sfunc, ops, ref, vmask, wmask):
    ps = S.PipelineState()
    i = ps.i
    i[S.I_STENCIL_BITS], i[S.I_STENCIL_SHIFT] = fmt.stencil_bits, fmt.stencil_shift
    i[S.I_DEPTH_BITS], i[S.I_DEPTH_SHIFT] = fmt.depth_bits, fmt.depth_shift
    i[S.I_STENCIL_TEST] = 1
    i[S.I_STENCIL_FUNC], i[S.I_STENCIL_REF], i[S.I_STENCIL_VALUE_MASK] = sfunc, ref, vmask
    i[S.I_STENCIL_SFAIL], i[S.I_STENCIL_ZFAIL], i[S.I_STENCIL_ZPASS] = ops
    i[S.I_STENCIL_WRITE_MASK] = wmask
    return ps


@pytest.mark.parametrize("fmt", FORMATS, ids=lambda f: f.name)
def test_span_matches_per_fragment_steps(fmt):
    rng = np.random.default_rng(fmt.stencil_bits)
    smax, dmax = fmt.stencil_max, fmt.depth_max
    n = 48
    # Stored words: every stencil value, depths around the incoming one (less, equal, greater).
    zq = dmax // 2
    stencil = rng.integers(0, smax + 1, n)
    stencil[: smax + 1 if smax < n else n] = np.arange(min(smax + 1, n))
    depth = zq + rng.integers(-1, 2, n)
    words = ((stencil << fmt.stencil_shift) | (depth << fmt.depth_shift)).astype(fmt.dtype)
    z = zq / dmax
    # Three different ops, and the forms where one op serves every outcome that changes
    # the stencil (the span's single-op loops).
    op_triples = [(op, (op + 3) % 8, (op + 5) % 8) for op in range(8)]
    k = C.KEEP
    op_triples += [t for op in range(1, 8) for t in ((k, k, op), (k, op, k), (op, k, k), (op, op, op), (op, k, op))]
    checked = 0
    for sfunc, dfunc, ops, (ref, vmask, wmask) in itertools.product(
            range(8), range(8), op_triples, [(1, -1, -1), (smax, smax >> 1 | 1, smax ^ 1)]):
        ps = _state(fmt, sfunc, ops, min(ref, smax), vmask, wmask)
        row = words.copy()
        alive = np.zeros(n, np.int64)
        depth_stencil_span(row, 0, n - 1, np.arange(n, dtype=np.float64), z, 0.0, 0.0, 1.0,
                           face_params(ps.i, False), dfunc, True, ps.i, alive)
        fp = face_params(ps.i, False)
        for k in range(n):
            want, ok = depth_stencil_update(
                int(words[k]), int(np.rint(np.float32(np.float32(z) * np.float32(dmax)))), True, True,
                sfunc, min(ref, smax), vmask & smax, ops[0], ops[1], ops[2],
                (wmask & smax) << fmt.stencil_shift, smax, fmt.stencil_shift, dfunc, True, dmax,
                fmt.depth_shift)
            assert int(row[k]) == want and alive[k] == int(ok), (
                f"{fmt.name} sfunc {sfunc} dfunc {dfunc} ops {ops} ref/masks {ref, vmask, wmask} "
                f"stored {int(words[k]):#x}: span {int(row[k]):#x}/{alive[k]}, twin {want:#x}/{ok}")
            checked += 1
        assert fp[0] == sfunc
    assert checked == 8 * 8 * len(op_triples) * 2 * n


def _span_depths(profile, zrow, pzx, n, zlo=0.0, zhi=1.0, fmt=formats.D24S8):
    """Depths the span writes (func ALWAYS, writes on) for z = zrow + pzx * i, i < n."""
    ps = _state(fmt, C.ALWAYS, (C.KEEP, C.KEEP, C.INCR_SAT), 0, -1, -1)
    ps.i[S.I_PROFILE] = profile
    row = np.zeros(n, fmt.dtype)
    alive = np.zeros(n, np.int64)
    depth_stencil_span(row, 0, n - 1, np.arange(n, dtype=np.float64), zrow, pzx, zlo, zhi,
                       face_params(ps.i, False), C.ALWAYS, True, ps.i, alive)
    assert alive.all()
    if fmt.stencil_bits:
        assert ((row.astype(np.int64) >> fmt.stencil_shift) == 1).all()
    return (row.astype(np.int64) >> fmt.depth_shift) & fmt.depth_max


PLANES = [(0.25, 0.0), (0.1, 1e-4), (0.999, -3e-3), (1 / 3, 1 / 7e3), (0.5, 1.7e-7),
          (-0.5, 2e-3), (0.9, 1e-3), (0.0, 0.0), (1.0, 0.0), (2.0, -5.0)]


@pytest.mark.parametrize("zrow, pzx", PLANES)
def test_fast_depth_is_the_nearest_unit_of_the_plane(zrow, pzx):
    """Fast steps depth in fixed point: each pixel gets the unit nearest to the plane
    (clamped to the depth range), away from ties; exact's float32 product is within one
    unit of it."""
    n = 640
    fmt = formats.D24S8
    fast = _span_depths(profiles.FAST, zrow, pzx, n)
    exact = _span_depths(profiles.EXACT, zrow, pzx, n)
    z = np.clip(zrow + pzx * np.arange(n), 0.0, 1.0) * fmt.depth_max
    nearest = np.floor(z + 0.5).astype(np.int64)
    away_from_ties = np.abs(z - np.floor(z) - 0.5) > 1e-4
    assert (fast == nearest)[away_from_ties].all()
    assert np.abs(fast - exact).max() <= 1
    want_exact = np.array([int(np.rint(np.float32(np.float32(v / fmt.depth_max) * np.float32(fmt.depth_max))))
                           for v in z])
    assert (exact == want_exact).all()


def test_fast_depth_keeps_the_range_and_wide_planes():
    """Clamped to a narrowed depth range in fixed point too; a 32-bit plane takes exact's path."""
    fast = _span_depths(profiles.FAST, -0.2, 0.01, 200, zlo=0.25, zhi=0.75)
    exact = _span_depths(profiles.EXACT, -0.2, 0.01, 200, zlo=0.25, zhi=0.75)
    lo, hi = int(np.rint(0.25 * formats.D24S8.depth_max)), int(np.rint(0.75 * formats.D24S8.depth_max))
    assert fast.min() == lo and fast.max() == hi and np.abs(fast - exact).max() <= 1
    wide = [_span_depths(p, 0.1, 1e-4, 100, fmt=formats.D32) for p in (profiles.FAST, profiles.EXACT)]
    assert (wide[0] == wide[1]).all() and wide[0][0] == int(np.rint(0.1 * formats.D32.depth_max))
