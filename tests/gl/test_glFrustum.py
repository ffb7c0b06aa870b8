"""glFrustum(l, r, b, t, n, f): C = C * F with the spec's perspective matrix (GL 1.5, 2.11.2).

n <= 0, f <= 0, l == r, b == t or n == f is INVALID_VALUE (no effect). f < n and l > r are
legal (Mesa 22 agrees).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, error_of, glemu_matrix, mesa_matrix, new_ctx, read_depth,
                       read_rgba, requires_mesa)


def frustum(l, r, b, t, n, f):
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]])


ARGS = [(-1, 1, -1, 1, 1, 3), (-0.5, 1.5, -0.25, 0.75, 0.1, 100.0), (2, -2, -1, 1, 1, 10), (-1, 1, -1, 1, 10, 1)]


@pytest.mark.parametrize("args", ARGS)
def test_matrix(ctx, args):
    glMatrixMode(GL_PROJECTION)
    got = glemu_matrix([("glLoadIdentity", ()), ("glFrustum", args)], "GL_PROJECTION_MATRIX")
    assert np.allclose(got, frustum(*args).T.ravel(), rtol=1e-6, atol=1e-7)


def test_multiplies_current_matrix(ctx):
    glMatrixMode(GL_PROJECTION)
    got = glemu_matrix([("glLoadIdentity", ()), ("glScaled", (2, 3, 4)), ("glFrustum", ARGS[1])],
                       "GL_PROJECTION_MATRIX")
    assert np.allclose(got, (np.diag([2, 3, 4, 1.0]) @ frustum(*ARGS[1])).T.ravel())


@requires_mesa
def test_matches_mesa(ctx):
    calls = [("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()), ("glTranslated", (0.1, 0.2, 0.3)),
             ("glFrustum", (-0.7, 0.3, -0.4, 0.6, 0.5, 50.0))]
    assert np.allclose(glemu_matrix(calls, "GL_PROJECTION_MATRIX"), mesa_matrix(calls, "GL_PROJECTION_MATRIX"),
                       rtol=1e-6, atol=1e-7)


def test_depth_of_a_drawn_quad():
    """With glFrustum(-1, 1, -1, 1, 1, 3), eye z = -2 gives z_ndc = 0.5: window depth 0.75 everywhere."""
    new_ctx(8, 8)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1, 3)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glBegin(GL_QUADS)
    for x, y in [(-2, -2), (2, -2), (2, 2), (-2, 2)]:
        glVertex3f(x, y, -2)
    glEnd()
    assert np.allclose(read_depth(), 0.75, atol=1e-6)
    # a half-size quad at the same depth covers the middle half of the window
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    for x, y in [(-1, -1), (1, -1), (1, 1), (-1, 1)]:
        glVertex3f(x, y, -2)
    glEnd()
    red = read_rgba()[..., 0]
    want = np.zeros((8, 8))
    want[2:6, 2:6] = 255
    assert (red == want).all()


BAD = [(-1, 1, -1, 1, 0, 10), (-1, 1, -1, 1, -1, 10), (-1, 1, -1, 1, 1, 0), (-1, 1, -1, 1, 1, -5),
       (1, 1, -1, 1, 1, 10), (-1, 1, 2, 2, 1, 10), (-1, 1, -1, 1, 2, 2)]


@pytest.mark.parametrize("args", BAD)
def test_bad_args_invalid_value_no_effect(ctx, args):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glTranslatef(1, 2, 3)
    before = np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).ravel()
    assert_raises_gl(GL_INVALID_VALUE, glFrustum, *args)
    assert error_of(glFrustum, *args) == GL_INVALID_VALUE
    assert (np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).ravel() == before).all()
