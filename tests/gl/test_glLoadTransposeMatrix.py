"""glLoadTransposeMatrix / glMultTransposeMatrix (GL 1.3): the matrix in row-major order,
the same as glLoadMatrix / glMultMatrix of its transpose."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx

ROWS = np.arange(16, dtype=float).reshape(4, 4) + 1   # row-major: ROWS[i, j] is m_ij


def test_load_transpose_is_load_of_the_transpose():
    new_ctx(4, 4)
    glLoadTransposeMatrixf(ROWS)
    # glGet returns column-major: the transpose of the row-major layout.
    np.testing.assert_allclose(np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).reshape(4, 4), ROWS.T)


def test_mult_transpose_multiplies_on_the_right():
    new_ctx(4, 4)
    glTranslatef(1.0, 2.0, 3.0)
    glMultTransposeMatrixd(ROWS.reshape(-1))
    t = np.eye(4)
    t[:3, 3] = (1.0, 2.0, 3.0)
    np.testing.assert_allclose(np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).reshape(4, 4).T, t @ ROWS)


def test_wrong_size_is_invalid_value():
    new_ctx(4, 4)
    assert_raises_gl(GL_INVALID_VALUE, glLoadTransposeMatrixf, np.zeros(9))
