"""Far/near ratios from 10 to 10^7 in 16-, 24- and 32-bit depth, and the z-fighting that
polygon offset removes (the seed's decal technique).

A floor plane fills the lower part of a perspective view out to 0.9 of the far plane. Its
depth is checked against the exact plane (float64). A second pass draws the same plane
split into other triangles, in another colour, with GL_LESS: without polygon offset the
pass loses the depth test on a large part of the floor (z-fighting: equal or rounding-
dependent depths); with glPolygonOffset(-1, -2) it wins on every floor pixel.
"""
import numpy as np
import pytest

import glemu as gl
from exactdepth import _frustum as frustum_matrix
from xhelp import H, W, color, depth, gl_context

RATIOS = [10.0, 1e3, 1e5, 1e7]
FORMATS = {"D16": 16, "D24S8": 24, "D32": 32}
NEAR = 1.0
FRUSTUM = (-0.5, 0.5, -0.375, 0.375)
FLOOR_Y = -1.0
GREEN, RED = (0, 255, 0, 255), (255, 0, 0, 255)


def _rotation(roll_deg, yaw_deg):
    r, y = np.radians(roll_deg), np.radians(yaw_deg)
    rz = np.array([[np.cos(r), -np.sin(r), 0], [np.sin(r), np.cos(r), 0], [0, 0, 1]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    return rz @ ry


# The floor rolled and turned, so that its depth varies along rows and columns alike.
TILT = _rotation(20.0, 15.0)


def floor_corners(ratio):
    zf = 0.9 * ratio
    x = zf
    flat = np.array([(-x, FLOOR_Y, -1.5), (x, FLOOR_Y, -1.5), (x, FLOOR_Y, -zf), (-x, FLOOR_Y, -zf)])
    return flat @ TILT.T


def exact_floor_depth(ratio, bits):
    """The floor's exact window depth in buffer units at every pixel centre, by casting the
    eye ray of each centre onto the floor plane (in long double)."""
    f, n = np.longdouble(ratio), np.longdouble(NEAR)
    l, r, b, t = (np.longdouble(v) for v in FRUSTUM)
    ys, xs = np.mgrid[0:H, 0:W].astype(np.longdouble) + np.longdouble(0.5)
    # the centre's point on the near plane (z = -n), and the floor plane normal . p = d
    px = l + (r - l) * xs / W
    py = b + (t - b) * ys / H
    normal = (TILT @ np.array([0.0, 1.0, 0.0])).astype(np.longdouble)
    d = normal @ (TILT @ np.array([0.0, FLOOR_Y, 0.0])).astype(np.longdouble)
    s = d / (normal[0] * px + normal[1] * py - normal[2] * n)   # ray p = s * (px, py, -n)
    ze = -n * s
    zndc = (-(f + n) / (f - n) * ze - 2 * f * n / (f - n)) / -ze
    return ((zndc + 1) / 2 * ((1 << bits) - 1)).astype(np.float64)


def setup_view(ratio):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(*FRUSTUM, NEAR, ratio)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def floor_pass(ratio):
    """The floor as one quad (two triangles along one diagonal), depth test ALWAYS."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for p in floor_corners(ratio):
        gl.glVertex3d(*p)
    gl.glEnd()


def decal_pass(ratio):
    """The same plane as a fan of eight triangles around an inner point, GL_LESS."""
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    c = floor_corners(ratio)
    centre = 0.3 * c[0] + 0.2 * c[1] + 0.1 * c[2] + 0.4 * c[3]
    ring = []
    for i in range(4):
        ring += [c[i], 0.5 * (c[i] + c[(i + 1) % 4])]
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex3d(*centre)
    for p in ring + ring[:1]:
        gl.glVertex3d(*p)
    gl.glEnd()


def draw(profile, fmt, ratio, offset):
    c = gl_context(profile, ds_format=fmt)
    setup_view(ratio)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    floor_pass(ratio)
    floor_depth = depth(c)
    floor = (color(c) == GREEN).all(axis=2)
    if offset:
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(-1.0, -2.0)
    decal_pass(ratio)
    return c, floor, floor_depth


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_floor_depth_is_the_exact_plane(profile, fmt, ratio):
    bits = FORMATS[fmt]
    c, floor, d = draw(profile, fmt, ratio, offset=False)
    assert floor.sum() > 0.3 * W * H, "the floor does not fill the lower part of the view"
    exact = exact_floor_depth(ratio, bits)
    # exact: llvmpipe's float32 product, within 1 unit of the exact plane; fast: 1 more
    tol = 1.0 + (1 if profile == "fast" and bits <= 24 else 0)
    err = np.abs(d[floor] - exact[floor])
    assert err.max() <= tol, f"floor depth {err.max():.2f} units from the exact plane"
    assert ((d[~floor]) == (1 << bits) - 1).all(), "depth written off the floor"


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_coplanar_second_pass_z_fights_without_offset(profile, fmt, ratio):
    c, floor, floor_depth = draw(profile, fmt, ratio, offset=False)
    col = color(c)
    red = (col == RED).all(axis=2)
    assert not (red & ~floor).any(), "decal drawn off the floor"
    lost = floor & ~red
    assert lost.sum() > 0.1 * floor.sum(), (
        f"no z-fighting: the coplanar pass won on {red.sum()} of {floor.sum()} floor pixels")
    # Where the decal lost, depth is the floor's; where it won, it is strictly nearer.
    d = depth(c)
    assert (d[lost] == floor_depth[lost]).all()
    assert (d[red] < floor_depth[red]).all()


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_polygon_offset_removes_the_z_fighting(profile, fmt, ratio):
    c, floor, floor_depth = draw(profile, fmt, ratio, offset=True)
    col = color(c)
    red = (col == RED).all(axis=2)
    assert (red == floor).all(), (
        f"with polygon offset the decal still lost {int((floor & ~red).sum())} of {floor.sum()} floor "
        f"pixels and was drawn on {int((red & ~floor).sum())} others")
    d = depth(c)
    # pulled towards the eye by at least r = 2 units times -units (4), less one of rounding
    assert (d[floor] <= floor_depth[floor] - 3).all()
