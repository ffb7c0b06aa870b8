"""Display-listed scenes against Mesa: the same calls, compiled and replayed."""
from diffutil import compare


def _star_lists(gl):
    """A fan, a strip and a nested list using both, as the classic programs build them."""
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex3f(0.0, 0.0, 0.2)
    for k in range(9):
        a = k * 0.785398
        gl.glColor3f(0.5 + 0.5 * (k % 2), 0.3, 0.1 * k)
        gl.glVertex3f(0.4 * __import__("math").cos(a), 0.4 * __import__("math").sin(a), -0.2)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(6):
        gl.glVertex2f(-0.9 + 0.3 * k, -0.9)
        gl.glVertex2f(-0.9 + 0.3 * k, -0.6 - 0.05 * k)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glTranslatef(0.3, 0.2, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glCallList(1)
    gl.glPopMatrix()
    gl.glColor3f(0.2, 0.8, 0.9)
    gl.glCallList(2)
    gl.glEndList()


def test_nested_lists_under_changing_state():
    def scene(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        _star_lists(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(50.0, 64.0 / 48.0, 0.5, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(0.0, 0.0, 2.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glCallList(3)
        gl.glColor3f(1.0, 1.0, 0.0)       # the strip inherits this colour in the second call
        gl.glRotatef(35.0, 0.0, 0.0, 1.0)
        gl.glCallList(3)
        gl.glListBase(1)
        gl.glTranslatef(-0.5, 0.1, 0.1)
        gl.glCallLists(1, gl.GL_UNSIGNED_BYTE, bytes([0]))
    # Depth is not compared here: the exact-depth judge (exactdepth.py) that settles
    # llvmpipe's float32 differences replays immediate-mode calls only, and replayed lists
    # reach the same batch path whose depth tests/mesa/test_diff_depth.py checks.
    compare(scene, stencil_levels=3, color_levels=4, depth=False)


def test_compile_and_execute_with_state_inside():
    def scene(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glNewList(5, gl.GL_COMPILE_AND_EXECUTE)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glColor4f(0.9, 0.2, 0.3, 0.5)
        gl.glRectf(-0.7, -0.7, 0.5, 0.4)
        gl.glDisable(gl.GL_BLEND)
        gl.glEndList()
        gl.glTranslatef(0.25, 0.2, 0.0)
        gl.glCallList(5)
    compare(scene, stencil=False, depth=False, color_levels=3)


def test_edge_flags_in_compiled_lists():
    """glEdgeFlag inside and before compiled glBegin/glEnd blocks, in line and point
    polygon mode: the list draws the edges immediate mode would, and the flag a list
    leaves behind (FALSE here) applies to the next primitive outside it."""
    def scene(gl):
        from diffutil import ortho_window
        ortho_window(gl, 64, 48)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POLYGON)
        for k, v in enumerate(((6.5, 6.5), (30.5, 4.5), (36.5, 24.5), (20.5, 40.5), (4.5, 30.5))):
            gl.glEdgeFlag(k != 2)
            gl.glColor3f(0.2 * k, 1.0 - 0.2 * k, 0.5)
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)
        gl.glEnd()
        gl.glEdgeFlag(gl.GL_FALSE)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((40.5, 6.5), (60.5, 8.5), (50.5, 20.5)):
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)
        gl.glEdgeFlag(gl.GL_TRUE)
        for v in ((40.5, 26.5), (60.5, 28.5), (50.5, 44.5)):
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)
        gl.glEnd()
        gl.glEdgeFlag(gl.GL_FALSE)
        gl.glEndList()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glCallList(1)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glPointSize(3.0)
        gl.glTranslatef(2.0, 1.0, 0.0)
        gl.glCallList(1)
        gl.glBegin(gl.GL_QUADS)      # all flags FALSE: nothing
        for v in ((10.5, 40.5), (30.5, 40.5), (30.5, 46.5), (10.5, 46.5)):
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)
        gl.glEnd()
    compare(scene, stencil_levels=3, color_levels=3)
