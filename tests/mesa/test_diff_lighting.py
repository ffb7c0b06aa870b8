"""Lit scenes drawn on Mesa llvmpipe and on glemu: directional, positional and spot lights,
attenuation, local viewer, two-sided lighting, colour material, GL_NORMALIZE and
GL_RESCALE_NORMAL under scaled modelviews, several lights, flat shading, and the light
position taken through the modelview current at glLightfv (the mirror trick).

Geometry is built here with glBegin/glNormal/glVertex. Colours are compared within one
step per channel unless a test says otherwise: both sides light per vertex (llvmpipe in
float32, glemu in float64) and interpolate the clamped colours."""
import math

import pytest

from diffutil import compare

W, H = 96, 72


def camera(gl, eye=(0.0, 0.0, 5.0)):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, W / H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def clear(gl):
    gl.glClearColor(0.05, 0.05, 0.1, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)


def sphere(gl, radius=1.0, slices=24, stacks=16, normal_scale=1.0, colours=False):
    """A latitude/longitude sphere as quad strips; normals are the unit position times
    normal_scale (to test GL_NORMALIZE); colours: a per-vertex colour from the position."""
    for j in range(stacks):
        t0 = math.pi * j / stacks - math.pi / 2
        t1 = math.pi * (j + 1) / stacks - math.pi / 2
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(slices + 1):
            p = 2 * math.pi * i / slices
            for t in (t1, t0):
                x, y, z = math.cos(t) * math.cos(p), math.sin(t), math.cos(t) * math.sin(p)
                if colours:
                    gl.glColor4f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 + 0.5 * z, 1.0)
                gl.glNormal3f(x * normal_scale, y * normal_scale, z * normal_scale)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def grid(gl, n=16, size=2.0, z=0.0):
    """A finely divided square in the z plane facing +z, as triangle strips."""
    for j in range(n):
        y0, y1 = -size + 2 * size * j / n, -size + 2 * size * (j + 1) / n
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for i in range(n + 1):
            x = -size + 2 * size * i / n
            gl.glVertex3f(x, y1, z)
            gl.glVertex3f(x, y0, z)
        gl.glEnd()


def material(gl, face=None, diffuse=(0.8, 0.3, 0.2, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=30.0,
             ambient=(0.2, 0.1, 0.1, 1.0), emission=(0.0, 0.0, 0.0, 1.0)):
    face = gl.GL_FRONT_AND_BACK if face is None else face
    gl.glMaterialfv(face, gl.GL_AMBIENT, ambient)
    gl.glMaterialfv(face, gl.GL_DIFFUSE, diffuse)
    gl.glMaterialfv(face, gl.GL_SPECULAR, specular)
    gl.glMaterialf(face, gl.GL_SHININESS, shininess)
    gl.glMaterialfv(face, gl.GL_EMISSION, emission)


def test_directional_light_sphere():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
        material(gl)
        sphere(gl)
    compare(scene, width=W, height=H, color_levels=200, stencil_levels=0)


def test_default_light_and_material():
    # Only glEnable: LIGHT0 shines down -z with white diffuse and specular; the default
    # material is grey (0.8) with ambient 0.2 under a model ambient of 0.2.
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        sphere(gl)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def test_positional_light_attenuation_local_viewer():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1.5, 1.0, 2.0, 1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 0.5)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.2)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
        material(gl, shininess=12.0)
        sphere(gl, slices=32, stacks=20)
    compare(scene, width=W, height=H, color_levels=200, stencil_levels=0)


def test_spot_light_on_grid():
    def scene(gl):
        clear(gl)
        camera(gl, eye=(0.0, -2.0, 5.0))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT1)
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1.0, 0.9, 0.6, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.3, 0.2, 2.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (-0.2, -0.1, -1.0))
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30.0)
        gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 8.0)
        material(gl, diffuse=(0.7, 0.7, 0.7, 1.0), shininess=20.0)
        grid(gl, n=24)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def test_spot_light_directional():
    # A spot cutoff on a directional light: the spec's spot factor uses the light's
    # direction, the same for every vertex.
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.5, 1.0, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -0.4, -1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 45.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0)
        material(gl)
        sphere(gl)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def wavy_mesh(gl):
    """A strip that folds over itself: seen from +z, parts of it show their back faces."""
    n = 24
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(n + 1):
        a = 2.2 * math.pi * i / n
        x, z = 1.6 * math.cos(a) * (0.4 + 0.6 * i / n), 1.2 * math.sin(a)
        nx, nz = math.cos(a), math.sin(a)
        gl.glNormal3f(nx, 0.0, nz)
        gl.glVertex3f(x, -1.0, z)
        gl.glVertex3f(x, 1.0, z)
    gl.glEnd()


@pytest.mark.parametrize("cull", [False, True])
def test_two_sided_lighting(cull):
    def scene(gl):
        clear(gl)
        camera(gl, eye=(0.5, 1.5, 5.0))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        material(gl, face=gl.GL_FRONT, diffuse=(0.9, 0.2, 0.2, 1.0))
        material(gl, face=gl.GL_BACK, diffuse=(0.2, 0.3, 0.9, 1.0), specular=(0.2, 0.9, 0.2, 1.0),
                 shininess=5.0, emission=(0.1, 0.0, 0.1, 1.0))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(gl.GL_FRONT)
        wavy_mesh(gl)
    mesa, ours = compare(scene, width=W, height=H, color_levels=40, stencil_levels=0)
    # Both faces show (blue-dominated back pixels and red-dominated front ones, unless culled).
    c = mesa.color.astype(int)
    assert ((c[..., 2] > c[..., 0] + 40)).sum() > 50
    assert ((c[..., 0] > c[..., 2] + 40)).sum() > 50 or cull


def test_one_sided_lighting_back_faces_use_front_material():
    def scene(gl):
        clear(gl)
        camera(gl, eye=(0.5, 1.5, 5.0))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
        material(gl, face=gl.GL_FRONT, diffuse=(0.9, 0.2, 0.2, 1.0))
        material(gl, face=gl.GL_BACK, diffuse=(0.2, 0.3, 0.9, 1.0))
        wavy_mesh(gl)
    compare(scene, width=W, height=H, color_levels=40, stencil_levels=0)


@pytest.mark.parametrize("mode", ["GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE", "GL_EMISSION", "GL_SPECULAR"])
def test_color_material(mode):
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))
        material(gl, emission=(0.05, 0.05, 0.05, 1.0))
        gl.glColorMaterial(gl.GL_FRONT, getattr(gl, mode))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        sphere(gl, colours=True)
    compare(scene, width=W, height=H, color_levels=200, stencil_levels=0)


def test_color_material_persists_after_disable():
    # The tracked property keeps the last colour after GL_COLOR_MATERIAL is disabled.
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glPushMatrix()
        gl.glTranslatef(-1.2, 0.0, 0.0)
        gl.glColor3f(0.1, 0.9, 0.3)
        sphere(gl, radius=0.8)
        gl.glPopMatrix()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(1.0, 0.0, 1.0)     # no longer tracked
        gl.glTranslatef(1.2, 0.0, 0.0)
        sphere(gl, radius=0.8)
    mesa, _ = compare(scene, width=W, height=H, color_levels=40, stencil_levels=0)
    right = mesa.color[H // 2, W // 2 + 20].astype(int)
    assert right[1] > right[0] + 40


@pytest.mark.parametrize("mode", ["GL_NORMALIZE", "GL_RESCALE_NORMAL", None])
def test_normals_under_scaled_modelview(mode):
    # A uniformly scaled sphere with normals of length 2.5: GL_NORMALIZE and
    # GL_RESCALE_NORMAL both repair them; without either the lighting over-brightens.
    # (The light is not at 45 degrees in x-z: a vertex exactly on the terminator, n.L = 0
    # in exact arithmetic, would go either way by rounding, lit or unlit, and with normals
    # of length 5 its highlight saturates.)
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 0.5, 0.8, 0.0))
        if mode:
            gl.glEnable(getattr(gl, mode))
        material(gl, diffuse=(0.3, 0.5, 0.3, 1.0), shininess=40.0)
        gl.glScalef(0.5, 0.5, 0.5)
        sphere(gl, radius=2.0, normal_scale=1.0 if mode == "GL_RESCALE_NORMAL" else 2.5)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def test_normalize_non_uniform_scale():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
        material(gl)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glScalef(1.6, 0.7, 1.0)
        sphere(gl)
    compare(scene, width=W, height=H, color_levels=100, stencil_levels=0)


def test_eight_lights_emission_model_ambient():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.15, 0.2, 1.0))
        for k in range(8):
            a = 2 * math.pi * k / 8
            light = gl.GL_LIGHT0 + k
            gl.glEnable(light)
            gl.glLightfv(light, gl.GL_POSITION, (2.5 * math.cos(a), 2.5 * math.sin(a), 1.5, 1.0 if k % 2 else 0.0))
            gl.glLightfv(light, gl.GL_DIFFUSE, (0.3 + 0.08 * k, 0.5 - 0.05 * k, 0.2 + 0.1 * (k % 3), 1.0))
            gl.glLightfv(light, gl.GL_SPECULAR, (0.3, 0.3, 0.3, 1.0))
            gl.glLightfv(light, gl.GL_AMBIENT, (0.02, 0.02, 0.02, 1.0))
            gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.1 * (k % 2))
        material(gl, emission=(0.05, 0.0, 0.05, 1.0), shininess=60.0)
        sphere(gl, slices=32, stacks=20)
    compare(scene, width=W, height=H, color_levels=200, stencil_levels=0)


def test_flat_shading_lit():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 1.0, 0.0))
        material(gl)
        sphere(gl, slices=12, stacks=8)
    compare(scene, width=W, height=H, color_levels=15, stencil_levels=0)


def test_light_position_uses_modelview_at_call():
    # The mirror trick: the light is placed under a reflecting glScalef(1, -1, 1), then the
    # modelview changes before drawing; the light keeps its reflected eye position.
    def scene(gl):
        clear(gl)
        camera(gl, eye=(0.0, 1.0, 5.0))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glPushMatrix()
        gl.glScalef(1.0, -1.0, 1.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 1.5, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-0.3, -1.0, -0.5))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0)
        gl.glPopMatrix()
        gl.glRotatef(25.0, 0.0, 1.0, 0.0)
        material(gl)
        sphere(gl)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def test_material_before_first_vertex_inside_begin():
    # glMaterial between glBegin and glEnd (before the first vertex: the whole primitive).
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_NORMALIZE)
        for k, colour in enumerate([(0.9, 0.1, 0.1, 1.0), (0.1, 0.9, 0.1, 1.0), (0.1, 0.1, 0.9, 1.0)]):
            gl.glBegin(gl.GL_QUADS)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, colour)
            x = -1.5 + k
            for nx, vx, vy in ((-1.0, x, -0.5), (0.3, x + 0.9, -0.5), (0.3, x + 0.9, 0.5), (-1.0, x, 0.5)):
                gl.glNormal3f(nx, 0.2, 1.0)
                gl.glVertex3f(vx, vy, 0.0)
            gl.glEnd()
    compare(scene, width=W, height=H, color_levels=30, stencil_levels=0)


def test_lit_lines_and_points_use_front_colour():
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        material(gl, face=gl.GL_FRONT, diffuse=(0.9, 0.6, 0.1, 1.0))
        material(gl, face=gl.GL_BACK, diffuse=(0.1, 0.1, 0.9, 1.0))
        gl.glBegin(gl.GL_LINES)
        for k in range(10):
            y = -1.0 + 0.2 * k
            gl.glNormal3f(0.0, math.sin(k), math.cos(k))
            gl.glVertex3f(-1.4321, y + 0.0123, 0.0)
            gl.glNormal3f(0.0, -math.sin(k), -math.cos(k))
            gl.glVertex3f(1.4567, y + 0.0617, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        for k in range(10):
            gl.glNormal3f(math.cos(k), 0.0, math.sin(k))
            gl.glVertex3f(-1.4321 + 0.3 * k, 1.2123, 0.0)
        gl.glEnd()
    # Only the colours are checked here, where both drew: which pixels a line covers is
    # test_diff_primitives' subject (here one end pixel differs).
    def not_both(mesa, ours):
        return (mesa.depth == 0xFFFFFF) != (ours.depth == 0xFFFFFF)
    mesa, _ = compare(scene, width=W, height=H, color_levels=10, stencil_levels=0, depth=False, ignore=not_both)
    # The back colour (blue) never shows on a line or point.
    c = mesa.color.astype(int)
    assert not (c[..., 2] > c[..., 0] + 30).any()


def _material_strip(gl, faces=("GL_FRONT",), shininess=False):
    """A quad strip whose material changes between vertices (inside glBegin/glEnd).
    shininess: the specular colour too; "both": and GL_SHININESS, which makes Mesa 22's
    llvmpipe crash (segmentation fault) when it changes inside glBegin/glEnd, so only the
    glemu unit tests (tests/gl/test_glMaterial.py) use it."""
    colours = [(0.9, 0.1, 0.1, 1.0), (0.1, 0.9, 0.1, 0.5), (0.1, 0.1, 0.9, 1.0), (0.9, 0.9, 0.1, 0.8)]
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(9):
        x = -1.6 + 0.4 * i
        if i % 2 == 0:
            for face in faces:
                gl.glMaterialfv(getattr(gl, face), gl.GL_DIFFUSE, colours[(i // 2) % 4])
                if shininess:
                    gl.glMaterialfv(getattr(gl, face), gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
                    if shininess == "both":
                        gl.glMaterialf(getattr(gl, face), gl.GL_SHININESS, 4.0 + 20.0 * i)
        for y in (-0.7, 0.7):
            gl.glNormal3f(0.3 * math.sin(i), y * 0.4, 1.0)
            gl.glVertex3f(x, y, 0.0)
        if i == 4:
            gl.glMaterialfv(getattr(gl, faces[0]), gl.GL_EMISSION, (0.2, 0.0, 0.3, 1.0))
    gl.glEnd()


def _lit(gl):
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.8, 1.0, 0.0))


@pytest.mark.parametrize("shininess", [False, True])
def test_material_changes_per_vertex_inside_begin(shininess):
    """Spec 2.13.2: glMaterial between glBegin and glEnd changes the material of the
    vertices that follow, so one strip shows several materials, interpolated between."""
    def scene(gl):
        _lit(gl)
        _material_strip(gl, shininess=shininess)
        # The strip's last material is current afterwards.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0, 0, 1)
        for x, y in ((-1, 0.8), (1, 0.8), (0, 1.3)):
            gl.glVertex3f(x, y, 0)
        gl.glEnd()
    compare(scene, width=W, height=H, color_levels=60, stencil_levels=0)


def test_material_per_vertex_two_sided():
    def scene(gl):
        _lit(gl)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.6, 0.9, 1.0))
        gl.glRotatef(150, 0, 1, 0)     # the strip shows its back
        _material_strip(gl, faces=("GL_BACK", "GL_FRONT"))
    compare(scene, width=W, height=H, color_levels=20, stencil_levels=0)


def test_color_material_follows_each_vertex_with_material_changes():
    """GL_COLOR_MATERIAL tracks each vertex's colour (ambient and diffuse) while the
    glMaterial changes inside the same glBegin set the other properties per vertex."""
    def scene(gl):
        _lit(gl)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(9):
            gl.glColor3f(0.2 + 0.1 * i, 0.9 - 0.1 * i, 0.5)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.05 * i, 0.0, 0.1, 1.0))
            for y in (-0.7, 0.7):
                gl.glNormal3f(0.3 * math.sin(i), y * 0.4, 1.0)
                gl.glVertex3f(-1.6 + 0.4 * i, y, 0.0)
        gl.glEnd()
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)


def test_material_per_vertex_in_display_list():
    def scene(gl):
        _lit(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        _material_strip(gl, shininess=True)
        gl.glEndList()
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
        gl.glCallList(1)
        gl.glTranslatef(0, 0.3, -1)
        gl.glCallList(1)
    compare(scene, width=W, height=H, color_levels=50, stencil_levels=0)
