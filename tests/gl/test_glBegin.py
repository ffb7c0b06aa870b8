"""glBegin / glEnd: coverage of every primitive type, and the rules about what may come between.

Coverage model (written here, independent of glemu): a polygon covers a pixel whose centre
(x + 0.5, y + 0.5) lies inside it; a centre exactly on an edge is covered when the edge is a
left edge or a bottom (horizontal) edge -- what Mesa's llvmpipe does and what the spec's
"no double hits on shared edges" needs. Points of size 1 cover floor(x, y). Lines here run
between pixel centres along an axis or a diagonal; the diamond-exit rule (GL 1.5, 3.4.1)
then covers the start pixel and every pixel up to, not including, the end.
Every expectation below was also checked on Mesa 22 (llvmpipe).

Stencil GL_INCR counts hits per pixel, so a double hit is caught as a 2.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, c_errors, enum, error_of, new_ctx, pixel_space,
                       read_depth, read_rgba, read_stencil)

W, H = 16, 12


def _triangle_cover(a, b, c):
    """Hit mask of one triangle under the centre rule with left/bottom ties included."""
    pts = [np.array(p, float) for p in (a, b, c)]
    area = (pts[1][0] - pts[0][0]) * (pts[2][1] - pts[0][1]) - (pts[1][1] - pts[0][1]) * (pts[2][0] - pts[0][0])
    if area == 0:
        return np.zeros((H, W), bool)
    if area < 0:
        pts = [pts[0], pts[2], pts[1]]          # counter-clockwise from here on
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    inside = np.ones((H, W), bool)
    for i in range(3):
        p, q = pts[i], pts[(i + 1) % 3]
        e = (q[0] - p[0]) * (ys - p[1]) - (q[1] - p[1]) * (xs - p[0])
        # counter-clockwise, y up: a left edge runs downwards, a bottom edge runs rightwards
        tie_ok = (q[1] < p[1]) or (q[1] == p[1] and q[0] > p[0])
        inside &= (e > 0) | ((e == 0) & tie_ok)
    return inside


def _triangles(mode, v):
    n = len(v)
    if mode == "GL_TRIANGLES":
        return [(v[i], v[i + 1], v[i + 2]) for i in range(0, n - 2, 3)]
    if mode == "GL_TRIANGLE_STRIP":
        return [(v[i], v[i + 1], v[i + 2]) for i in range(n - 2)]
    if mode in ("GL_TRIANGLE_FAN", "GL_POLYGON"):
        return [(v[0], v[i], v[i + 1]) for i in range(1, n - 1)]
    if mode == "GL_QUADS":
        return [t for i in range(0, n - 3, 4) for t in ((v[i], v[i + 1], v[i + 2]), (v[i], v[i + 2], v[i + 3]))]
    if mode == "GL_QUAD_STRIP":
        return [t for i in range(0, n - 3, 2)
                for t in ((v[i], v[i + 1], v[i + 3]), (v[i], v[i + 3], v[i + 2]))]
    raise ValueError(mode)


def _line_pixels(p, q):
    """Axis-aligned or 45-degree line between pixel centres: start .. end exclusive."""
    (x0, y0), (x1, y1) = [(int(np.floor(a)), int(np.floor(b))) for a, b in (p, q)]
    n = max(abs(x1 - x0), abs(y1 - y0))
    assert x1 - x0 in (0, n, -n) and y1 - y0 in (0, n, -n)
    return [(x0 + i * np.sign(x1 - x0), y0 + i * np.sign(y1 - y0)) for i in range(n)]


def expected_hits(mode, verts):
    hits = np.zeros((H, W), int)
    if mode == "GL_POINTS":
        for x, y in verts:
            hits[int(np.floor(y)), int(np.floor(x))] += 1
        return hits
    if mode in ("GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"):
        if mode == "GL_LINES":
            segs = [(verts[i], verts[i + 1]) for i in range(0, len(verts) - 1, 2)]
        else:
            segs = list(zip(verts[:-1], verts[1:]))
            if mode == "GL_LINE_LOOP":
                segs.append((verts[-1], verts[0]))
        for p, q in segs:
            for x, y in _line_pixels(p, q):
                hits[y, x] += 1
        return hits
    for t in _triangles(mode, verts):
        hits += _triangle_cover(*t)
    return hits


CASES = [
    ("GL_POINTS", [(1.5, 1.5), (3.2, 4.9), (5.99, 6.01), (15.5, 11.5), (0.0, 0.0)]),
    ("GL_LINES", [(1.5, 1.5), (6.5, 1.5), (1.5, 3.5), (1.5, 8.5), (8.5, 1.5), (13.5, 6.5),
                  (14.5, 10.5), (9.5, 10.5), (12.5, 9.5), (8.5, 5.5)]),
    ("GL_LINE_STRIP", [(1.5, 1.5), (6.5, 1.5), (6.5, 6.5), (2.5, 10.5)]),
    ("GL_LINE_LOOP", [(1.5, 1.5), (6.5, 1.5), (6.5, 6.5)]),
    ("GL_TRIANGLES", [(2, 2), (12, 2), (2, 10), (12, 2), (12, 10), (2, 10), (13.25, 0.5), (15.75, 0.5), (14.5, 5.5)]),
    ("GL_TRIANGLE_STRIP", [(1, 1), (1, 9), (5, 2), (7, 10), (11, 1.5), (14, 11)]),
    ("GL_TRIANGLE_FAN", [(8, 6), (14, 6), (12, 11), (4, 11), (2, 6), (4, 1), (12, 1), (14, 6)]),
    ("GL_QUADS", [(2.5, 2.5), (6.5, 2.5), (6.5, 6.5), (2.5, 6.5), (8, 1), (15, 3), (13, 11), (9, 8)]),
    ("GL_QUAD_STRIP", [(1, 1), (1, 10), (5, 1), (5, 10), (9.5, 2.5), (9.5, 8.5), (15, 0), (15, 12)]),
    ("GL_POLYGON", [(3, 1), (11, 1.5), (14.5, 6), (10, 11), (4, 10.5), (1, 6)]),
]


@pytest.mark.parametrize("mode, verts", CASES, ids=[c[0] for c in CASES])
def test_primitive_coverage(mode, verts):
    new_ctx(W, H)
    pixel_space()
    glClearStencil(0)
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glColor3f(1, 1, 1)
    glBegin(enum(mode))
    for v in verts:
        glVertex2f(*v)
    glEnd()
    want = expected_hits(mode, verts)
    got = read_stencil()
    assert (got == want).all(), (f"{mode}: hits differ at (x, y) {[tuple(p[::-1]) for p in np.argwhere(got != want)][:8]}"
                                 f"\ngot (top row first)\n{got[::-1]}\nexpected\n{want[::-1]}")
    assert (read_rgba()[..., 0] == np.where(want > 0, 255, 0)).all()


def test_incomplete_primitives_are_dropped():
    """Spare vertices draw nothing: a triangle needs 3, a quad 4, a line 2 (GL 1.5, 2.6.1)."""
    new_ctx(W, H)
    pixel_space()
    glColor3f(1, 1, 1)
    for mode, verts in [(GL_TRIANGLES, [(1, 1), (9, 1), (1, 9), (12, 3), (15, 3)]),
                        (GL_QUADS, [(1, 1), (9, 1), (9, 9)]),
                        (GL_LINES, [(0.5, 11.5)]),
                        (GL_TRIANGLE_STRIP, [(1, 1), (9, 1)]),
                        (GL_POLYGON, [(1, 1), (9, 1)])]:
        glBegin(mode)
        for v in verts:
            glVertex2f(*v)
        glEnd()
    red = read_rgba()[..., 0]
    want = expected_hits("GL_TRIANGLES", [(1, 1), (9, 1), (1, 9)]) > 0
    assert (red == np.where(want, 255, 0)).all()


def test_shared_edges_hit_once_in_a_fine_mesh():
    """A 16x12 window tiled by a fan of 24 slivers around an interior point: every pixel exactly once."""
    new_ctx(W, H)
    pixel_space()
    glClear(GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    border = ([(x, 0) for x in np.linspace(0, W, 7)[:-1]] + [(W, y) for y in np.linspace(0, H, 7)[:-1]] +
              [(x, H) for x in np.linspace(W, 0, 7)[:-1]] + [(0, y) for y in np.linspace(H, 0, 7)[:-1]])
    glBegin(GL_TRIANGLE_FAN)
    glVertex2f(6.3, 5.1)
    for v in border + [border[0]]:
        glVertex2f(*v)
    glEnd()
    assert (read_stencil() == 1).all()


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
                                  "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"])
def test_mode_values(mode):
    assert getattr(glemu, mode) == ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
                                    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP",
                                    "GL_POLYGON"].index(mode)


# ------------------------------------------------------------------ errors

def test_end_without_begin(ctx):
    assert_raises_gl(GL_INVALID_OPERATION, glEnd)
    assert error_of(glEnd) == GL_INVALID_OPERATION


@pytest.mark.parametrize("bad", [0x000F, 0x1234, 0x0100])
def test_bad_mode_invalid_enum_and_not_begun(ctx, bad):
    assert error_of(glBegin, bad) == GL_INVALID_ENUM
    # not inside a glBegin now: glEnd is an error and state calls work
    assert error_of(glEnd) == GL_INVALID_OPERATION
    glEnable(GL_BLEND)
    assert_raises_gl(GL_INVALID_ENUM, glBegin, bad)
    assert error_of(glEnd) == GL_INVALID_OPERATION


def test_nested_begin_is_invalid_operation_and_ignored():
    new_ctx(W, H)
    pixel_space()
    glColor3f(1, 1, 1)
    with c_errors():
        glBegin(GL_TRIANGLES)
        glBegin(GL_POINTS)                    # error; the triangle block goes on
        glVertex2f(1, 1)
        glVertex2f(9, 1)
        glVertex2f(1, 9)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
        assert glGetError() == GL_NO_ERROR
        assert error_of(glEnd) == GL_INVALID_OPERATION   # only one glBegin was open
    want = expected_hits("GL_TRIANGLES", [(1, 1), (9, 1), (1, 9)]) > 0
    assert (read_rgba()[..., 0] == np.where(want, 255, 0)).all()


def test_nested_begin_raises_in_default_mode():
    new_ctx(W, H)
    glBegin(GL_TRIANGLES)
    try:
        assert_raises_gl(GL_INVALID_OPERATION, glBegin, GL_POINTS)
    finally:
        glEnd()
    assert error_of(glEnd) == GL_INVALID_OPERATION


# Calls the spec forbids between glBegin and glEnd, each with a probe that shows it had no effect.
def _probe_enable():
    return bool(glIsEnabled(GL_DEPTH_TEST))


FORBIDDEN = [
    ("glEnable", (0x0B71,), _probe_enable),
    ("glDisable", (0x0B71,), _probe_enable),
    ("glStencilFunc", (0x0201, 5, 0x0F), lambda: (int(glGetIntegerv(GL_STENCIL_FUNC)), int(glGetIntegerv(GL_STENCIL_REF)))),
    ("glStencilOp", (0x1E01, 0x1E01, 0x1E01), lambda: int(glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS))),
    ("glStencilMask", (0x0F,), lambda: int(glGetIntegerv(GL_STENCIL_WRITEMASK)) & 0xFF),
    ("glClear", (0x4000 | 0x0400,), lambda: (read_rgba()[H - 1, W - 1].tolist(), int(read_stencil()[H - 1, W - 1]))),
    ("glClearColor", (1.0, 1.0, 1.0, 1.0), lambda: list(np.asarray(glGetFloatv(GL_COLOR_CLEAR_VALUE)).ravel())),
    ("glClearStencil", (3,), lambda: int(glGetIntegerv(GL_STENCIL_CLEAR_VALUE))),
    ("glClearDepth", (0.5,), lambda: float(glGetFloatv(GL_DEPTH_CLEAR_VALUE))),
    ("glDepthFunc", (0x0207,), lambda: int(glGetIntegerv(GL_DEPTH_FUNC))),
    ("glDepthMask", (0,), lambda: bool(glGetBooleanv(GL_DEPTH_WRITEMASK))),
    ("glDepthRange", (0.25, 0.5), lambda: list(np.asarray(glGetFloatv(GL_DEPTH_RANGE)).ravel())),
    ("glColorMask", (0, 0, 0, 0), lambda: list(np.asarray(glGetBooleanv(GL_COLOR_WRITEMASK)).ravel())),
    ("glBlendFunc", (0x0302, 0x0303), lambda: int(glGetIntegerv(GL_BLEND_SRC))),
    ("glAlphaFunc", (0x0204, 0.5), lambda: int(glGetIntegerv(GL_ALPHA_TEST_FUNC))),
    ("glScissor", (1, 1, 2, 2), lambda: list(np.asarray(glGetIntegerv(GL_SCISSOR_BOX)).ravel())),
    ("glViewport", (1, 1, 2, 2), lambda: list(np.asarray(glGetIntegerv(GL_VIEWPORT)).ravel())),
    ("glShadeModel", (0x1D00,), lambda: int(glGetIntegerv(GL_SHADE_MODEL))),
    ("glCullFace", (0x0404,), lambda: int(glGetIntegerv(GL_CULL_FACE_MODE))),
    ("glFrontFace", (0x0900,), lambda: int(glGetIntegerv(GL_FRONT_FACE))),
    ("glMatrixMode", (0x1701,), lambda: int(glGetIntegerv(GL_MATRIX_MODE))),
    ("glLoadIdentity", (), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glPushMatrix", (), lambda: int(glGetIntegerv(GL_MODELVIEW_STACK_DEPTH))),
    ("glPopMatrix", (), lambda: int(glGetIntegerv(GL_MODELVIEW_STACK_DEPTH))),
    ("glTranslatef", (1.0, 2.0, 3.0), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glRotatef", (30.0, 0.0, 0.0, 1.0), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glScalef", (2.0, 2.0, 2.0), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glLoadMatrixf", ([2.0] * 16,), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glMultMatrixf", ([2.0] * 16,), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glOrtho", (0.0, 1.0, 0.0, 1.0, -1.0, 1.0), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glFrustum", (-1.0, 1.0, -1.0, 1.0, 1.0, 3.0), lambda: np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).ravel().tolist()),
    ("glRectf", (W - 4.0, H - 4.0, W, H), lambda: int(read_stencil()[H - 2, W - 2])),
    ("glReadPixels", (0, 0, 1, 1, 0x1908, 0x1401), lambda: None),
    ("glFinish", (), lambda: None),
    ("glFlush", (), lambda: None),
    ("glGetIntegerv", (0x0D57,), lambda: None),       # GL_STENCIL_BITS
    ("glGetFloatv", (0x0B21,), lambda: None),
    ("glGetBooleanv", (0x0B71,), lambda: None),
    ("glGetDoublev", (0x0BA6,), lambda: None),
    ("glGetString", (0x1F00,), lambda: None),
    ("glIsEnabled", (0x0B71,), lambda: None),
]


@pytest.mark.parametrize("name, args, probe", FORBIDDEN, ids=[f[0] for f in FORBIDDEN])
def test_call_between_begin_end_is_invalid_operation_and_no_effect(name, args, probe):
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glPushMatrix()                       # so that glPopMatrix would have something to pop
    glClearColor(0.2, 0.2, 0.2, 0.2)     # so that a glClear would show (the triangle leaves the top right alone)
    glClearStencil(7)
    before = probe()
    fn = getattr(glemu, name)
    with c_errors():
        glBegin(GL_TRIANGLES)
        glVertex2f(0, 0)
        result = fn(*args)
        glVertex2f(W, 0)
        glVertex2f(0, H)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION, f"{name} between glBegin/glEnd"
    if name == "glIsEnabled":
        assert not result
    assert probe() == before, f"{name} between glBegin/glEnd changed state"
    # the primitive itself was still drawn, once
    assert read_stencil()[1, 1] == 1


def test_forbidden_call_raises_and_primitive_continues():
    new_ctx(W, H)
    pixel_space()
    glColor3f(1, 1, 1)
    glBegin(GL_TRIANGLES)
    glVertex2f(1, 1)
    try:
        assert_raises_gl(GL_INVALID_OPERATION, glEnable, GL_BLEND)
        glVertex2f(9, 1)
        glVertex2f(1, 9)
    finally:
        glEnd()
    assert not glIsEnabled(GL_BLEND)
    assert read_rgba()[2, 2, 0] == 255


def test_allowed_calls_between_begin_end():
    """glVertex, glColor, glNormal, glTexCoord (and glEdgeFlag) are legal inside; they set current state."""
    new_ctx(W, H)
    pixel_space()
    with c_errors():
        glBegin(GL_TRIANGLES)
        glColor3f(0.0, 1.0, 0.0)
        glNormal3f(0.0, 0.0, 1.0)
        glTexCoord2f(0.5, 0.5)
        glVertex2f(1, 1)
        glColor4ub(0, 255, 0, 255)
        glVertex3f(9, 1, 0)
        glColor3d(0.0, 1.0, 0.0)
        glVertex2d(1, 9)
        glEnd()
        assert glGetError() == GL_NO_ERROR
    assert tuple(read_rgba()[2, 2, :3]) == (0, 255, 0)
    assert list(np.asarray(glGetFloatv(GL_CURRENT_NORMAL)).ravel()) == [0.0, 0.0, 1.0]
    assert list(np.asarray(glGetFloatv(GL_CURRENT_TEXTURE_COORDS)).ravel()) == [0.5, 0.5, 0.0, 1.0]


def test_depth_of_vertices(ctx):
    """glVertex3 z goes through to window depth (z_ndc + 1) / 2 with identity matrices."""
    pixel_space()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glBegin(GL_QUADS)
    for x, y in [(0, 0), (64, 0), (64, 48), (0, 48)]:
        glVertex3f(x, y, -0.5)
    glEnd()
    assert np.allclose(read_depth(), 0.25, atol=1e-6)
