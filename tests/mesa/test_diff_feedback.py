"""Feedback token streams against Mesa: the same calls in GL_FEEDBACK mode on both.

Both runs use a 64x48 window, the default viewport and the raw C convention for the
result (the value count, -1 on overflow): on OSMesa PyOpenGL's high-level glRenderMode
fails while parsing (it asks for the platform's current context through ctypes.voidp),
so Mesa is called through OpenGL.raw, and glemu with set_raise_errors(False).

Tolerances: Mesa computes the viewport transform and clipping in float32, glemu in
float64 and then rounds to the float32 buffer, so window x, y (up to 64 pixels) differ
by a few float32 steps (2^-18 at 64) and depth by a few steps of 2^-24: positions are
compared within 1e-4, depth and colours within 1e-6. A misplaced vertex is off by far
more.

Where the spec leaves the choice open, glemu follows Mesa and these tests compare the
streams exactly: quads, quad strips and polygons come out in Mesa's draw-module order
(a quad split along 1-3), a clipped triangle as the fan Mesa cuts its clipped polygon
into, plain lines as GL_LINE_TOKEN (Mesa writes GL_LINE_RESET_TOKEN only for polygons
drawn as lines). tests/mesa/test_diff_feedback_streams.py covers the rest, random scenes
among them.
"""
import ctypes

import numpy as np
import pytest

from oracle import requires_mesa

W, H = 64, 48
POINT, LINE, POLYGON, PASS, BITMAP, DRAW, COPY, RESET = (0x0701, 0x0702, 0x0703, 0x0700, 0x0704, 0x0705,
                                                       0x0706, 0x0707)
SIZES = {0x0600: 2, 0x0601: 3, 0x0602: 7, 0x0603: 11, 0x0604: 12}   # values per vertex


def mesa_feedback(scene, type, size, setup=None):
    from OpenGL import GL, arrays, osmesa
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    from oracle import _mesa_namespace
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H)
    try:
        if setup is not None:
            setup(_mesa_namespace())     # in GL_RENDER mode (display lists, say)
        fb = (ctypes.c_float * size)()
        raw.glFeedbackBuffer(size, type, fb)
        raw.glRenderMode(GL.GL_FEEDBACK)
        scene(_mesa_namespace())
        n = raw.glRenderMode(GL.GL_RENDER)
        return n, np.frombuffer(fb, np.float32).copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def glemu_feedback(scene, type, size, setup=None):
    import glemu
    from glemu import context
    c = context.create_context(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    context.make_current(c)
    try:
        if setup is not None:
            setup(glemu)
        fb = glemu.glFeedbackBuffer(size, type)
        glemu.glRenderMode(glemu.GL_FEEDBACK)
        scene(glemu)
        glemu.set_raise_errors(False)
        n = glemu.glRenderMode(glemu.GL_RENDER)
        assert glemu.glGetError() == glemu.GL_NO_ERROR
        return n, fb.copy()
    finally:
        glemu.set_raise_errors(True)
        context.make_current(None)


def parse(values, n, type):
    """[(token, (k, vsize) vertices, or the pass-through value)] of the first n values."""
    vs = SIZES[type]
    out, i = [], 0
    while i < n:
        t = int(values[i])
        i += 1
        if t == PASS:
            out.append((t, np.float64(values[i])))
            i += 1
            continue
        k = {POINT: 1, BITMAP: 1, DRAW: 1, COPY: 1, LINE: 2, RESET: 2}.get(t)
        if t == POLYGON:
            k = int(values[i])
            i += 1
        assert k is not None, f"unknown token {t:#x} at value {i - 1}"
        out.append((t, values[i:i + k * vs].reshape(k, vs).astype(np.float64)))
        i += k * vs
    assert i == n, "a record runs past the value count"
    return out


def assert_vertices_close(ours, mesa, type):
    assert ours.shape == mesa.shape
    np.testing.assert_allclose(ours[:, :2], mesa[:, :2], rtol=0, atol=1e-4)
    np.testing.assert_allclose(ours[:, 2:], mesa[:, 2:], rtol=0, atol=1e-6)


def run_both(scene, type=0x0603, size=4096, setup=None):
    from oracle import mesa_available
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    return mesa_feedback(scene, type, size, setup), glemu_feedback(scene, type, size, setup)


def describe(recs, limit=12):
    names = {POINT: "POINT", LINE: "LINE", RESET: "RESET", POLYGON: "POLYGON", PASS: "PASS",
             BITMAP: "BITMAP", DRAW: "DRAW", COPY: "COPY"}
    out = []
    for t, v in recs[:limit]:
        out.append(f"{names[t]} {v}" if t == PASS else f"{names[t]} {np.round(v[:, :3], 3).tolist()}")
    return "\n".join(out)


def compare_streams(scene, type=0x0603, colours=True, size=16384, allow_empty=False, setup=None, ztol=None):
    """The token streams equal, record for record, the vertices within
    assert_vertices_close's tolerances. ztol: the window depth's tolerance where it
    differs from assert_vertices_close's (a polygon offset: Mesa computes the slopes in
    float32, which a steep triangle magnifies to some 1e-5 of the depth)."""
    (nm, vm), (ng, vg) = run_both(scene, type, size=size, setup=setup)
    assert nm > 0 or allow_empty, "Mesa gave no feedback: the scene is wrong"
    rm, rg = parse(vm, nm, type), parse(vg, ng, type)
    msg = f"\nMesa:\n{describe(rm)}\nglemu:\n{describe(rg)}"
    assert [r[0] for r in rg] == [r[0] for r in rm], "tokens differ" + msg
    for k, (a, b) in enumerate(zip(rg, rm)):
        if a[0] == PASS:
            assert a[1] == b[1]
            continue
        assert a[1].shape == b[1].shape, f"record {k}: vertex counts differ" + msg
        if not colours and type >= 0x0602:
            a, b = (a[0], a[1][:, :3]), (b[0], b[1][:, :3])
        try:
            if ztol is not None and type != 0x0600:
                np.testing.assert_allclose(a[1][:, 2], b[1][:, 2], rtol=0, atol=ztol)
                a[1][:, 2] = b[1][:, 2]
            assert_vertices_close(a[1], b[1], type)
        except AssertionError as e:
            raise AssertionError(f"record {k}: {e}" + msg) from None
    assert ng == nm


def _area(poly):
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def compare_regions(scene, type=0x0603):
    (nm, vm), (ng, vg) = run_both(scene, type)
    assert nm > 0
    rm, rg = parse(vm, nm, type), parse(vg, ng, type)
    assert {r[0] for r in rm} == {r[0] for r in rg} == {POLYGON}
    am = sum(_area(r[1]) for r in rm)
    ag = sum(_area(r[1]) for r in rg)
    assert abs(am - ag) < 1e-3, f"area: glemu {ag}, Mesa {am}"

    def distinct(recs):
        v = np.concatenate([r[1] for r in recs])
        return np.unique(np.round(v, 3), axis=0)
    dm, dg = distinct(rm), distinct(rg)
    assert dm.shape == dg.shape, f"distinct vertices: glemu {len(dg)}, Mesa {len(dm)}"
    assert_vertices_close(dg, dm, type)


def prim(mode, verts, colors=None):
    def scene(g):
        g.glBegin(getattr(g, mode))
        for k, v in enumerate(verts):
            if colors is not None:
                g.glColor4f(*colors[k % len(colors)])
            g.glTexCoord2f(v[0] * 0.5 + 0.5, v[1] * 0.25)
            g.glVertex3f(*v)
        g.glEnd()
    return scene


RGB = [(1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 1), (1, 1, 0, 0.25)]
FAN = [(0, 0, 0.1), (0.6, -0.2, 0.2), (0.7, 0.5, 0.3), (0.1, 0.8, -0.4), (-0.5, 0.4, 0.0)]
STREAMS = {
    "points": prim("GL_POINTS", FAN, RGB),
    "points_clipped": prim("GL_POINTS", [(0, 0, 0), (1.5, 0, 0), (0, 0, 1.5), (0.9, -0.9, 0.9)], RGB),
    "lines": prim("GL_LINES", FAN[:4], RGB),
    "line_strip": prim("GL_LINE_STRIP", FAN, RGB),
    "line_loop": prim("GL_LINE_LOOP", FAN, RGB),
    "lines_clipped": prim("GL_LINE_STRIP", [(0, 0, 0), (2, 0.5, 0), (0.5, -3, 0.5), (0.2, 0.2, 3)], RGB),
    "triangles": prim("GL_TRIANGLES", FAN[:3] + [FAN[0], FAN[3], FAN[4]], RGB),
    "triangle_strip": prim("GL_TRIANGLE_STRIP", FAN, RGB),
    "triangle_fan": prim("GL_TRIANGLE_FAN", FAN, RGB),
    # Wholly outside: nothing, then the point after it.
    "triangle_outside": lambda g: (prim("GL_TRIANGLES", [(1.2, 0, 0), (2, 0, 0), (1.5, 1, 0)], RGB)(g),
                                   prim("GL_POINTS", FAN[:1], RGB)(g)),
}


@requires_mesa
@pytest.mark.parametrize("name", list(STREAMS))
def test_stream_equals_mesa(name):
    compare_streams(STREAMS[name])


@requires_mesa
@pytest.mark.parametrize("type", [0x0600, 0x0601, 0x0602, 0x0603, 0x0604],
                         ids=["2D", "3D", "3D_COLOR", "3D_COLOR_TEXTURE", "4D_COLOR_TEXTURE"])
def test_types_equal_mesa(type):
    def scene(g):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-1, 1, -1, 1, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glTranslatef(0.1, -0.2, -3)
        g.glRotatef(30, 1, 1, 0)
        prim("GL_TRIANGLE_STRIP", FAN, RGB)(g)
        prim("GL_POINTS", FAN, RGB)(g)
        prim("GL_LINE_STRIP", FAN, RGB)(g)
    compare_streams(scene, type)


@requires_mesa
@pytest.mark.parametrize("cull", ["GL_BACK", "GL_FRONT"])
@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
def test_culling_equals_mesa(cull, front):
    def scene(g):
        g.glEnable(g.GL_CULL_FACE)
        g.glCullFace(getattr(g, cull))
        g.glFrontFace(getattr(g, front))
        prim("GL_TRIANGLE_STRIP", FAN, RGB)(g)   # its triangles alternate in winding on screen
        prim("GL_TRIANGLES", [FAN[0], FAN[2], FAN[1], FAN[0], FAN[1], FAN[2]], RGB)(g)
    compare_streams(scene)


@requires_mesa
def test_lit_equals_mesa():
    def scene(g):
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
        g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, (0.8, 0.6, 0.2, 1.0))
        g.glNormal3f(0.2, 0.1, 0.97)
        prim("GL_TRIANGLE_FAN", FAN)(g)
    compare_streams(scene, 0x0602)


@requires_mesa
def test_pass_through_equals_mesa():
    def scene(g):
        g.glPassThrough(1.0)
        prim("GL_POINTS", FAN[:2], RGB)(g)
        g.glPassThrough(-2.5)
        prim("GL_TRIANGLES", FAN[:3], RGB)(g)
        g.glPassThrough(3.0)
    compare_streams(scene)


REGIONS = {
    "quads": prim("GL_QUADS", [(-0.5, -0.5, 0), (0.5, -0.4, 0.2), (0.6, 0.5, 0.4), (-0.4, 0.6, -0.2)], RGB),
    "quad_strip": prim("GL_QUAD_STRIP", [(-0.5, -0.5, 0), (0.5, -0.5, 0), (-0.4, 0, 0.2), (0.4, 0.1, 0.2),
                                         (-0.5, 0.6, 0.4), (0.5, 0.5, 0.4)], RGB),
    "polygon": prim("GL_POLYGON", FAN, RGB),
    "triangle_clipped_x": prim("GL_TRIANGLES", [(0, 0, 0), (2, 0, 0), (0, 0.5, 0)], RGB),
    "triangle_clipped_corner": prim("GL_TRIANGLES", [(0, 0, 0), (2, 0, 0), (0, 2, 0)], RGB),
    "triangle_clipped_near": prim("GL_TRIANGLES", [(0, 0, -2), (0.5, 0, 0), (0, 0.5, 0)], RGB),
    "polygon_clipped": prim("GL_POLYGON", [(0, 0, 0), (2, 0, 0), (2, 0.5, 0), (0, 0.5, 0)], RGB),
}


@requires_mesa
@pytest.mark.parametrize("name", list(REGIONS))
def test_region_equals_mesa(name):
    compare_regions(REGIONS[name])
    compare_exact(REGIONS[name])


@requires_mesa
@pytest.mark.parametrize("size", [0, 5, 12, 13])
def test_overflow_equals_mesa(size):
    # Two points of 3D (4 values each) and a pass-through (2): 10 values.
    def scene(g):
        prim("GL_POINTS", FAN[:2], RGB)(g)
        g.glPassThrough(7.0)
    (nm, vm), (ng, vg) = run_both(scene, 0x0601, size=max(size, 1))
    want = 10 if size >= 10 else -1
    assert nm == want and ng == want


@requires_mesa
@pytest.mark.parametrize("type", [0x0601, 0x0602, 0x0604], ids=["3D", "3D_COLOR", "4D_COLOR_TEXTURE"])
def test_pixel_tokens_equal_mesa(type):
    # glBitmap reports the raster position before its move; all three leave the buffers alone.
    def scene(g):
        g.glColor4f(0.25, 0.5, 0.75, 1.0)
        g.glRasterPos3f(-0.5, 0.25, 0.5)
        g.glBitmap(0, 0, 0, 0, 3.0, -2.0, None)
        g.glDrawPixels(1, 1, g.GL_RGBA, g.GL_UNSIGNED_BYTE, b"\0\0\0\0")
        g.glCopyPixels(0, 0, 2, 2, g.GL_COLOR)
        g.glRasterPos3f(3.0, 0.0, 0.0)   # invalid: no token follows
        g.glDrawPixels(1, 1, g.GL_RGBA, g.GL_UNSIGNED_BYTE, b"\0\0\0\0")
    (nm, vm), (ng, vg) = run_both(scene, type)
    vs = SIZES[type]
    assert nm == ng == 3 * (1 + vs)
    assert [vm[k * (1 + vs)] for k in range(3)] == [0x0704, 0x0705, 0x0706]
    assert [vg[k * (1 + vs)] for k in range(3)] == [0x0704, 0x0705, 0x0706]
    m = vm[:nm].reshape(3, 1 + vs)[:, 1:].astype(np.float64)
    o = vg[:ng].reshape(3, 1 + vs)[:, 1:].astype(np.float64)
    assert_vertices_close(o, m, type)


def _clip_plane(g):
    g.glClipPlane(g.GL_CLIP_PLANE0, (1.0, 0.5, 0.0, -0.1))   # keeps x + y / 2 >= 0.1
    g.glEnable(g.GL_CLIP_PLANE0)


@requires_mesa
def test_user_clip_plane_points_lines_equal_mesa():
    def scene(g):
        _clip_plane(g)
        prim("GL_POINTS", FAN, RGB)(g)
        prim("GL_LINES", FAN[:4], RGB)(g)
    compare_streams(scene)


@requires_mesa
def test_user_clip_plane_polygon_equals_mesa():
    def scene(g):
        _clip_plane(g)
        prim("GL_TRIANGLE_FAN", FAN, RGB)(g)
    compare_regions(scene)
    compare_exact(scene)


# ---- glPolygonMode in feedback ---------------------------------------------------------
# Polygons in GL_LINE mode come back as line records of their boundary edges, in GL_POINT
# mode as point records of the vertices starting them (spec 3.5.4 happens before feedback's
# rasterization stand-in, 5.3). The order and the RESET tokens are the implementation's;
# glemu follows Mesa's (glemu/polygon.py mesa_order), so these streams compare exactly,
# RESET tokens included (each polygon's first line is GL_LINE_RESET_TOKEN in Mesa).
# Not compared: edge flags (Mesa 22's feedback drops every polygon of a glBegin that uses
# glEdgeFlag: no records at all; tests/gl/test_glFeedbackBuffer.py checks the spec's).

def parse_raw(values, n, type):
    """[(token, vertices)] keeping GL_LINE_RESET_TOKEN apart."""
    vs = SIZES[type]
    out, i = [], 0
    while i < n:
        t = int(values[i])
        i += 1
        k = {POINT: 1, LINE: 2, RESET: 2}.get(t)
        if t == POLYGON:
            k = int(values[i])
            i += 1
        out.append((t, values[i:i + k * vs].reshape(k, vs).astype(np.float64)))
        i += k * vs
    assert i == n
    return out


def compare_exact(scene, type=0x0603):
    (nm, vm), (ng, vg) = run_both(scene, type)
    assert nm > 0, "Mesa gave no feedback: the scene is wrong"
    assert ng == nm, f"value count: glemu {ng}, Mesa {nm}"
    rm, rg = parse_raw(vm, nm, type), parse_raw(vg, ng, type)
    assert [r[0] for r in rg] == [r[0] for r in rm]
    for a, b in zip(rg, rm):
        assert_vertices_close(a[1], b[1], type)


SQUARE = [(-0.5, -0.5, 0.1), (0.5, -0.45, 0.2), (0.55, 0.5, -0.3), (-0.45, 0.55, 0.0)]
PENTAGON = [(0, -0.6, 0.1), (0.6, -0.2, 0.3), (0.4, 0.5, -0.2), (-0.4, 0.5, 0.0), (-0.6, -0.2, 0.4)]
POLYGON_MODE_PRIMS = {
    "triangles": ("GL_TRIANGLES", SQUARE[:3] + [SQUARE[0]] + SQUARE[2:]),
    "strip": ("GL_TRIANGLE_STRIP", [SQUARE[0], SQUARE[1], SQUARE[3], SQUARE[2]]),
    "fan": ("GL_TRIANGLE_FAN", PENTAGON),
    "quads": ("GL_QUADS", SQUARE + [(x * 0.5, y * 0.5 + 0.2, z) for x, y, z in SQUARE]),
    "quad_strip": ("GL_QUAD_STRIP", [(-0.5, -0.5, 0), (-0.45, 0.5, 0.1), (0, -0.5, 0.2), (0.05, 0.5, 0.3),
                                     (0.5, -0.45, 0.4), (0.55, 0.5, 0.5)]),
    "polygon": ("GL_POLYGON", PENTAGON),
    "triangle_polygon": ("GL_POLYGON", PENTAGON[:3]),
}


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
@pytest.mark.parametrize("name", list(POLYGON_MODE_PRIMS))
def test_polygon_mode_stream_equals_mesa(name, mode):
    prim_mode, verts = POLYGON_MODE_PRIMS[name]

    def scene(g):
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        prim(prim_mode, verts, RGB)(g)
        prim(prim_mode, [(x * 0.8, y * 0.8 - 0.1, z) for x, y, z in verts], RGB[::-1])(g)
    compare_exact(scene)


@requires_mesa
@pytest.mark.parametrize("cull", [None, "GL_BACK"])
def test_polygon_mode_per_face_equals_mesa(cull):
    """Front faces as lines, back faces as points (a strip alternates its winding on
    screen here), under flat shading; 4D_COLOR_TEXTURE carries the texture coordinates."""
    def scene(g):
        g.glPolygonMode(g.GL_FRONT, g.GL_LINE)
        g.glPolygonMode(g.GL_BACK, g.GL_POINT)
        g.glShadeModel(g.GL_FLAT)
        if cull:
            g.glEnable(g.GL_CULL_FACE)
            g.glCullFace(getattr(g, cull))
        prim("GL_TRIANGLE_STRIP", FAN, RGB)(g)
        prim("GL_QUADS", SQUARE, RGB)(g)
    compare_exact(scene, 0x0604)


@requires_mesa
def test_polygon_mode_fill_back_equals_mesa():
    def scene(g):
        g.glPolygonMode(g.GL_FRONT, g.GL_LINE)
        g.glPolygonMode(g.GL_BACK, g.GL_FILL)
        prim("GL_TRIANGLES", [FAN[0], FAN[1], FAN[2], FAN[0], FAN[2], FAN[1], FAN[0], FAN[3], FAN[4]], RGB)(g)
    compare_exact(scene)


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_mode_clipped_equals_mesa(mode):
    """Polygons cut by the view volume: Mesa clips the triangle and draws no edge along the
    volume's faces (its NVIDIA-like rule), in the order of the fan it cuts the clipped
    polygon into; glemu does the same (core/feedback.py), so the streams compare exactly,
    and as sets (lines as unordered pairs) for a clearer message."""
    def scene(g):
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        prim("GL_TRIANGLES", [(-0.5, -0.5, 0), (1.5, -0.5, 0), (0.5, 0.5, 0)], RGB)(g)
        prim("GL_QUADS", [(-0.5, -0.5, 0), (1.5, -0.5, 0.2), (1.5, 0.5, 0.4), (-0.5, 0.5, 0)], RGB)(g)
        prim("GL_POLYGON", [(x * 2.5, y * 2.5, z) for x, y, z in PENTAGON], RGB)(g)

    (nm, vm), (ng, vg) = run_both(scene)
    assert nm > 0

    def records(values, n):
        out = set()
        for t, v in parse(values, n, 0x0603):
            rows = sorted(tuple(np.round(r, 3)) for r in v)
            out.add((t, tuple(rows)))
        return out
    assert records(vg, ng) == records(vm, nm)
    compare_exact(scene)


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_mode_user_clip_plane_equals_mesa(mode):
    """A triangle cut by a user clip plane is reported as its clipped polygon: the cut is
    an edge, its end vertices are points; a cut triangle comes out in Mesa's order (the
    clipped polygon's edges from its first vertex; its points 1, 0, 2, 3)."""
    def one(g):
        _clip_plane(g)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        prim("GL_TRIANGLES", [(-0.5, -0.5, 0), (0.6, -0.4, 0.2), (0.1, 0.6, -0.1)], RGB)(g)
    compare_exact(one)

    def several(g):
        _clip_plane(g)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        prim("GL_TRIANGLE_FAN", FAN, RGB)(g)
        prim("GL_TRIANGLES", SQUARE[:3], RGB)(g)
        prim("GL_QUADS", SQUARE, RGB)(g)
    (nm, vm), (ng, vg) = run_both(several)

    def records(values, n):
        return {(t, tuple(sorted(tuple(np.round(r, 3)) for r in v))) for t, v in parse(values, n, 0x0603)}
    assert records(vg, ng) == records(vm, nm)
    compare_exact(several)
