"""gluProject, gluUnProject, gluUnProject4 (GLU 1.2 / 1.3), gluGetString, gluCheckExtension.

PyOpenGL's conventions (OpenGL/GLU/projection.py): matrices and viewport default to the
current ones; the results are tuples of floats; where libGLU returns GL_FALSE (clip w of 0,
a singular matrix) a ValueError is raised. gluGetString returns bytes, None for an unknown
name (libGLU's NULL).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.fixture
def view():
    new_ctx(64, 48)
    glViewport(4, 2, 56, 40)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, 56 / 40, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)


def test_project_matches_the_pipeline(view):
    p = np.array([0.3, -0.2, 0.4, 1.0])
    m = np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).reshape(4, 4).T
    pr = np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).reshape(4, 4).T
    c = pr @ m @ p
    ndc = c[:3] / c[3]
    expect = (4 + 56 * (ndc[0] + 1) / 2, 2 + 40 * (ndc[1] + 1) / 2, (ndc[2] + 1) / 2)
    got = gluProject(*p[:3])
    assert all(isinstance(v, float) for v in got)
    assert np.allclose(got, expect, rtol=0, atol=1e-12)


def test_unproject_inverts_project(view):
    for p in ((0.3, -0.2, 0.4), (-1.0, 0.5, 2.0), (0.0, 0.0, 0.0)):
        w = gluProject(*p)
        assert np.allclose(gluUnProject(*w), p, atol=1e-9)


def test_explicit_matrices_and_viewport(view):
    model = np.eye(4)
    proj = np.eye(4)
    assert gluProject(0.5, -0.5, 0.0, model, proj, (0, 0, 100, 50)) == (75.0, 12.5, 0.5)
    assert gluUnProject(75.0, 12.5, 0.5, model, proj, (0, 0, 100, 50)) == (0.5, -0.5, 0.0)


def test_failures_raise_value_error(view):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    with pytest.raises(ValueError):
        gluProject(0.0, 0.0, 0.0)           # at the eye: clip w = 0
    with pytest.raises(ValueError):
        gluUnProject(1, 1, 0.5, np.eye(4), np.zeros((4, 4)), (0, 0, 64, 48))


def test_unproject4(view):
    model = np.eye(4)
    proj = np.eye(4)
    # Depth range [0.5, 1]: window z 0.75 is NDC 0; the result is not divided by w.
    assert gluUnProject4(50.0, 25.0, 0.75, 2.0, model, proj, (0, 0, 100, 50), 0.5, 1.0) == (0.0, 0.0, 0.0, 2.0)


def test_strings():
    assert gluGetString(GLU_VERSION) == b"1.3"
    assert gluGetString(GLU_EXTENSIONS) == b""
    assert gluGetString(5) is None
    assert gluCheckExtension(b"GLU_EXT_a", b"GLU_EXT_ab GLU_EXT_a") == 1
    assert gluCheckExtension(b"GLU_EXT", b"GLU_EXT_ab") == 0
    assert gluCheckExtension("GLU_EXT_a", "GLU_EXT_a") == 1
