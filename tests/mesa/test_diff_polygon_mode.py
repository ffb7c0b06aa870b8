"""glPolygonMode, glEdgeFlag and GL_POLYGON_OFFSET_LINE / _POINT against Mesa.

Facing and culling are decided on the polygon before it becomes lines or points (spec
3.5.4); the fan diagonals of decomposed quads and polygons are not edges; a FALSE edge
flag removes the edge starting at its vertex (and, in point mode, that vertex).
"""
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48


def shapes(gl):
    """A counter-clockwise quad, a clockwise polygon, CCW and CW triangles, a strip."""
    gl.glColor3f(0.9, 0.3, 0.2)
    gl.glBegin(gl.GL_QUADS)
    for v in ((3.5, 3.5), (24.5, 5.5), (22.5, 20.5), (5.5, 18.5)):
        gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
    gl.glEnd()
    gl.glColor3f(0.2, 0.9, 0.3)
    gl.glBegin(gl.GL_POLYGON)
    for v in ((30.5, 4.5), (36.5, 20.5), (50.5, 22.5), (58.5, 10.5), (44.5, 2.5)):
        gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.4, 1.0)
    for v in ((4.5, 26.5), (20.5, 28.5), (8.5, 44.5)):
        gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
    gl.glColor3f(1.0, 1.0, 0.3)
    for v in ((24.5, 26.5), (28.5, 44.5), (40.5, 30.5)):
        gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
    gl.glEnd()
    gl.glColor3f(0.8, 0.2, 0.9)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for v in ((44.5, 28.5), (46.5, 44.5), (52.5, 27.5), (56.5, 45.5), (61.5, 30.5)):
        gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
    gl.glEnd()


def mode_scene(front, back, cull=None):
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)    # counts fragments per pixel
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, back))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(getattr(gl, cull))
        shapes(gl)
    return scene


@pytest.mark.parametrize("front,back,cull", [
    ("GL_LINE", "GL_LINE", None), ("GL_POINT", "GL_POINT", None), ("GL_LINE", "GL_POINT", None),
    ("GL_FILL", "GL_LINE", None), ("GL_POINT", "GL_FILL", None),
    ("GL_LINE", "GL_LINE", "GL_BACK"), ("GL_LINE", "GL_POINT", "GL_FRONT"),
    ("GL_POINT", "GL_LINE", "GL_FRONT_AND_BACK"),
])
def test_polygon_modes(front, back, cull):
    levels = 1 if cull == "GL_FRONT_AND_BACK" else 2
    compare(mode_scene(front, back, cull), stencil_levels=levels, color_levels=levels)


def test_wide_lines_flat_shaded_with_edge_flags():
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_POLYGON)
        for k, v in enumerate(((6.5, 6.5), (30.5, 4.5), (36.5, 24.5), (20.5, 40.5), (4.5, 30.5))):
            gl.glEdgeFlag(k != 2)                  # the edge 2 -> 3 is not drawn
            gl.glColor3f(0.2 * k, 1.0 - 0.2 * k, 0.5)
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
        gl.glEnd()
        gl.glEdgeFlag(gl.GL_TRUE)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glLineWidth(1.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glPointSize(2.0)
        gl.glBegin(gl.GL_QUADS)
        for k, v in enumerate(((40.5, 6.5), (60.5, 8.5), (58.5, 40.5), (42.5, 38.5))):
            gl.glEdgeFlag(k != 1)                  # vertex 1 starts no boundary edge
            gl.glColor3f(1.0, 0.25 * k, 0.2)
            gl.glVertex2f(v[0] + 0.17, v[1] + 0.09)   # off pixel centres: no end-point ties
        gl.glEnd()
    compare(scene, stencil_levels=2, color_levels=3)


@pytest.mark.parametrize("with_offset", [False, True])
def test_hidden_line_with_offset(with_offset):
    """The classic hidden-line pass: filled polygons in the background colour, then their
    outlines in line mode; GL_POLYGON_OFFSET_LINE pulls the lines in front (units only:
    on a face seen at a slant the factor term would follow the slope)."""
    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(50.0, W / H, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glRotatef(35.0, 1.0, 0.6, 0.2)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        faces = [((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
                 ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)),
                 ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))]

        def box():
            gl.glBegin(gl.GL_QUADS)
            for f in faces:
                for v in f:
                    gl.glVertex3f(*v)
            gl.glEnd()
        gl.glColor3f(0.1, 0.1, 0.1)
        box()
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        if with_offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonOffset(0.0, -20.0)
        gl.glColor3f(1.0, 1.0, 1.0)
        box()
    compare(scene, stencil_levels=0, color_levels=2, depth_levels=20, depth_tol=2)


@pytest.mark.parametrize("mode", ["GL_POINT", "GL_LINE"])
def test_polygons_cut_by_the_window(mode):
    """Polygons crossing the view volume's faces: in point mode the clipped polygon's
    vertices where a boundary edge enters the volume are drawn too (at the window edge),
    in line mode the cut along the face is no edge (Mesa; spec 2.13 leaves the edge flags
    of new vertices open)."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.5, 0.2)
        for v in ((20.37, 10.21), (90.3, 20.13), (30.23, 40.39)):
            gl.glVertex2f(*v)
        gl.glColor3f(0.2, 0.5, 1.0)
        for v in ((-10.3, 30.2), (12.13, 25.31), (8.3, 60.7)):
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glColor3f(0.3, 1.0, 0.3)
        gl.glBegin(gl.GL_QUADS)
        for v in ((40.2, -8.3), (58.1, -6.2), (57.33, 12.41), (41.37, 11.23)):
            gl.glVertex2f(*v)
        gl.glEnd()
    compare(scene, stencil_levels=2, color_levels=3)
