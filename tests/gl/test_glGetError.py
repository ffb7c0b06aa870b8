"""glGetError, glemu.GLError and glemu.set_raise_errors.

C semantics (set_raise_errors(False)): a failing call has no effect and sets the error flag;
glemu keeps one sticky flag, so the first error stays until glGetError returns it (and
resets it to GL_NO_ERROR) and later errors are dropped meanwhile (GL 1.5, 2.5 allows
several flags; Mesa also keeps just the first). Default (raising) semantics follow PyOpenGL:
the call raises GLError with `.err`, and the flag is left clear, as PyOpenGL's own
glGetError check consumes it.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, new_ctx


def test_no_error_initially(ctx):
    assert glGetError() == GL_NO_ERROR


def test_sticky_first_error(ctx):
    with c_errors():
        glEnable(0x1234)                    # INVALID_ENUM
        glScissor(0, 0, -1, -1)             # INVALID_VALUE: dropped, the flag is taken
        glPopMatrix()                       # STACK_UNDERFLOW: dropped
        glClearColor(0.5, 0.5, 0.5, 0.5)    # a good call does not clear the flag
        assert glGetError() == GL_INVALID_ENUM
        assert glGetError() == GL_NO_ERROR
        glPopMatrix()
        assert glGetError() == GL_STACK_UNDERFLOW
        assert glGetError() == GL_NO_ERROR
    assert list(np.asarray(glGetFloatv(GL_COLOR_CLEAR_VALUE)).ravel()) == [0.5] * 4


def test_failing_call_has_no_effect_in_c_mode(ctx):
    with c_errors():
        glScissor(1, 2, 3, 4)
        glScissor(5, 5, -5, 5)
        assert glGetError() == GL_INVALID_VALUE
    assert list(np.asarray(glGetIntegerv(GL_SCISSOR_BOX)).ravel()) == [1, 2, 3, 4]


def test_raising_is_default_and_carries_the_code(ctx):
    with pytest.raises(glemu.GLError) as info:
        glStencilFunc(0x1234, 0, 0)
    assert info.value.err == GL_INVALID_ENUM
    assert isinstance(info.value, Exception)
    # PyOpenGL's checker read the flag: nothing is left for glGetError
    assert glGetError() == GL_NO_ERROR
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_ALWAYS


@pytest.mark.parametrize("call, args, err", [("glViewport", (0, 0, -1, 1), 0x0501), ("glEnd", (), 0x0502),
                                             ("glPopMatrix", (), 0x0504), ("glDepthFunc", (0,), 0x0500)])
def test_raised_codes(ctx, call, args, err):
    with pytest.raises(glemu.GLError) as info:
        getattr(glemu, call)(*args)
    assert info.value.err == err


def test_switching_modes(ctx):
    glemu.set_raise_errors(False)
    try:
        glEnable(0x1234)                    # no exception
    finally:
        glemu.set_raise_errors(True)
    assert glGetError() == GL_INVALID_ENUM
    with pytest.raises(glemu.GLError):
        glEnable(0x1234)


def test_get_error_between_begin_and_end():
    """glGetError is not among the calls allowed between glBegin and glEnd (GL 1.5, 2.6.3): it
    reports nothing there and itself sets GL_INVALID_OPERATION (Mesa 22: returns 0)."""
    new_ctx(8, 8)
    with c_errors():
        glBegin(GL_POINTS)
        got = glGetError()
        glEnd()
        assert not got
        assert glGetError() == GL_INVALID_OPERATION


def test_error_values():
    assert (GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW,
            GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY) == (0, 0x0500, 0x0501, 0x0502, 0x0503, 0x0504, 0x0505)
