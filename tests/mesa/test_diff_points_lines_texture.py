"""Texturing and fog on points and lines against Mesa llvmpipe (GL 1.5 3.8, 3.10: every
fragment is textured and fogged, whatever primitive made it).

A point takes its vertex's texture coordinates and fog coordinate over its whole square;
its texture derivatives are zero, so it samples as magnified (llvmpipe gives non-sprite
points constant coefficients). A line interpolates s/w, t/w, q/w along itself (llvmpipe's
line setup: the gradient is da * (dx, dy) / length^2, so the pixels beside a wide line take
the value at their projection onto it) and the fog coordinate along it.

Textures are coarse next to the primitives and coordinates are chosen off texel edges, so
NEAREST does not hinge on the last bit; colour is compared within 2 steps (llvmpipe filters
and fogs in 8-bit fixed point). Wide lines are compared where both draw a fragment (their
ends are implementation-defined within the spec's allowances, see test_diff_primitives.py).
"""
import numpy as np
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48
IMG = np.array([[[255, 40, 0, 255], [30, 200, 90, 128], [200, 200, 200, 255], [10, 10, 120, 60]],
                [[0, 90, 255, 200], [240, 240, 60, 255], [90, 0, 160, 255], [250, 130, 20, 30]]], np.uint8)


def texture(gl, filt="GL_NEAREST", env="GL_MODULATE"):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG.tobytes())
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, getattr(gl, filt))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glEnable(gl.GL_TEXTURE_2D)


def fog(gl, mode="GL_LINEAR"):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    gl.glFogfv(gl.GL_FOG_COLOR, (0.6, 0.7, 0.9, 1.0))
    gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 9.0)


def perspective(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def clear(gl):
    gl.glClearColor(0.1, 0.05, 0.0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


# Points in the frustum: eye z from -1.5 to -9, texture coordinates off texel edges.
POINTS = [(-0.8 + 0.21 * k, -0.55 + 0.13 * (k % 7), -1.5 - 0.6 * k, 0.07 + 0.19 * k, 0.1 + 0.37 * (k % 3))
          for k in range(13)]


def draw_points(gl):
    colours = [(1, 1, 1, 1), (1, 0.5, 0.2, 0.8), (0.3, 1, 0.6, 1)]
    gl.glBegin(gl.GL_POINTS)
    for k, (x, y, z, s, t) in enumerate(POINTS):
        gl.glColor4f(*colours[k % 3])
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x * -z, y * -z, z)
    gl.glEnd()


@pytest.mark.parametrize("size", [1, 4, 5])
@pytest.mark.parametrize("what", ["texture", "fog", "both"])
def test_points(what, size):
    def scene(gl):
        perspective(gl)
        clear(gl)
        if what != "fog":
            texture(gl, env="GL_MODULATE")
        if what != "texture":
            fog(gl)
        gl.glPointSize(size)
        draw_points(gl)

    compare(scene, color_tol=2, color_levels=5, stencil=False)


@pytest.mark.parametrize("env", ["GL_REPLACE", "GL_DECAL", "GL_BLEND"])
def test_points_env_and_linear_filter(env):
    """LINEAR at a point samples the magnified image at its coordinate (zero derivatives)."""
    def scene(gl):
        perspective(gl)
        clear(gl)
        texture(gl, filt="GL_LINEAR", env=env)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.3, 0.5))
        gl.glPointSize(3)
        draw_points(gl)

    compare(scene, color_tol=2, color_levels=5, stencil=False)


def draw_lines(gl, mode="GL_LINE_STRIP"):
    """A strip receding from z = -1.2 to -12 (perspective shows in s), and steep pieces."""
    verts = [(-0.9, -0.6, -1.2, 0.05, 0.2), (0.7, -0.4, -3.0, 2.3, 0.3), (-0.6, 0.1, -6.0, 0.4, 1.6),
             (0.8, 0.5, -12.0, 3.6, 0.7), (0.75, -0.7, -2.0, 0.15, 0.85), (-0.2, 0.6, -1.6, 1.9, 0.15)]
    colours = [(1, 1, 1, 1), (1, 0.3, 0.3, 1), (0.3, 1, 0.5, 0.7), (0.4, 0.5, 1, 1)]
    gl.glBegin(getattr(gl, mode))
    for k, (x, y, z, s, t) in enumerate(verts):
        gl.glColor4f(*colours[k % 4])
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x * -z, y * -z, z)
    gl.glEnd()


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("what", ["texture", "fog", "both"])
def test_lines(what, filt):
    def scene(gl):
        perspective(gl)
        clear(gl)
        if what != "fog":
            texture(gl, filt=filt)
        if what != "texture":
            fog(gl, "GL_EXP")
        draw_lines(gl)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_lines_flat_shaded_keep_smooth_texture_coordinates():
    """GL_FLAT: the colour is the provoking vertex's, texture and fog still vary."""
    def scene(gl):
        perspective(gl)
        clear(gl)
        gl.glShadeModel(gl.GL_FLAT)
        texture(gl)
        fog(gl)
        draw_lines(gl, "GL_LINES")

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def _where_both_drew(background):
    def ignore(mesa, ours):
        bg = np.array(background, np.uint8)
        return (mesa.color == bg).all(axis=2) | (ours.color == bg).all(axis=2)
    return ignore


@pytest.mark.parametrize("width", [2, 3])
def test_wide_lines(width):
    def scene(gl):
        perspective(gl)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        texture(gl)
        fog(gl)
        gl.glLineWidth(width)
        draw_lines(gl, "GL_LINES")

    compare(scene, color_tol=2, color_levels=8, stencil=False, depth=False,
            ignore=_where_both_drew((0, 0, 0, 0)))


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_mode_lines_and_points(mode):
    """A textured, fogged quad strip in line or point mode: its edges and vertices are
    lines and points, textured and fogged as such."""
    def scene(gl):
        perspective(gl)
        clear(gl)
        texture(gl, filt="GL_LINEAR")
        fog(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glPointSize(3)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k in range(5):
            z = -1.5 - 2.0 * k
            gl.glColor4f(1, 1 - 0.15 * k, 0.5, 1)
            for side in (-1, 1):
                gl.glTexCoord2f(0.13 + 0.4 * k, 0.5 + 0.37 * side)
                gl.glVertex3f(0.7 * side * -z + 0.0437, (0.05 * k - 0.4 + 0.011) * -z, z)
        gl.glEnd()

    compare(scene, color_tol=2, color_levels=5, stencil=False)


def test_pixel_space_textured_line_columns():
    """A horizontal line in pixel space: each column samples texel floor(s * 4) of row 0."""
    def scene(gl):
        ortho_window(gl, W, H)
        clear(gl)
        texture(gl, env="GL_REPLACE")
        gl.glBegin(gl.GL_LINES)
        gl.glTexCoord2f(0.0, 0.25)
        gl.glVertex2f(0.0, 10.5)
        gl.glTexCoord2f(1.0, 0.25)
        gl.glVertex2f(64.0, 10.5)
        gl.glEnd()

    mesa, ours = compare(scene, color_tol=2, color_levels=3, stencil=False)
    row = ours.color[10, :, :3]
    for x in range(W):
        assert tuple(row[x]) == tuple(IMG[0, x // 16, :3])
