"""glClipPlane / glGetClipPlane and GL_CLIP_PLANEi (GL 1.5, 2.11).

The plane is transformed by the inverse of the modelview matrix current at the call and
kept in eye coordinates; a vertex is inside where p_eye . v_eye >= 0. Polygons and lines
are clipped, points outside are discarded. Later modelview changes do not move the plane;
the projection does not enter (clipping happens in eye space).
"""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, full_quad, new_ctx, pixel_space, read_rgba

W, H = 16, 8


def _lit():
    return read_rgba()[..., 0] > 0


def test_defaults_and_get():
    new_ctx(W, H)
    assert glGetIntegerv(GL_MAX_CLIP_PLANES) == 6
    for p in range(6):
        assert not glIsEnabled(GL_CLIP_PLANE0 + p)
        assert np.array_equal(glGetClipPlane(GL_CLIP_PLANE0 + p), [0, 0, 0, 0])
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(2.0, 0.0, 0.0)
    glClipPlane(GL_CLIP_PLANE3, (1.0, 0.0, 0.0, -1.0))      # object x >= 1 -> eye x >= 3
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE3), [1.0, 0.0, 0.0, -3.0])


def test_bad_plane():
    new_ctx(W, H)
    assert_raises_gl(GL_INVALID_ENUM, glClipPlane, GL_CLIP_PLANE0 + 6, (1, 0, 0, 0))
    assert_raises_gl(GL_INVALID_ENUM, glGetClipPlane, GL_LIGHT0)


def test_half_plane_clips_quad():
    new_ctx(W, H)
    pixel_space()
    glClipPlane(GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 6.0))      # keep x <= 6
    glEnable(GL_CLIP_PLANE0)
    full_quad()
    lit = _lit()
    assert lit[:, :6].all() and not lit[:, 6:].any()
    glDisable(GL_CLIP_PLANE0)
    glClear(GL_COLOR_BUFFER_BIT)
    full_quad()
    assert _lit().all()


def test_two_planes_and_later_modelview():
    new_ctx(W, H)
    pixel_space()
    glClipPlane(GL_CLIP_PLANE1, (1.0, 0.0, 0.0, -4.0))      # x >= 4
    glClipPlane(GL_CLIP_PLANE5, (0.0, -1.0, 0.0, 6.0))      # y <= 6
    glEnable(GL_CLIP_PLANE1)
    glEnable(GL_CLIP_PLANE5)
    glTranslatef(1.0, 0.0, 0.0)                             # moves the quad, not the planes
    glBegin(GL_QUADS)
    for v in ((-1, 0), (15, 0), (15, 8), (-1, 8)):
        glVertex2f(*v)
    glEnd()
    lit = _lit()
    assert lit[:6, 4:].all() and not lit[6:].any() and not lit[:, :4].any()


def test_lines_clipped_points_discarded():
    new_ctx(W, H)
    pixel_space()
    glClipPlane(GL_CLIP_PLANE2, (-1.0, 0.0, 0.0, 8.0))      # x <= 8
    glEnable(GL_CLIP_PLANE2)
    glBegin(GL_LINES)
    glVertex2f(0.0, 2.5)
    glVertex2f(16.0, 2.5)
    glEnd()
    glBegin(GL_POINTS)
    glVertex2f(4.5, 5.5)
    glVertex2f(12.5, 5.5)
    glEnd()
    lit = _lit()
    assert lit[2, :8].all() and not lit[2, 8:].any()
    assert lit[5, 4] and not lit[5, 12]


def test_plane_independent_of_projection():
    """Clipping is in eye space: changing the projection after glClipPlane moves the
    geometry and the plane together."""
    new_ctx(W, H)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 16, 0, 8, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClipPlane(GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 4.0))      # eye x <= 4
    glEnable(GL_CLIP_PLANE0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 8, 0, 8, -1, 1)                               # twice the scale in x
    glMatrixMode(GL_MODELVIEW)
    glBegin(GL_QUADS)
    for v in ((0, 0), (8, 0), (8, 8), (0, 8)):
        glVertex2f(*v)
    glEnd()
    lit = _lit()
    assert lit[:, :8].all() and not lit[:, 8:].any()


def test_line_mode_draws_the_cut_edge():
    """A polygon in line mode cut by a plane: the cut is a new boundary edge (spec 2.13)."""
    new_ctx(W, H)
    pixel_space()
    glClipPlane(GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 8.2))      # x <= 8.2
    glEnable(GL_CLIP_PLANE0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glBegin(GL_QUADS)
    for v in ((1.3, 1.3), (14.3, 1.3), (14.3, 6.3), (1.3, 6.3)):
        glVertex2f(*v)
    glEnd()
    lit = _lit()
    assert lit[2:6, 8].all() and not lit[:, 9:].any()
    assert lit[2:6, 1].all() and not lit[2:6, 2:8].any()
