"""glViewport: NDC -> window mapping x_w = x + (x_ndc + 1) * w / 2 (and y alike).

Spec (GL 1.5, 2.11.1): negative width or height is INVALID_VALUE; sizes are silently clamped
to GL_MAX_VIEWPORT_DIMS; the initial viewport is the window.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, ndc_space, new_ctx, quad, read_rgba

W, H = 16, 12


def _vp():
    return list(np.asarray(glGetIntegerv(GL_VIEWPORT)).ravel())


def test_default_is_window():
    new_ctx(W, H)
    assert _vp() == [0, 0, W, H]


@pytest.mark.parametrize("vp", [(4, 2, 8, 6), (0, 0, 4, 4), (-8, -6, 32, 24), (10, 7, 12, 10), (1, 1, 2, 2)])
def test_unit_square_fills_viewport(vp):
    new_ctx(W, H)
    glViewport(*vp)
    assert _vp() == list(vp)
    ndc_space()
    glColor3f(1, 1, 1)
    quad(-1, -1, 1, 1)
    x, y, w, h = vp
    want = np.zeros((H, W), int)
    want[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)] = 255
    assert (read_rgba()[..., 0] == want).all()


def test_mapping_inside_viewport():
    """NDC x in [-0.5, 0.5] on a viewport of width 8 at x=4 covers window x 6..9."""
    new_ctx(W, H)
    glViewport(4, 0, 8, 12)
    ndc_space()
    glColor3f(1, 1, 1)
    quad(-0.5, -1, 0.5, 1 / 3)
    want = np.zeros((H, W), int)
    want[0:8, 6:10] = 255
    assert (read_rgba()[..., 0] == want).all()


@pytest.mark.parametrize("args", [(0, 0, -1, 4), (0, 0, 4, -1), (0, 0, -5, -5)])
def test_negative_size_invalid_value_no_effect(args):
    new_ctx(W, H)
    glViewport(1, 2, 3, 4)
    assert_raises_gl(GL_INVALID_VALUE, glViewport, *args)
    assert error_of(glViewport, *args) == GL_INVALID_VALUE
    assert _vp() == [1, 2, 3, 4]


def test_clamped_to_max_dims():
    new_ctx(W, H)
    mx = list(np.asarray(glGetIntegerv(GL_MAX_VIEWPORT_DIMS)).ravel())
    assert len(mx) == 2 and mx[0] >= W and mx[1] >= H
    glViewport(0, 0, 10 ** 7, 10 ** 7)
    assert _vp() == [0, 0, mx[0], mx[1]]
