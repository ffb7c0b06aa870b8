"""Polygon offset at steep slopes and at the depth range's limits; glDepthRange reversed
(1, 0) and degenerate (0.5, 0.5).

Depth is read back and checked against the exact plane (ortho views: window depth is
affine in object z), within 1 unit (2 in the fast profile, which steps depth along spans
in fixed point), and compared with Mesa where the spec leaves a choice (the clamp of an
offset depth to the depth range, as llvmpipe does it).
"""
import numpy as np
import pytest

import glemu as gl
from oracle import mesa_available, run_mesa
from xhelp import H, W, depth, gl_context, ortho_window

DMAX = (1 << 24) - 1
YS, XS = np.mgrid[0:H, 0:W] + 0.5


def plane_scene(gz, z0, offset=None, depth_range=(0.0, 1.0), func="GL_ALWAYS"):
    """A quad over the whole window whose window depth before offset is
    n + (f - n) * (z0 + gz[0] (x - 32) + gz[1] (y - 24)) (z01 of the quad's plane)."""
    def z01(x, y):
        return z0 + gz[0] * (x - 32) + gz[1] * (y - 24)

    def scene(g):
        ortho_window(g)
        g.glClearDepth(1.0 if depth_range[1] >= depth_range[0] else 0.0)
        g.glClear(g.GL_DEPTH_BUFFER_BIT | g.GL_COLOR_BUFFER_BIT)
        g.glDepthRange(*depth_range)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glDepthFunc(getattr(g, func))
        if offset is not None:
            g.glEnable(g.GL_POLYGON_OFFSET_FILL)
            g.glPolygonOffset(*offset)
        g.glBegin(g.GL_QUADS)
        for x, y in ((0, 0), (W, 0), (W, H), (0, H)):
            g.glVertex3d(x, y, -(2 * z01(x, y) - 1))     # glOrtho's z: object -1..1 -> 1..0
        g.glEnd()
    return scene, z01(XS, YS)


def glemu_depth(profile, scene):
    c = gl_context(profile)
    scene(gl)
    return depth(c)


def tol(profile):
    return 1 + (1 if profile == "fast" else 0)


# slopes in depth (0..1) per pixel: 1e-7 is ~2 units of 24 bits, 0.05 crosses [0, 1] in 20 px
SLOPES = [(1e-7, 0.0), (1e-4, -3e-5), (3e-3, 7e-3), (0.05, 0.0), (0.013, -0.049)]


@pytest.mark.parametrize("factor", [1.0, -1.0, 4.0])
@pytest.mark.parametrize("gz", SLOPES)
def test_offset_factor_at_steep_slopes(profile, gz, factor):
    """Offset = factor * m with m between max(|dz/dx|, |dz/dy|) (what the spec allows as the
    approximation) and sqrt(dz/dx^2 + dz/dy^2); the result clamped to [0, 1]."""
    plain, exact = plane_scene(gz, 0.5)
    off, _ = plane_scene(gz, 0.5, offset=(factor, 0.0))
    d0 = glemu_depth(profile, plain)
    d1 = glemu_depth(profile, off)
    visible = (exact >= 0) & (exact <= 1)
    assert visible.sum() > 100
    assert (np.abs(d0[visible] - exact[visible] * DMAX) <= tol(profile)).all()
    m_lo, m_hi = max(abs(gz[0]), abs(gz[1])), np.hypot(*gz)
    lo = np.clip(exact + factor * (m_lo if factor > 0 else m_hi), 0, 1) * DMAX
    hi = np.clip(exact + factor * (m_hi if factor > 0 else m_lo), 0, 1) * DMAX
    ok = (d1 >= lo - tol(profile)) & (d1 <= hi + tol(profile))
    assert ok[visible].all(), (
        f"offset depth outside [{lo[~ok & visible][0]:.1f}, {hi[~ok & visible][0]:.1f}]: "
        f"{d1[~ok & visible][0]} ({int((~ok & visible).sum())} pixels)")
    # Where the offset plane leaves [0, 1], depth stays at the end of the range.
    over = visible & (exact + factor * m_lo > 1.0 + 1e-6)
    under = visible & (exact + factor * m_lo < -1e-6)
    assert (d1[over] == DMAX).all() and (d1[under] == 0).all()


@pytest.mark.parametrize("units", [1.0, -1.0, 1e3, -1e6, 2.0 ** 24])
def test_offset_units_at_the_depth_range_limits(profile, units):
    """A plane lying on the near (z = 0) or the far (z = 1) end of the range: units * r
    (r = 2 units, as Mesa) pushes it beyond, and it stays at the end of the range."""
    for z0 in (0.0, 1.0):
        scene, exact = plane_scene((0.0, 0.0), z0, offset=(0.0, units), func="GL_ALWAYS")
        d = glemu_depth(profile, scene)
        want = np.clip(z0 * DMAX + 2 * units, 0, DMAX)
        assert (np.abs(d - want) <= tol(profile)).all(), (z0, units, np.unique(d)[:5], want)


def mesa_depth(scene):
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for the reference half")
    return run_mesa(scene).depth.astype(np.float64)


@pytest.mark.parametrize("depth_range", [(0.2, 0.6), (1.0, 0.0), (0.5, 0.5), (0.0, 0.0), (1.0, 1.0),
                                         (0.7, 0.3)])
@pytest.mark.parametrize("offset", [None, (2.0, 4.0), (-2.0, -4.0), (0.0, 1e5)])
def test_depth_range_and_offset_inside_the_range(profile, depth_range, offset):
    """Reversed, degenerate and partial depth ranges, with and without offset, on a plane
    whose offset depth stays inside [min(n, f), max(n, f)] (a degenerate range: the plane
    without offset): the exact plane mapped into the range, n + (f - n) z, plus the offset;
    and Mesa gives the same."""
    n, f = depth_range
    if n == f and offset is not None:
        offset = (offset[0], 0.0)              # slope 0 under a degenerate range: no offset at all
    scene, z = plane_scene((0.004, -0.003), 0.45, offset=offset, depth_range=depth_range)
    ours = glemu_depth(profile, scene).astype(np.float64)
    lo, hi = min(n, f) * DMAX, max(n, f) * DMAX
    assert ((ours >= np.floor(lo)) & (ours <= np.ceil(hi))).all(), "depth outside the depth range"
    exact = (n + (f - n) * z) * DMAX
    if offset is None:
        assert (np.abs(ours - exact) <= tol(profile)).all()
    else:
        m = max(0.004, 0.003) * abs(f - n)
        o = (offset[0] * m + offset[1] * 2.0 / DMAX) * DMAX
        assert (np.abs(ours - (exact + o)) <= tol(profile)).all()
    if n == f:
        assert (np.abs(ours - n * DMAX) <= 1).all(), "a degenerate range gives one depth"
    mesa = mesa_depth(scene)
    # llvmpipe sets up planes in float32: a few units from exact on these slopes
    assert np.abs(mesa - ours).max() <= 4 + tol(profile), f"differs from Mesa by {np.abs(mesa - ours).max()}"


# (depth range, plane z before the range, offset units): the offset takes the depth beyond an
# end of the depth range but not beyond [0, 1].
BEYOND_RANGE = [((0.2, 0.6), 1.0, 1e5), ((0.2, 0.6), 0.0, -1e5), ((0.5, 0.5), 0.5, 1e5),
                ((0.5, 0.5), 0.5, -1e5), ((0.0, 0.0), 0.5, 1e5), ((1.0, 1.0), 0.5, -1e5)]


@pytest.mark.parametrize("depth_range,z0,units", BEYOND_RANGE)
def test_offset_beyond_the_depth_range_is_clamped_to_0_1(profile, depth_range, z0, units):
    """GL 1.x 3.5.5: "fragment depth values are always limited to the range [0, 1], either by
    clamping after offset addition is performed (preferred), or by clamping the vertex
    values used in the rasterization of the polygon": the limit is [0, 1], not the depth
    range, so an offset can take a polygon out of a narrow or degenerate range (Mesa does)."""
    n, f = depth_range
    scene, _ = plane_scene((0.0, 0.0), z0, offset=(0.0, units), depth_range=depth_range)
    want = np.clip((n + (f - n) * z0) * DMAX + 2 * units, 0, DMAX)
    mesa = mesa_depth(scene)
    assert (np.abs(mesa - want) <= 2).all(), "Mesa does not do what this test says it does"
    ours = glemu_depth(profile, scene).astype(np.float64)
    assert (np.abs(ours - want) <= tol(profile)).all(), f"glemu {np.unique(ours)[:3]}, spec and Mesa {want}"


def test_reversed_range_flips_which_surface_is_nearer(profile):
    """Under glDepthRange(1, 0) the nearer surface has the larger depth: GL_GREATER keeps it
    (stencil counts which pass won), GL_LESS keeps the farther one."""
    for func, winner in (("GL_GREATER", "near"), ("GL_LESS", "far")):
        c = gl_context(profile)
        ortho_window(gl)
        gl.glDepthRange(1.0, 0.0)
        gl.glClearDepth(0.0 if func == "GL_GREATER" else 1.0)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(getattr(gl, func))
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        for ref, z in ((1, -0.5), (2, 0.5), (3, -0.5)):      # far, near, far again (object z)
            gl.glStencilFunc(gl.GL_ALWAYS, ref, 0xFF)
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((4, 4), (60, 4), (60, 44), (4, 44)):
                gl.glVertex3f(x, y, z)
            gl.glEnd()
        s = c.fb.stencil_values()
        d = depth(c)
        inner = s[10:40, 10:50]
        # object z 0.5 is nearer the eye (ortho looks down -z); window depth 1 - 0.75 = 0.25
        # becomes 0.75 under the reversed range
        if winner == "near":
            assert (inner == 2).all(), np.unique(inner)
            assert (np.abs(d[10:40, 10:50] - 0.75 * DMAX) <= 1).all()
        else:
            assert (inner == 1).all(), np.unique(inner)
            assert (np.abs(d[10:40, 10:50] - 0.25 * DMAX) <= 1).all()
