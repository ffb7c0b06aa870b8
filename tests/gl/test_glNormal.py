"""glNormal3*: the current normal; integer forms map to [-1, 1] (GL 1.x table 2.6)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.mark.parametrize("call, bits", [(glNormal3b, 8), (glNormal3s, 16), (glNormal3i, 32)])
def test_signed_integer_normals_are_scaled(call, bits):
    new_ctx(4, 4)
    top = (1 << (bits - 1)) - 1
    call(top, -top - 1, 0)
    # (2c + 1) / (2^b - 1): the largest value is 1, the smallest -1, zero a little above 0.
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [1.0, -1.0, 1.0 / ((1 << bits) - 1)],
                               rtol=1e-6)


def test_float_normal_is_kept_unnormalised():
    new_ctx(4, 4)
    glNormal3f(0.0, 3.0, 4.0)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [0.0, 3.0, 4.0])


@pytest.mark.parametrize("name, bits", [("glNormal3bv", 8), ("glNormal3sv", 16), ("glNormal3iv", 32)])
def test_vector_forms_scale_as_scalar_forms(name, bits):
    new_ctx(4, 4)
    top = (1 << (bits - 1)) - 1
    globals()[name](np.array([top, 0, -top - 1]))
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [1.0, 1.0 / ((1 << bits) - 1), -1.0],
                               rtol=1e-6)
