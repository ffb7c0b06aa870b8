"""glOrtho(l, r, b, t, n, f): C = C * O (GL 1.5, 2.11.2); l == r, b == t or n == f is INVALID_VALUE.

n and f may be negative or reversed (Mesa 22 agrees).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, error_of, glemu_matrix, mesa_matrix, new_ctx, read_depth,
                       read_rgba, requires_mesa)


def ortho(l, r, b, t, n, f):
    return np.array([[2 / (r - l), 0, 0, -(r + l) / (r - l)],
                     [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                     [0, 0, -2 / (f - n), -(f + n) / (f - n)],
                     [0, 0, 0, 1]])


ARGS = [(0, 64, 0, 48, -1, 1), (-2.5, 1.5, 3, -1, 0.5, 20), (1, -1, -1, 1, 10, -10), (0, 1, 0, 1, -5, -1)]


@pytest.mark.parametrize("args", ARGS)
def test_matrix(ctx, args):
    glMatrixMode(GL_PROJECTION)
    got = glemu_matrix([("glLoadIdentity", ()), ("glOrtho", args)], "GL_PROJECTION_MATRIX")
    assert np.allclose(got, ortho(*args).T.ravel(), rtol=1e-6, atol=1e-7)


@requires_mesa
def test_matches_mesa(ctx):
    calls = [("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()), ("glRotated", (10, 0, 0, 1)),
             ("glOrtho", (-3.0, 5.0, -1.0, 2.0, 0.25, 9.0))]
    assert np.allclose(glemu_matrix(calls, "GL_PROJECTION_MATRIX"), mesa_matrix(calls, "GL_PROJECTION_MATRIX"),
                       rtol=1e-6, atol=1e-7)


def test_pixel_exact_mapping():
    """glOrtho(0, w, 0, h, -1, 1): a rectangle with integer corners covers exactly those pixels;
    eye z = -0.5 maps to z_ndc 0.5, window depth 0.75."""
    new_ctx(16, 12)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 16, 0, 12, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glBegin(GL_QUADS)
    for x, y in [(3, 2), (11, 2), (11, 9), (3, 9)]:
        glVertex3f(x, y, -0.5)
    glEnd()
    want = np.zeros((12, 16), bool)
    want[2:9, 3:11] = True
    assert (read_rgba()[..., 0] == np.where(want, 255, 0)).all()
    assert np.allclose(read_depth()[want], 0.75, atol=1e-6)


BAD = [(1, 1, 0, 1, -1, 1), (0, 1, 2, 2, -1, 1), (0, 1, 0, 1, 3, 3)]


@pytest.mark.parametrize("args", BAD)
def test_bad_args_invalid_value_no_effect(ctx, args):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glScalef(2, 2, 2)
    before = np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).ravel()
    assert_raises_gl(GL_INVALID_VALUE, glOrtho, *args)
    assert error_of(glOrtho, *args) == GL_INVALID_VALUE
    assert (np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).ravel() == before).all()
