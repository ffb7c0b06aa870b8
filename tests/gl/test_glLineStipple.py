"""glLineStipple with GL_LINE_STIPPLE (GL 1.1 3.4.2): fragment number c of a line is drawn
where bit floor(c / factor) mod 16 of the pattern is 1. The counter starts at 0 at each
glBegin and at each GL_LINES segment and runs on along strips and loops; a wide line's
column counts once. (Between pixel centres the count follows Mesa: see
tests/mesa/test_diff_stipple.py.)"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba, read_stencil

W, H = 48, 8


@pytest.fixture
def ctx():
    c = new_ctx(W, H)
    pixel_space()
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glColor3f(1, 1, 1)
    yield c


def row(y=2):
    return read_rgba()[y, :, 0] > 0


def model(n, factor, pattern, start=0):
    return np.array([(pattern >> (((start + c) // factor) % 16)) & 1 for c in range(n)], bool)


def hline(x0, x1, y=2.5, mode=GL_LINES):
    glBegin(mode)
    glVertex2f(x0, y)
    glVertex2f(x1, y)
    glEnd()


@pytest.mark.parametrize("factor,pattern", [(1, 0x00FF), (1, 0xA5C3), (2, 0x3333), (3, 0x0F01), (256, 0x0001)])
def test_pattern_and_factor(ctx, factor, pattern):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(factor, pattern)
    hline(0.5, 40.5)
    got = row()
    assert (got[:40] == model(40, factor, pattern)).all() and not got[40:].any()


def test_reverse_direction_counts_from_first_vertex(ctx):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x00FF)
    hline(40.5, 0.5)
    # Fragments at x = 40 .. 1, numbered from x = 40 down.
    assert (row()[1:41][::-1] == model(40, 1, 0x00FF)).all()


def test_strip_continues_lines_restart(ctx):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x0FF0)
    glBegin(GL_LINE_STRIP)
    for x in (0.5, 7.5, 20.5, 30.5):
        glVertex2f(x, 2.5)
    glEnd()
    assert (row()[:30] == model(30, 1, 0x0FF0)).all()
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_LINES)
    for x0, x1 in ((0.5, 7.5), (7.5, 20.5), (20.5, 30.5)):
        glVertex2f(x0, 2.5)
        glVertex2f(x1, 2.5)
    glEnd()
    got = row()
    assert (got[0:7] == model(7, 1, 0x0FF0)).all()
    assert (got[7:20] == model(13, 1, 0x0FF0)).all()
    assert (got[20:30] == model(10, 1, 0x0FF0)).all()


def test_each_begin_restarts(ctx):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x0FF0)
    hline(0.5, 10.5, mode=GL_LINE_STRIP)
    hline(10.5, 30.5, mode=GL_LINE_STRIP)
    got = row()
    assert (got[0:10] == model(10, 1, 0x0FF0)).all()
    assert (got[10:30] == model(20, 1, 0x0FF0)).all()


def test_loop_closing_segment_continues(ctx):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0xA5C3)
    glBegin(GL_LINE_LOOP)
    for x, y in ((0.5, 0.5), (20.5, 0.5), (20.5, 6.5), (0.5, 6.5)):
        glVertex2f(x, y)
    glEnd()
    img = read_rgba()[..., 0] > 0
    m = model(52, 1, 0xA5C3)
    # Counts: bottom x 0..19, right y 0..5, top x 20..1, closing side y 6..1.
    assert (img[0, :20] == m[:20]).all()
    assert (img[0:6, 20] == m[20:26]).all()
    assert (img[6, 1:21][::-1] == m[26:46]).all()
    assert (img[1:7, 0][::-1] == m[46:52]).all()
    assert (m[46:52] != model(6, 1, 0xA5C3)).any()      # a restart would show


def test_wide_line_columns(ctx):
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x00FF)
    glLineWidth(3)
    hline(0.5, 40.5, y=3.5)
    img = read_rgba()[..., 0] > 0
    m = model(40, 1, 0x00FF)
    for y in (2, 3, 4):
        assert (img[y, :40] == m).all()
    assert not img[[0, 1, 5, 6, 7]].any()


def test_stippled_out_fragments_touch_nothing(ctx):
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(2, 0x5555)
    hline(0.5, 40.5)
    assert (read_stencil()[2, :40] == model(40, 2, 0x5555)).all()


def test_disabled_by_default_and_queries(ctx):
    assert not glIsEnabled(GL_LINE_STIPPLE)
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 1
    glLineStipple(0, 0x1234)
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 1          # clamped to [1, 256]
    glLineStipple(1000, 0x12345)
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 256
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0x2345    # low 16 bits
    glLineStipple(1, 0)
    hline(0.5, 40.5)                                           # not enabled: solid
    assert row()[:40].all()


def test_in_begin_is_an_error(ctx):
    glBegin(GL_LINES)
    assert_raises_gl(GL_INVALID_OPERATION, glLineStipple, 1, 0xF0F0)
    glEnd()
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0xFFFF


def test_push_pop_line_bit(ctx):
    glLineStipple(3, 0xF00F)
    glPushAttrib(GL_LINE_BIT)
    glLineStipple(1, 0x1111)
    glEnable(GL_LINE_STIPPLE)
    glPopAttrib()
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0xF00F
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 3
    assert not glIsEnabled(GL_LINE_STIPPLE)


def test_display_list(ctx):
    glNewList(1, GL_COMPILE)
    glLineStipple(2, 0x0F0F)
    glEndList()
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    glCallList(1)
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0x0F0F
