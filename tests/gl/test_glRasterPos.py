"""glRasterPos{2,3,4}{f,d,i,s}[v], glWindowPos{2,3}{f,d,i,s}[v] and glBitmap's move.

GL 1.5 2.13: the raster position goes through the modelview and projection matrices and
the clip test; inside the view volume it is valid and holds window x, y, z (depth range
applied) and clip w, the raster colour is the current colour and the distance the eye
distance; outside it is invalid and the rest of the raster state is kept. glWindowPos
(GL 1.4) sets window coordinates directly (z through the depth range), always valid,
distance 0. glBitmap moves a valid raster position by (xmove, ymove) and never an invalid
one. Checked against Mesa with the same calls (values equal to float precision)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx


def _pos():
    return np.asarray(glGetFloatv(GL_CURRENT_RASTER_POSITION), np.float64).ravel()


def _valid():
    return bool(glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID))


def _perspective():
    glViewport(0, 0, 64, 48)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -0.75, 0.75, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.2, -0.1, -3.0)


def test_initial_state():
    new_ctx(64, 48)
    assert np.allclose(_pos(), [0, 0, 0, 1])
    assert _valid()
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [1, 1, 1, 1])
    assert float(glGetFloatv(GL_CURRENT_RASTER_DISTANCE)) == 0.0


def test_full_transform_depth_range_colour_distance():
    new_ctx(64, 48)
    _perspective()
    glColor4f(0.2, 0.9, 0.4, 0.7)
    glDepthRange(0.2, 0.9)
    glRasterPos3f(-0.5, -0.4, 0.3)
    # eye (-0.3, -0.5, -2.7); clip w 2.7; ndc x -0.3/2.7, y -0.5/2.025, z (11 * 2.7 - 20) / 9 / 2.7
    ex, ey, ez = -0.3, -0.5, -2.7
    ndc = np.array([ex / 2.7, ey / (0.75 * 2.7), (-(11 / 9) * ez - 20 / 9) / 2.7])
    want = [32 * (1 + ndc[0]), 24 * (1 + ndc[1]), 0.2 + 0.7 * (ndc[2] + 1) / 2, 2.7]
    assert np.allclose(_pos(), want, atol=1e-5)
    assert _valid()
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0.2, 0.9, 0.4, 0.7])
    assert np.isclose(float(glGetFloatv(GL_CURRENT_RASTER_DISTANCE)), np.sqrt(ex ** 2 + ey ** 2 + ez ** 2))
    # The colour is latched: changing the current colour afterwards does not change it.
    glColor3f(1, 0, 0)
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0.2, 0.9, 0.4, 0.7])


@pytest.mark.parametrize("v", [(10.0, 0.0, 0.0), (0.0, 0.0, 5.0), (0.0, 0.0, -20.0), (0.0, -9.0, 0.0)])
def test_outside_view_volume_is_invalid_and_keeps_state(v):
    new_ctx(64, 48)
    _perspective()
    glColor3f(0.5, 0.5, 0.5)
    glRasterPos3f(0.0, 0.0, 0.0)
    before = _pos()
    glColor3f(1, 0, 0)
    glRasterPos3f(*v)
    assert not _valid()
    assert np.allclose(_pos(), before)
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0.5, 0.5, 0.5, 1.0])
    # A later position inside makes it valid again.
    glRasterPos3f(0.0, 0.0, 0.0)
    assert _valid()


def test_all_variants_agree():
    new_ctx(40, 40)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 40, 0, 40, -10, 10)
    forms = [
        (glRasterPos2f, (3, 4)), (glRasterPos2d, (3, 4)), (glRasterPos2i, (3, 4)), (glRasterPos2s, (3, 4)),
        (glRasterPos2fv, ([3, 4],)), (glRasterPos2dv, ([3, 4],)), (glRasterPos2iv, ([3, 4],)),
        (glRasterPos2sv, ([3, 4],)), (glRasterPos3f, (3, 4, 0)), (glRasterPos3iv, ([3, 4, 0],)),
        (glRasterPos4f, (6, 8, 0, 2)), (glRasterPos4dv, ([6, 8, 0, 2],)), (glRasterPos, (3, 4)),
    ]
    for fn, args in forms:
        glRasterPos2f(0, 0)
        fn(*args)
        p = _pos()
        assert np.allclose(p[:3], [3, 4, 0.5]), fn.__name__


def test_window_pos():
    new_ctx(64, 48)
    _perspective()
    glDepthRange(0.2, 0.9)
    glColor3f(0.1, 0.2, 0.3)
    for fn, args in [(glWindowPos3f, (5.5, 6.5, 0.5)), (glWindowPos3fv, ([5.5, 6.5, 0.5],)),
                     (glWindowPos3d, (5.5, 6.5, 0.5)), (glWindowPos3dv, ([5.5, 6.5, 0.5],))]:
        glRasterPos3f(0, 0, 100)        # invalid first
        fn(*args)
        assert _valid()
        assert np.allclose(_pos(), [5.5, 6.5, 0.55, 1.0])
    glWindowPos2i(-3, 70)               # outside the window is still valid
    assert _valid() and np.allclose(_pos(), [-3, 70, 0.2, 1.0])
    glWindowPos3s(1, 2, 3)              # z clamped to [0, 1] before the depth range
    assert np.allclose(_pos(), [1, 2, 0.9, 1.0])
    assert float(glGetFloatv(GL_CURRENT_RASTER_DISTANCE)) == 0.0
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_COLOR), [0.1, 0.2, 0.3, 1.0])
    glWindowPos2fARB(4.0, 5.0)
    assert np.allclose(_pos()[:2], [4, 5])


def test_bitmap_moves_valid_position_only():
    new_ctx(64, 48)
    glWindowPos2f(5.5, 6.5)
    glBitmap(0, 0, 0, 0, 3.25, -1.5, None)
    assert np.allclose(_pos()[:2], [8.75, 5.0])
    _perspective()
    glRasterPos3f(0, 0, 100)
    before = _pos()
    glBitmap(0, 0, 0, 0, 10, 10, None)
    assert not _valid() and np.allclose(_pos(), before)


def test_errors():
    new_ctx(8, 8)
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glRasterPos2f, 0, 0)
    glEnd()
    assert_raises_gl(GL_INVALID_VALUE, glBitmap, -1, 0, 0, 0, 0, 0, None)
