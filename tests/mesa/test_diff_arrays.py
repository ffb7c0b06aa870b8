"""Vertex-array scenes against Mesa: lit, coloured, textured, interleaved, edge-flagged and
display-listed glDrawArrays / glDrawElements / glArrayElement, the same calls on both."""
import numpy as np

from diffutil import compare


# llvmpipe's float32 depth differs from glemu's by up to ~10 units at 24 bits in these
# scenes (measured). The exact-depth judge that settles such pixels elsewhere
# (exactdepth.py) replays glBegin/glEnd calls only, not arrays, so depth is compared here
# with a wider tolerance instead (well within MESA_FLOAT32_DEPTH_ERROR).
ARRAY_DEPTH_TOL = 16


def _sphere(rows=10, cols=14, r=0.8):
    """A latitude-longitude sphere: (positions, normals, colours ub, triangle indices uint16)."""
    th = np.linspace(0.15, np.pi - 0.15, rows)
    ph = np.linspace(0.0, 2.0 * np.pi, cols)
    t, p = np.meshgrid(th, ph, indexing="ij")
    n = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    pos = (r * n).astype(np.float32)
    col = (np.stack([0.5 + 0.5 * n[:, 0], 0.5 + 0.5 * n[:, 1], 0.5 - 0.5 * n[:, 2], np.ones(len(n))], axis=1)
           * 255).round().astype(np.uint8)
    a = (np.arange(rows - 1)[:, None] * cols + np.arange(cols - 1)[None, :]).reshape(-1)
    tris = np.stack([a, a + cols, a + 1, a + 1, a + cols, a + cols + 1], axis=1).reshape(-1)
    return pos, n.astype(np.float32), col, tris.astype(np.uint16)


def _perspective(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 6.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -2.5)
    gl.glRotatef(25.0, 1.0, 0.3, 0.0)


def test_lit_sphere_draw_elements():
    pos, nrm, col, tris = _sphere()

    def scene(gl):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _perspective(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glDrawElements(gl.GL_TRIANGLES, len(tris), gl.GL_UNSIGNED_SHORT, tris)
    compare(scene, stencil=False, color_levels=20, depth_levels=20, depth_tol=ARRAY_DEPTH_TOL, color_tol=2)


def test_coloured_arrays_smooth_and_flat():
    pos, _, col, tris = _sphere(6, 9, 0.35)

    def scene(gl):
        gl.glClearColor(0.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, col)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glTranslatef(-0.5, 0.0, 0.0)
        gl.glDrawElements(gl.GL_TRIANGLES, len(tris), gl.GL_UNSIGNED_SHORT, tris)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glDrawElements(gl.GL_TRIANGLES, len(tris), gl.GL_UNSIGNED_SHORT, tris)
        # A strip of shorts with a double colour array, interleaved by stride.
        strip = np.array([[x, y, 0.0, 0.0] for x in range(-9, 10, 3) for y in (-9, -6)], np.float64)
        strip[:, 2] = np.linspace(0.0, 1.0, len(strip))
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glLoadIdentity()
        gl.glScalef(0.1, 0.1, 1.0)
        gl.glVertexPointer(2, gl.GL_DOUBLE, 32, strip)
        gl.glColorPointer(3, gl.GL_DOUBLE, 32, strip.reshape(-1)[1:])   # y z w of each record
        gl.glColor4f(1.0, 1.0, 1.0, 1.0)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 6)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 6, 8)
    compare(scene, stencil=False, color_levels=20, depth_levels=20, depth_tol=ARRAY_DEPTH_TOL)


def test_textured_interleaved_quads():
    checker = (np.indices((8, 8)).sum(axis=0) % 2)[..., None] * np.array([200, 40, 90, 255]) + 40
    checker = checker.clip(0, 255).astype(np.uint8)
    # GL_T2F_C4UB_V3F records: s t, r g b a (4 bytes), x y z.
    recs = np.zeros(8, dtype=[("t", np.float32, 2), ("c", np.uint8, 4), ("v", np.float32, 3)])
    corners = [(-0.9, -0.8), (-0.1, -0.7), (-0.2, 0.8), (-0.8, 0.6),
               (0.1, -0.6), (0.9, -0.9), (0.8, 0.7), (0.2, 0.9)]
    for k, (x, y) in enumerate(corners):
        recs[k] = ((k % 4 in (1, 2)) * 2.0, (k % 4 >= 2) * 1.5), (255, 255 - 30 * k, 128 + 15 * k, 255), (x, y, 0.0)
    assert recs.itemsize == 24

    def scene(gl):
        gl.glClearColor(0.0, 0.2, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, checker)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glInterleavedArrays(gl.GL_T2F_C4UB_V3F, 0, recs)
        gl.glDrawArrays(gl.GL_QUADS, 0, 8)
    compare(scene, stencil=False, color_levels=20, depth=False, color_tol=2)


def test_edge_flags_in_line_mode():
    quad = np.array([[-0.8, -0.8], [0.7, -0.7], [0.8, 0.8], [-0.7, 0.7],
                     [-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]], np.float32)
    flags = np.array([1, 0, 1, 1, 0, 1, 0, 1], np.int8)

    def scene(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(1.0, 0.8, 0.2)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, quad)
        gl.glEdgeFlagPointerb(flags)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glDrawArrays(gl.GL_QUADS, 0, 8)
    compare(scene, stencil=False, depth=False)


def test_display_listed_arrays():
    pos, nrm, col, tris = _sphere(7, 10, 0.45)
    fan = np.array([[0.0, 0.0]] + [[0.5 * np.cos(a), 0.5 * np.sin(a)] for a in np.linspace(0, 6.2832, 9)],
                   np.float32)
    fan_col = np.linspace([1.0, 0.0, 0.0], [0.0, 0.3, 1.0], len(fan)).astype(np.float32)

    def scene(gl):
        gl.glClearColor(0.05, 0.05, 0.05, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _perspective(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        p, c = pos.copy(), col.copy()
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, p)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, c)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glDrawElements(gl.GL_TRIANGLES, len(tris), gl.GL_UNSIGNED_SHORT, tris)
        gl.glEndList()
        f, fc = fan.copy(), fan_col.copy()
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, f)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, fc)
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, len(fan))
        gl.glBegin(gl.GL_TRIANGLES)          # glArrayElement compiles as the calls it stands for
        for k in (1, 3, 5):
            gl.glArrayElement(k)
        gl.glEnd()
        gl.glEndList()
        # The lists keep the data of their compile time.
        p[:] = 0.0
        c[:] = 0
        f[:] = 0.0
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glPushMatrix()
        gl.glTranslatef(-0.45, 0.0, 0.0)
        gl.glCallList(1)
        gl.glPopMatrix()
        gl.glTranslatef(0.5, 0.1, 0.3)
        gl.glRotatef(30.0, 0.0, 0.0, 1.0)
        gl.glCallList(2)
    compare(scene, stencil=False, color_levels=20, depth_levels=20, depth_tol=ARRAY_DEPTH_TOL)



def _feedback(gl, draw, size=256):
    """Feedback values of draw(gl) in GL_3D_COLOR, on Mesa through OpenGL.raw (PyOpenGL's
    high-level glRenderMode fails on OSMesa leaving feedback mode) or on glemu."""
    import glemu
    if gl is glemu:
        buf = gl.glFeedbackBuffer(size, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        draw(gl)
        n = len(gl.glRenderMode(gl.GL_RENDER))
        return n, np.array(buf, np.float64)
    import ctypes
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    fb = (ctypes.c_float * size)()
    raw.glFeedbackBuffer(size, gl.GL_3D_COLOR, fb)
    raw.glRenderMode(gl.GL_FEEDBACK)
    draw(gl)
    raw.glRenderMode(gl.GL_RENDER)
    return None, np.frombuffer(fb, np.float32).astype(np.float64)


def test_feedback_of_draw_elements():
    from diffutil import glemu_only, mesa_only
    pos = np.array([[-0.5, -0.5, 0.0], [0.5, -0.4, 0.2], [0.4, 0.5, -0.2], [-0.6, 0.3, 0.1]], np.float32)
    col = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 128]], np.uint8)
    idx = np.array([0, 1, 2, 0, 2, 3, 3, 1], np.uint8)
    out = {}
    # Lines are left out: glemu's feedback marks the first segment of every glBegin/glEnd
    # (and so of every array draw) GL_LINE_RESET_TOKEN where Mesa 22 writes GL_LINE_TOKEN
    # without line stipple, a difference of glemu/feedback.py, not of the arrays.

    def draw(gl):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, col)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, idx)
        gl.glDrawElements(gl.GL_POINTS, 2, gl.GL_UNSIGNED_BYTE, idx[6:])

    def scene(gl):
        out[gl.__name__ if hasattr(gl, "__name__") else "mesa"] = _feedback(gl, draw)

    mesa_only(scene)
    glemu_only(scene)
    want = out["mesa"][1]
    n, got = out["glemu"]
    assert want[0] == 0x0703 and np.count_nonzero(want) > 20     # a GL_POLYGON_TOKEN first
    assert n == 4                                                # two polygons, two points
    np.testing.assert_allclose(got, want, atol=1e-4)
