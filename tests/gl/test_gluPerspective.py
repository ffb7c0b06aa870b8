"""gluPerspective(fovy, aspect, n, f): multiplies by the GLU 1.3 perspective matrix
(f' = cot(fovy / 2)), compared with the formula and with Mesa's libGLU through PyOpenGL."""
import math

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import glemu_matrix, mesa_matrix, requires_mesa


def perspective(fovy, aspect, n, f):
    c = 1.0 / math.tan(math.radians(fovy) / 2)
    return np.array([[c / aspect, 0, 0, 0], [0, c, 0, 0],
                     [0, 0, (f + n) / (n - f), 2 * f * n / (n - f)], [0, 0, -1, 0]])


ARGS = [(60.0, 1.5, 0.5, 20.0), (45.0, 4 / 3, 1.0, 1000.0), (90.0, 1.0, 0.01, 1e6), (10.0, 0.5, 2.0, 3.0)]


def _calls(args):
    return [("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()), ("glTranslated", (0.0, 0.0, 0.0)),
            ("gluPerspective", args)]


@pytest.mark.parametrize("args", ARGS)
def test_matrix(ctx, args):
    got = glemu_matrix(_calls(args), "GL_PROJECTION_MATRIX")
    assert np.allclose(got, perspective(*args).T.ravel(), rtol=1e-6, atol=1e-7)


@requires_mesa
@pytest.mark.parametrize("args", ARGS + [(60.0, 0.0, 1.0, 10.0), (60.0, 1.0, 5.0, 5.0)])
def test_matches_mesa(ctx, args):
    """Includes the degenerate aspect 0 and n == f, where Mesa's GLU leaves the matrix unchanged."""
    calls = _calls(args)
    calls.insert(2, ("glScaled", (1.0, 2.0, 1.0)))
    assert np.allclose(glemu_matrix(calls, "GL_PROJECTION_MATRIX"), mesa_matrix(calls, "GL_PROJECTION_MATRIX"),
                       rtol=1e-6, atol=1e-7)
