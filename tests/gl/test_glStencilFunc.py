"""glStencilFunc: every function against every op, over all 256 stored values, on real buffers.

Spec (GL 1.5, 4.1.5): the test passes when (ref & mask) FUNC (stored & mask) -- ref on the
left, so GL_LESS passes when ref < stored; ref is clamped to [0, 2^s - 1]. A failing fragment
gets sfail and dies; a passing one gets zpass when depth testing is off.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (FUNC_NAMES, OP_NAMES, STENCIL_FUNCS, assert_raises_gl, clamp_ref, enum,
                       error_of, full_quad, load_rgba, load_stencil, new_ctx,
                       pixel_space, read_rgba, read_stencil, stencil_op_model)

# Every stored value 0..255 once: s(x, y) = x | (y << 4) on a 16x16 window.
PATTERN = np.arange(16)[None, :] | (np.arange(16)[:, None] << 4)

REF_MASKS = [(0x5A, 0xFF), (0x37, 0x0F), (0xC3, 0xF0), (0x00, 0xFF), (0xFF, 0xFF)]


def _expected(func, ref, mask, sfail, zpass, stored, bits=8):
    r = clamp_ref(ref, bits) & mask
    passed = STENCIL_FUNCS[func](r, stored & mask)
    value = np.where(passed, stencil_op_model(zpass, stored, ref, bits),
                     stencil_op_model(sfail, stored, ref, bits))
    return passed, value


@pytest.mark.parametrize("func", FUNC_NAMES)
def test_function_by_op_table(func):
    """Full-window quad over all 256 stored values; for each op as sfail and (rotated) as zpass."""
    new_ctx(16, 16)
    pixel_space()
    failures = []
    for ref, mask in REF_MASKS:
        for i, sfail in enumerate(OP_NAMES):
            zpass = OP_NAMES[(i + 3) % len(OP_NAMES)]
            load_stencil(PATTERN)
            glClear(GL_COLOR_BUFFER_BIT)
            glEnable(GL_STENCIL_TEST)
            glStencilFunc(enum(func), ref, mask)
            glStencilOp(enum(sfail), GL_KEEP, enum(zpass))
            glColor3f(1.0, 1.0, 1.0)
            full_quad()
            glDisable(GL_STENCIL_TEST)
            passed, want = _expected(func, ref, mask, sfail, zpass, PATTERN)
            got = read_stencil()
            colour = read_rgba()[..., 0]
            case = f"{func} ref=0x{ref:02X} mask=0x{mask:02X} sfail={sfail} zpass={zpass}"
            if not (got == want).all():
                y, x = np.argwhere(got != want)[0]
                failures.append(f"{case}: stencil at ({x},{y}) stored {PATTERN[y, x]} -> {got[y, x]}, "
                                f"expected {want[y, x]} ({(got != want).sum()} pixels)")
            if not (colour == np.where(passed, 255, 0)).all():
                y, x = np.argwhere(colour != np.where(passed, 255, 0))[0]
                failures.append(f"{case}: colour at ({x},{y}) stored {PATTERN[y, x]}: "
                                f"{'passed' if passed[y, x] else 'failed'} but red={colour[y, x]}")
    assert not failures, "\n".join(failures[:10])


def test_defaults_always_ref0_all_ones(ctx):
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_ALWAYS
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 0
    # "all 1's": Mesa reports 0xFF for an 8-bit buffer; the low 8 bits are what matter.
    assert int(glGetIntegerv(GL_STENCIL_VALUE_MASK)) & 0xFF == 0xFF


def test_state_queries(ctx):
    glStencilFunc(GL_GEQUAL, 0x21, 0x3C)
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_GEQUAL
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 0x21
    assert int(glGetIntegerv(GL_STENCIL_VALUE_MASK)) == 0x3C


@pytest.mark.parametrize("ref, shown", [(300, 255), (256, 255), (255, 255), (-5, 0), (~0, 0), (-300, 0)])
def test_ref_query_is_clamped(ctx, ref, shown):
    """GL 1.5 4.1.5 clamps ref; GL 4.5 says 'queries of ref clamp its value'. Mesa 22: 300 -> 255, -5 -> 0.

    ~0 is the GLint -1 (as in C, where ~0 is an int), so it clamps to 0, not to the maximum.
    """
    glStencilFunc(GL_ALWAYS, ref, 0xFF)
    assert int(glGetIntegerv(GL_STENCIL_REF)) == shown


def test_ref_0xFFFFFFFF_is_the_glint_minus_one(ctx):
    """PyOpenGL passes ref through ctypes GLint, so 0xFFFFFFFF arrives as -1 and clamps to 0.

    Measured on Mesa 22.3 through PyOpenGL: GL_STENCIL_REF 0, and GL_REPLACE writes 0.
    """
    pixel_space()
    glClearStencil(9)
    glClear(GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0xFFFFFFFF, 0xFF)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 0
    full_quad()
    assert (read_stencil() == 0).all()


@pytest.mark.parametrize("ref", [300, 256, -1, -5, 0x7FFFFFFF])
def test_ref_is_clamped_at_use(ref):
    """EQUAL with an out-of-range ref behaves as EQUAL with the clamped ref; REPLACE writes the clamped ref."""
    new_ctx(16, 16)
    pixel_space()
    load_stencil(PATTERN)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_EQUAL, ref, 0xFF)
    glStencilOp(GL_ZERO, GL_KEEP, GL_INCR)   # pass: +1 (saturating), fail: 0
    full_quad()
    c = clamp_ref(ref, 8)
    want = np.where(PATTERN == c, np.minimum(PATTERN + 1, 255), 0)
    assert (read_stencil() == want).all()
    load_stencil(PATTERN)
    glStencilFunc(GL_ALWAYS, ref, 0xFF)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    full_quad()
    assert (read_stencil() == c).all()


@pytest.mark.parametrize("fmt, bits", [("D15S1", 1), ("D24X4S4", 4)])
def test_ref_clamped_to_small_buffers(fmt, bits):
    """With s stencil bits the clamp is to 2^s - 1: ref 300 is 1 on D15S1 and 15 on D24X4S4."""
    new_ctx(16, 16, ds_format=formats.FORMATS[fmt])
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == bits
    top = (1 << bits) - 1
    pattern = PATTERN & top
    pixel_space()
    load_stencil(pattern)
    glStencilFunc(GL_EQUAL, 300, ~0)
    assert int(glGetIntegerv(GL_STENCIL_REF)) == top
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_ZERO, GL_KEEP, GL_KEEP)   # pass keeps, fail zeroes
    full_quad()
    assert (read_stencil() == np.where(pattern == top, top, 0)).all()


def test_value_mask_masks_both_sides():
    """LESS with mask 0x0F compares only the low nibbles: ref 0x35 -> 5 < (s & 15)."""
    new_ctx(16, 16)
    pixel_space()
    load_stencil(PATTERN)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_LESS, 0x35, 0x0F)
    glStencilOp(GL_ZERO, GL_KEEP, GL_KEEP)
    full_quad()
    assert (read_stencil() == np.where(5 < (PATTERN & 0x0F), PATTERN, 0)).all()


def test_disabled_test_neither_tests_nor_writes():
    new_ctx(16, 16)
    pixel_space()
    load_stencil(PATTERN)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
    glColor3f(1, 1, 1)
    full_quad()
    assert (read_stencil() == PATTERN).all()
    assert (read_rgba()[..., :3] == 255).all()


@pytest.mark.parametrize("fmt", ["D24X8", "NONE"])
def test_no_stencil_buffer_means_always_pass(fmt):
    """GL 1.5 4.1.5: with no stencil buffer no modification occurs and the test always passes."""
    new_ctx(8, 8, ds_format=formats.FORMATS[fmt])
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == 0
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 1, 0xFF)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glColor3f(0, 1, 0)
    full_quad()
    assert (read_rgba()[..., 1] == 255).all()


@pytest.mark.parametrize("bad", [0x0208, 0x01FF, 0x1E00, 0x0301])
def test_bad_func_is_invalid_enum_and_no_effect(ctx, bad):
    glStencilFunc(GL_LEQUAL, 3, 0x0F)
    assert_raises_gl(GL_INVALID_ENUM, glStencilFunc, bad, 7, 0xFF)
    assert error_of(glStencilFunc, bad, 7, 0xFF) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_LEQUAL
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 3
    assert int(glGetIntegerv(GL_STENCIL_VALUE_MASK)) == 0x0F


def test_failing_fragments_write_no_colour(ctx):
    """A fragment failing the stencil test is discarded: colour untouched, only sfail applied."""
    pixel_space()
    load_rgba(np.full((48, 64, 4), [10, 20, 30, 40]))
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_INCR, GL_KEEP, GL_KEEP)
    glColor4f(1, 1, 1, 1)
    full_quad()
    assert (read_rgba() == [10, 20, 30, 40]).all()
    assert (read_stencil() == 1).all()
