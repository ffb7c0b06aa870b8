"""Display lists (GL 1.5 5.4): glGenLists, glNewList/glEndList, glCallList(s), glListBase,
glIsList, glDeleteLists, and which calls are executed at once instead of compiled."""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from contexts import make_ctx
from glhelpers import assert_raises_gl

W = H = 16


@pytest.fixture
def c():
    ctx = make_ctx(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, W, 0, H, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    return ctx


def rgba():
    return np.asarray(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(H, W, 4)


def stencil():
    return np.asarray(glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)).reshape(H, W)


def square(x0, y0, x1, y1):
    glBegin(GL_QUADS)
    glVertex2f(x0, y0)
    glVertex2f(x1, y0)
    glVertex2f(x1, y1)
    glVertex2f(x0, y1)
    glEnd()


def test_gen_is_delete(c):
    first = glGenLists(3)
    assert first >= 1
    assert glGenLists(0) == 0
    assert glIsList(first)              # GL 1.5 5.4: the names are empty lists (as Mesa)
    glNewList(first + 1, GL_COMPILE)
    glEndList()
    assert glIsList(first + 1)
    glDeleteLists(first, 2)
    assert not glIsList(first) and not glIsList(first + 1) and glIsList(first + 2)
    # Names are never reused: the next ones lie above the largest used (as Mesa).
    assert glGenLists(2) == first + 3
    glNewList(first + 50, GL_COMPILE)
    glEndList()
    assert glGenLists(1) == first + 51


def test_gen_lists_limits(c):
    assert_raises_gl(GL_INVALID_VALUE, glGenLists, -1)
    assert_raises_gl(GL_OUT_OF_MEMORY, glGenLists, 2 ** 31 - 1)
    first = glGenLists(1)
    glDeleteLists(1, 2 ** 31 - 1)       # a huge range deletes what is there, at once
    assert not glIsList(first)


def test_compile_records_without_drawing(c):
    glNewList(1, GL_COMPILE)
    glColor3f(1, 0, 0)
    square(2, 2, 10, 10)
    glEndList()
    assert (rgba() == 0).all()
    assert tuple(glGetFloatv(GL_CURRENT_COLOR)) == (1.0, 1.0, 1.0, 1.0)  # glColor was compiled
    glCallList(1)
    img = rgba()
    assert (img[2:10, 2:10] == [255, 0, 0, 255]).all() and (img[10:, :] == 0).all()
    assert tuple(glGetFloatv(GL_CURRENT_COLOR)) == (1.0, 0.0, 0.0, 1.0)  # left as the calls leave it


def test_compile_and_execute_draws_once(c):
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glNewList(1, GL_COMPILE_AND_EXECUTE)
    square(0, 0, 8, 8)
    glEndList()
    assert stencil()[4, 4] == 1
    glCallList(1)
    assert stencil()[4, 4] == 2


def test_inherited_colour_comes_from_replay_time(c):
    glNewList(1, GL_COMPILE)
    glBegin(GL_TRIANGLES)               # no colour inside: the current colour at replay
    glVertex2f(0, 0)
    glVertex2f(16, 0)
    glVertex2f(0, 16)
    glEnd()
    glEndList()
    glColor3f(0, 0, 1)
    glCallList(1)
    assert tuple(rgba()[2, 2]) == (0, 0, 255, 255)
    glColor3f(0, 1, 0)
    glCallList(1)
    assert tuple(rgba()[2, 2]) == (0, 255, 0, 255)


def test_matrices_apply_at_replay(c):
    glNewList(1, GL_COMPILE)
    square(0, 0, 4, 4)
    glEndList()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    for k in range(3):
        glPushMatrix()
        glTranslatef(5 * k, 5 * k, 0)
        glCallList(1)
        glPopMatrix()
    s = stencil()
    assert s[1, 1] == 1 and s[6, 6] == 1 and s[11, 11] == 1 and s[1, 6] == 0
    assert s.sum() == 3 * 16


def test_state_calls_and_glu_are_recorded(c):
    glNewList(1, GL_COMPILE)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 2 * W, 0, 2 * H)      # recorded as the matrix calls it makes
    glMatrixMode(GL_MODELVIEW)
    glEndList()
    assert not glIsEnabled(GL_DEPTH_TEST)
    glCallList(1)
    assert glIsEnabled(GL_DEPTH_TEST)
    assert np.allclose(glGetDoublev(GL_PROJECTION_MATRIX)[0, 0], 2.0 / (2 * W))


def test_nested_lists_and_call_lists_with_base(c):
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glNewList(10, GL_COMPILE)
    square(0, 0, 2, 2)
    glEndList()
    glNewList(11, GL_COMPILE)
    glCallList(10)                       # recorded, run when 11 runs
    square(2, 0, 4, 2)
    glEndList()
    glNewList(12, GL_COMPILE)
    square(4, 0, 6, 2)
    glEndList()
    glListBase(10)
    assert int(glGetIntegerv(GL_LIST_BASE)) == 10
    glCallLists([1, 2])                  # PyOpenGL form: lists 11 and 12
    glCallLists(1, GL_UNSIGNED_BYTE, bytes([0]))   # C form: list 10
    s = stencil()
    assert s[0, 0] == 2 and s[0, 3] == 1 and s[0, 5] == 1 and s[0, 7] == 0


def test_recursion_is_bounded(c):
    glNewList(1, GL_COMPILE)
    glCallList(1)
    glEndList()
    glCallList(1)                        # must return: nesting stops at GL_MAX_LIST_NESTING
    assert int(glGetIntegerv(GL_MAX_LIST_NESTING)) >= 64


def test_immediate_commands_run_while_compiling(c):
    glNewList(1, GL_COMPILE)
    assert int(glGetIntegerv(GL_LIST_INDEX)) == 1
    assert int(glGetIntegerv(GL_LIST_MODE)) == GL_COMPILE
    assert not glIsEnabled(GL_BLEND)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    assert int(glGetIntegerv(GL_PACK_ALIGNMENT)) == 1
    assert np.asarray(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)).size == 4
    glEndList()
    assert int(glGetIntegerv(GL_LIST_INDEX)) == 0


def test_errors():
    make_ctx(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    assert_raises_gl(GL_INVALID_VALUE, glNewList, 0, GL_COMPILE)
    assert_raises_gl(GL_INVALID_ENUM, glNewList, 1, GL_RENDER)
    assert_raises_gl(GL_INVALID_OPERATION, glEndList)
    assert_raises_gl(GL_INVALID_VALUE, glGenLists, -1)
    glNewList(1, GL_COMPILE)
    assert_raises_gl(GL_INVALID_OPERATION, glNewList, 2, GL_COMPILE)
    glEndList()
    assert glIsList(1) and not glIsList(2)


def test_compiled_errors_are_raised_at_execution(c):
    glNewList(1, GL_COMPILE)
    glDepthFunc(0x1234)                  # recorded, not checked yet
    glEndList()
    assert_raises_gl(GL_INVALID_ENUM, glCallList, 1)
    assert int(glGetIntegerv(GL_DEPTH_FUNC)) == GL_LESS


def test_list_inside_begin_end_supplies_vertices(c):
    glNewList(1, GL_COMPILE)
    glVertex2f(16, 0)
    glVertex2f(0, 16)
    glEndList()
    glColor3f(1, 1, 0)
    glBegin(GL_TRIANGLES)
    glVertex2f(0, 0)
    glCallList(1)
    glEnd()
    assert tuple(rgba()[2, 2]) == (255, 255, 0, 255)
