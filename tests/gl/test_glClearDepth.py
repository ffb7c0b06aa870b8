"""glClearDepth: clamped to [0, 1] (GL 1.5, 4.2.3), stored at the buffer's precision."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import new_ctx, read_depth


def test_default_is_one(ctx):
    assert float(glGetFloatv(GL_DEPTH_CLEAR_VALUE)) == 1.0
    glClear(GL_DEPTH_BUFFER_BIT)
    assert (read_depth() == 1.0).all()


@pytest.mark.parametrize("value, clamped", [(0.5, 0.5), (0.0, 0.0), (0.3, 0.3), (5.0, 1.0), (-2.0, 0.0),
                                            (1.0, 1.0)])
def test_value_clamped_in_query_and_buffer(value, clamped):
    new_ctx(8, 6)
    glClearDepth(value)
    assert float(glGetDoublev(GL_DEPTH_CLEAR_VALUE)) == pytest.approx(clamped, abs=1e-7)
    glClear(GL_DEPTH_BUFFER_BIT)
    assert np.allclose(read_depth(), clamped, atol=1.0 / (2 ** 24 - 1))


@pytest.mark.parametrize("fmt, bits", [("D16", 16), ("D15S1", 15), ("D24S8", 24), ("D24X8", 24)])
def test_precision_of_buffer(fmt, bits):
    new_ctx(8, 6, ds_format=formats.FORMATS[fmt])
    assert int(glGetIntegerv(GL_DEPTH_BITS)) == bits
    top = (1 << bits) - 1
    # 0.37 and 0.66 are far from a half step at 15, 16 and 24 bits, so they tell rounding from truncation
    for value in (0.37, 0.66, 0.81, 0.123, 1.0, 0.0):
        glClearDepth(value)
        glClear(GL_DEPTH_BUFFER_BIT)
        # Spec 2.11.1: k / (2^m - 1) represents the value; nearest k (Mesa 22 rounds to nearest).
        # GL_UNSIGNED_INT returns round(k / top * (2^32 - 1)); its top `bits` bits are the stored k
        ui = np.asarray(glReadPixels(0, 0, 8, 6, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)).astype(np.int64).ravel()
        k = ui >> (32 - bits)
        assert (k == k[0]).all()
        assert abs(k[0] - value * top) <= 0.5 + 1e-6, f"{fmt}: clear {value} stored {k[0]}, want {value * top}"
        assert read_depth()[0, 0] == pytest.approx(k[0] / top, abs=1e-7)
