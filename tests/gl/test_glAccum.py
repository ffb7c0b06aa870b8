"""glAccum and glClearAccum on real buffer contents (GL 1.5 4.2.4).

ACCUM adds value * colour, LOAD replaces, MULT scales, ADD offsets, RETURN writes
value * accumulation to the colour buffer through the colour mask. Like glClear, all of
them stop at the scissor box. No accumulation buffer: GL_INVALID_OPERATION.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from contexts import make_ctx
from glhelpers import assert_raises_gl


def _ctx(**kw):
    return make_ctx(16, 8, alpha_bits=8, depth_bits=24, stencil_bits=8, accum_bits=16, **kw)


def _colour(x=0, y=0):
    return np.asarray(glReadPixels(0, 0, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(8, 16, 4)[y, x]


def test_average_of_passes_is_exact():
    """Four passes of 0.25 each: the classic soft-shadow average, exact in 8 bits."""
    _ctx()
    glClear(GL_ACCUM_BUFFER_BIT)
    for level in (0.0, 0.2, 0.6, 1.0):
        glClearColor(level, 1.0 - level, 0.4, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glAccum(GL_ACCUM, 0.25)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour()) == [115, 140, 102, 255]  # 0.45, 0.55, 0.4, 1.0 of 255; Mesa 22 agrees


@pytest.mark.parametrize("op, value, want", [
    (GL_LOAD, 1.0, [51, 102, 153, 204]),
    (GL_LOAD, 0.5, [25, 51, 76, 102]),     # 0.1 of 255 is 25.5: the 16-bit grid truncates to 25
    (GL_ACCUM, 0.5, [25, 51, 76, 102]),
])
def test_load_and_accum(op, value, want):
    _ctx()
    glClearColor(0.2, 0.4, 0.6, 0.8)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    glAccum(op, value)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour()) == want


def test_mult_add_and_return_scale():
    _ctx()
    glClearColor(0.2, 0.4, 0.6, 0.8)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    glAccum(GL_LOAD, 1.0)
    glAccum(GL_MULT, 0.5)
    glAccum(GL_ADD, 0.1)
    glAccum(GL_RETURN, 2.0)
    assert list(_colour()) == [102, 153, 204, 255]   # (0.5 c + 0.1) * 2, as Mesa 22 returns


def test_clear_accum_value_clamped_and_queried():
    _ctx()
    glClearAccum(2.0, -3.0, 0.5, 0.25)
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), [1.0, -1.0, 0.5, 0.25])
    glClear(GL_ACCUM_BUFFER_BIT)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour()) == [255, 0, 127, 64]     # as Mesa 22 returns


def test_scissor_and_colour_mask_limit_return():
    _ctx()
    glClearColor(1, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    glAccum(GL_LOAD, 0.5)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(4, 2, 4, 4)
    glColorMask(1, 0, 1, 0)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour(5, 3)) == [127, 0, 127, 0]
    assert list(_colour(0, 0)) == [0, 0, 0, 0]
    assert list(_colour(9, 3)) == [0, 0, 0, 0]


def test_scissor_limits_accum_and_clear():
    _ctx()
    glClearColor(1, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 8, 8)
    glAccum(GL_LOAD, 1.0)
    glDisable(GL_SCISSOR_TEST)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour(2, 2)) == [255, 255, 255, 255]
    assert list(_colour(12, 2)) == [0, 0, 0, 0]


def test_overflow_clamps():
    """Beyond [-1, 1] the spec leaves results undefined; we clamp (Mesa 22 wraps: three
    ACCUMs of 0.4 return green 0 there)."""
    _ctx()
    glClearColor(0.2, 0.4, 0.6, 0.8)
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    for _ in range(3):
        glAccum(GL_ACCUM, 1.0)
    glAccum(GL_RETURN, 1.0)
    assert list(_colour()) == [153, 255, 255, 255]


def test_no_accumulation_buffer_is_invalid_operation():
    make_ctx(16, 8, alpha_bits=8, depth_bits=24, stencil_bits=8)
    assert int(glGetIntegerv(GL_ACCUM_RED_BITS)) == 0
    assert_raises_gl(GL_INVALID_OPERATION, glAccum, GL_ACCUM, 1.0)
    glClear(GL_ACCUM_BUFFER_BIT)  # clearing a missing buffer is no error


def test_bad_op_and_inside_begin():
    _ctx()
    assert_raises_gl(GL_INVALID_ENUM, glAccum, GL_ACCUM_BUFFER_BIT, 1.0)
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glAccum, GL_ACCUM, 1.0)
    glEnd()
    assert int(glGetIntegerv(GL_ACCUM_GREEN_BITS)) == 16
