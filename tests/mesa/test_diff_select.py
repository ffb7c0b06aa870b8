"""Selection against Mesa: the same calls in GL_SELECT mode on both, hit records compared.

Mesa is called through OpenGL.raw for glSelectBuffer and glRenderMode (PyOpenGL's
high-level glRenderMode asks for the platform's current context through ctypes, which
fails on OSMesa), glemu with set_raise_errors(False): both give the C result, the hit
count or -1 on overflow, and the raw uint32 buffer.

Records must agree in count, layout and names exactly. Depth: Mesa computes window z in
float32 (matrices, clipping, viewport) and stores (GLuint)(z * 2^32f), truncated; glemu
computes in float64 and stores round(z * (2^32 - 1)) as the spec says. So z values agree
within float32's error of z: Z_TOL units of 2^-32 (2^-20, about 16 float32 steps at 1).
The scenes keep clear of z = 1, where Mesa's conversion wraps to 0.
"""
import ctypes

import numpy as np
import pytest

from oracle import requires_mesa

W, H = 64, 48
Z_TOL = 2 ** 12


def mesa_select(scene, size):
    from OpenGL import GL, arrays, osmesa
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    from oracle import _mesa_namespace
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H)
    try:
        sb = (ctypes.c_uint * size)()
        raw.glSelectBuffer(size, sb)
        raw.glRenderMode(GL.GL_SELECT)
        scene(_mesa_namespace())
        n = raw.glRenderMode(GL.GL_RENDER)
        assert GL.glGetError() == GL.GL_NO_ERROR
        return n, np.frombuffer(sb, np.uint32).copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def glemu_select(scene, size):
    import glemu
    from glemu import context
    c = context.create_context(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    context.make_current(c)
    try:
        sb = glemu.glSelectBuffer(size)
        glemu.glRenderMode(glemu.GL_SELECT)
        scene(glemu)
        glemu.set_raise_errors(False)
        n = glemu.glRenderMode(glemu.GL_RENDER)
        assert glemu.glGetError() == glemu.GL_NO_ERROR
        return n, sb.copy()
    finally:
        glemu.set_raise_errors(True)
        context.make_current(None)


def records(buf, n):
    """[(names, zmin, zmax)] of the first n records (n < 0: as many as fit whole)."""
    out, i = [], 0
    while (n < 0 or len(out) < n) and i + 3 <= len(buf):
        k = int(buf[i])
        if i + 3 + k > len(buf):
            break
        out.append((tuple(int(v) for v in buf[i + 3:i + 3 + k]), int(buf[i + 1]), int(buf[i + 2])))
        i += 3 + k
    return out


def compare(scene, size=256, min_hits=1):
    mn, mbuf = mesa_select(scene, size)
    gn, gbuf = glemu_select(scene, size)
    assert mn == gn, f"hit count: Mesa {mn}, glemu {gn}"
    assert mn == -1 or mn >= min_hits, f"scene is trivial: Mesa reports {mn} hits"
    mrec, grec = records(mbuf, mn), records(gbuf, gn)
    assert [r[0] for r in mrec] == [r[0] for r in grec], f"names: Mesa {mrec}, glemu {grec}"
    for m, g in zip(mrec, grec):
        assert abs(m[1] - g[1]) <= Z_TOL and abs(m[2] - g[2]) <= Z_TOL, f"z: Mesa {m}, glemu {g}"
    return mrec, grec


def picking(pick, objects):
    """A perspective view picked around window point `pick` (5 x 5 pixels); objects:
    [(name, fn drawing it)] under glLoadName, inside a pushed group name 100."""
    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPickMatrix(pick[0], pick[1], 5.0, 5.0, (0, 0, W, H))
        gl.gluPerspective(50.0, W / H, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(0.5, 1.0, 6.0, 0, 0, 0, 0, 1, 0)
        gl.glInitNames()
        gl.glPushName(100)
        gl.glPushName(0)
        for name, draw in objects:
            gl.glLoadName(name)
            draw(gl)
        gl.glPopName()
        gl.glPopName()
    return scene


def quad(x, y, z, s=0.6):
    def draw(gl):
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex3f(x - s, y - s, z)
        gl.glVertex3f(x + s, y - s, z)
        gl.glVertex3f(x + s, y + s, z)
        gl.glVertex3f(x - s, y + s, z)
        gl.glEnd()
    return draw


def slab(x, y, z0, z1, s=0.5):
    """A tilted quad spanning depths z0..z1."""
    def draw(gl):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glVertex3f(x - s, y - s, z0)
        gl.glVertex3f(x + s, y - s, z0)
        gl.glVertex3f(x - s, y + s, z1)
        gl.glVertex3f(x + s, y + s, z1)
        gl.glEnd()
    return draw


def line(a, b):
    def draw(gl):
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(*a)
        gl.glVertex3f(*b)
        gl.glEnd()
    return draw


def points(*ps):
    def draw(gl):
        gl.glBegin(gl.GL_POINTS)
        for p in ps:
            gl.glVertex3f(*p)
        gl.glEnd()
    return draw


@requires_mesa
def test_pick_overlapping_objects():
    # Three quads stacked in depth under the pick point, one beside it that misses, and a
    # tilted one whose z range is cut by the pick region's side planes.
    objects = [(1, quad(0, 0, 0)), (2, quad(0, 0, -1.5)), (3, quad(3.0, 0, 0)),
               (4, quad(0.1, 0.1, 1.0)), (5, slab(0, 0, -3.0, 2.0, s=2.0))]
    pick = (W / 2 + 1, H / 2 - 1)
    mrec, _ = compare(picking(pick, objects), min_hits=3)
    assert 3 not in [r[0][1] for r in mrec]


@requires_mesa
def test_pick_lines_and_points():
    objects = [(1, line((-2, 0, 0), (2, 0.1, -1))), (2, points((0, 0, 0.5), (0.05, 0.02, -0.5), (3, 3, 0))),
               (3, line((1.5, 1.5, 0), (2, 2, 0))), (4, points((2, 2, 0)))]
    compare(picking((W / 2 + 1, H / 2 - 1), objects), min_hits=2)


@requires_mesa
def test_culling_and_clip_planes():
    def scene(gl):
        gl.glInitNames()
        gl.glPushName(1)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glBegin(gl.GL_TRIANGLES)          # clockwise: culled
        gl.glVertex3f(-0.5, -0.5, 0.1)
        gl.glVertex3f(0.0, 0.5, 0.1)
        gl.glVertex3f(0.5, -0.5, 0.1)
        gl.glEnd()
        gl.glLoadName(2)
        gl.glCullFace(gl.GL_FRONT)
        gl.glBegin(gl.GL_TRIANGLES)          # the same, now kept, crossing the near plane
        gl.glVertex3f(-0.5, -0.5, -1.5)
        gl.glVertex3f(0.0, 0.5, 0.3)
        gl.glVertex3f(0.5, -0.5, 0.2)
        gl.glEnd()
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glLoadName(3)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, 0.0, -1.0, 0.25))   # keeps z <= 0.25
        gl.glEnable(gl.GL_CLIP_PLANE0)
        slab(0, 0, -0.75, 0.75)(gl)
        gl.glLoadName(4)
        quad(0, 0, 0.5)(gl)                  # wholly beyond the clip plane: no hit
        gl.glDisable(gl.GL_CLIP_PLANE0)
    mrec, _ = compare(scene, min_hits=2)
    assert [r[0] for r in mrec] == [(2,), (3,)]


@requires_mesa
def test_nested_names_and_empty_stack():
    def scene(gl):
        gl.glInitNames()
        quad(0, 0, -0.2, 0.2)(gl)             # a hit with no names
        for i in range(1, 6):
            gl.glPushName(i * 10)
            quad(0.1 * i, 0, -0.1 * i, 0.2)(gl)
        for i in range(5):
            gl.glPopName()
            quad(-0.1 * i, 0.1, 0.1 * i, 0.2)(gl)
    mrec, _ = compare(scene, min_hits=10)
    assert max(len(r[0]) for r in mrec) == 5


@requires_mesa
def test_buffer_overflow():
    def scene(gl):
        gl.glInitNames()
        gl.glPushName(1)
        for i in range(6):
            gl.glLoadName(i)
            quad(0, 0, -0.1 * i, 0.3)(gl)
    mn, mbuf = mesa_select(scene, 14)
    gn, gbuf = glemu_select(scene, 14)
    assert mn == gn == -1
    # What fits is written: three whole records and the start of the fourth.
    assert list(mbuf[[0, 3, 4, 7, 8, 11, 12]]) == list(gbuf[[0, 3, 4, 7, 8, 11, 12]])
    assert np.all(np.abs(mbuf[[1, 2, 5, 6, 9, 10, 13]].astype(np.int64)
                         - gbuf[[1, 2, 5, 6, 9, 10, 13]].astype(np.int64)) <= Z_TOL)


@requires_mesa
def test_name_stack_overflow():
    def scene(gl):
        gl.glInitNames()
        for i in range(64):
            gl.glPushName(i)
        quad(0, 0, 0.3)(gl)
    compare(scene, size=256)


@requires_mesa
def test_wide_primitives_and_polygon_mode():
    # Wide points and lines whose centre lies just outside the volume: no hit (they are
    # clipped as points and lines before widening, in Mesa as in glemu); a polygon drawn
    # as points is a hit with the polygon's z range.
    def scene(gl):
        gl.glInitNames()
        gl.glPushName(1)
        gl.glPointSize(8.0)
        points((1.02, 0, 0.2))(gl)
        gl.glLoadName(2)
        gl.glLineWidth(8.0)
        line((1.02, -0.5, 0.2), (1.02, 0.5, 0.4))(gl)
        gl.glLoadName(3)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(-0.5, -0.5, -0.5)
        gl.glVertex3f(0.5, -0.5, 0.0)
        gl.glVertex3f(0.0, 0.5, 0.5)
        gl.glEnd()
    mrec, _ = compare(scene)
    assert [r[0] for r in mrec] == [(3,)]


@requires_mesa
def test_raster_position_hits():
    # A valid glRasterPos or glWindowPos is a hit at its z (spec 5.2); an invalid one and
    # glBitmap, glDrawPixels, glCopyPixels are not (Mesa).
    def scene(gl):
        gl.glInitNames()
        gl.glPushName(1)
        gl.glRasterPos3f(0.0, 0.0, 0.5)
        gl.glLoadName(2)
        gl.glRasterPos3f(3.0, 0.0, 0.5)
        gl.glLoadName(3)
        gl.glWindowPos3f(3.0, 4.0, 0.25)
        gl.glLoadName(4)
        gl.glRasterPos3f(0.0, 0.0, -0.5)
        gl.glLoadName(5)
        gl.glBitmap(1, 1, 0, 0, 0, 0, b"\xff" * 4)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
    mrec, _ = compare(scene)
    assert [r[0] for r in mrec] == [(1,), (3,), (4,)]


def _render_mode(gl, mode):
    """Enter `mode` (with a buffer) or leave it for GL_RENDER: through glemu, or through
    Mesa's raw entry points (PyOpenGL's wrappers lose their buffer on OSMesa)."""
    import glemu
    if gl is glemu:
        if mode == "GL_SELECT":
            glemu.glSelectBuffer(64)
        elif mode == "GL_FEEDBACK":
            glemu.glFeedbackBuffer(64, glemu.GL_2D)
        return glemu.glRenderMode(getattr(glemu, mode))
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    buf = _render_mode.buffer = (ctypes.c_float * 64)()
    if mode == "GL_SELECT":
        raw.glSelectBuffer(64, ctypes.cast(buf, ctypes.POINTER(ctypes.c_uint)))
    elif mode == "GL_FEEDBACK":
        raw.glFeedbackBuffer(64, gl.GL_2D, buf)
    return raw.glRenderMode(getattr(gl, mode))


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_SELECT", "GL_FEEDBACK"])
def test_no_pixels_change_outside_render_mode(mode):
    # glClear, glAccum and pixel rectangles in selection or feedback mode leave the
    # buffers alone (Mesa; the modes produce no fragments).
    from diffutil import compare as compare_buffers

    def scene(gl):
        gl.glClearColor(0.2, 0.4, 0.6, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_ACCUM_BUFFER_BIT)
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        _render_mode(gl, mode)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glAccum(gl.GL_RETURN, 1.0)
        gl.glWindowPos2i(1, 1)
        gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 16)
        _render_mode(gl, "GL_RENDER")
    mesa, ours = compare_buffers(scene, accum_bits=16, stencil=False, depth=False, color_levels=1)
    assert (mesa.color[..., :3] == (51, 102, 153)).all()
