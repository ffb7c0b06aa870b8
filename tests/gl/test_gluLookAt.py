"""gluLookAt(eye, centre, up): a rotation taking (centre - eye) to -z and up into the y-z plane,
then a translation by -eye (GLU 1.3, 4.2); compared with the formula and with Mesa's libGLU."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import glemu_matrix, mesa_matrix, requires_mesa


def look_at(ex, ey, ez, cx, cy, cz, ux, uy, uz):
    f = np.array([cx - ex, cy - ey, cz - ez], float)
    f /= np.linalg.norm(f)
    up = np.array([ux, uy, uz], float)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    t = np.eye(4)
    t[:3, 3] = (-ex, -ey, -ez)
    return m @ t


ARGS = [(0, 0, 5, 0, 0, 0, 0, 1, 0), (3, 4, 5, 1, -1, 0.5, 0, 0, 1), (-2, 1, 0.5, 4, 0, -3, 0.2, 1, 0.1),
        (1, 1, 1, 0, 0, 0, 0, 2, 0)]


@pytest.mark.parametrize("args", ARGS)
def test_matrix(ctx, args):
    got = glemu_matrix([("glMatrixMode", (GL_MODELVIEW,)), ("glLoadIdentity", ()), ("gluLookAt", args)])
    assert np.allclose(got, look_at(*args).T.ravel(), atol=1e-5)


def test_eye_goes_to_origin_and_centre_to_minus_z(ctx):
    args = ARGS[2]
    m = glemu_matrix([("glLoadIdentity", ()), ("gluLookAt", args)]).reshape(4, 4).T
    eye = m @ np.array([*args[0:3], 1.0])
    centre = m @ np.array([*args[3:6], 1.0])
    assert np.allclose(eye[:3], 0, atol=1e-5)
    assert np.allclose(centre[:2], 0, atol=1e-5) and centre[2] < 0


@requires_mesa
@pytest.mark.parametrize("args", ARGS)
def test_matches_mesa(ctx, args):
    calls = [("glMatrixMode", (GL_MODELVIEW,)), ("glLoadIdentity", ()), ("glTranslated", (1.0, -2.0, 0.5)),
             ("gluLookAt", args)]
    assert np.allclose(glemu_matrix(calls), mesa_matrix(calls), rtol=1e-6, atol=1e-6)
