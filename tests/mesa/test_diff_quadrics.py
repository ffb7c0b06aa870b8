"""GLU quadrics against Mesa's libGLU: the same gluSphere/gluCylinder/gluDisk/gluPartialDisk
calls through PyOpenGL's GLU on OSMesa, unlit (flat colour), every fragment counted with
stencil INCR, depth tested with GL_LESS.

glemu's quadrics rebuild libGLU's vertices bit for bit (float32 where quad.c uses GLfloat),
in its primitive order, so coverage counts must be identical: a wrong strip order, a
missing triangle or a vertex one float32 step off shows as a stencil difference at an edge.
Normals do not change an unlit picture; every normal mode is still run (FLAT takes other
code paths in quad.c than SMOOTH and NONE) and texture coordinates on and off, since the
vertices must not depend on either.

Depth: llvmpipe's float32 transform puts depth up to tens of units of a 24-bit buffer off
the exact value (see exactdepth.py); the exact-depth judge cannot be used here because its
recorder does not model GLU calls, so depth is compared within DEPTH_TOL of llvmpipe (the
same bound diffutil allows llvmpipe against the exact depth). Colour and stencil: exact.
"""
import numpy as np
import pytest

from diffutil import compare

W, H = 64, 48
DEPTH_TOL = 64

GLU_SMOOTH, GLU_FLAT, GLU_NONE = 100000, 100001, 100002
GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE = 100010, 100011, 100012, 100013
GLU_OUTSIDE, GLU_INSIDE = 100020, 100021

SHAPES = {
    "sphere": lambda g, q: g.gluSphere(q, 1.2, 13, 9),
    "sphere_thin": lambda g, q: g.gluSphere(q, 1.0, 5, 2),
    "cylinder": lambda g, q: g.gluCylinder(q, 1.0, 0.3, 1.5, 11, 3),
    "cone": lambda g, q: g.gluCylinder(q, 1.0, 0.0, 1.5, 11, 3),
    "disk": lambda g, q: g.gluDisk(q, 0.3, 1.2, 12, 3),
    "disk_solid": lambda g, q: g.gluDisk(q, 0.0, 1.2, 12, 3),
    "disk_ring": lambda g, q: g.gluDisk(q, 0.8, 0.8, 12, 2),
    "partial_disk": lambda g, q: g.gluPartialDisk(q, 0.2, 1.2, 10, 2, 30, 250),
    "partial_disk_negative_sweep": lambda g, q: g.gluPartialDisk(q, 0.0, 1.2, 10, 2, 30, -100),
}
STYLES = {"fill": GLU_FILL, "line": GLU_LINE, "silhouette": GLU_SILHOUETTE, "point": GLU_POINT}
NORMALS = [GLU_SMOOTH, GLU_FLAT, GLU_NONE]


def quadric_scene(draw, style, orientation, normals, texture, rotate=(30, 1, 0.5, 0)):
    def scene(g):
        g.glViewport(0, 0, W, H)
        g.glClearColor(0, 0, 0, 0)
        g.glClearStencil(0)
        g.glClearDepth(1)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glDepthFunc(g.GL_LESS)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 0, 255)
        g.glStencilOp(g.GL_INCR, g.GL_INCR, g.GL_INCR)   # count every fragment
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.gluPerspective(40, W / H, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.glTranslatef(0, 0, -4)
        g.glRotatef(*rotate)
        q = g.gluNewQuadric()
        g.gluQuadricDrawStyle(q, style)
        g.gluQuadricNormals(q, normals)
        g.gluQuadricOrientation(q, orientation)
        g.gluQuadricTexture(q, texture)
        g.glColor3f(1, 0.5, 0.25)
        draw(g, q)
        g.gluDeleteQuadric(q)
    return scene


# A ring of zero width has no area to fill: see test_zero_width_ring_fills_nothing.
CASES = [(shape, style) for shape in SHAPES for style in STYLES if (shape, style) != ("disk_ring", "fill")]


@pytest.mark.parametrize("orientation", [GLU_OUTSIDE, GLU_INSIDE], ids=["outside", "inside"])
@pytest.mark.parametrize("shape,style", CASES, ids=[f"{a}-{b}" for a, b in CASES])
def test_quadric_matches_libglu(shape, style, orientation):
    k = list(SHAPES).index(shape) + list(STYLES).index(style) + (orientation == GLU_INSIDE)
    scene = quadric_scene(SHAPES[shape], STYLES[style], orientation, NORMALS[k % 3], bool(k % 2))
    # Points of a quadric are few; a silhouette of a disk is two rings only.
    compare(scene, width=W, height=H, depth_levels=2, depth_tol=DEPTH_TOL)


@pytest.mark.parametrize("normals", NORMALS, ids=["smooth", "flat", "none"])
@pytest.mark.parametrize("texture", [False, True], ids=["notex", "tex"])
def test_sphere_fill_all_modes(normals, texture):
    """A textured sphere is quad strips from pole to pole, an untextured one has fans at the
    poles (quad.c): both must cover what libGLU's cover, fragment for fragment."""
    scene = quadric_scene(SHAPES["sphere"], GLU_FILL, GLU_OUTSIDE, normals, texture, rotate=(75, 1, 0, 0))
    compare(scene, width=W, height=H, depth_levels=2, depth_tol=DEPTH_TOL)


def test_culled_faces_follow_orientation():
    """GLU_INSIDE reverses the winding: with back faces culled only the inside of a cut-open
    cylinder remains, as in libGLU."""
    def draw(g, q):
        g.glEnable(g.GL_CULL_FACE)
        g.gluCylinder(q, 1.0, 1.0, 1.5, 16, 2)
    for orientation in (GLU_OUTSIDE, GLU_INSIDE):
        compare(quadric_scene(draw, GLU_FILL, orientation, GLU_SMOOTH, False, rotate=(60, 1, 0, 0)),
                width=W, height=H, depth_levels=2, depth_tol=DEPTH_TOL)


def test_many_slices_clamped_like_libglu():
    """libGLU clamps slices (and a sphere's stacks) to 239: 400 x 300 must cover, fragment
    for fragment, what libGLU's clamped sphere covers (a textured sphere, so every stack is
    a quad strip, and a cylinder)."""
    for draw in (lambda g, q: g.gluSphere(q, 1.3, 400, 300),
                 lambda g, q: g.gluCylinder(q, 1.0, 0.5, 1.2, 300, 2)):
        scene = quadric_scene(draw, GLU_FILL, GLU_OUTSIDE, GLU_SMOOTH, True, rotate=(80, 1, 0.2, 0))
        compare(scene, width=W, height=H, depth_levels=2, depth_tol=DEPTH_TOL)


def test_zero_width_ring_fills_nothing():
    """gluDisk with inner == outer radius: quad strips of zero area, no fragment in libGLU
    on Mesa nor here; its GLU_LINE form is one circle (quad.c's special case)."""
    from diffutil import glemu_only, mesa_only
    scene = quadric_scene(SHAPES["disk_ring"], GLU_FILL, GLU_OUTSIDE, GLU_SMOOTH, False)
    assert (mesa_only(scene, width=W, height=H).stencil == 0).all()
    assert (glemu_only(scene, width=W, height=H).stencil == 0).all()


# ---------------------------------------------------------------- vertex for vertex (feedback)
#
# Mesa's feedback mode hands back, for every point and line segment libGLU drew, its window
# and texture coordinates. Texture coordinates pass through unchanged (identity texture
# matrix), and libGLU computes them in the same float32 arithmetic as its vertices (a disk's
# are texLow * sinCache[i] + 0.5: its radii and sine caches), so they must equal glemu's bit
# for bit. Window x, y, z (viewport -1, -1, 2, 2: window = object coordinates) go through
# llvmpipe's float32 viewport transform, y inversion and depth scaling, which moves them by
# a few float32 steps (measured: up to 6e-8 on values below 1), so they are compared within
# 2^-21 -- far below any misplaced or misordered vertex. Mesa writes GL_LINE_TOKEN also for
# the first segment of a strip (the spec's GL_LINE_RESET_TOKEN is tied to stipple resets):
# the two tokens are not told apart here (the feedback tests own that), the segments are.

POINT_TOKEN, LINE_TOKEN, LINE_RESET_TOKEN = 0x0701, 0x0702, 0x0707
FEEDBACK_SHAPES = {
    "sphere": lambda g, q: g.gluSphere(q, 0.7, 7, 5),
    "cylinder": lambda g, q: g.gluCylinder(q, 0.6, 0.2, 0.9, 9, 3),
    "disk": lambda g, q: g.gluDisk(q, 0.25, 0.9, 8, 3),
    "disk_solid": lambda g, q: g.gluDisk(q, 0.0, 0.9, 8, 2),
    "disk_ring": lambda g, q: g.gluDisk(q, 0.5, 0.5, 8, 2),
    "partial_disk": lambda g, q: g.gluPartialDisk(q, 0.1, 0.8, 6, 2, -40, 200),
}


def _feedback_scene(draw, style, orientation, normals, texture):
    def scene(g):
        q = g.gluNewQuadric()
        g.gluQuadricDrawStyle(q, style)
        g.gluQuadricNormals(q, normals)
        g.gluQuadricOrientation(q, orientation)
        g.gluQuadricTexture(q, texture)
        draw(g, q)
    return scene


def mesa_feedback(scene):
    import ctypes
    from OpenGL import GL, arrays, osmesa
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw   # PyOpenGL's glRenderMode wrapper breaks on feedback
    from oracle import _mesa_namespace
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((2, 2, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 2, 2)
    try:
        GL.glViewport(-1, -1, 2, 2)   # window x, y = object x, y exactly
        fb = (ctypes.c_float * 200000)()
        raw.glFeedbackBuffer(200000, GL.GL_3D_COLOR_TEXTURE, fb)
        raw.glRenderMode(GL.GL_FEEDBACK)
        scene(_mesa_namespace())
        n = raw.glRenderMode(GL.GL_RENDER)
        assert n > 0
        return np.frombuffer(fb, np.float32)[:n].copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def glemu_feedback(scene, monkeypatch):
    """Record glemu's quadric calls and build the feedback stream Mesa would give for them."""
    import glemu
    from glemu import gl
    state = {"tex": (0.0, 0.0), "mode": None, "verts": []}
    out, kinds = [], []   # kinds: 0 token, 1 exact value, 2 window coordinate

    def entry(v):
        x, y, z, s, t = (np.float32(c) for c in v)
        one, half = np.float32(1), np.float32(0.5)
        return [x, y, z * half + half, 1, 1, 1, 1, s, t, 0, 1]

    def end():
        vs, mode = state["verts"], state["mode"]
        kind = [2, 2, 2] + [1] * 8
        if mode == gl.GL_POINTS:
            for v in vs:
                out.extend([POINT_TOKEN] + entry(v))
                kinds.extend([0] + kind)
        else:
            assert mode == gl.GL_LINE_STRIP, mode
            for k in range(len(vs) - 1):
                out.extend([LINE_RESET_TOKEN if k == 0 else LINE_TOKEN] + entry(vs[k]) + entry(vs[k + 1]))
                kinds.extend([0] + kind + kind)
        state["mode"], state["verts"] = None, []

    monkeypatch.setattr(gl, "glBegin", lambda m: state.update(mode=m))
    monkeypatch.setattr(gl, "glEnd", end)
    monkeypatch.setattr(gl, "glNormal3f", lambda x, y, z: None)
    monkeypatch.setattr(gl, "glTexCoord2f", lambda s, t: state.update(tex=(s, t)))
    monkeypatch.setattr(gl, "glVertex3f", lambda x, y, z: state["verts"].append((x, y, z) + state["tex"]))
    scene(glemu)
    return np.array(out, np.float32), np.array(kinds)


@pytest.mark.parametrize("texture", [False, True], ids=["notex", "tex"])
@pytest.mark.parametrize("orientation", [GLU_OUTSIDE, GLU_INSIDE], ids=["outside", "inside"])
@pytest.mark.parametrize("style", ["point", "line", "silhouette"])
@pytest.mark.parametrize("shape", list(FEEDBACK_SHAPES))
def test_vertices_equal_libglu_feedback(shape, style, orientation, texture, monkeypatch):
    from oracle import mesa_available
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    k = list(FEEDBACK_SHAPES).index(shape) + (orientation == GLU_INSIDE)
    scene = _feedback_scene(FEEDBACK_SHAPES[shape], STYLES[style], orientation, NORMALS[k % 3], texture)
    mesa = mesa_feedback(scene)
    ours, kinds = glemu_feedback(scene, monkeypatch)
    assert len(ours) == len(mesa), f"feedback length: glemu {len(ours)} values, Mesa {len(mesa)}"
    tokens = kinds == 0
    mesa[tokens & (mesa == LINE_RESET_TOKEN)] = LINE_TOKEN
    ours[tokens & (ours == LINE_RESET_TOKEN)] = LINE_TOKEN
    diff = np.abs(ours.astype(np.float64) - mesa)
    bad = np.flatnonzero(np.where(kinds == 2, diff > 2.0 ** -21, diff != 0))
    assert len(bad) == 0, (f"{len(bad)} feedback values differ, first at {bad[0]}: "
                           f"glemu {ours[bad[0]]!r} Mesa {mesa[bad[0]]!r}")
