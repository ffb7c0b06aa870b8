"""The accumulation buffer against Mesa: jittered passes averaged as softshadow.c does,
and each operation alone (results kept inside [-1, 1], where the spec defines them)."""
import pytest

from diffutil import compare

OPS = {
    "load-return": [("GL_LOAD", 1.0), ("GL_RETURN", 1.0)],
    "accum-half": [("GL_ACCUM", 0.5), ("GL_RETURN", 1.0)],
    "return-half": [("GL_LOAD", 1.0), ("GL_RETURN", 0.5)],
    "mult": [("GL_LOAD", 1.0), ("GL_MULT", 0.5), ("GL_RETURN", 1.0)],
    "add": [("GL_LOAD", 1.0), ("GL_ADD", 0.05), ("GL_RETURN", 1.0)],
    "add-negative": [("GL_LOAD", 0.75), ("GL_ADD", -0.3), ("GL_RETURN", 1.5)],
}


@pytest.mark.parametrize("name", OPS)
def test_operations(name):
    def scene(gl):
        gl.glClearColor(0.2, 0.4, 0.6, 0.8)
        gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_ACCUM_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor4f(0.9, 0.1, 0.3, 0.6)
        gl.glVertex2f(-0.9, -0.9)
        gl.glVertex2f(0.9, -0.5)
        gl.glVertex2f(-0.2, 0.9)
        gl.glEnd()
        for op, value in OPS[name]:
            gl.glAccum(getattr(gl, op), value)
    compare(scene, accum_bits=16, color_levels=2, stencil=False, depth=False, color_tol=0)


def test_jittered_passes_averaged():
    """softshadow.c's loop in miniature: n passes of a scene moved by sub-pixel jitter,
    each added with weight 1/n, then returned; with scissor and colour mask on the return."""
    jitter = [(0.0, 0.0), (0.37, 0.11), (-0.21, 0.43), (0.12, -0.38), (-0.45, -0.17)]

    def scene(gl):
        gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 64, 0, 48, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_DEPTH_TEST)
        for dx, dy in jitter:
            gl.glClearColor(0.1, 0.1, 0.2, 1.0)
            gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
            gl.glLoadIdentity()
            gl.glTranslatef(dx, dy, 0.0)
            gl.glBegin(gl.GL_QUADS)
            gl.glColor3f(0.9, 0.8, 0.2)
            gl.glVertex2f(5.3, 4.1)
            gl.glVertex2f(40.6, 7.9)
            gl.glVertex2f(37.2, 40.4)
            gl.glVertex2f(9.8, 35.5)
            gl.glEnd()
            gl.glAccum(gl.GL_ACCUM, 1.0 / len(jitter))
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(2, 2, 56, 40)
        gl.glColorMask(1, 1, 0, 1)
        gl.glAccum(gl.GL_RETURN, 1.0)

    compare(scene, accum_bits=16, color_levels=4, stencil=False, depth=False, color_tol=1)
