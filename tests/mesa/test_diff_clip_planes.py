"""User clip planes (glClipPlane) against Mesa: a gluSphere cut by planes given under
different modelview matrices, with lines and points crossing a plane, and in line mode.
Stencil counts fragments (INCR), so a pixel drawn twice at a clipped edge would show.
Depth is compared within test_diff_quadrics.DEPTH_TOL of llvmpipe: its float32 transform is
off the exact depth by more than 1 unit, and the exact-depth judge does not model GLU."""
import pytest

from diffutil import compare
from test_diff_quadrics import DEPTH_TOL


W, H = 64, 48


def camera(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, W / H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0.3, 0.8, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def sphere_scene(planes, polygon_mode=None):
    def scene(gl):
        camera(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        for k, (eq, rot) in enumerate(planes):
            gl.glPushMatrix()
            gl.glRotatef(rot, 0.0, 0.0, 1.0)
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + k, eq)
            gl.glPopMatrix()
            gl.glEnable(gl.GL_CLIP_PLANE0 + k)
        if polygon_mode:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        q = gl.gluNewQuadric()
        gl.glColor3f(0.8, 0.5, 0.2)
        gl.glPushMatrix()
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        gl.gluSphere(q, 1.2, 16, 12)
        gl.glPopMatrix()
        gl.gluDeleteQuadric(q)
    return scene


@pytest.mark.parametrize("planes", [
    [((1.0, 0.0, 0.0, 0.2), 0.0)],
    [((0.0, -1.0, 0.0, 0.3), 25.0), ((1.0, 0.0, 0.0, 0.5), -40.0)],
    [((0.0, 0.0, 1.0, 0.0), 0.0), ((0.0, 1.0, 0.0, 0.4), 10.0), ((-1.0, 0.0, 0.0, 0.6), 0.0)],
], ids=["one", "two", "three"])
def test_sphere_cut(planes):
    # Back faces show through the cut: the stencil counts 1 or 2 layers.
    compare(sphere_scene(planes), stencil_levels=3, color_levels=2, depth_levels=30, depth_tol=DEPTH_TOL)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_sphere_cut_wireframe(mode):
    """Line and point mode: the edges and vertices a plane's cut creates are boundary ones
    (spec 2.13), drawn as Mesa draws them."""
    planes = [((0.0, -1.0, 0.0, 0.3), 25.0), ((1.0, 0.0, 0.0, 0.5), -40.0)]
    compare(sphere_scene(planes, mode), stencil_levels=2, color_levels=2, depth_tol=DEPTH_TOL)


def test_lines_and_points_across_plane():
    def scene(gl):
        camera(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 0.3, 0.0, 0.1))
        gl.glEnable(gl.GL_CLIP_PLANE2)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for k in range(9):
            gl.glVertex3f(-1.6 + 0.4 * k, 0.9 * (-1) ** k + 0.03 * k, 0.1 * k)
        gl.glEnd()
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_POINTS)
        for k in range(10):
            gl.glVertex3f(-1.5 + 0.33 * k, -1.2, 0.0)
        gl.glEnd()
    compare(scene, stencil_levels=2, color_levels=2)
