"""glPolygonOffset (GL 1.5, 3.5.5): o = factor * max(|dz/dx|, |dz/dy|) + units * r.

r is the smallest difference that resolves two window depths. llvmpipe takes
r = 1 / (2^24 - 1) for a 24-bit unsigned-normalised depth buffer (util_get_depth_format_mrd),
Mesa measures r = two units of a 24-bit buffer (gallium scales offset_units by 2 * mrd,
mrd = 1 / (2^24 - 1)); the spec leaves r to the implementation, and core takes Mesa's.
llvmpipe adds the offset to its float32 depth plane, which rounds it once more: depths
are compared to within 2 units (OFFSET_DEPTH_TOL) instead of the usual 1; the exact-depth
judge (exactdepth.py) knows no offset, so it must not be reached.
Each scene also runs its offset-less variant on Mesa to prove it shows the z-fighting
the offset removes.
"""
import numpy as np
import pytest

from diffutil import compare, mesa_only, ortho_window
from test_diff_techniques import H as TH, W as TW, camera, clear, draw_floor, draw_object, shadow_matrix

W, H = 64, 48
OFFSET_DEPTH_TOL = 2


def plane_quad(gl, z0, dzdx, dzdy, x0=4, y0=4, x1=60, y1=44):
    """A quad on the plane z = z0 + dzdx * x + dzdy * y (object = window x, y)."""
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z0 + dzdx * x + dzdy * y)
    gl.glEnd()


def decal_scene(factor, units, offset=True):
    """A sloped base, then a decal on the same plane drawn with GL_LESS: without offset
    the decal loses wherever its (identical) depth does not pass LESS."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.3, 0.8)
        plane_quad(gl, -0.8, 0.02, 0.01)
        if offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(factor, units)
        gl.glColor3f(0.9, 0.8, 0.1)
        plane_quad(gl, -0.8, 0.02, 0.01, 12, 10, 50, 38)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    return scene


@pytest.mark.parametrize("factor,units", [(-1.0, -1.0), (0.0, -2.0), (-2.0, 0.0), (-1.0, -4.0)])
def test_decal_offset_toward_viewer(factor, units):
    mesa, ours = compare(decal_scene(factor, units), stencil_levels=0, color_levels=3, depth_levels=30, depth_tol=OFFSET_DEPTH_TOL)
    inner = mesa.color[11:37, 13:49, :3].astype(int)
    assert (np.abs(inner - [229, 204, 25]).max(axis=2) <= 1).all(), "decal did not win everywhere"


def test_decal_without_offset_fights():
    bad = mesa_only(decal_scene(0, 0, offset=False))
    inner = bad.color[11:37, 13:49, :3].astype(int)
    assert not (np.abs(inner - [229, 204, 25]).max(axis=2) <= 1).all()


def test_offset_away_hides_and_depth_moves():
    """Positive offset pushes the second quad back: it fails LESS everywhere, and with depth
    writes under GL_ALWAYS its stored depth is the offset one."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glColor3f(0.2, 0.3, 0.8)
        plane_quad(gl, -0.5, 0.015, 0.005)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 1.0)
        gl.glColor3f(0.9, 0.1, 0.1)
        plane_quad(gl, -0.5, 0.015, 0.005)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glPolygonOffset(3.0, 100.0)
        gl.glColorMask(False, False, False, False)
        plane_quad(gl, -0.5, 0.015, 0.005, 4, 4, 30, 44)
    mesa, ours = compare(scene, stencil_levels=0, color_levels=2, depth_levels=30, depth_tol=OFFSET_DEPTH_TOL)
    assert (mesa.color[10:40, 10:50, 0] < 100).all()


def shadow_offset_scene(offset=True):
    """The seed's planar shadow drawn on the floor with depth testing kept on: the shadow
    is coplanar with the floor, and the offset pulls it in front."""
    from test_diff_techniques import LIGHT
    floor_plane = (0.0, 1.0, 0.0, 0.0)     # exactly the floor: the lift the seed used is gone

    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        draw_floor(gl, size=4.0)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 2, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        if offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(-1.0, -2.0)
        gl.glPushMatrix()
        gl.glMultMatrixf(shadow_matrix(floor_plane, LIGHT))
        gl.glColor3f(0.1, 0.1, 0.1)
        draw_object(gl, colours=False)
        gl.glPopMatrix()
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_STENCIL_TEST)
        draw_object(gl)
    return scene


def test_planar_shadow_with_offset():
    # The floor seen at a grazing angle has a steep depth slope, so the offset is thousands of
    # units and llvmpipe's float32 sum of plane and offset is off by one unit more.
    mesa, ours = compare(shadow_offset_scene(True), width=TW, height=TH, stencil_levels=2,
                         color_levels=8, depth_levels=50, depth_tol=OFFSET_DEPTH_TOL + 1)
    bad = mesa_only(shadow_offset_scene(False), width=TW, height=TH)
    assert (bad.stencil == 2).sum() < (mesa.stencil == 2).sum() - 20, "no z-fighting without offset"
