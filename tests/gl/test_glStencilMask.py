"""glStencilMask: the write mask on draws and on clears.

Spec (GL 1.5, 4.2.2): the s low bits of mask enable writing the matching stencil bitplanes,
for fragments and for glClear (4.2.3): new = (old & ~mask) | (value & mask).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (OP_NAMES, enum, full_quad, load_stencil, masked_write, new_ctx,
                       pixel_space, read_rgba, read_stencil, stencil_op_model)

PATTERN = np.arange(16)[None, :] | (np.arange(16)[:, None] << 4)
WMASKS = [0xFF, 0x0F, 0xF0, 0xA5, 0x01, 0x00]


@pytest.mark.parametrize("wmask", WMASKS, ids=lambda m: f"0x{m:02X}")
def test_write_mask_on_draws_for_every_op(wmask):
    new_ctx(16, 16)
    pixel_space()
    failures = []
    for op in OP_NAMES:
        load_stencil(PATTERN)
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 0x6C, 0xFF)
        glStencilOp(GL_KEEP, GL_KEEP, enum(op))
        glStencilMask(wmask)
        full_quad()
        glStencilMask(0xFF)
        glDisable(GL_STENCIL_TEST)
        want = masked_write(PATTERN, stencil_op_model(op, PATTERN, 0x6C, 8), wmask, 8)
        got = read_stencil()
        if not (got == want).all():
            y, x = np.argwhere(got != want)[0]
            failures.append(f"{op}: stored {PATTERN[y, x]} -> {got[y, x]}, expected {want[y, x]}")
    assert not failures, "\n".join(failures)


def test_write_mask_applies_to_sfail_and_zfail_too():
    new_ctx(16, 16)
    pixel_space()
    load_stencil(PATTERN)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_INVERT, GL_KEEP, GL_KEEP)
    glStencilMask(0x3C)
    full_quad()
    assert (read_stencil() == PATTERN ^ 0x3C).all()


@pytest.mark.parametrize("wmask", WMASKS, ids=lambda m: f"0x{m:02X}")
def test_write_mask_on_clears(wmask):
    new_ctx(16, 16)
    load_stencil(PATTERN)
    glClearStencil(0xC6)
    glStencilMask(wmask)
    glClear(GL_STENCIL_BUFFER_BIT)
    assert (read_stencil() == (PATTERN & ~wmask & 0xFF) | (0xC6 & wmask)).all()


def test_write_mask_does_not_mask_the_test():
    """The write mask only gates writes: the comparison still sees all bits."""
    new_ctx(16, 16)
    pixel_space()
    load_stencil(PATTERN)
    glEnable(GL_STENCIL_TEST)
    glStencilMask(0x00)
    glStencilFunc(GL_EQUAL, 0x42, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO)
    glColor3f(1, 1, 1)
    full_quad()
    assert (read_stencil() == PATTERN).all()
    assert (read_rgba()[..., 0] == np.where(PATTERN == 0x42, 255, 0)).all()


def test_write_mask_at_four_bits():
    """Bits of the mask above the buffer's 4 bits change nothing; 0x1A masks the buffer with 0xA."""
    new_ctx(16, 16, ds_format=formats.D24X4S4)
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == 4
    pixel_space()
    p = PATTERN & 0xF
    load_stencil(p)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0xF, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glStencilMask(0x1A)
    full_quad()
    assert (read_stencil() == (p & 0x5) | 0xA).all()


def test_default_and_query(ctx):
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) & 0xFF == 0xFF
    glStencilMask(0x3C)
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) == 0x3C
    glStencilMask(0)
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) == 0
