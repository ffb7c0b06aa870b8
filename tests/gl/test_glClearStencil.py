"""glClearStencil: the clear value is masked to the buffer's bits when it is written.

Spec (GL 1.5, 4.2.3): "s is masked to the number of bitplanes in the stencil buffer".
"""
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import new_ctx, read_stencil


@pytest.mark.parametrize("fmt, bits, value, written", [
    ("D24S8", 8, 0x5A, 0x5A),
    ("D24S8", 8, 0x1FF, 0xFF),
    ("D24S8", 8, 0x1234, 0x34),
    ("D24S8", 8, -1, 0xFF),
    ("D24S8", 8, -256, 0x00),
    ("D24X4S4", 4, 0x123, 0x3),
    ("D24X4S4", 4, -1, 0xF),
    ("D24X4S4", 4, 0x10, 0x0),
    ("D15S1", 1, 2, 0),
    ("D15S1", 1, 3, 1),
    ("D15S1", 1, -1, 1),
])
def test_clear_value_masked_to_bits(fmt, bits, value, written):
    new_ctx(8, 6, ds_format=formats.FORMATS[fmt])
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == bits
    glClearStencil(value)
    glClear(GL_STENCIL_BUFFER_BIT)
    got = read_stencil()
    assert got.shape == (6, 8)
    assert (got == written).all(), f"glClearStencil({value:#x}) at {bits} bits wrote {got[0, 0]:#x}"


def test_default_is_zero():
    new_ctx(8, 6)
    assert int(glGetIntegerv(GL_STENCIL_CLEAR_VALUE)) == 0
    glClearStencil(77)
    glClear(GL_STENCIL_BUFFER_BIT)
    new_ctx(8, 6)                    # a fresh context clears to 0 by default
    glClear(GL_STENCIL_BUFFER_BIT)
    assert (read_stencil() == 0).all()


@pytest.mark.parametrize("value", [0x21, 0x1234, -1])
def test_query(value):
    """The spec leaves open whether the query shows s or s masked; Mesa 22 returns s as given
    (0x1234 -> 0x1234, -1 -> -1). Either is accepted; the low 8 bits must match."""
    new_ctx(8, 6)
    glClearStencil(value)
    got = int(glGetIntegerv(GL_STENCIL_CLEAR_VALUE))
    assert got in (value, value & 0xFF)


def test_clear_value_is_not_the_write_mask():
    """Clearing with a value does not change later draws' ref or mask."""
    new_ctx(8, 6)
    glClearStencil(0x42)
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 0
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) & 0xFF == 0xFF
    glClear(GL_STENCIL_BUFFER_BIT)
    assert (read_stencil() == 0x42).all()
