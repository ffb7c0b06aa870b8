"""The vectorisable depth/stencil span against its plain per-fragment twin, over every
comparison function and stencil op, at 1, 4 and 8 stencil bits, masks included."""
import itertools

import numpy as np
import pytest

from core import formats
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
    op_triples = [(op, (op + 3) % 8, (op + 5) % 8) for op in range(8)]
    checked = 0
    for sfunc, dfunc, ops, (ref, vmask, wmask) in itertools.product(
            range(8), range(8), op_triples, [(1, -1, -1), (smax, smax >> 1 | 1, smax ^ 1)]):
        ps = _state(fmt, sfunc, ops, min(ref, smax), vmask, wmask)
        row = words.copy()
        alive = np.zeros(n, np.int64)
        depth_stencil_span(row, 0, n - 1, z, 0.0, 0.0, 1.0, face_params(ps.i, False), dfunc, True, ps.i, alive)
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
    assert checked == 8 * 8 * 8 * 2 * n
