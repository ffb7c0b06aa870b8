"""Huge coordinates: vertices up to 10^7 pixels (and far beyond) outside the viewport, and
around the edge of the fixed-point range (the guard band at 2^20 pixels, core/clip.py).

No wraparound (coverage is the exact half-plane's), no cracks (two triangles sharing an
edge cover every pixel exactly once: stencil INCR = 1 everywhere, INVERT = 1), no writes
out of bounds (outside the scissor box or the viewport, every buffer keeps its clear value).
"""
import numpy as np
import pytest

import glemu as gl
from xhelp import H, W, clear_all, color, counting, depth, gl_context, ortho_window, stencil

GUARD = float(1 << 20)
# Pixels from the window. The GL spec asks for magnitudes up to 2^32 (2.1.1); 2^40 is beyond.
MAGNITUDES = [1e3, GUARD - 1, GUARD, GUARD + 1, 2.0 ** 31, 1e7, 2.0 ** 32, 2.0 ** 40]
# Far beyond: float64 itself cannot place these vertices to the pixel (the clipper's
# intersections cancel), so only safety is asserted there.
BEYOND = [1e15, 1e30, 1e150, 1e300]


def centred_ortho():
    """Object (0, 0) at the window centre, one unit a pixel. Shapes below are symmetric about
    the object origin, so their edges through the window are exact whatever their size (an
    off-centre position would be lost in rounding next to 10^30)."""
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-W / 2, W / 2, -H / 2, H / 2, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def quad_through(angle, size):
    """A square of half-diagonal `size` about the object origin, corners 2 = -0 and 3 = -1
    exactly: split along the diagonal 0-2, the shared edge runs through the window centre."""
    q0 = size * np.array([np.cos(angle), np.sin(angle)])
    q1 = size * np.array([-np.sin(angle), np.cos(angle)])
    return np.array([q0, q1, -q0, -q1])


def draw_split_quad(q, z=0.0, op="GL_INCR"):
    counting(gl, op)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 1, 2, 0, 2, 3):
        gl.glVertex3d(q[i, 0], q[i, 1], z)
    gl.glEnd()


@pytest.mark.parametrize("size", MAGNITUDES)
@pytest.mark.parametrize("op", ["GL_INCR", "GL_INVERT"])
def test_no_cracks_along_a_shared_edge_of_huge_triangles(profile, size, op):
    """Eight quads at different angles, each split by a diagonal running through the window:
    every pixel covered exactly once by each quad."""
    c = gl_context(profile)
    centred_ortho()
    rng = np.random.default_rng(int(np.log2(size)))
    for k in range(8):
        clear_all(gl)
        q = quad_through(rng.uniform(0, np.pi) if k > 1 else k * np.pi / 4, size)
        draw_split_quad(q, op=op)
        s = stencil(c)
        expect = 1 if op == "GL_INCR" else 0xFF
        assert (s == expect).all(), (f"quad {k}: stencil values {np.unique(s)} "
                                     f"({int((s != expect).sum())} pixels not hit exactly once)")


@pytest.mark.parametrize("size", BEYOND)
def test_beyond_float_precision_never_hits_a_pixel_twice(profile, size):
    """Beyond what float64 can place (and the spec's 2^32), coverage may be lost, but a pixel
    is never hit twice and no warning or error reaches the program."""
    c = gl_context(profile)
    centred_ortho()
    for k in range(4):
        clear_all(gl)
        draw_split_quad(quad_through(k * 0.4, size))
        assert stencil(c).max() <= 1


@pytest.mark.parametrize("size", MAGNITUDES)
def test_huge_triangle_edge_through_the_window_is_the_exact_line(profile, size):
    """One triangle with two vertices `size` pixels away and its third beyond the opposite
    corner: its edge through the window is where the exact line says, without wraparound."""
    c = gl_context(profile)
    centred_ortho()
    clear_all(gl)
    counting(gl)
    # the edge from p0 to p1 = -p0 passes through the window centre with slope 0.37
    d = np.array([1.0, 0.37]) / np.hypot(1.0, 0.37)
    mid = np.array([W / 2, H / 2])
    p0, p1 = -size * d, size * d
    p2 = size * np.array([-d[1], d[0]])          # to the left of p0 -> p1
    gl.glBegin(gl.GL_TRIANGLES)
    for p in (p0, p1, p2):
        gl.glVertex2d(*p)
    gl.glEnd()
    s = stencil(c)
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    e = (xs - mid[0]) * -d[1] + (ys - mid[1]) * d[0]        # > 0 on p2's side
    sure = np.abs(e) > 0.01
    assert ((s == 1) == (e > 0))[sure].all(), f"{int(((s == 1) != (e > 0))[sure].sum())} pixels wrong"
    assert s.max() == 1 and (s == 1).sum() > 0.2 * W * H


@pytest.mark.parametrize("size", [1e3, 1e7, 2.0 ** 32])
def test_depth_of_a_huge_triangle(profile, size):
    """A huge triangle's depth where it is seen is its exact plane, although its vertices
    lie far outside (the plane's origin is moved near the window, core/triangles.py)."""
    c = gl_context(profile)
    ortho_window(gl)
    clear_all(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    # window z(x, y) = 0.5 + gx (x - 32) + gy (y - 24): a plane through the window centre
    gx, gy = 0.004, -0.003
    pts = [(-size, -size), (size, -size * 0.5), (0.0, size)]
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in pts:
        zw = 0.5 + gx * (x - 32) + gy * (y - 24)
        gl.glVertex3d(x, y, -(2 * zw - 1))       # glOrtho(.., -1, 1) maps object z to -z_ndc
    gl.glEnd()
    d = depth(c)
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    exact = (0.5 + gx * (xs - 32) + gy * (ys - 24)) * ((1 << 24) - 1)
    tol = 1 + (1 if profile == "fast" else 0)
    err = np.abs(d - exact)
    assert err.max() <= tol, f"depth up to {err.max():.1f} units from the exact plane"


@pytest.mark.parametrize("size", [1e7, 2.0 ** 32] + BEYOND)
def test_nothing_written_outside_scissor_or_viewport(profile, size):
    """A huge split quad covering everything, drawn under a scissor box and then under a
    viewport smaller than the window: inside, each pixel exactly once; outside, colour,
    depth and stencil keep their clear values."""
    c = gl_context(profile)
    for mode in ("scissor", "viewport"):
        gl.glDisable(gl.GL_SCISSOR_TEST)
        clear_all(gl, stencil=5, depth=0.75, rgba=(0.0, 0.0, 1.0, 1.0))
        box = (9, 7, 29, 21)      # x, y, w, h
        if mode == "scissor":
            ortho_window(gl)
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(*box)
        else:
            gl.glViewport(*box)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glOrtho(0, box[2], 0, box[3], -1, 1)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glColor4f(1.0, 1.0, 0.0, 1.0)
        draw_split_quad(quad_through(0.3, size) + (W / 2, H / 2), z=0.5)
        s, d, col = stencil(c), depth(c), color(c)
        inside = np.zeros((H, W), bool)
        x, y, w, h = box
        inside[y:y + h, x:x + w] = True
        if size <= 2.0 ** 32:
            assert (s[inside] == 6).all(), f"{mode}: stencil inside {np.unique(s[inside])}"
        else:
            assert np.isin(s[inside], (5, 6)).all(), f"{mode}: stencil inside {np.unique(s[inside])}"
        assert (s[~inside] == 5).all(), f"{mode}: stencil written outside"
        assert (d[~inside] == round(0.75 * ((1 << 24) - 1))).all(), f"{mode}: depth written outside"
        assert (col[~inside] == (0, 0, 255, 255)).all(), f"{mode}: colour written outside"
        hit = s == 6
        assert (np.abs(d[hit] - 0.25 * ((1 << 24) - 1)) <= 1).all()
        assert (col[hit] == (255, 255, 0, 255)).all()
        assert (col[inside & ~hit] == (0, 0, 255, 255)).all()
