"""gluPickMatrix (GLU 1.2): multiplies the current matrix by the one that maps the
delX x delY window region around (x, y) onto the whole viewport, so that in selection
mode only what is drawn near the pick point is a hit. libGLU issues glTranslatef and
glScalef (float32 factors); a non-positive region size leaves the matrix unchanged.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.fixture
def proj():
    new_ctx(64, 48)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()


def current():
    return np.asarray(glGetDoublev(GL_PROJECTION_MATRIX)).reshape(4, 4).T


def test_matrix(proj):
    gluPickMatrix(10.3, 20.7, 3.0, 5.0, (0, 0, 64, 48))
    f = np.float32
    expect = np.array([[f(64 / 3), 0, 0, f((64 - 2 * 10.3) / 3)],
                       [0, f(48 / 5), 0, f((48 - 2 * 20.7) / 5)],
                       [0, 0, 1, 0], [0, 0, 0, 1]], np.float64)
    assert np.allclose(current(), expect, rtol=0, atol=1e-6)


def test_region_maps_to_the_view_volume(proj):
    # The region's corners, in normalized device coordinates of the unpicked view, land on
    # the corners of [-1, 1]^2.
    vp = (4, 2, 56, 40)
    x, y, dx, dy = 20.0, 30.0, 8.0, 4.0
    gluPickMatrix(x, y, dx, dy, vp)
    m = current()
    for sx, sy in ((-1, -1), (1, 1), (1, -1)):
        wx, wy = x + sx * dx / 2, y + sy * dy / 2
        ndc = np.array([(wx - vp[0]) / vp[2] * 2 - 1, (wy - vp[1]) / vp[3] * 2 - 1, 0.5, 1.0])
        out = m @ ndc
        assert np.allclose(out[:2], (sx, sy), atol=1e-5)


def test_non_positive_size_does_nothing(proj):
    gluPickMatrix(10, 10, 0.0, 5.0, (0, 0, 64, 48))
    gluPickMatrix(10, 10, 5.0, -1.0, (0, 0, 64, 48))
    assert np.array_equal(current(), np.eye(4))


def test_multiplies_current_matrix(proj):
    glScalef(2, 2, 2)
    gluPickMatrix(32, 24, 64, 48, (0, 0, 64, 48))    # the whole viewport: identity
    assert np.allclose(current(), np.diag([2, 2, 2, 1]))


def test_picks_in_selection_mode(proj):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glSelectBuffer(32)
    names = []
    for px in (16, 48):
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPickMatrix(px, 24, 2, 2, (0, 0, 64, 48))
        glRenderMode(GL_SELECT)
        glInitNames()
        glPushName(1)
        glRectf(-1, -1, 0, 1)     # left half of the window
        glLoadName(2)
        glRectf(0, -1, 1, 1)      # right half
        names.append([r.names for r in glRenderMode(GL_RENDER)])
    assert names == [[[1]], [[2]]]
