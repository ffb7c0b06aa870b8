"""glColorMask: per-channel colour write enables for draws and clears (GL 1.5, 4.2.2).

Masking all colour off leaves the depth and stencil work of the fragments intact.
"""
import itertools

import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import (full_quad, load_depth, load_rgba, load_stencil, new_ctx, pixel_space,
                       read_depth, read_rgba, read_stencil)

W, H = 8, 6
OLD = np.array([10, 20, 30, 40])
NEW = np.array([255, 0, 255, 51])       # glColor4f(1, 0, 1, 0.2)


def test_default_and_query(ctx):
    assert list(np.asarray(glGetBooleanv(GL_COLOR_WRITEMASK)).astype(bool).ravel()) == [True] * 4
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
    assert list(np.asarray(glGetBooleanv(GL_COLOR_WRITEMASK)).astype(bool).ravel()) == [True, False, True, False]


def test_every_mask_on_draw():
    new_ctx(W, H)
    pixel_space()
    for mask in itertools.product((0, 1), repeat=4):
        load_rgba(np.full((H, W, 4), OLD))
        glColorMask(*mask)
        glColor4f(1.0, 0.0, 1.0, 0.2)
        full_quad()
        glColorMask(1, 1, 1, 1)
        want = np.where(np.array(mask, bool), NEW, OLD)
        assert (read_rgba() == want).all(), f"mask {mask}: {read_rgba()[0, 0]} != {want}"


def test_every_mask_on_clear():
    new_ctx(W, H)
    for mask in itertools.product((0, 1), repeat=4):
        load_rgba(np.full((H, W, 4), OLD))
        glColorMask(*mask)
        glClearColor(1.0, 0.0, 1.0, 0.2)
        glClear(GL_COLOR_BUFFER_BIT)
        glColorMask(1, 1, 1, 1)
        want = np.where(np.array(mask, bool), NEW, OLD)
        assert (read_rgba() == want).all(), f"mask {mask}: {read_rgba()[0, 0]} != {want}"


def test_all_off_still_does_depth_and_stencil():
    """The stencil-only passes of the classic techniques rely on this."""
    new_ctx(W, H)
    pixel_space()
    load_rgba(np.full((H, W, 4), OLD))
    load_stencil(np.zeros((H, W)))
    load_depth(np.full((H, W), 1.0))
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glEnable(GL_DEPTH_TEST)
    full_quad(z=0.0)
    full_quad(z=0.0)          # fails GL_LESS against its own depth: stencil stays 1
    assert (read_rgba() == OLD).all()
    assert (read_stencil() == 1).all()
    assert np.allclose(read_depth(), 0.5, atol=1e-6)
