"""gluOrtho2D(l, r, b, t) is glOrtho(l, r, b, t, -1, 1) (GLU 1.3, 4.1)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import glemu_matrix, mesa_matrix, new_ctx, read_rgba, requires_mesa

ARGS = [(0.0, 64.0, 0.0, 48.0), (-1.5, 2.5, 3.0, -1.0), (10.0, 20.0, -5.0, 5.0)]


@pytest.mark.parametrize("args", ARGS)
def test_same_as_glOrtho(ctx, args):
    glMatrixMode(GL_PROJECTION)
    a = glemu_matrix([("glLoadIdentity", ()), ("gluOrtho2D", args)], "GL_PROJECTION_MATRIX")
    l, r, b, t = args
    want = np.array([[2 / (r - l), 0, 0, -(r + l) / (r - l)], [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                     [0, 0, -1, 0], [0, 0, 0, 1]])
    assert np.allclose(a, want.T.ravel(), atol=1e-7)


@requires_mesa
@pytest.mark.parametrize("args", ARGS)
def test_matches_mesa(ctx, args):
    calls = [("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()), ("glScaled", (1.0, 0.5, 2.0)),
             ("gluOrtho2D", args)]
    assert np.allclose(glemu_matrix(calls, "GL_PROJECTION_MATRIX"), mesa_matrix(calls, "GL_PROJECTION_MATRIX"),
                       rtol=1e-6, atol=1e-7)


def test_pixel_space_drawing():
    new_ctx(16, 12)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 16, 0, 12)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRecti(1, 1, 4, 3)
    want = np.zeros((12, 16))
    want[1:3, 1:4] = 255
    assert (read_rgba()[..., 0] == want).all()
