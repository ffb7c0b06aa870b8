"""glCullFace / glFrontFace and GL_CULL_FACE (GL 1.5, 2.14.1 and 3.5.1).

The facing of a polygon comes from the sign of its window-space area: counter-clockwise is
front under glFrontFace(GL_CCW) (the default). Culling discards polygons only: points and
lines are drawn even with GL_FRONT_AND_BACK.
"""
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, enum, error_of, new_ctx, pixel_space, read_rgba

W, H = 16, 8
CCW = [(1, 1), (7, 1), (1, 7)]          # left square half, counter-clockwise in window space
CW = [(9, 1), (9, 7), (15, 1)]          # right half, clockwise


def _draw():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 1, 1)
    glBegin(GL_TRIANGLES)
    for v in CCW + CW:
        glVertex2f(*v)
    glEnd()
    c = read_rgba()[..., 0]
    return bool(c[2, 2]), bool(c[2, 10])      # (ccw drawn, cw drawn)


@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("cull", [None, "GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
def test_cull_table(front, cull):
    new_ctx(W, H)
    pixel_space()
    glFrontFace(enum(front))
    if cull:
        glEnable(GL_CULL_FACE)
        glCullFace(enum(cull))
    ccw_is_front = front == "GL_CCW"
    want = []
    for is_front in (ccw_is_front, not ccw_is_front):
        culled = cull == "GL_FRONT_AND_BACK" or (cull == "GL_FRONT" and is_front) or (cull == "GL_BACK" and not is_front)
        want.append(not culled)
    assert _draw() == tuple(want)


def test_cull_enabled_with_default_mode_culls_back():
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_CULL_FACE)
    assert _draw() == (True, False)


def test_mode_set_while_disabled_does_nothing():
    new_ctx(W, H)
    pixel_space()
    glCullFace(GL_FRONT_AND_BACK)
    assert _draw() == (True, True)


def test_mirroring_transform_flips_facing():
    """Facing is decided in window space: a modelview with negative determinant swaps it."""
    new_ctx(W, H)
    pixel_space()
    glTranslatef(W, 0, 0)
    glScalef(-1, 1, 1)
    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)
    ccw_drawn_mirrored, cw_drawn_mirrored = _draw()
    # the CCW triangle, mirrored to the right half, is now clockwise: culled; the CW one now drawn on the left
    assert (ccw_drawn_mirrored, cw_drawn_mirrored) == (True, False)
    c = read_rgba()[..., 0]
    assert c[2, 13] == 0 and c[2, 5] == 255


def test_front_and_back_keeps_points_and_lines():
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_CULL_FACE)
    glCullFace(GL_FRONT_AND_BACK)
    glColor3f(1, 1, 1)
    glBegin(GL_POINTS)
    glVertex2f(3.5, 5.5)
    glEnd()
    glBegin(GL_LINES)
    glVertex2f(0.5, 0.5)
    glVertex2f(6.5, 0.5)
    glEnd()
    glRectf(8, 2, 12, 6)
    c = read_rgba()[..., 0]
    assert c[5, 3] == 255
    assert (c[0, 0:6] == 255).all()
    assert (c[2:6, 8:12] == 0).all()


def test_defaults_and_queries(ctx):
    assert not glIsEnabled(GL_CULL_FACE)
    assert int(glGetIntegerv(GL_CULL_FACE_MODE)) == GL_BACK
    assert int(glGetIntegerv(GL_FRONT_FACE)) == GL_CCW
    glCullFace(GL_FRONT)
    glFrontFace(GL_CW)
    assert int(glGetIntegerv(GL_CULL_FACE_MODE)) == GL_FRONT
    assert int(glGetIntegerv(GL_FRONT_FACE)) == GL_CW


@pytest.mark.parametrize("bad", [0x0406, 0x0400, 0x0900, 0x1234])   # GL_LEFT, GL_FRONT_LEFT, GL_CW
def test_bad_cull_mode(ctx, bad):
    glCullFace(GL_FRONT)
    assert_raises_gl(GL_INVALID_ENUM, glCullFace, bad)
    assert error_of(glCullFace, bad) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_CULL_FACE_MODE)) == GL_FRONT


@pytest.mark.parametrize("bad", [0x0404, 0x0902, 0x1234])          # GL_FRONT, CCW+1
def test_bad_front_face(ctx, bad):
    glFrontFace(GL_CW)
    assert_raises_gl(GL_INVALID_ENUM, glFrontFace, bad)
    assert error_of(glFrontFace, bad) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_FRONT_FACE)) == GL_CW
