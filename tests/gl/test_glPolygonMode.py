"""glPolygonMode (GL 1.5, 3.5.4): front and back polygons as points, outlines or filled.

Facing and culling are decided on the polygon before it becomes points or lines; the
diagonals of decomposed quads and polygons are not edges; points and lines are unaffected.
"""
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, enum, new_ctx, pixel_space, read_rgba

W, H = 16, 16


def _quad(ccw=True, x0=2.3, y0=2.3, x1=13.3, y1=13.3):
    vs = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    glBegin(GL_QUADS)
    for v in (vs if ccw else vs[::-1]):
        glVertex2f(*v)
    glEnd()


def _lit():
    return read_rgba()[..., 0] > 0


def _loop_pixels():
    """The quad's outline drawn as a GL_LINE_LOOP (what line mode must draw)."""
    glPushMatrix()
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_LINE_LOOP)
    for v in ((2.3, 2.3), (13.3, 2.3), (13.3, 13.3), (2.3, 13.3)):
        glVertex2f(*v)
    glEnd()
    lit = _lit()
    glClear(GL_COLOR_BUFFER_BIT)
    glPopMatrix()
    return lit


def test_default_and_query():
    new_ctx(W, H)
    assert list(glGetIntegerv(GL_POLYGON_MODE)) == [GL_FILL, GL_FILL]
    glPolygonMode(GL_FRONT, GL_LINE)
    assert list(glGetIntegerv(GL_POLYGON_MODE)) == [GL_LINE, GL_FILL]
    glPolygonMode(GL_BACK, GL_POINT)
    assert list(glGetIntegerv(GL_POLYGON_MODE)) == [GL_LINE, GL_POINT]
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    assert list(glGetIntegerv(GL_POLYGON_MODE)) == [GL_FILL, GL_FILL]


def test_bad_enums():
    new_ctx(W, H)
    assert_raises_gl(GL_INVALID_ENUM, glPolygonMode, GL_LEFT, GL_LINE)
    assert_raises_gl(GL_INVALID_ENUM, glPolygonMode, GL_FRONT, GL_LINES)


@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_quad_modes(mode):
    new_ctx(W, H)
    pixel_space()
    loop = _loop_pixels()
    glPolygonMode(GL_FRONT_AND_BACK, enum(mode))
    _quad()
    lit = _lit()
    if mode == "GL_FILL":
        assert lit.sum() == 121
    elif mode == "GL_LINE":
        # the outline as a line loop draws it, not the 0-2 diagonal
        assert (lit == loop).all() and lit.sum() > 36
        assert not lit[5:11, 5:11].any()
    else:
        assert lit.sum() == 4 and lit[2, 2] and lit[13, 13]


@pytest.mark.parametrize("cull", [None, "GL_BACK", "GL_FRONT"])
def test_facing_and_culling_on_the_polygon(cull):
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_POINT)
    if cull:
        glEnable(GL_CULL_FACE)
        glCullFace(enum(cull))
    outline = _loop_pixels().sum()
    _quad(ccw=True)
    front = _lit().sum()
    glClear(GL_COLOR_BUFFER_BIT)
    _quad(ccw=False)
    back = _lit().sum()
    assert front == (0 if cull == "GL_FRONT" else outline)
    assert back == (0 if cull == "GL_BACK" else 4)


def test_points_and_lines_unaffected():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glBegin(GL_LINES)
    glVertex2f(0, 4.5)
    glVertex2f(16, 4.5)
    glEnd()
    assert _lit().sum() == 16


def test_triangle_strip_draws_every_triangle_edge():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glBegin(GL_TRIANGLE_STRIP)
    for v in ((2.3, 2.3), (2.3, 13.3), (13.3, 2.3), (13.3, 13.3)):
        glVertex2f(*v)
    glEnd()
    lit = _lit()
    assert lit[7, 7] or lit[7, 8] or lit[8, 7]     # the shared diagonal is an edge of both


def test_display_list_quads_have_no_diagonal():
    new_ctx(W, H)
    pixel_space()
    loop = _loop_pixels()
    glNewList(1, GL_COMPILE)
    _quad()
    glEndList()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCallList(1)
    assert (_lit() == loop).all()
