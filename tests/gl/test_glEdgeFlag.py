"""glEdgeFlag / glEdgeFlagv (GL 1.5, 2.6.2): a vertex flagged FALSE starts no boundary
edge of an independent triangle, quad or polygon in line mode (and is not drawn in point
mode); strips and fans ignore the flags. The flag is current state, queryable."""
from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, pixel_space, read_rgba

W, H = 16, 16
SQUARE = ((2.3, 2.3), (13.3, 2.3), (13.3, 13.3), (2.3, 13.3))


def _polygon(mode, flags):
    glBegin(mode)
    for v, f in zip(SQUARE, flags):
        glEdgeFlag(f)
        glVertex2f(*v)
    glEnd()
    glEdgeFlag(GL_TRUE)
    return read_rgba()[..., 0] > 0


def test_default_and_query():
    new_ctx(W, H)
    assert glGetBooleanv(GL_EDGE_FLAG)
    glEdgeFlag(GL_FALSE)
    assert not glGetBooleanv(GL_EDGE_FLAG)
    glEdgeFlagv([GL_TRUE])
    assert glGetBooleanv(GL_EDGE_FLAG)


def test_false_flag_removes_its_edge():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    full = _polygon(GL_POLYGON, (True,) * 4)
    glClear(GL_COLOR_BUFFER_BIT)
    cut = _polygon(GL_POLYGON, (True, False, True, True))   # edge 1 -> 2: the right side
    assert full[5:11, 13].all() and not cut[5:11, 13].any()
    assert (cut[5:11, 2] == full[5:11, 2]).all()


def test_quads_and_points():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    lit = _polygon(GL_QUADS, (True, True, False, True))
    assert lit.sum() == 3 and not lit[13, 13]


def test_strips_ignore_flags():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glBegin(GL_TRIANGLE_FAN)
    for v in SQUARE:
        glEdgeFlag(GL_FALSE)
        glVertex2f(*v)
    glEnd()
    assert (read_rgba()[..., 0] > 0).sum() == 4


def _compiled_steps():
    from glemu import context
    return [s[0] for s in context.current().state.lists[1]]


def test_display_list_compiles_flags_like_immediate_mode():
    # glEdgeFlag inside a compiled glBegin/glEnd is a vertex attribute there too: the
    # block is compiled (one batch) and removes the same edge as in immediate mode.
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    immediate = _polygon(GL_POLYGON, (True, False, True, True))
    glClear(GL_COLOR_BUFFER_BIT)
    glNewList(1, GL_COMPILE)
    glBegin(GL_POLYGON)
    for v, f in zip(SQUARE, (True, False, True, True)):
        glEdgeFlag(f)
        glVertex2f(*v)
    glEnd()
    glEndList()
    assert _compiled_steps() == ["block"]
    glCallList(1)
    assert (read_rgba()[..., 0] > 0).tolist() == immediate.tolist()
    assert glGetBooleanv(GL_EDGE_FLAG)      # the list's last flag (TRUE) is current after it


def test_display_list_inherits_the_current_flag_and_leaves_its_last():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glNewList(1, GL_COMPILE)
    glBegin(GL_QUADS)
    for k, v in enumerate(SQUARE):
        if k == 2:
            glEdgeFlag(GL_TRUE)          # only edges 2 -> 3 and 3 -> 0 follow a TRUE flag
        glVertex2f(*v)
    glEnd()
    glEndList()
    glEdgeFlag(GL_FALSE)
    glCallList(1)
    lit = read_rgba()[..., 0] > 0
    assert not lit[5:11, 13].any() and not lit[2, 5:11].any()      # right and bottom: FALSE
    assert lit[13, 5:11].all() and lit[5:11, 2].all()              # top and left: TRUE
    assert glGetBooleanv(GL_EDGE_FLAG)
    glClear(GL_COLOR_BUFFER_BIT)
    glEdgeFlag(GL_TRUE)
    glCallList(1)
    assert (read_rgba()[..., 0] > 0)[5:11, 13].all()


def test_flag_before_a_compiled_block_applies_to_it():
    new_ctx(W, H)
    pixel_space()
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glNewList(1, GL_COMPILE)
    glEdgeFlag(GL_FALSE)
    glBegin(GL_TRIANGLES)
    for v in SQUARE[:3]:
        glVertex2f(*v)
    glEnd()
    glEndList()
    glCallList(1)
    assert not (read_rgba()[..., 0] > 0).any()
    assert not glGetBooleanv(GL_EDGE_FLAG)
