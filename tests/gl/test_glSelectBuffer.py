"""glSelectBuffer and glRenderMode(GL_SELECT) (spec 5.2).

Return values, PyOpenGL's convention (OpenGL/GL/pointers.py, OpenGL/GL/selection.py):
glSelectBuffer returns the uint32 buffer it fills; leaving GL_SELECT, glRenderMode returns
a list of records (near, far in [0, 1] as stored / (2^32 - 1), names list) and raises
GLError(GL_STACK_OVERFLOW) when the records did not fit. With C semantics it returns the
hit count, or -1 on overflow. Depth is stored as z * (2^32 - 1), rounded (the spec's rule;
Mesa truncates a float32 product and wraps z = 1 to 0, tests/mesa/test_diff_select.py).

Selection rasterizes nothing: what counts is what survives clipping and culling.
"""
import ctypes

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, ndc_space, read_rgba

ZMAX = 2 ** 32 - 1


@pytest.fixture
def ndc():
    new_ctx(16, 16)
    ndc_space()


def tri(z=0.0, x=0.0, y=0.0, s=0.5):
    glBegin(GL_TRIANGLES)
    glVertex3f(x - s, y - s, z)
    glVertex3f(x + s, y - s, z)
    glVertex3f(x, y + s, z)
    glEnd()


def select(draw, size=64):
    """(C result of leaving GL_SELECT, the raw buffer)."""
    buf = glSelectBuffer(size)
    assert glRenderMode(GL_SELECT) == 0
    assert glGetIntegerv(GL_RENDER_MODE) == GL_SELECT
    draw()
    with c_errors():
        n = glRenderMode(GL_RENDER)
    return n, buf


def test_returns_uint32_buffer_of_size(ndc):
    buf = glSelectBuffer(12)
    assert isinstance(buf, np.ndarray) and buf.dtype == np.uint32 and buf.shape == (12,)
    assert glGetIntegerv(GL_SELECTION_BUFFER_SIZE) == 12


def test_user_buffers_are_filled(ndc):
    for buf in (np.zeros(8, np.uint32), (ctypes.c_uint * 8)()):
        assert glSelectBuffer(8, buf) is buf
        glRenderMode(GL_SELECT)
        glInitNames()
        glPushName(5)
        tri()
        assert len(glRenderMode(GL_RENDER)) == 1
        assert list(buf)[:4] == [1, 2 ** 31, 2 ** 31, 5]


def test_errors(ndc):
    assert error_of(glSelectBuffer, -1) == GL_INVALID_VALUE
    glSelectBuffer(4)
    glRenderMode(GL_SELECT)
    assert error_of(glSelectBuffer, 4) == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_SELECTION_BUFFER_SIZE) == 4
    glRenderMode(GL_RENDER)
    with c_errors():
        glBegin(GL_POINTS)
        glSelectBuffer(4)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION


def test_select_without_buffer_is_invalid_operation_and_keeps_mode():
    # Mesa records the error and switches anyway; the spec ignores the failing command.
    new_ctx(8, 8)
    assert error_of(glRenderMode, GL_SELECT) == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER


def test_records_and_pyopengl_return(ndc):
    glSelectBuffer(64)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(7)
    tri(0.0)
    glLoadName(8)
    tri(-1.0)
    tri(1.0)
    glPushName(9)
    tri(0.5)
    recs = glRenderMode(GL_RENDER)
    assert [r.names for r in recs] == [[7], [8], [8, 9]]
    assert [(r.near, r.far) for r in recs] == [(2 ** 31 / ZMAX,) * 2, (0.0, 1.0), (round(0.75 * ZMAX) / ZMAX,) * 2]
    near, far, names = recs[2]
    assert names == [8, 9] and (recs[2][0], recs[2][1]) == (near, far)


def test_hit_count_and_raw_layout(ndc):
    def draw():
        glInitNames()
        tri(0.0)            # a hit with an empty stack: a record without names
        glPushName(3)
        tri(0.2)
        glPopName()
    n, buf = select(draw)
    z06 = round(0.6 * ZMAX)
    assert n == 2
    assert list(buf[:7]) == [0, 2 ** 31, 2 ** 31, 1, z06, z06, 3]


def test_min_max_z_over_hits_between_name_changes(ndc):
    def draw():
        glPushName(1)
        tri(-0.5)
        tri(0.5, x=0.2)
        glBegin(GL_LINES)
        glVertex3f(0, 0, 0.9)
        glVertex3f(0.1, 0.1, 0.9)
        glEnd()
    n, buf = select(draw)
    assert n == 1 and list(buf[:4]) == [1, round(0.25 * ZMAX), round(0.95 * ZMAX), 1]


def test_clipped_and_culled_primitives_do_not_hit(ndc):
    def draw():
        glPushName(1)
        tri(x=3.0)                   # outside the view volume
        glBegin(GL_POINTS)
        glVertex3f(0, 0, 1.5)        # beyond the far plane
        glEnd()
        glEnable(GL_CULL_FACE)
        glBegin(GL_TRIANGLES)        # clockwise: a back face, culled
        glVertex3f(-0.5, -0.5, 0)
        glVertex3f(0, 0.5, 0)
        glVertex3f(0.5, -0.5, 0)
        glEnd()
    n, _ = select(draw)
    assert n == 0


def test_z_range_of_clipped_part(ndc):
    # A triangle crossing the near plane: the hit starts at window z 0 (the cut), and a
    # line leaving through the far plane ends at 1.
    def draw():
        glPushName(1)
        glBegin(GL_TRIANGLES)
        glVertex3f(-0.5, -0.5, -2.0)
        glVertex3f(0.5, -0.5, 0.0)
        glVertex3f(0.0, 0.5, 0.0)
        glEnd()
        glLoadName(2)
        glBegin(GL_LINES)
        glVertex3f(0, 0, 0.0)
        glVertex3f(0, 0, 3.0)
        glEnd()
    n, buf = select(draw)
    assert n == 2
    assert list(buf[:8]) == [1, 0, 2 ** 31, 1, 1, 2 ** 31, ZMAX, 2]


def test_depth_range_maps_hits(ndc):
    glDepthRange(0.25, 0.5)
    n, buf = select(lambda: (glPushName(1), tri(0.0)))
    assert n == 1 and list(buf[:3]) == [1, round(0.375 * ZMAX), round(0.375 * ZMAX)]


def test_overflow(ndc):
    def draw():
        glPushName(1)
        tri()
        glLoadName(2)
        tri()
        glLoadName(3)
        tri()
    n, buf = select(draw, size=10)
    assert n == -1
    # What fits is written: two records and the start of the third.
    assert list(buf) == [1, 2 ** 31, 2 ** 31, 1, 1, 2 ** 31, 2 ** 31, 2, 1, 2 ** 31]
    glRenderMode(GL_SELECT)
    glPushName(1)
    tri()
    glLoadName(2)
    tri()
    glLoadName(3)
    tri()
    assert_raises_gl(GL_STACK_OVERFLOW, glRenderMode, GL_RENDER)
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER


def test_nothing_is_drawn(ndc):
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    n, _ = select(lambda: (glPushName(1), glRectf(-1, -1, 1, 1)))
    assert n == 1
    assert read_rgba().max() == 0


def test_reentering_select_reports_and_restarts(ndc):
    glSelectBuffer(16)
    glRenderMode(GL_SELECT)
    glPushName(4)
    tri()
    with c_errors():
        assert glRenderMode(GL_SELECT) == 1
    assert glGetIntegerv(GL_NAME_STACK_DEPTH) == 0
    with c_errors():
        assert glRenderMode(GL_RENDER) == 0


def test_display_list_records_name_calls(ndc):
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glPushName(11)
    tri()
    glPopName()
    glEndList()
    n, buf = select(lambda: glCallList(lst))
    assert n == 1 and list(buf[:4]) == [1, 2 ** 31, 2 ** 31, 11]
