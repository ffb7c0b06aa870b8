"""glLogicOp against Mesa llvmpipe (GL 1.1 4.1.7): every op on triangles, lines, points and
pixel rectangles, with the colour mask, and replacing blending while enabled.

The destination is a grid of colours drawn first, so every op meets many bit patterns of
source and destination. Source and destination colours are flat, so both sides feed the
op the same 8-bit values."""
import numpy as np
import pytest
from diffutil import compare, ortho_window

W, H = 64, 48
OPS = ["GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR",
       "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED",
       "GL_OR_INVERTED", "GL_NAND", "GL_SET"]


def background(gl):
    """A grid of flat rectangles of distinct colours: exact 8-bit destinations."""
    ortho_window(gl, W, H)
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    for gy in range(6):
        for gx in range(8):
            k = gy * 8 + gx
            gl.glColor4ub(k * 53 % 256, k * 101 % 256, 255 - k * 29 % 256, k * 71 % 256)
            gl.glRecti(8 * gx, 8 * gy, 8 * gx + 8, 8 * gy + 8)


def source(gl):
    """Flat triangles, wide and thin lines and points over the background (flat colours:
    a smooth colour may round one step apart, which an op like XOR turns into any bits)."""
    gl.glShadeModel(gl.GL_FLAT)
    gl.glColor4ub(0x5A, 0xC3, 0x0F, 0xF0)
    gl.glRectf(2, 2, 30, 22)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4ub(0xE1, 0x1E, 0x87, 0x33)
    for x, y in ((32, 2), (62, 4), (47, 30)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColor4ub(0xFF, 0x81, 0x3C, 0x7E)
    gl.glLineWidth(3)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(3.3, 27.2)
    gl.glVertex2f(40.6, 44.1)
    gl.glEnd()
    gl.glLineWidth(1)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glVertex2f(44.2, 44.7)
    gl.glVertex2f(60.1, 34.3)
    gl.glVertex2f(62.4, 46.2)
    gl.glEnd()
    gl.glPointSize(4)
    gl.glBegin(gl.GL_POINTS)
    for k in range(6):
        gl.glColor4ub(40 * k, 255 - 37 * k, 0x99, 17 * k)
        gl.glVertex2f(5.5 + 9 * k, 36.5)
    gl.glEnd()
    gl.glPointSize(1)
    gl.glShadeModel(gl.GL_SMOOTH)


@pytest.mark.parametrize("op", OPS)
def test_logic_op_primitives(op):
    def scene(gl):
        background(gl)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(getattr(gl, op))
        source(gl)
    compare(scene, width=W, height=H, stencil=False, color_levels=1 if op in ("GL_CLEAR", "GL_SET") else 2)


@pytest.mark.parametrize("op", ["GL_XOR", "GL_AND_REVERSE", "GL_EQUIV", "GL_OR_INVERTED"])
def test_logic_op_pixels(op):
    """glDrawPixels, glCopyPixels and glBitmap fragments go through the op too. The copy
    is zoomed by whole factors: under a fractional zoom the two may pick neighbouring
    source rows, which an op like XOR magnifies."""
    img = (np.arange(12 * 10 * 4) * 37 % 256).astype(np.uint8).reshape(10, 12, 4)
    bits = bytes([0b10110011, 0b01000000, 0b11111111, 0b10000000] * 8)

    def scene(gl):
        background(gl)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(getattr(gl, op))
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glRasterPos2i(3, 4)
        gl.glDrawPixels(12, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glPixelZoom(2, 2)
        gl.glRasterPos2i(30, 20)
        gl.glCopyPixels(0, 0, 14, 12, gl.GL_COLOR)
        gl.glPixelZoom(1, 1)
        gl.glColor4ub(0x3C, 0xA5, 0xFF, 0x81)
        gl.glRasterPos2i(20, 36)
        gl.glBitmap(10, 8, 0, 0, 0, 0, bits[:16])
    compare(scene, width=W, height=H, stencil=False)


def test_logic_op_replaces_blending_and_honours_mask():
    def scene(gl):
        background(gl)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(gl.GL_XOR)
        gl.glColorMask(1, 0, 1, 0)
        source(gl)
        gl.glColorMask(1, 1, 1, 1)
        gl.glDisable(gl.GL_COLOR_LOGIC_OP)
        gl.glColor4f(1, 1, 1, 0.5)       # blending is back once the op is off
        gl.glRectf(50, 30, 60, 40)
    compare(scene, width=W, height=H, stencil=False)


def test_index_logic_op_has_no_effect_in_rgba():
    def scene(gl):
        background(gl)
        gl.glEnable(gl.GL_INDEX_LOGIC_OP)
        gl.glLogicOp(gl.GL_XOR)
        source(gl)
    compare(scene, width=W, height=H, stencil=False)


def test_logic_op_with_depth_and_stencil():
    """The op applies only to fragments that passed every test."""
    def scene(gl):
        background(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glColor3f(0.1, 0.2, 0.3)
        gl.glRectf(10, 10, 40, 40)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(gl.GL_XOR)
        gl.glStencilFunc(gl.GL_EQUAL, 0, 0xFF)
        source(gl)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glDepthFunc(gl.GL_GREATER)
        gl.glLogicOp(gl.GL_INVERT)
        gl.glRectf(20, 0, 50, 30)
    compare(scene, width=W, height=H)
