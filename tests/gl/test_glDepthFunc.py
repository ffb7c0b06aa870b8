"""glDepthFunc: incoming FUNC stored, on real depth buffer contents.

Spec (GL 1.5, 4.1.6): the test passes when the fragment's depth FUNC the stored depth;
a passing fragment's depth is written if the depth mask is on. With the test disabled the
depth buffer is neither tested nor written; with no depth buffer the test always passes.
Initial function GL_LESS.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (FUNC_NAMES, STENCIL_FUNCS, assert_raises_gl, enum, error_of, full_quad,
                       load_depth, load_rgba, new_ctx, pixel_space, read_depth, read_rgba)

W, H = 10, 4
# Stored depth per column. 0.25 and 0.5 were checked on Mesa 22 to compare EQUAL with a
# fragment drawn at the same depth (1/3 and 0.1 do not: clear and draw convert differently).
STORED = np.array([0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 1.0, 0.4, 0.6, 1.0])


@pytest.mark.parametrize("func", FUNC_NAMES)
@pytest.mark.parametrize("incoming", [0.5, 0.25])
def test_function(func, incoming):
    new_ctx(W, H)
    pixel_space()
    stored = np.tile(STORED, (H, 1))
    load_depth(stored)
    load_rgba(np.zeros((H, W, 4)))
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(enum(func))
    assert int(glGetIntegerv(GL_DEPTH_FUNC)) == enum(func)
    glColor3f(1, 1, 1)
    full_quad(z=2 * incoming - 1)
    passed = STENCIL_FUNCS[func](np.full_like(stored, incoming), stored)
    assert (read_rgba()[..., 0] == np.where(passed, 255, 0)).all(), \
        f"{func} incoming {incoming}: colour row {read_rgba()[0, :, 0]} for stored {STORED}"
    assert np.allclose(read_depth(), np.where(passed, incoming, stored), atol=1e-6)


def test_default_is_less(ctx):
    assert int(glGetIntegerv(GL_DEPTH_FUNC)) == GL_LESS
    assert not glIsEnabled(GL_DEPTH_TEST)


def test_disabled_test_does_not_write_depth():
    """GL 1.5 4.1.6: when the depth test is disabled the depth buffer is not updated."""
    new_ctx(W, H)
    pixel_space()
    load_depth(np.full((H, W), 0.75))
    glDepthFunc(GL_NEVER)
    glColor3f(1, 1, 1)
    full_quad(z=-0.5)
    assert (read_rgba()[..., 0] == 255).all()
    assert np.allclose(read_depth(), 0.75, atol=1e-6)


@pytest.mark.parametrize("fmt", ["NONE", "S8"])
def test_no_depth_buffer_always_passes(fmt):
    new_ctx(W, H, ds_format=formats.FORMATS[fmt])
    assert int(glGetIntegerv(GL_DEPTH_BITS)) == 0
    pixel_space()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_NEVER)
    glColor3f(1, 1, 1)
    full_quad()
    assert (read_rgba()[..., 0] == 255).all()


def test_sixteen_bit_depth_compares_in_buffer_precision():
    """On D16 a fragment four units nearer than the stored value passes GL_LESS and is stored
    to the buffer's precision."""
    new_ctx(W, H, ds_format=formats.D16)
    assert int(glGetIntegerv(GL_DEPTH_BITS)) == 16
    pixel_space()
    load_depth(np.full((H, W), 0.5))
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    glColor3f(1, 1, 1)
    unit = 1.0 / 65535
    stored = read_depth()[0, 0]
    full_quad(z=2 * (stored - 4 * unit) - 1)
    assert (read_rgba()[..., 0] == 255).all()
    assert np.allclose(read_depth(), stored - 4 * unit, atol=unit / 2)


@pytest.mark.parametrize("bad", [0x0208, 0x01FF, 0x1E00])
def test_bad_func_invalid_enum_no_effect(ctx, bad):
    glDepthFunc(GL_GEQUAL)
    assert_raises_gl(GL_INVALID_ENUM, glDepthFunc, bad)
    assert error_of(glDepthFunc, bad) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_DEPTH_FUNC)) == GL_GEQUAL
