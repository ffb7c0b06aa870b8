"""glStencilOp: each op's arithmetic at 1, 4 and 8 stencil bits, and which op the outcome selects.

Spec (GL 1.5, 4.1.5 and EXT_stencil_wrap / GL 1.4): INCR saturates at 2^s - 1 and DECR at 0;
INCR_WRAP / DECR_WRAP wrap modulo 2^s; INVERT is bitwise not (within s bits); REPLACE writes
the clamped ref. sfail applies when the stencil test fails; when it passes, zfail / zpass by
the depth test, and zpass when depth testing is disabled.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (OP_NAMES, assert_raises_gl, enum, error_of, full_quad, load_depth,
                       load_stencil, new_ctx, pixel_space, read_stencil, stencil_op_model)

BUFFERS = [pytest.param(formats.D15S1, 1, id="D15S1"),
           pytest.param(formats.D24X4S4, 4, id="D24X4S4"),
           pytest.param(formats.D24S8, 8, id="D24S8")]


def _setup(fmt, bits):
    new_ctx(16, 16, ds_format=fmt)
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == bits
    pixel_space()
    top = (1 << bits) - 1
    # every representable value, repeated over the window
    return (np.arange(256).reshape(16, 16) % (top + 1)).astype(np.int64)


@pytest.mark.parametrize("fmt, bits", BUFFERS)
@pytest.mark.parametrize("op", OP_NAMES)
def test_op_once_on_every_value(fmt, bits, op):
    pattern = _setup(fmt, bits)
    load_stencil(pattern)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0x5A, ~0)       # ref clamps to 1 / 15 / 0x5A
    glStencilOp(GL_KEEP, GL_KEEP, enum(op))
    full_quad()
    want = stencil_op_model(op, pattern, 0x5A, bits)
    got = read_stencil()
    bad = np.argwhere(got != want)
    assert bad.size == 0, (f"{op} at {bits} bits: stored {pattern[tuple(bad[0])]} -> {got[tuple(bad[0])]}, "
                           f"expected {want[tuple(bad[0])]}")


@pytest.mark.parametrize("fmt, bits", BUFFERS)
def test_saturation_and_wrap_over_repeated_passes(fmt, bits):
    """top + 2 passes of INCR saturate everywhere; top + 1 passes of a WRAP op return to the start."""
    pattern = _setup(fmt, bits)
    top = (1 << bits) - 1
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, ~0)
    for op, passes, want in [("GL_INCR", top + 2, np.full_like(pattern, top)),
                             ("GL_DECR", top + 2, np.zeros_like(pattern)),
                             ("GL_INCR_WRAP", top + 1, pattern),
                             ("GL_DECR_WRAP", top + 1, pattern),
                             ("GL_INCR_WRAP", 3, (pattern + 3) % (top + 1)),
                             ("GL_DECR_WRAP", 3, (pattern - 3) % (top + 1)),
                             ("GL_INVERT", 2, pattern),
                             ("GL_INVERT", 3, top - pattern)]:
        glDisable(GL_STENCIL_TEST)
        load_stencil(pattern)
        glEnable(GL_STENCIL_TEST)
        glStencilOp(GL_KEEP, GL_KEEP, enum(op))
        for _ in range(passes):
            full_quad()
        got = read_stencil()
        assert (got == want).all(), f"{op} x{passes} at {bits} bits: got {got[0, :8]}, expected {want[0, :8]}"


@pytest.mark.parametrize("fmt, bits", BUFFERS)
def test_outcome_selects_sfail_zfail_zpass(fmt, bits):
    """Rows: stencil passes (even rows) or fails (odd rows). Columns: depth passes (left) or fails (right)."""
    pattern = _setup(fmt, bits)
    top = (1 << bits) - 1
    ys, xs = np.mgrid[0:16, 0:16]
    stored = np.where(ys % 2 == 0, top, 0) if bits > 1 else np.where(ys % 2 == 0, 1, 0)
    stored = np.where(xs % 3 == 0, stored ^ (top & 0b10), stored)   # vary the values a little
    depth = np.where(xs < 8, 1.0, 0.25)        # quad at depth 0.5 with GL_LESS: passes left, fails right
    stencil_passes = (ys % 2 == 0)
    depth_passes = xs < 8
    for i in range(len(OP_NAMES)):
        sfail, zfail, zpass = OP_NAMES[i], OP_NAMES[(i + 1) % 8], OP_NAMES[(i + 2) % 8]
        load_stencil(stored)
        load_depth(depth)
        glEnable(GL_DEPTH_TEST)
        glDepthFunc(GL_LESS)
        glEnable(GL_STENCIL_TEST)
        # EQUAL against the stored value of even rows (top has bit 0 set, so even-row values keep it)
        glStencilFunc(GL_EQUAL, 1, 1)
        glStencilOp(enum(sfail), enum(zfail), enum(zpass))
        full_quad(z=0.0)                       # window depth 0.5
        glDisable(GL_STENCIL_TEST)
        glDisable(GL_DEPTH_TEST)
        want = np.where(~stencil_passes, stencil_op_model(sfail, stored, 1, bits),
                        np.where(depth_passes, stencil_op_model(zpass, stored, 1, bits),
                                 stencil_op_model(zfail, stored, 1, bits)))
        got = read_stencil()
        bad = np.argwhere(got != want)
        assert bad.size == 0, (f"sfail={sfail} zfail={zfail} zpass={zpass} at {bits} bits: pixel (x,y)="
                               f"{tuple(bad[0][::-1])} stored {stored[tuple(bad[0])]} got {got[tuple(bad[0])]} "
                               f"expected {want[tuple(bad[0])]}")


def test_depth_test_off_means_zpass():
    """With GL_DEPTH_TEST disabled every stencil-passing fragment gets zpass, whatever the depth buffer holds."""
    new_ctx(16, 16)
    pixel_space()
    load_stencil(np.zeros((16, 16)))
    load_depth(np.zeros((16, 16)))            # a depth test would fail everywhere
    glDepthFunc(GL_LESS)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 7, 0xFF)
    glStencilOp(GL_ZERO, GL_INCR, GL_REPLACE)
    full_quad(z=0.5)
    assert (read_stencil() == 7).all()


def test_depth_mask_off_still_selects_by_depth_result():
    """glDepthMask(GL_FALSE) stops depth writes, not the depth test that picks zfail over zpass."""
    new_ctx(16, 16)
    pixel_space()
    load_stencil(np.zeros((16, 16)))
    xs = np.mgrid[0:16, 0:16][1]
    load_depth(np.where(xs < 5, 1.0, 0.0))
    glEnable(GL_DEPTH_TEST)
    glDepthMask(GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 9, 0xFF)
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE)
    full_quad(z=0.0)
    assert (read_stencil() == np.where(xs < 5, 9, 1)).all()


def test_defaults_and_queries(ctx):
    for pname in (GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS):
        assert int(glGetIntegerv(pname)) == GL_KEEP
    glStencilOp(GL_INCR_WRAP, GL_INVERT, GL_DECR_WRAP)
    assert int(glGetIntegerv(GL_STENCIL_FAIL)) == GL_INCR_WRAP
    assert int(glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL)) == GL_INVERT
    assert int(glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS)) == GL_DECR_WRAP


def test_enum_values():
    """Real GL enum values (gl.h / EXT_stencil_wrap)."""
    assert (GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP) == \
        (0x1E00, 0, 0x1E01, 0x1E02, 0x1E03, 0x150A, 0x8507, 0x8508)


@pytest.mark.parametrize("position", [0, 1, 2])
@pytest.mark.parametrize("bad", [0x1E04, 0x0001, 0x0207])
def test_bad_op_is_invalid_enum_and_no_effect(ctx, position, bad):
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT)
    args = [GL_REPLACE, GL_REPLACE, GL_REPLACE]
    args[position] = bad
    assert_raises_gl(GL_INVALID_ENUM, glStencilOp, *args)
    assert error_of(glStencilOp, *args) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_STENCIL_FAIL)) == GL_INCR
    assert int(glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL)) == GL_DECR
    assert int(glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS)) == GL_INVERT


def test_ops_inactive_while_stencil_test_disabled():
    new_ctx(8, 8)
    pixel_space()
    load_stencil(np.full((8, 8), 5))
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
    full_quad()
    assert (read_stencil() == 5).all()
