"""The name stack: glInitNames, glPushName, glPopName, glLoadName (spec 5.2).

Outside GL_SELECT the calls are ignored (the stack stays empty, no error). In GL_SELECT:
pushing onto a full stack (GL_MAX_NAME_STACK_DEPTH = 64, as Mesa) is GL_STACK_OVERFLOW,
popping an empty one GL_STACK_UNDERFLOW, glLoadName on an empty one GL_INVALID_OPERATION;
the stack is then unchanged. Every change writes the pending hit record first (as Mesa:
also when the push or pop then fails). Names are GLuint.
"""
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, error_of, new_ctx, ndc_space


@pytest.fixture
def sel():
    new_ctx(8, 8)
    ndc_space()
    buf = glSelectBuffer(256)
    glRenderMode(GL_SELECT)
    return buf


def hit():
    glBegin(GL_POINTS)
    glVertex3f(0, 0, 0)
    glEnd()


def leave():
    with c_errors():
        return glRenderMode(GL_RENDER)


def depth():
    return glGetIntegerv(GL_NAME_STACK_DEPTH)


def test_limits_and_initial_depth():
    new_ctx(8, 8)
    assert glGetIntegerv(GL_MAX_NAME_STACK_DEPTH) == 64
    assert depth() == 0


def test_ignored_outside_select():
    new_ctx(8, 8)
    glPushName(1)
    assert depth() == 0
    assert error_of(glLoadName, 2) == GL_NO_ERROR
    assert error_of(glPopName) == GL_NO_ERROR
    glInitNames()
    assert depth() == 0


def test_push_pop_load(sel):
    glPushName(1)
    glPushName(2)
    assert depth() == 2
    glLoadName(5)
    hit()
    glPopName()
    assert depth() == 1
    glInitNames()
    assert depth() == 0
    assert leave() == 1
    assert list(sel[:5]) == [2, 2 ** 31, 2 ** 31, 1, 5]


def test_overflow(sel):
    for i in range(64):
        glPushName(i)
    assert error_of(glPushName, 99) == GL_STACK_OVERFLOW
    assert depth() == 64
    hit()
    assert leave() == 1
    assert list(sel[3:67]) == list(range(64))


def test_underflow_and_load_on_empty(sel):
    assert error_of(glPopName) == GL_STACK_UNDERFLOW
    assert error_of(glLoadName, 3) == GL_INVALID_OPERATION
    assert depth() == 0


def test_failing_pop_writes_pending_hit_first(sel):
    hit()
    assert error_of(glPopName) == GL_STACK_UNDERFLOW
    hit()
    assert leave() == 2


def test_names_are_unsigned(sel):
    glPushName(-1)
    glPushName(2 ** 32 + 3)
    hit()
    assert leave() == 1
    assert list(sel[3:5]) == [2 ** 32 - 1, 3]


def test_not_allowed_between_begin_and_end(sel):
    with c_errors():
        glBegin(GL_POINTS)
        glPushName(1)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert depth() == 0


def test_stack_emptied_when_leaving_select(sel):
    glPushName(1)
    leave()
    assert depth() == 0
    glRenderMode(GL_SELECT)
    assert depth() == 0
