"""glLogicOp with GL_COLOR_LOGIC_OP (GL 1.1 4.1.7): the op combines the fragment's and the
framebuffer's 8-bit values bit by bit, replaces blending while enabled and honours the
colour mask; GL_INDEX_LOGIC_OP is for colour-index buffers and does nothing in RGBA."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, enum, error_of, full_quad, load_rgba, new_ctx, pixel_space, read_rgba

OPS = {
    "GL_CLEAR": lambda s, d: 0, "GL_AND": lambda s, d: s & d, "GL_AND_REVERSE": lambda s, d: s & ~d,
    "GL_COPY": lambda s, d: s, "GL_AND_INVERTED": lambda s, d: ~s & d, "GL_NOOP": lambda s, d: d,
    "GL_XOR": lambda s, d: s ^ d, "GL_OR": lambda s, d: s | d, "GL_NOR": lambda s, d: ~(s | d),
    "GL_EQUIV": lambda s, d: ~(s ^ d), "GL_INVERT": lambda s, d: ~d, "GL_OR_REVERSE": lambda s, d: s | ~d,
    "GL_COPY_INVERTED": lambda s, d: ~s, "GL_OR_INVERTED": lambda s, d: ~s | d,
    "GL_NAND": lambda s, d: ~(s & d), "GL_SET": lambda s, d: 255,
}
SRC = (0x5A, 0xC3, 0x0F, 0xF0)
DST = [[(0x33, 0x99, 0xF0, 0x0F), (0xFF, 0x00, 0xAA, 0x55)]]


def expect(op, dst):
    return [[[OPS[op](s, d) & 255 for s, d in zip(SRC, px)] for px in row] for row in dst]


@pytest.fixture
def ctx():
    c = new_ctx(2, 1)
    pixel_space()
    yield c


@pytest.mark.parametrize("op", list(OPS))
def test_every_op_on_triangles(ctx, op):
    load_rgba(DST)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(enum(op))
    glColor4ub(*SRC)
    full_quad()
    assert (read_rgba() == expect(op, DST)).all()


@pytest.mark.parametrize("op", ["GL_XOR", "GL_NAND", "GL_OR_REVERSE"])
def test_points_lines_and_pixels(ctx, op):
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(enum(op))
    for draw in ("point", "line", "pixels", "bitmap"):
        load_rgba(DST)
        glColor4ub(*SRC)
        glRasterPos2f(0, 0)
        if draw == "point":
            glPointSize(2)
            glBegin(GL_POINTS)
            glVertex2f(1, 0.5)
            glEnd()
        elif draw == "line":
            glBegin(GL_LINES)
            glVertex2f(0, 0.5)
            glVertex2f(2, 0.5)
            glEnd()
        elif draw == "pixels":
            glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes(SRC * 2))
        else:
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
            glBitmap(2, 1, 0, 0, 0, 0, bytes([0xC0]))
        assert (read_rgba() == expect(op, DST)).all(), draw


def test_replaces_blending(ctx):
    load_rgba(DST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColor4ub(*SRC)
    full_quad()
    assert (read_rgba() == expect("GL_XOR", DST)).all()
    glDisable(GL_COLOR_LOGIC_OP)
    load_rgba(DST)
    full_quad()
    assert (read_rgba() == np.minimum(np.array(DST) + SRC, 255)).all()


def test_colour_mask(ctx):
    load_rgba(DST)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_SET)
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
    full_quad()
    got = read_rgba()
    d = np.array(DST)
    assert (got[..., [0, 2]] == 255).all() and (got[..., [1, 3]] == d[..., [1, 3]]).all()


def test_index_logic_op_no_effect_in_rgba(ctx):
    load_rgba(DST)
    glEnable(GL_INDEX_LOGIC_OP)
    assert glIsEnabled(GL_INDEX_LOGIC_OP)
    assert not glIsEnabled(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColor4ub(*SRC)
    full_quad()
    assert (read_rgba() == [[SRC, SRC]]).all()


def test_query_and_errors(ctx):
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_COPY
    glLogicOp(GL_NOR)
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_NOR
    assert error_of(glLogicOp, GL_ZERO) == GL_INVALID_ENUM
    assert error_of(glLogicOp, GL_SET + 1) == GL_INVALID_ENUM
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_NOR
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glLogicOp, GL_AND)
    glEnd()


def test_push_pop_colour_buffer_bit(ctx):
    glLogicOp(GL_AND)
    glEnable(GL_COLOR_LOGIC_OP)
    glPushAttrib(GL_COLOR_BUFFER_BIT)
    glLogicOp(GL_OR)
    glDisable(GL_COLOR_LOGIC_OP)
    glPopAttrib()
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_AND and glIsEnabled(GL_COLOR_LOGIC_OP)
    glPushAttrib(GL_ENABLE_BIT)
    glDisable(GL_COLOR_LOGIC_OP)
    glPopAttrib()
    assert glIsEnabled(GL_COLOR_LOGIC_OP)


def test_display_list(ctx):
    load_rgba(DST)
    glNewList(1, GL_COMPILE)
    glLogicOp(GL_INVERT)
    glEndList()
    assert glGetIntegerv(GL_LOGIC_OP_MODE) == GL_COPY
    glCallList(1)
    glEnable(GL_COLOR_LOGIC_OP)
    full_quad()
    assert (read_rgba() == expect("GL_INVERT", DST)).all()
