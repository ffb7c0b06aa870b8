"""GLU quadrics: gluNewQuadric, gluQuadricDrawStyle/Normals/Orientation/Texture/Callback,
gluSphere, gluCylinder, gluDisk, gluPartialDisk.

The calls a quadric makes are recorded (glBegin/glNormal3f/glTexCoord2f/glVertex3f/glEnd
replaced on glemu.gl, which is what the quadrics call) and checked against the structure of
libGLU's quad.c; tests/mesa/test_diff_quadrics.py compares the pixels and the vertices
themselves with libGLU on Mesa.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import gl as _gl


class Recorder:
    """The immediate-mode calls of a quadric: prims = [(mode, [vertex dicts])], and the
    normal set before the first glBegin (pre_normal)."""

    def __init__(self, monkeypatch):
        self.prims, self.mode, self.verts = [], None, []
        self.normal, self.tex, self.pre_normal, self.normal_calls = None, None, None, 0
        monkeypatch.setattr(_gl, "glBegin", self.begin)
        monkeypatch.setattr(_gl, "glEnd", self.end)
        monkeypatch.setattr(_gl, "glNormal3f", self.set_normal)
        monkeypatch.setattr(_gl, "glTexCoord2f", self.set_tex)
        monkeypatch.setattr(_gl, "glVertex3f", self.vertex)

    def begin(self, mode):
        assert self.mode is None, "glBegin inside glBegin"
        self.mode, self.verts = mode, []

    def end(self):
        assert self.mode is not None
        self.prims.append((self.mode, self.verts))
        self.mode = None

    def set_normal(self, x, y, z):
        self.normal_calls += 1
        if self.mode is None and not self.prims:
            self.pre_normal = (x, y, z)
        self.normal = (x, y, z)

    def set_tex(self, s, t):
        self.tex = (s, t)

    def vertex(self, x, y, z):
        assert self.mode is not None, "vertex outside glBegin/glEnd"
        for c in (x, y, z):
            assert isinstance(c, float)
            assert np.float32(c) == c, "glVertex3f gets float32 values, as from C"
        self.verts.append({"v": (x, y, z), "n": self.normal, "t": self.tex})

    def positions(self):
        return np.array([v["v"] for _, vs in self.prims for v in vs])

    def normals(self):
        return np.array([v["n"] for _, vs in self.prims for v in vs], float)


def record(monkeypatch, draw, style=GLU_FILL, normals=GLU_SMOOTH, orientation=GLU_OUTSIDE, texture=False):
    rec = Recorder(monkeypatch)
    q = gluNewQuadric()
    gluQuadricDrawStyle(q, style)
    gluQuadricNormals(q, normals)
    gluQuadricOrientation(q, orientation)
    gluQuadricTexture(q, texture)
    draw(q)
    assert rec.mode is None
    return rec


# ---------------------------------------------------------------- state and enums

def test_enum_values_are_glu_h():
    assert (GLU_SMOOTH, GLU_FLAT, GLU_NONE) == (100000, 100001, 100002)
    assert (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE) == (100010, 100011, 100012, 100013)
    assert (GLU_OUTSIDE, GLU_INSIDE, GLU_ERROR) == (100020, 100021, 100103)
    assert (GLU_INVALID_ENUM, GLU_INVALID_VALUE) == (100900, 100901)


def test_enum_values_equal_pyopengl():
    GLU = pytest.importorskip("OpenGL.GLU")
    for name in ("GLU_SMOOTH", "GLU_FLAT", "GLU_NONE", "GLU_POINT", "GLU_LINE", "GLU_FILL",
                 "GLU_SILHOUETTE", "GLU_OUTSIDE", "GLU_INSIDE", "GLU_ERROR", "GLU_INVALID_ENUM",
                 "GLU_INVALID_VALUE"):
        assert getattr(glemu, name) == int(getattr(GLU, name)), name


def test_new_quadric_defaults():
    q = gluNewQuadric()
    assert (q.normals, q.textureCoords, q.orientation, q.drawStyle) == (GLU_SMOOTH, False, GLU_OUTSIDE, GLU_FILL)
    gluDeleteQuadric(q)


def test_bad_enums_go_to_the_error_callback_and_change_nothing(ctx):
    q = gluNewQuadric()
    errors = []
    gluQuadricCallback(q, GLU_ERROR, errors.append)
    gluQuadricDrawStyle(q, GL_LINE)          # a GL enum, not a GLU one
    gluQuadricNormals(q, GLU_FILL)
    gluQuadricOrientation(q, GLU_SMOOTH)
    gluQuadricCallback(q, GLU_FILL, None)
    assert errors == [GLU_INVALID_ENUM] * 4
    assert (q.drawStyle, q.normals, q.orientation) == (GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE)
    assert glGetError() == GL_NO_ERROR       # GLU errors never reach GL's error flag


@pytest.mark.parametrize("draw", [
    lambda q: gluSphere(q, -1.0, 8, 8), lambda q: gluSphere(q, 1.0, 1, 8), lambda q: gluSphere(q, 1.0, 8, 0),
    lambda q: gluCylinder(q, -1.0, 1.0, 1.0, 8, 1), lambda q: gluCylinder(q, 1.0, 1.0, -1.0, 8, 1),
    lambda q: gluCylinder(q, 0.0, 0.0, 0.0, 8, 1),   # zero length: no normal can be made
    lambda q: gluDisk(q, 0.0, 0.0, 8, 1), lambda q: gluDisk(q, 2.0, 1.0, 8, 1), lambda q: gluDisk(q, 0.0, 1.0, 8, 0),
    lambda q: gluPartialDisk(q, -0.5, 1.0, 8, 1, 0, 90)])
def test_invalid_values_draw_nothing(monkeypatch, draw):
    rec = Recorder(monkeypatch)
    q = gluNewQuadric()
    errors = []
    gluQuadricCallback(q, GLU_ERROR, errors.append)
    draw(q)
    assert errors == [GLU_INVALID_VALUE]
    assert rec.prims == [] and rec.normal_calls == 0


def test_invalid_value_without_callback_is_silent(monkeypatch):
    rec = Recorder(monkeypatch)
    gluSphere(gluNewQuadric(), -1.0, 8, 8)
    assert rec.prims == []


# ---------------------------------------------------------------- gluSphere

def test_sphere_fill_structure(monkeypatch):
    """Untextured: a fan at each pole (apex + slices + 1), then stacks - 2 quad strips."""
    rec = record(monkeypatch, lambda q: gluSphere(q, 2.0, 10, 6))
    modes = [m for m, _ in rec.prims]
    assert modes == [GL_TRIANGLE_FAN, GL_TRIANGLE_FAN] + [GL_QUAD_STRIP] * 4
    assert [len(vs) for _, vs in rec.prims] == [12, 12] + [22] * 4
    assert rec.prims[0][1][0]["v"] == (0.0, 0.0, 2.0) and rec.prims[1][1][0]["v"] == (0.0, 0.0, -2.0)
    p = rec.positions()
    assert np.allclose(np.linalg.norm(p, axis=1), 2.0, atol=1e-6)
    n = rec.normals()
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)
    # smooth normals are the outward radial directions (the quad strips' exactly)
    strips = np.array([v["v"] for _, vs in rec.prims[2:] for v in vs])
    strip_n = np.array([v["n"] for _, vs in rec.prims[2:] for v in vs])
    assert np.allclose(strip_n, strips / 2.0, atol=1e-6)
    assert np.all(np.sum(n * p, axis=1) > 0)


def test_sphere_textured_is_all_quad_strips(monkeypatch):
    rec = record(monkeypatch, lambda q: gluSphere(q, 1.0, 8, 5), texture=True)
    assert [m for m, _ in rec.prims] == [GL_QUAD_STRIP] * 5
    first = rec.prims[0][1]
    # outside: (1 - i/slices, 1 - (j+1)/stacks) then (.., 1 - j/stacks)
    assert first[0]["t"] == (1.0, np.float32(1) - np.float32(1) / np.float32(5))
    assert first[1]["t"] == (1.0, 1.0)
    assert first[-1]["t"][0] == 0.0


def test_sphere_inside_reverses_winding_and_normals(monkeypatch):
    out = record(monkeypatch, lambda q: gluSphere(q, 1.0, 8, 5))
    ins = record(monkeypatch, lambda q: gluSphere(q, 1.0, 8, 5), orientation=GLU_INSIDE)
    # north fan: outside runs i = slices .. 0, inside i = 0 .. slices
    assert [v["v"] for v in out.prims[0][1][1:]] == [v["v"] for v in ins.prims[0][1][1:]][::-1]
    assert np.all(np.sum(ins.normals() * ins.positions(), axis=1) < 0)


def test_sphere_flat_normals_one_per_face(monkeypatch):
    """GLU_FLAT: a quad strip sets the normal before every second vertex only (quad.c), the
    face normal at the middle of the face."""
    rec = record(monkeypatch, lambda q: gluSphere(q, 1.0, 6, 4), normals=GLU_FLAT)
    strip = rec.prims[2][1]
    assert all(strip[k]["n"] == strip[k + 1]["n"] for k in range(1, len(strip) - 1, 2))


def test_sphere_none_normals_makes_no_normal_calls(monkeypatch):
    rec = record(monkeypatch, lambda q: gluSphere(q, 1.0, 6, 4), normals=GLU_NONE)
    assert rec.normal_calls == 0


def test_sphere_lines_and_points(monkeypatch):
    rec = record(monkeypatch, lambda q: gluSphere(q, 1.0, 7, 4), style=GLU_LINE)
    assert [m for m, _ in rec.prims] == [GL_LINE_STRIP] * (3 + 7)
    assert [len(vs) for _, vs in rec.prims] == [8] * 3 + [5] * 7
    sil = record(monkeypatch, lambda q: gluSphere(q, 1.0, 7, 4), style=GLU_SILHOUETTE)
    assert [v["v"] for _, vs in sil.prims for v in vs] == [v["v"] for _, vs in rec.prims for v in vs]
    pts = record(monkeypatch, lambda q: gluSphere(q, 1.0, 7, 4), style=GLU_POINT)
    assert [(m, len(vs)) for m, vs in pts.prims] == [(GL_POINTS, 5 * 7)]


def test_slices_clamped_to_239(monkeypatch):
    rec = record(monkeypatch, lambda q: gluSphere(q, 1.0, 1000, 500), texture=True)
    assert len(rec.prims) == 239 and len(rec.prims[0][1]) == 2 * 240


# ---------------------------------------------------------------- gluCylinder

def test_cylinder_fill(monkeypatch):
    rec = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 0.5, 2.0, 8, 3), texture=True)
    assert [(m, len(vs)) for m, vs in rec.prims] == [(GL_QUAD_STRIP, 18)] * 3
    p = rec.positions()
    assert p[:, 2].min() == 0.0 and p[:, 2].max() == 2.0
    r = np.hypot(p[:, 0], p[:, 1])
    assert np.allclose(r, 1.0 - 0.25 * p[:, 2], atol=1e-6)     # radius falls linearly
    n = rec.normals()
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)
    # slope normal: z component (base - top) / length
    assert np.allclose(n[:, 2], 0.5 / np.hypot(0.5, 2.0), atol=1e-7)
    first = rec.prims[0][1]
    assert first[0]["v"] == (0.0, 1.0, 0.0) and first[0]["t"] == (1.0, 0.0)


def test_cylinder_inside_swaps_pairs(monkeypatch):
    out = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 1.0, 1.0, 6, 1))
    ins = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 1.0, 1.0, 6, 1), orientation=GLU_INSIDE)
    o, i = out.prims[0][1], ins.prims[0][1]
    assert [v["v"] for v in o[0::2]] == [v["v"] for v in i[1::2]]
    assert np.all(np.sum(ins.normals()[:, :2] * ins.positions()[:, :2], axis=1) < 0)


def test_cylinder_line_silhouette_point(monkeypatch):
    line = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 1.0, 1.0, 6, 3), style=GLU_LINE)
    # inner rings j = 1, 2, then the end rings j = 0, 3, then one line per slice
    assert [len(vs) for _, vs in line.prims] == [7] * 4 + [4] * 6
    assert [line.prims[k][1][0]["v"][2] for k in range(4)] == [np.float32(1 / 3), np.float32(2 / 3), 0.0, 1.0]
    sil = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 1.0, 1.0, 6, 3), style=GLU_SILHOUETTE)
    assert [len(vs) for _, vs in sil.prims] == [7] * 2 + [4] * 6
    pts = record(monkeypatch, lambda q: gluCylinder(q, 1.0, 1.0, 1.0, 6, 3), style=GLU_POINT)
    assert [(m, len(vs)) for m, vs in pts.prims] == [(GL_POINTS, 24)]


# ---------------------------------------------------------------- gluDisk, gluPartialDisk

def test_disk_fill(monkeypatch):
    rec = record(monkeypatch, lambda q: gluDisk(q, 0.0, 1.0, 8, 3), texture=True)
    assert [(m, len(vs)) for m, vs in rec.prims] == [(GL_TRIANGLE_FAN, 10), (GL_QUAD_STRIP, 18), (GL_QUAD_STRIP, 18)]
    assert rec.pre_normal == (0.0, 0.0, 1.0) and rec.normal_calls == 1
    fan = rec.prims[0][1]
    assert fan[0]["v"] == (0.0, 0.0, 0.0) and fan[0]["t"] == (0.5, 0.5)
    p = rec.positions()
    assert np.all(p[:, 2] == 0) and np.hypot(p[:, 0], p[:, 1]).max() == pytest.approx(1.0)
    t = np.array([v["t"] for _, vs in rec.prims for v in vs])
    assert np.allclose(t, p[:, :2] / 2 + 0.5, atol=1e-7)        # texture = position mapped to [0, 1]


def test_disk_with_hole_and_inside(monkeypatch):
    rec = record(monkeypatch, lambda q: gluDisk(q, 0.5, 1.0, 8, 2), orientation=GLU_INSIDE)
    assert [m for m, _ in rec.prims] == [GL_QUAD_STRIP] * 2
    assert rec.pre_normal == (0.0, 0.0, -1.0)
    r = np.hypot(*rec.positions()[:, :2].T)
    assert r.min() == pytest.approx(0.5) and r.max() == pytest.approx(1.0)


def test_partial_disk_angles(monkeypatch):
    """Angles are clockwise from +y (x = r sin a, y = r cos a); a negative sweep starts at
    start + sweep; a sweep beyond 360 is clamped to a full disk."""
    rec = record(monkeypatch, lambda q: gluPartialDisk(q, 0.5, 1.0, 4, 1, 90, 90), style=GLU_SILHOUETTE)
    ends = [vs for _, vs in rec.prims]
    assert len(ends) == 4                      # two radial edges, outer and inner arcs
    assert np.allclose(ends[0][0]["v"], (1.0, 0.0, 0.0), atol=1e-7)
    assert np.allclose(ends[1][0]["v"], (0.0, -1.0, 0.0), atol=1e-7)
    neg = record(monkeypatch, lambda q: gluPartialDisk(q, 0.5, 1.0, 4, 1, 180, -90), style=GLU_SILHOUETTE)
    assert np.allclose([v["v"] for _, vs in neg.prims for v in vs], [v["v"] for _, vs in rec.prims for v in vs],
                       atol=1e-7)
    full = record(monkeypatch, lambda q: gluPartialDisk(q, 0.5, 1.0, 6, 1, 0, 400), style=GLU_SILHOUETTE)
    assert len(full.prims) == 2                # a full disk has no radial edges


def test_disk_line_and_point(monkeypatch):
    line = record(monkeypatch, lambda q: gluDisk(q, 0.5, 1.0, 6, 2), style=GLU_LINE)
    assert [len(vs) for _, vs in line.prims] == [7] * 3 + [3] * 6
    ring = record(monkeypatch, lambda q: gluDisk(q, 0.5, 0.5, 6, 2), style=GLU_LINE)
    assert [len(vs) for _, vs in ring.prims] == [7]
    pts = record(monkeypatch, lambda q: gluPartialDisk(q, 0.5, 1.0, 6, 2, 0, 90), style=GLU_POINT)
    assert [(m, len(vs)) for m, vs in pts.prims] == [(GL_POINTS, 7 * 3)]


def test_quadric_draws_through_gl(ctx):
    """End to end on a real context: a disk fills the pixels inside its radius."""
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 64, 0, 48, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(32, 24, 0)
    glColor3f(1, 1, 1)
    gluDisk(gluNewQuadric(), 0.0, 20.0, 64, 1)
    img = glReadPixels(0, 0, 64, 48, GL_RGBA, GL_UNSIGNED_BYTE).reshape(48, 64, 4)
    ys, xs = np.mgrid[0:48, 0:64] + 0.5
    r = np.hypot(xs - 32, ys - 24)
    assert (img[r < 19.5, 0] == 255).all() and (img[r > 20.5, 0] == 0).all()
