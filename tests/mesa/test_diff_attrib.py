"""glPushAttrib / glPopAttrib against Mesa: state changed inside a push is undone by the
pop, so what is drawn after the pop is drawn under the state before the push."""
from diffutil import compare, ortho_window

W, H = 64, 48


def quad(gl, x0, y0, x1, y1, z=0.0):
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def test_push_pop_scene():
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glColor3f(0.2, 0.4, 0.8)
        quad(gl, 2, 2, 30, 30, 0.2)
        gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_STENCIL_BUFFER_BIT | gl.GL_COLOR_BUFFER_BIT
                        | gl.GL_CURRENT_BIT | gl.GL_POLYGON_BIT | gl.GL_VIEWPORT_BIT)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 5, 0xFF)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glColor4f(0.9, 0.2, 0.1, 0.5)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glViewport(0, 0, W // 2, H // 2)
        quad(gl, 10.3, 10.7, 50.4, 40.6, 0.5)    # lines: corners off the pixel grid (no ties)
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glColorMask(False, True, True, True)
        gl.glPopAttrib()
        gl.glPopAttrib()
        # back to: depth test on, stencil ref 1, no blending, blue, filled, full viewport
        quad(gl, 16, 8, 60, 44, 0.5)
        gl.glPushAttrib(gl.GL_DEPTH_BUFFER_BIT | gl.GL_LIGHTING_BIT | gl.GL_SCISSOR_BIT | gl.GL_TRANSFORM_BIT)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 20, 20)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopAttrib()
        gl.glTranslatef(4.0, 0.0, 0.0)   # 4 pixels on the modelview (restored matrix mode)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(4, 40, -0.5)
        gl.glColor3f(0, 1, 0)
        gl.glVertex3f(40, 44, -0.5)
        gl.glColor3f(0, 0, 1)
        gl.glVertex3f(20, 4, 0.9)
        gl.glEnd()
    compare(scene, stencil_levels=3, color_levels=8, depth_levels=4)
