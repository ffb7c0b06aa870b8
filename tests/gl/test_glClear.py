"""glClear: which buffers, under the scissor box and the colour, depth and stencil write masks.

Spec (GL 1.5, 4.2.3): Clear writes the selected buffers inside the scissor box (when the
scissor test is on) through the write masks; it skips alpha, stencil and depth tests,
blending and dithering. A mask with bits other than COLOR/DEPTH/STENCIL/ACCUM gives
INVALID_VALUE; a missing buffer is simply not cleared.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (assert_raises_gl, error_of, load_depth, load_rgba, load_stencil, new_ctx,
                       read_depth, read_rgba, read_stencil)

W, H = 16, 12
OLD_RGBA = [10, 20, 30, 40]
NEW = (0.2, 0.4, 0.6, 0.8)
NEW_RGBA = np.array([51, 102, 153, 204])


def _fill_old():
    load_rgba(np.full((H, W, 4), OLD_RGBA))
    load_depth(np.full((H, W), 0.25))
    load_stencil(np.full((H, W), 0x33))
    glClearColor(*NEW)
    glClearDepth(0.75)
    glClearStencil(0xC5)


@pytest.mark.parametrize("bits", ["COLOR", "DEPTH", "STENCIL", "COLOR|DEPTH", "DEPTH|STENCIL",
                                  "COLOR|DEPTH|STENCIL", "COLOR|STENCIL"])
def test_selected_buffers_only(bits):
    new_ctx(W, H)
    _fill_old()
    mask = 0
    for b in bits.split("|"):
        mask |= getattr(glemu, f"GL_{b}_BUFFER_BIT")
    glClear(mask)
    sel = bits.split("|")
    assert (read_rgba() == (NEW_RGBA if "COLOR" in sel else OLD_RGBA)).all()
    assert np.allclose(read_depth(), 0.75 if "DEPTH" in sel else 0.25, atol=1e-6)
    assert (read_stencil() == (0xC5 if "STENCIL" in sel else 0x33)).all()


def test_scissor_box_limits_all_buffers():
    new_ctx(W, H)
    _fill_old()
    glEnable(GL_SCISSOR_TEST)
    glScissor(3, 2, 5, 7)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    inside = np.zeros((H, W), bool)
    inside[2:9, 3:8] = True
    assert (read_rgba()[inside] == NEW_RGBA).all() and (read_rgba()[~inside] == OLD_RGBA).all()
    d = read_depth()
    assert np.allclose(d[inside], 0.75, atol=1e-6) and np.allclose(d[~inside], 0.25, atol=1e-6)
    s = read_stencil()
    assert (s[inside] == 0xC5).all() and (s[~inside] == 0x33).all()


def test_scissor_box_partly_outside_window():
    new_ctx(W, H)
    _fill_old()
    glEnable(GL_SCISSOR_TEST)
    glScissor(-4, 9, 10, 100)
    glClear(GL_STENCIL_BUFFER_BIT)
    want = np.full((H, W), 0x33)
    want[9:, 0:6] = 0xC5
    assert (read_stencil() == want).all()


def test_scissor_box_ignored_when_scissor_test_disabled():
    new_ctx(W, H)
    _fill_old()
    glScissor(3, 2, 5, 7)
    glClear(GL_STENCIL_BUFFER_BIT)
    assert (read_stencil() == 0xC5).all()


@pytest.mark.parametrize("mask", [(1, 0, 0, 0), (0, 1, 0, 1), (1, 1, 1, 0), (0, 0, 0, 0), (0, 0, 1, 1)])
def test_colour_mask(mask):
    new_ctx(W, H)
    _fill_old()
    glColorMask(*mask)
    glClear(GL_COLOR_BUFFER_BIT)
    want = np.where(np.array(mask, bool), NEW_RGBA, OLD_RGBA)
    assert (read_rgba() == want).all()


def test_depth_mask():
    new_ctx(W, H)
    _fill_old()
    glDepthMask(GL_FALSE)
    glClear(GL_DEPTH_BUFFER_BIT)
    assert np.allclose(read_depth(), 0.25, atol=1e-6)
    glDepthMask(GL_TRUE)
    glClear(GL_DEPTH_BUFFER_BIT)
    assert np.allclose(read_depth(), 0.75, atol=1e-6)


def test_stencil_mask_and_scissor_together():
    new_ctx(W, H)
    _fill_old()
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 4, 4)
    glStencilMask(0x0F)
    glClear(GL_STENCIL_BUFFER_BIT)
    want = np.full((H, W), 0x33)
    want[:4, :4] = 0x35            # (0x33 & 0xF0) | (0xC5 & 0x0F)
    assert (read_stencil() == want).all()


def test_fragment_tests_do_not_apply():
    """Alpha, stencil and depth tests and blending are not part of clearing."""
    new_ctx(W, H)
    _fill_old()
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_NEVER, 0.0)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_NEVER)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ZERO, GL_ONE)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    assert (read_rgba() == NEW_RGBA).all()
    assert np.allclose(read_depth(), 0.75, atol=1e-6)
    assert (read_stencil() == 0xC5).all()


@pytest.mark.parametrize("bad", [0x8000, 0x0001, 0x4000 | 0x0002, 0xFFFFFFFF, 0x00010000])
def test_bad_bits_invalid_value_and_no_effect(bad):
    new_ctx(W, H)
    _fill_old()
    assert_raises_gl(GL_INVALID_VALUE, glClear, bad)
    assert error_of(glClear, bad | GL_STENCIL_BUFFER_BIT) == GL_INVALID_VALUE
    assert (read_rgba() == OLD_RGBA).all()
    assert (read_stencil() == 0x33).all()


def test_zero_mask_is_valid_and_clears_nothing():
    new_ctx(W, H)
    _fill_old()
    assert error_of(glClear, 0) == GL_NO_ERROR
    assert (read_rgba() == OLD_RGBA).all()


def test_accum_bit_without_accum_buffer_is_not_an_error():
    """Mesa 22 and the spec: a clear of a missing buffer has no effect, no error."""
    new_ctx(W, H)
    _fill_old()
    assert error_of(glClear, GL_ACCUM_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) == GL_NO_ERROR
    assert (read_stencil() == 0xC5).all()


def test_missing_depth_and_stencil_buffers():
    new_ctx(W, H, ds_format=formats.NONE)
    glClearColor(*NEW)
    assert error_of(glClear, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) == GL_NO_ERROR
    assert (read_rgba() == NEW_RGBA).all()


def test_bit_values():
    assert (GL_DEPTH_BUFFER_BIT, GL_ACCUM_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_COLOR_BUFFER_BIT) == \
        (0x100, 0x200, 0x400, 0x4000)
