"""Depth test, glDepthRange, glDepthMask, glScissor, and glClear under scissor and masks."""
import numpy as np
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48
DEPTH_FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
               "GL_GEQUAL", "GL_ALWAYS"]


def sloped_quad(gl, x0, y0, x1, y1, z00, z10, z11, z01):
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x0, y0, z00)
    gl.glVertex3f(x1, y0, z10)
    gl.glVertex3f(x1, y1, z11)
    gl.glVertex3f(x0, y1, z01)
    gl.glEnd()


@pytest.mark.parametrize("func", DEPTH_FUNCS)
def test_depth_funcs(func):
    """A quad sloping in x over one sloping in y, then the second quad again (invariance:
    the same geometry must give the same depths, so EQUAL passes on all of it)."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearDepth(0.75)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        gl.glColor3f(0.2, 0.4, 0.9)
        sloped_quad(gl, 0, 0, 48, 40, -0.9, 0.9, 0.9, -0.9)
        gl.glDepthFunc(getattr(gl, func))
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_REPLACE)
        gl.glStencilFunc(gl.GL_ALWAYS, 7, 0xFF)
        gl.glColor3f(0.9, 0.6, 0.1)
        sloped_quad(gl, 8, 4, 64, 48, -0.8, -0.8, 0.8, 0.8)
        gl.glColor3f(0.3, 0.9, 0.3)
        gl.glStencilFunc(gl.GL_ALWAYS, 9, 0xFF)
        sloped_quad(gl, 8, 4, 64, 48, -0.8, -0.8, 0.8, 0.8)

    mesa, ours = compare(scene, color_levels=2, depth_levels=30, stencil_levels=2)


def test_same_geometry_equal_invariance():
    """Multipass invariance (appendix A): the second pass with GL_EQUAL covers the whole of the
    first pass, even with blending, colour mask and stencil state changed in between."""
    rng = np.random.default_rng(3)
    tris = [[tuple(map(float, (*rng.uniform(0, (W, H)), rng.uniform(-1, 1)))) for _ in range(3)]
            for _ in range(30)]

    def draw(gl):
        gl.glBegin(gl.GL_TRIANGLES)
        for t in tris:
            for v in t:
                gl.glVertex3f(*v)
        gl.glEnd()

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColorMask(False, False, False, False)
        draw(gl)
        gl.glColorMask(True, True, True, True)
        gl.glDepthFunc(gl.GL_EQUAL)
        gl.glDepthMask(False)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glColor3f(0.25, 0.5, 0.125)
        draw(gl)

    mesa, ours = compare(scene, color_levels=2, depth_levels=30)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            visible = buf.depth < (1 << 24) - 1
            assert (buf.stencil[visible] >= 1).all(), f"{name}: EQUAL pass missed pixels of the same geometry"


@pytest.mark.parametrize("near,far", [(0.0, 1.0), (0.2, 0.6), (1.0, 0.0), (0.5, 0.5), (0.9, 0.1)])
def test_depth_range(near, far):
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearDepth(1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glDepthRange(near, far)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LEQUAL)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(2, 2, -1)
        gl.glVertex3f(60, 8, 0.5)
        gl.glVertex3f(20, 46, 1)
        gl.glColor3f(0, 1, 0)
        gl.glVertex3f(62, 2, 0.3)
        gl.glVertex3f(40, 46, -0.7)
        gl.glVertex3f(5, 30, 0.0)
        gl.glEnd()

    compare(scene, color_levels=2, depth_levels=2, stencil_levels=1)


def test_depth_mask():
    """With glDepthMask(False) the depth test still applies but nothing is written."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearDepth(0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0, 0, 1)
        sloped_quad(gl, 0, 0, 40, 48, 0.9, -0.9, -0.9, 0.9)
        gl.glDepthMask(False)
        gl.glColor3f(1, 1, 0)
        sloped_quad(gl, 20, 0, 64, 48, 0.2, 0.2, 0.2, 0.2)
        gl.glDepthMask(True)
        gl.glColor3f(0, 1, 1)
        sloped_quad(gl, 30, 10, 50, 30, 0.1, 0.1, 0.1, 0.1)

    compare(scene, color_levels=3, depth_levels=10, stencil=False)


def test_depth16():
    """A 16-bit depth buffer (glemu D16, Mesa Z16): depth within one 16-bit unit."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(1, 0, 0)
        sloped_quad(gl, 0, 0, 64, 48, -1, 1, 0.3, -0.2)
        gl.glColor3f(0, 1, 0)
        sloped_quad(gl, 0, 0, 64, 48, 1, -1, -0.2, 0.3)

    compare(scene, depth_bits=16, stencil_bits=0, color_levels=2, depth_levels=30)


def test_scissor_drawing():
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        for k, (box, colour) in enumerate([((3, 5, 20, 17), (1, 0, 0)), ((-10, 30, 25, 40), (0, 1, 0)),
                                           ((50, 20, 100, 100), (0, 0, 1)), ((10, 10, 0, 30), (1, 1, 0)),
                                           ((30, 2, 1, 1), (1, 0, 1)), ((15, 15, 20, 20), (0, 1, 1))]):
            gl.glScissor(*box)
            gl.glColor3f(*colour)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glVertex2f(-5, -5)
            gl.glVertex2f(70, 3)
            gl.glVertex2f(20, 60)
            gl.glEnd()
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glColor3f(0.5, 0.5, 0.5)
        gl.glRectf(60, 0, 64, 48)     # scissor off again: drawn everywhere

    compare(scene, stencil_levels=3, color_levels=6)


def test_clear_under_scissor_and_masks():
    """glClear honours the scissor box, the colour mask per channel, the depth mask and the
    stencil write mask ((s & ~mask) | (clear & mask))."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0.2, 0.4, 0.6, 0.8)
        gl.glClearDepth(0.25)
        gl.glClearStencil(0x5A)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(4, 4, 30, 20)
        gl.glColorMask(True, False, True, False)
        gl.glClearColor(1, 1, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glScissor(20, 10, 40, 30)
        gl.glColorMask(False, True, False, True)
        gl.glClearColor(0, 0, 0, 0)
        gl.glDepthMask(False)
        gl.glClearDepth(0.9)
        gl.glStencilMask(0x0F)
        gl.glClearStencil(0xF3)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glScissor(0, 30, 50, 18)
        gl.glColorMask(True, True, True, True)
        gl.glDepthMask(True)
        gl.glStencilMask(0xC0)
        gl.glClearStencil(0xFF)
        gl.glClearColor(0.1, 0.9, 0.3, 0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glScissor(40, 0, 24, 10)
        gl.glStencilMask(0xFF)
        gl.glClearStencil(0x1FF)        # masked to the 8 bits of the buffer
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)

    mesa, _ = compare(scene, stencil_levels=4, color_levels=4, depth_levels=2)
    assert mesa.stencil[20, 25] == 0x53 and mesa.stencil[40, 10] == 0xDA and mesa.stencil[0, 63] == 0xFF
