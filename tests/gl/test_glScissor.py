"""glScissor and GL_SCISSOR_TEST: fragments outside the box do not exist (no colour, depth or stencil work).

Spec (GL 1.5, 4.1.2): the box is (left, bottom, width, height); a negative width or height
is INVALID_VALUE; the initial box is the window; left/bottom may be negative.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, error_of, full_quad, new_ctx, pixel_space, read_depth,
                       read_rgba, read_stencil)

W, H = 16, 12


def _box_mask(x, y, w, h):
    m = np.zeros((H, W), bool)
    m[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)] = True
    return m


def test_default_box_is_window_and_test_off():
    new_ctx(W, H)
    assert list(np.asarray(glGetIntegerv(GL_SCISSOR_BOX)).ravel()) == [0, 0, W, H]
    assert not glIsEnabled(GL_SCISSOR_TEST)


@pytest.mark.parametrize("box", [(3, 2, 5, 7), (0, 0, 1, 1), (-3, -2, 8, 6), (10, 8, 50, 50), (4, 4, 0, 3),
                                 (0, 0, W, H)])
def test_draw_limited_to_box(box):
    new_ctx(W, H)
    pixel_space()
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    glScissor(*box)
    assert list(np.asarray(glGetIntegerv(GL_SCISSOR_BOX)).ravel()) == list(box)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glColor3f(1, 1, 1)
    full_quad(z=0.0)
    inside = _box_mask(*box)
    assert (read_rgba()[..., 0] == np.where(inside, 255, 0)).all()
    assert (read_stencil() == inside.astype(int)).all()
    assert np.allclose(read_depth(), np.where(inside, 0.5, 1.0), atol=1e-6)


def test_disabling_restores_full_window():
    new_ctx(W, H)
    pixel_space()
    glScissor(0, 0, 2, 2)
    glEnable(GL_SCISSOR_TEST)
    glDisable(GL_SCISSOR_TEST)
    glColor3f(1, 1, 1)
    full_quad()
    assert (read_rgba()[..., 0] == 255).all()


@pytest.mark.parametrize("args", [(0, 0, -1, 5), (0, 0, 5, -1), (2, 2, -3, -3)])
def test_negative_size_invalid_value_no_effect(args):
    new_ctx(W, H)
    glScissor(1, 2, 3, 4)
    assert_raises_gl(GL_INVALID_VALUE, glScissor, *args)
    assert error_of(glScissor, *args) == GL_INVALID_VALUE
    assert list(np.asarray(glGetIntegerv(GL_SCISSOR_BOX)).ravel()) == [1, 2, 3, 4]
