"""glTranslate{f,d}, glRotate{f,d}, glScale{f,d}: C = C * T (GL 1.5, 2.11.2), checked against the
spec's matrices written out here and against Mesa through PyOpenGL.

glRotate(angle, x, y, z): angle in degrees, counter-clockwise looking down the axis towards
the origin, axis normalized first.
"""
import math as _math

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import glemu_matrix, mesa_matrix, new_ctx, read_rgba, requires_mesa


def translate(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def rotate(angle, x, y, z):
    """The spec's R = u u^T + cos(a) (I - u u^T) + sin(a) S."""
    u = np.array([x, y, z], float)
    u /= np.linalg.norm(u)
    a = _math.radians(angle)
    uu = np.outer(u, u)
    s = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    m = np.eye(4)
    m[:3, :3] = uu + _math.cos(a) * (np.eye(3) - uu) + _math.sin(a) * s
    return m


def as_stored(m):
    return m.T.ravel()


CASES = [
    ("glTranslatef", (1.5, -2.0, 3.25), translate(1.5, -2.0, 3.25)),
    ("glTranslated", (0.1, 0.2, -0.3), translate(0.1, 0.2, -0.3)),
    ("glScalef", (2.0, -0.5, 4.0), scale(2.0, -0.5, 4.0)),
    ("glScaled", (0.0, 1.0, 1e-3), scale(0.0, 1.0, 1e-3)),
    ("glRotatef", (90.0, 0.0, 0.0, 1.0), rotate(90, 0, 0, 1)),
    ("glRotated", (30.0, 1.0, 0.0, 0.0), rotate(30, 1, 0, 0)),
    ("glRotatef", (-45.0, 0.0, 2.0, 0.0), rotate(-45, 0, 1, 0)),
    ("glRotated", (123.0, 1.0, 2.0, 3.0), rotate(123, 1, 2, 3)),
    ("glRotatef", (360.0, 1.0, 1.0, 0.0), np.eye(4)),
]


@pytest.mark.parametrize("name, args, want", CASES, ids=[f"{c[0]}{c[1]}" for c in CASES])
def test_matrix_from_identity(ctx, name, args, want):
    got = glemu_matrix([(name, args)])
    tol = 1e-6            # float32 matrices (as in Mesa) are good enough
    assert np.allclose(got, as_stored(want), atol=tol), got.reshape(4, 4)


def test_composition_right_multiplies(ctx):
    calls = [("glTranslatef", (1, 2, 3)), ("glRotatef", (90, 0, 0, 1)), ("glScalef", (2, 3, 4))]
    want = translate(1, 2, 3) @ rotate(90, 0, 0, 1) @ scale(2, 3, 4)
    assert np.allclose(glemu_matrix(calls), as_stored(want), atol=1e-6)


def test_rotate_direction_in_pixels():
    """Rotating (1, 0) by +90 degrees about z gives (0, 1): counter-clockwise on screen."""
    new_ctx(16, 16)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(90, 0, 0, 1)
    glBegin(GL_POINTS)
    glVertex2f(0.5 + 1 / 16, 1 / 16)        # -> NDC (-1/16, 0.5625): pixel (7, 12)
    glEnd()
    red = read_rgba()[..., 0]
    assert red[12, 7] == 255 and red.sum() == 255


@requires_mesa
def test_matches_mesa(ctx):
    calls = [("glMatrixMode", (GL_MODELVIEW,)), ("glLoadIdentity", ()),
             ("glTranslated", (0.5, -1.25, 2.0)), ("glRotated", (37.5, 0.3, -0.4, 0.866)),
             ("glScaled", (1.5, 0.25, -2.0)), ("glRotatef", (-200.0, 0.0, 1.0, 1.0)),
             ("glTranslatef", (3.0, 0.0, -1.0))]
    ours = glemu_matrix(calls)
    mesa = mesa_matrix(calls)
    assert np.allclose(ours, mesa, atol=1e-5), (ours - mesa).reshape(4, 4)


@requires_mesa
def test_rotate_zero_axis_matches_mesa(ctx):
    """A zero axis has no direction; Mesa leaves the matrix unchanged (the spec is silent)."""
    calls = [("glLoadIdentity", ()), ("glTranslatef", (1, 2, 3)), ("glRotatef", (45.0, 0.0, 0.0, 0.0))]
    assert np.allclose(glemu_matrix(calls), mesa_matrix(calls), atol=1e-6)
