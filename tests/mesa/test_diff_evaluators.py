"""Evaluators against Mesa: Bezier curves (glEvalMesh1 lines and points, glEvalCoord1 in a
line strip, coloured by a colour map), Bezier patches lit with GL_AUTO_NORMAL, coloured
and textured by 2D maps, rational (VERTEX_4) patches, grids drawn as lines, and all of it
compiled into display lists. Calls use PyOpenGL's conventions (glMap1f/glMap2f take the
control points as an array and derive order and strides from its shape).

Mesa evaluates in float32 (glemu in float64), so vertices can differ in the last bits;
colour is compared within 1 step (2 where a texture is filtered), depth within
DEPTH_TOL units of 2^24 (measured: 3). The split of the
quads of glEvalMesh2(GL_FILL) is the implementation's choice: glemu splits them as Mesa
does (Mesa draws triangle strips). Flat shading is not compared: there the spec's quad
strip takes a quad's colour from its last vertex, which glemu does, while Mesa's
triangle strips colour each triangle from its own last vertex."""
import numpy as np
import pytest

from diffutil import compare

W, H = 80, 64
DEPTH_TOL = 4      # float32 rounding of Mesa's evaluated vertices, seen in 24-bit depth

# A wavy 4x4 bicubic patch over [-1, 1]^2: points[i][j], i along u (x), j along v (y).
_g = np.linspace(-1.0, 1.0, 4)
WAVE = np.array([[[x, y, 0.6 * np.sin(2.2 * x + 1.3 * y) * (0.4 if 0 < i < 3 else 1.0)]
                  for j, y in enumerate(_g)] for i, x in enumerate(_g)], np.float32)
CURVE = np.array([[-0.9, -0.7, 0.0], [-0.5, 0.9, 0.0], [0.3, -0.9, 0.0], [0.9, 0.6, 0.0]], np.float32)
CURVE_COLOURS = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], np.float32)


def camera(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.2)
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)


def flat_camera(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def clear(gl):
    gl.glClearColor(0.05, 0.05, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def light(gl):
    # The mesh's quads run (u, v), (u, v + dv), (u + du, v + dv): clockwise where
    # dp/du x dp/dv faces the eye, so the side the auto normal points to is GL_CW.
    gl.glFrontFace(gl.GL_CW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.6, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)


def wave_map(gl, n=12):
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, WAVE)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(n, 0.0, 1.0, n, 0.0, 1.0)


def in_list(gl, draw, use_list):
    if not use_list:
        draw()
        return
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    draw()
    gl.glEndList()
    gl.glCallList(lst)


@pytest.mark.parametrize("use_list", [False, True])
def test_curve_lines_points_and_eval_coord(use_list):
    def scene(gl):
        flat_camera(gl)
        clear(gl)

        def draw():
            gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
            gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, CURVE_COLOURS)
            gl.glEnable(gl.GL_MAP1_VERTEX_3)
            gl.glEnable(gl.GL_MAP1_COLOR_4)
            gl.glMapGrid1f(24, 0.0, 1.0)
            gl.glEvalMesh1(gl.GL_LINE, 0, 24)
            gl.glPointSize(3.0)
            gl.glPushMatrix()
            gl.glTranslatef(0.0, -0.15, 0.0)
            gl.glEvalMesh1(gl.GL_POINT, 2, 20)
            gl.glPopMatrix()
            gl.glTranslatef(0.05, 0.2, 0.0)
            gl.glDisable(gl.GL_MAP1_COLOR_4)
            gl.glColor3f(0.9, 0.9, 0.9)
            gl.glBegin(gl.GL_LINE_STRIP)
            for k in range(31):
                gl.glEvalCoord1f(k / 30.0)
            gl.glEnd()
        in_list(gl, draw, use_list)
    compare(scene, width=W, height=H, stencil=False, color_levels=8, depth=False, color_tol=1)


@pytest.mark.parametrize("use_list", [False, True])
def test_lit_patch_with_auto_normal(use_list):
    def scene(gl):
        camera(gl)
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        light(gl)

        def draw():
            wave_map(gl, 14)
            gl.glEnable(gl.GL_AUTO_NORMAL)
            gl.glEvalMesh2(gl.GL_FILL, 0, 14, 0, 14)
        in_list(gl, draw, use_list)
    compare(scene, width=W, height=H, stencil=False, color_levels=30, color_tol=1, depth_tol=DEPTH_TOL)


def test_coloured_and_textured_patch():
    def scene(gl):
        camera(gl)
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        img = np.array([[[255, 40, 40], [40, 255, 40]], [[40, 40, 255], [250, 250, 60]]], np.uint8)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        wave_map(gl, 10)
        gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0,
                   np.array([[[1, 1, 1, 1], [1, 0.5, 0.5, 1]], [[0.5, 1, 0.5, 1], [0.6, 0.6, 1, 1]]], np.float32))
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0,
                   np.array([[[0.25, 0.25], [0.25, 0.75]], [[0.75, 0.25], [0.75, 0.75]]], np.float32))
        gl.glEnable(gl.GL_MAP2_COLOR_4)
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
        gl.glEvalMesh2(gl.GL_FILL, 0, 10, 0, 10)
    compare(scene, width=W, height=H, stencil=False, color_levels=30, color_tol=2, depth_tol=DEPTH_TOL)


@pytest.mark.parametrize("use_list", [False, True])
def test_patch_grid_as_lines_and_points(use_list):
    def scene(gl):
        camera(gl)
        clear(gl)

        def draw():
            wave_map(gl, 6)
            gl.glColor3f(0.9, 0.8, 0.3)
            gl.glEvalMesh2(gl.GL_LINE, 0, 6, 1, 5)
            gl.glPointSize(2.0)
            gl.glColor3f(0.3, 0.9, 0.9)
            gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
            gl.glEvalMesh2(gl.GL_POINT, 0, 4, 0, 4)
            gl.glBegin(gl.GL_POINTS)
            gl.glEvalPoint2(1, 3)
            gl.glEvalCoord2f(0.9, 0.1)
            gl.glEnd()
        in_list(gl, draw, use_list)
    compare(scene, width=W, height=H, stencil=False, color_levels=3, depth=False, color_tol=1)


def test_rational_patch_lit():
    """A VERTEX_4 patch with weights: positions divide by w, GL_AUTO_NORMAL uses the
    derivatives of p / w."""
    def scene(gl):
        camera(gl)
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        light(gl)
        w = np.array([[1.0, 0.6, 1.4, 1.0], [0.8, 2.0, 1.0, 1.2], [1.0, 1.0, 0.5, 1.0], [1.3, 1.0, 1.0, 0.7]])
        p4 = np.concatenate([WAVE * w[:, :, None], w[:, :, None]], axis=2).astype(np.float32)
        gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, p4)
        gl.glEnable(gl.GL_MAP2_VERTEX_4)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
        gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 12)
    compare(scene, width=W, height=H, stencil=False, color_levels=30, color_tol=1, depth_tol=DEPTH_TOL)


def test_filled_mesh_in_polygon_mode_line():
    """glPolygonMode(GL_LINE) on glEvalMesh2(GL_FILL): the edges of the triangles both
    draw (Mesa's triangle strips, module note), diagonals included."""
    def scene(gl):
        camera(gl)
        clear(gl)
        wave_map(gl, 5)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(0.9, 0.9, 0.5)
        gl.glEvalMesh2(gl.GL_FILL, 0, 5, 0, 5)
    compare(scene, width=W, height=H, stencil=False, color_levels=2, depth=False, color_tol=1)


def test_teapot_patches_as_glut_draws_them():
    """GLUT's glutSolidTeapot: its 32 bicubic patches through glMap2f (GLUT's points are
    [v][u]: PyOpenGL's form takes them transposed), glMapGrid2f(7, ...), GL_AUTO_NORMAL
    and GL_NORMALIZE, lit, in a display list. The lid and bottom patches are left out: a
    row of their control points is one point, where dp/du x dp/dv is zero and the normal
    undefined (glemu gives zero, Mesa's float32 rounding a direction of its own)."""
    from glemu.glut.shapes import teapot_control_patches

    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, -0.1, -3.0)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        gl.glRotatef(-30.0, 0.0, 1.0, 0.0)
        clear(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        light(gl)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glRotatef(270.0, 1.0, 0.0, 0.0)
        gl.glScalef(0.5, 0.5, 0.5)
        gl.glTranslatef(0.0, 0.0, -1.5)
        for patch in teapot_control_patches():
            if (patch == patch[:, :1]).all(axis=(1, 2)).any():
                continue
            gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch.transpose(1, 0, 2).copy())
            gl.glMapGrid2f(7, 0.0, 1.0, 7, 0.0, 1.0)
            gl.glEvalMesh2(gl.GL_FILL, 0, 7, 0, 7)
        gl.glEndList()
        gl.glCallList(lst)
    # Larger coordinates than the wave: Mesa's float32 vertices differ by up to 11 units of
    # depth (measured) at a few pixels.
    compare(scene, width=W, height=H, stencil=False, color_levels=30, color_tol=1, depth_tol=16)
