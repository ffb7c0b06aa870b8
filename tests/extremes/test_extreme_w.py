"""w near zero and negative: vertices behind the eye, triangles crossing the eye plane (w = 0).

Vertices are given in clip coordinates (glVertex4f under identity matrices), so the exact
clipped triangle is known (xhelp.window_polygon, float64 Sutherland-Hodgman against
-w <= z <= w). Each pixel whose centre is more than EDGE_SLACK pixels from the clipped
triangle's edges must be covered exactly once (stencil INCR = 1) inside and never outside;
nothing at all may be written outside (no garbage from a divide by w ~ 0).
"""
import numpy as np
import pytest

import glemu as gl
from oracle import mesa_available, run_mesa
from xhelp import H, W, clear_all, color, counting, coverage, gl_context, stencil, window_polygon

EDGE_SLACK = 0.01    # pixels: centres nearer an edge than this may go either way (snapping)

# Triangles in clip space (x, y, z, w). The eye plane is w = 0; w < 0 is behind the eye.
CROSSING = {
    # one vertex behind the eye, two in front: the near plane cuts a quad out of it
    "one_behind": [(-0.8, -0.6, 0.2, 1.0), (0.9, -0.5, 0.5, 1.0), (0.3, 2.0, -3.0, -1.0)],
    # two behind, one in front: a sliver of a triangle survives the near plane
    "two_behind": [(-0.5, -0.5, 0.0, 1.0), (4.0, -1.0, -3.0, -2.0), (-1.0, 3.0, -2.5, -1.5)],
    # a vertex exactly on the eye plane (w = 0), and one a hair in front of it
    "on_eye_plane": [(-0.7, -0.7, 0.3, 1.0), (0.8, -0.6, 0.3, 1.0), (0.1, 0.5, -0.5, 0.0)],
    "w_tiny_positive": [(-0.7, -0.7, 0.3, 1.0), (0.8, -0.6, 0.3, 1.0), (1e-10, 1e-10, -1e-10, 1e-10)],
    "w_tiny_negative": [(-0.7, -0.7, 0.3, 1.0), (0.8, -0.6, 0.3, 1.0), (1e-10, 1e-10, -1e-10, -1e-10)],
    # near the eye, x/w enormous: the guard band and the near plane cut it
    "x_over_w_huge": [(-0.9, -0.9, -0.5, 1.0), (50.0, 0.2, -1e-6, 1e-6), (-0.9, 0.8, 0.1, 1.0)],
    # the eye point itself (0, 0, 0, 0) as a vertex
    "eye_point": [(-0.9, -0.8, 0.5, 1.0), (0.9, -0.7, 0.5, 1.0), (0.0, 0.0, 0.0, 0.0)],
}


def identity(g):
    g.glViewport(0, 0, W, H)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def crossing_scene(tri):
    def scene(g):
        identity(g)
        clear_all(g, rgba=(0, 0, 0, 0))
        counting(g, "GL_INCR")
        g.glColor4f(1.0, 0.5, 0.25, 1.0)
        g.glBegin(g.GL_TRIANGLES)
        for v in tri:
            g.glVertex4f(*v)
        g.glEnd()
    return scene


@pytest.mark.parametrize("name", CROSSING)
def test_crossing_eye_plane_covers_the_clipped_triangle(profile, name):
    tri = CROSSING[name]
    c = gl_context(profile)
    crossing_scene(tri)(gl)
    s, col = stencil(c), color(c)
    inside, dist = coverage(window_polygon(tri))
    sure = dist > EDGE_SLACK
    assert s.max() <= 1, f"a pixel was hit {s.max()} times"
    assert (s[sure] == inside[sure]).all(), (
        f"{int((s[sure] != inside[sure]).sum())} pixels differ from the clipped triangle's coverage, "
        f"first (row, col) {tuple(np.argwhere(sure & (s != inside))[0])}")
    # Colour only where the stencil says a fragment was; the clear colour everywhere else.
    drawn = s == 1
    assert (col[~drawn] == 0).all(), "colour written where no fragment was"
    assert (col[drawn] == (255, 128, 64, 255)).all()


def test_reference_scenes_are_not_trivial():
    """The reference coverage of most crossing triangles is a real shape on the screen."""
    sizes = {name: int(coverage(window_polygon(t))[0].sum()) for name, t in CROSSING.items()}
    assert sum(1 for v in sizes.values() if v > 50) >= 5, sizes


@pytest.mark.parametrize("name", CROSSING)
def test_crossing_eye_plane_matches_mesa(profile, name):
    """Mesa (llvmpipe) clips the same triangles: the same pixels, away from the edges."""
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    tri = CROSSING[name]
    mesa = run_mesa(crossing_scene(tri))
    c = gl_context(profile)
    crossing_scene(tri)(gl)
    ours = stencil(c)
    _, dist = coverage(window_polygon(tri))
    sure = dist > 0.05
    bad = sure & (mesa.stencil.astype(np.int64) != ours)
    assert not bad.any(), f"{int(bad.sum())} pixels differ from Mesa, first {tuple(np.argwhere(bad)[0])}"


def test_all_vertices_behind_the_eye_draw_nothing(profile):
    """w < 0 at every vertex: the triangle lies wholly outside -w <= x, y, z <= w, even where
    (x/w, y/w, z/w) would fall inside the viewport (the homogeneous point -p is p itself,
    but GL clips before the divide)."""
    c = gl_context(profile)
    identity(gl)
    clear_all(gl)
    counting(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in [(0.5, 0.5, 0.5, -1.0), (-0.5, 0.5, 0.5, -1.0), (0.0, -0.5, 0.5, -1.0)]:
        gl.glVertex4f(*v)
    gl.glEnd()
    assert (stencil(c) == 0).all() and (color(c) == 0).all()
    # The same triangle with w > 0 does draw: the test above is not trivially empty.
    gl.glBegin(gl.GL_TRIANGLES)
    for v in [(0.5, 0.5, 0.5, 1.0), (-0.5, 0.5, 0.5, 1.0), (0.0, -0.5, 0.5, 1.0)]:
        gl.glVertex4f(*v)
    gl.glEnd()
    assert stencil(c).sum() > 200


@pytest.mark.parametrize("k", [2.0 ** -60, 2.0 ** -30, 2.0 ** 30, 2.0 ** 60])
def test_scaling_the_homogeneous_coordinates_changes_nothing(profile, k):
    """(k x, k y, k z, k w) is the same point: with k a power of two the divide is exact, so
    stencil and depth are bit for bit those of k = 1, for w down to 1e-18 and up to 1e18."""
    tri = [(-0.8, -0.7, -0.6, 1.0), (0.9, -0.3, 0.2, 1.0), (-0.1, 0.95, 0.9, 1.0)]

    def draw(scale):
        c = gl_context(profile)
        identity(gl)
        clear_all(gl)
        counting(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in tri:
            gl.glVertex4d(*(scale * np.array(v)))
        gl.glEnd()
        return stencil(c), c.fb.depth_values().astype(np.int64)

    s1, d1 = draw(1.0)
    sk, dk = draw(k)
    assert s1.sum() > 500
    assert (s1 == sk).all()
    assert (d1 == dk).all()


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_TRIANGLES"])
def test_eye_point_vertex_in_every_primitive(profile, mode):
    """The eye point (0, 0, 0, 0) passes every clip plane (all its distances are 0) but has no
    window position: a point there is dropped, a line or triangle through it is seen edge-on
    (covers nothing new); the rest of the batch is drawn as without it."""
    c = gl_context(profile)
    identity(gl)
    clear_all(gl)
    counting(gl)
    gl.glPointSize(3.0)
    gl.glBegin(getattr(gl, mode))
    for v in [(0.0, 0.0, 0.0, 0.0), (0.5, 0.5, 0.0, 1.0), (-0.5, 0.5, 0.0, 1.0)]:
        gl.glVertex4f(*v)
    gl.glEnd()
    # A control primitive in the same batch, away from the others.
    gl.glBegin(getattr(gl, mode))
    for v in [(-0.9, -0.9, 0.0, 1.0), (-0.5, -0.9, 0.0, 1.0), (-0.7, -0.5, 0.0, 1.0)]:
        gl.glVertex4f(*v)
    gl.glEnd()
    s = stencil(c)
    assert s.max() <= (2 if mode == "GL_LINE_LOOP" else 1)
    assert s[: H // 2 - 2].sum() > 0, "the control primitive was not drawn"
    top = s[H // 2 + 2:]
    if mode == "GL_LINE_LOOP":
        # the segment between the two finite vertices is drawn (64 * 0.5 pixels long)
        assert 25 <= top.sum() <= 40, top.sum()
    else:
        # points: only the two finite ones (3x3 each); the one line (eye to a vertex) and
        # the triangle project to a point and a segment: nothing
        assert top.sum() == (18 if mode == "GL_POINTS" else 0), top.sum()


def test_eye_point_in_feedback_mode(profile):
    """Feedback of a triangle through the eye point returns without error and without NaN
    (the triangle is dropped; the control triangle after it is returned)."""
    gl_context(profile)
    identity(gl)
    buf = gl.glFeedbackBuffer(1000, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in [(0.0, 0.0, 0.0, 0.0), (0.5, 0.5, 0.0, 1.0), (-0.5, 0.5, 0.0, 1.0)]:
        gl.glVertex4f(*v)
    for v in [(-0.9, -0.9, 0.0, 1.0), (-0.5, -0.9, 0.0, 1.0), (-0.7, -0.5, 0.0, 1.0)]:
        gl.glVertex4f(*v)
    gl.glEnd()
    out = gl.glRenderMode(gl.GL_RENDER)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert len(out) == 1, out
    assert out[0][0] == gl.GL_POLYGON_TOKEN
    values = np.array([tuple(v.vertex) for v in out[0][1:]], np.float64)
    assert np.isfinite(values).all()
    assert np.allclose(values[:, :2], [(3.2, 2.4), (16.0, 2.4), (9.6, 12.0)])
