"""Texture coordinate generation against Mesa: object-linear contour stripes from a 1D
texture, eye-linear planes given under one modelview and used under another, sphere
mapping on a lit sphere, texgen followed by the texture matrix.

Textures are smooth (bilinear over few texels) so that NEAREST ties at texel boundaries,
a matter of coordinate precision tested in test_diff_texture.py, do not decide pixels;
colour is compared within 2 steps (llvmpipe filters in 8-bit fixed point)."""
import numpy as np
import pytest

from diffutil import compare

W, H = 64, 48


def perspective(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def texture_1d(gl, wrap="GL_REPEAT"):
    img = np.array([[255, 30, 0, 255], [20, 220, 60, 255], [0, 60, 255, 255], [240, 240, 40, 255]], np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_1D, p, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.glEnable(gl.GL_TEXTURE_1D)


def texture_2d(gl):
    rng = np.random.default_rng(11)
    img = rng.integers(0, 256, (4, 4, 3), dtype=np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)


def tilted_quad(gl):
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 1, 1)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x, y, 0.2 * x)
    gl.glEnd()


@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP_TO_EDGE"])
def test_object_linear_contours_1d(wrap):
    """As the classic texgen demos: s = a plane in object space, stripes of a 1D texture
    over a rotated, perspective quad."""
    def scene(gl):
        perspective(gl)
        gl.glClearColor(0.1, 0.1, 0.1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        texture_1d(gl, wrap)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.7, 0.4, 0.0, 0.5))
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glTranslatef(0, 0, -3)
        gl.glRotatef(35, 0.3, 1, 0.2)
        tilted_quad(gl)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_eye_linear_plane_under_other_modelview():
    """The eye planes are taken through the inverse of the modelview at glTexGen time;
    drawing happens under another modelview, so the texture slides over the quad."""
    def scene(gl):
        perspective(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        texture_2d(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glTranslatef(0.2, -0.1, -2)
        gl.glRotatef(20, 0, 0, 1)
        for c, plane in ((gl.GL_S, (0.6, 0.1, 0.2, 0.4)), (gl.GL_T, (-0.1, 0.5, 0.3, 0.3))):
            gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(c, gl.GL_EYE_PLANE, plane)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glLoadIdentity()
        gl.glTranslatef(0, 0, -3)
        gl.glRotatef(-30, 1, 0.5, 0)
        tilted_quad(gl)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


@pytest.mark.parametrize("normalize", [False, True])
def test_sphere_map_on_lit_sphere(normalize):
    """Sphere mapping from eye position and eye normal on a gluSphere (MODULATE over
    lighting). Without GL_NORMALIZE the scaled modelview leaves the normals long, which
    both sides keep in the reflection."""
    def scene(gl):
        perspective(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 2, 0))
        if normalize:
            gl.glEnable(gl.GL_NORMALIZE)
        texture_2d(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        for c in (gl.GL_S, gl.GL_T):
            gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glTranslatef(0, 0, -3)
        gl.glScalef(1.2, 1.2, 1.2)
        q = gl.gluNewQuadric()
        gl.gluSphere(q, 0.9, 24, 16)
        gl.gluDeleteQuadric(q)

    # Colour only: the sphere's depth is test_diff_quadrics.py's subject (exactdepth.py
    # does not model quadrics).
    compare(scene, color_tol=2, color_levels=8, stencil=False, depth=False)


def test_texgen_then_texture_matrix():
    """Generated coordinates go through the texture matrix, as given ones do."""
    def scene(gl):
        perspective(gl)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        texture_2d(gl)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (0.0, 0.5, 0.5, 0.5))
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.3, 0.1, 0)
        gl.glRotatef(25, 0, 0, 1)
        gl.glScalef(0.6, 0.8, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, 0, -2.5)
        tilted_quad(gl)

    compare(scene, color_tol=2, color_levels=8, stencil=False)
