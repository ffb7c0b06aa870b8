"""GLUT 3.7's geometric objects: glutSolid*/glutWire* Sphere, Cone, Cube, Torus,
Tetrahedron, Octahedron, Dodecahedron, Icosahedron, Teapot.

GLUT itself cannot run on Mesa without a window, so the shapes are checked by their
geometry: primitive and vertex counts of GLUT 3.7's code, bounding boxes, unit outward
normals, closed solids (every pixel covered an even number of times: stencil INVERT parity
0), the sphere and cone equal to the GLU quadric calls GLUT makes. The teapot is compared
with Mesa evaluating GLUT's own glMap2f/glMapGrid2f/glEvalMesh2 calls on the same patches.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import gl as _gl
from glemu.glut import shapes

from contexts import make_ctx


class Recorder:
    def __init__(self, monkeypatch):
        self.prims, self.mode, self.verts, self.normal, self.calls = [], None, [], None, []
        monkeypatch.setattr(_gl, "glBegin", self.begin)
        monkeypatch.setattr(_gl, "glEnd", self.end)
        monkeypatch.setattr(_gl, "glNormal3f", self.set_normal)
        monkeypatch.setattr(_gl, "glTexCoord2f", lambda s, t: self.calls.append(("t", s, t)))
        monkeypatch.setattr(_gl, "glVertex3f", self.vertex)
        # wire shapes set line mode inside glPushAttrib(GL_POLYGON_BIT)
        for name in ("glPushAttrib", "glPopAttrib", "glPolygonMode"):
            monkeypatch.setattr(_gl, name, (lambda n: lambda *a: self.calls.append((n,) + a))(name))

    def begin(self, mode):
        self.calls.append(("b", mode))
        self.mode, self.verts = mode, []

    def end(self):
        self.calls.append(("e",))
        self.prims.append((self.mode, self.verts))
        self.mode = None

    def set_normal(self, x, y, z):
        self.calls.append(("n", x, y, z))
        self.normal = (x, y, z)

    def vertex(self, x, y, z):
        self.calls.append(("v", x, y, z))
        self.verts.append(((x, y, z), self.normal))

    def positions(self):
        return np.array([v for _, vs in self.prims for v, _ in vs])

    def normals(self):
        return np.array([n for _, vs in self.prims for _, n in vs], float)


def recorded(monkeypatch, fn, *args):
    rec = Recorder(monkeypatch)
    fn(*args)
    return rec


# ---------------------------------------------------------------- sphere and cone are GLU quadrics

@pytest.mark.parametrize("glut_fn,style,glu_call", [
    (lambda: glutSolidSphere(1.5, 12, 7), GLU_FILL, lambda q: gluSphere(q, 1.5, 12, 7)),
    (lambda: glutWireSphere(1.5, 12, 7), GLU_LINE, lambda q: gluSphere(q, 1.5, 12, 7)),
    (lambda: glutSolidCone(1.0, 2.0, 9, 3), GLU_FILL, lambda q: gluCylinder(q, 1.0, 0.0, 2.0, 9, 3)),
    (lambda: glutWireCone(1.0, 2.0, 9, 3), GLU_LINE, lambda q: gluCylinder(q, 1.0, 0.0, 2.0, 9, 3))])
def test_sphere_and_cone_are_the_glu_quadric(monkeypatch, glut_fn, style, glu_call):
    # GLUT shares one quadric: leave it in the other style first, the call must set its own.
    recorded(monkeypatch, glutWireSphere if style == GLU_FILL else glutSolidSphere, 1.0, 4, 4)
    ours = recorded(monkeypatch, glut_fn)
    q = gluNewQuadric()
    gluQuadricDrawStyle(q, style)
    gluQuadricNormals(q, GLU_SMOOTH)
    ref = recorded(monkeypatch, glu_call, q)
    assert ours.calls == ref.calls and len(ours.calls) > 20


# ---------------------------------------------------------------- counts, boxes, normals

@pytest.mark.parametrize("fn,mode,counts", [
    (lambda: glutSolidCube(2.0), GL_QUADS, [4] * 6),
    (lambda: glutWireCube(2.0), GL_LINE_LOOP, [4] * 6),
    (glutSolidTetrahedron, GL_TRIANGLES, [3] * 4),
    (glutWireTetrahedron, GL_LINE_LOOP, [3] * 4),
    (glutSolidOctahedron, GL_TRIANGLES, [3] * 8),
    (glutWireOctahedron, GL_LINE_LOOP, [3] * 8),
    (glutSolidIcosahedron, GL_TRIANGLES, [3] * 20),
    (glutWireIcosahedron, GL_LINE_LOOP, [3] * 20),
    (glutSolidDodecahedron, GL_TRIANGLE_FAN, [5] * 12),
    (glutWireDodecahedron, GL_LINE_LOOP, [5] * 12)])
def test_polyhedra_structure_and_normals(monkeypatch, fn, mode, counts):
    rec = recorded(monkeypatch, fn)
    assert [m for m, _ in rec.prims] == [mode] * len(counts)
    assert [len(vs) for _, vs in rec.prims] == counts
    for _, vs in rec.prims:                     # one face normal per face: unit, outward, flat
        p = np.array([v for v, _ in vs])
        n = np.array(vs[0][1])
        assert all(nn == vs[0][1] for _, nn in vs)
        assert np.linalg.norm(n) == pytest.approx(1.0, abs=1e-6)
        assert n @ p.mean(axis=0) > 0
        assert np.allclose((p - p[0]) @ n, 0, atol=1e-6)      # planar, normal perpendicular


def test_polyhedra_sizes(monkeypatch):
    p = recorded(monkeypatch, glutSolidCube, 3.0).positions()
    assert p.min() == -1.5 and p.max() == 1.5 and len(np.unique(p, axis=0)) == 8
    for fn, radius, nverts in ((glutSolidOctahedron, 1.0, 6), (glutSolidIcosahedron, 1.0, 12),
                               (glutSolidTetrahedron, 1.0, 4), (glutSolidDodecahedron, 3 ** 0.5, 20)):
        p = recorded(monkeypatch, fn).positions()
        assert np.allclose(np.linalg.norm(p, axis=1), radius, atol=1e-6), fn.__name__
        assert len(np.unique(p, axis=0)) == nverts, fn.__name__


def test_torus_structure(monkeypatch):
    """GLUT 3.7: one quad strip of 2 (nsides + 1) vertices per ring; x, y within R + r,
    z within r; each normal is the unit vector from the tube's centre line to the vertex."""
    r, R, nsides, rings = 0.25, 1.0, 8, 10
    rec = recorded(monkeypatch, glutSolidTorus, r, R, nsides, rings)
    assert [(m, len(vs)) for m, vs in rec.prims] == [(GL_QUAD_STRIP, 2 * (nsides + 1))] * rings
    p, n = rec.positions(), rec.normals()
    assert np.abs(p[:, 2]).max() == pytest.approx(r, abs=1e-6)
    assert np.hypot(p[:, 0], p[:, 1]).max() == pytest.approx(R + r, abs=1e-6)
    assert np.hypot(p[:, 0], p[:, 1]).min() == pytest.approx(R - r, abs=1e-2)
    centre = p[:, :2] / np.hypot(p[:, 0], p[:, 1])[:, None] * R
    radial = p - np.column_stack([centre, np.zeros(len(p))])
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)
    assert np.allclose(radial / r, n, atol=1e-5)


def test_wire_torus_same_vertices_as_solid(monkeypatch):
    solid = recorded(monkeypatch, glutSolidTorus, 0.3, 1.0, 5, 7).positions()
    wire = recorded(monkeypatch, glutWireTorus, 0.3, 1.0, 5, 7).positions()
    assert set(map(tuple, wire)) == set(map(tuple, solid))


# ---------------------------------------------------------------- closed solids: INVERT parity

def _parity_and_coverage(draw, rotate):
    make_ctx(64, 64, alpha_bits=8, depth_bits=24, stencil_bits=8)
    glemu.set_raise_errors(True)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.2, 2.2, -2.2, 2.2, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(*rotate)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT)
    glStencilMask(0x01)                   # parity in bit 0
    draw()
    parity = glReadPixels(0, 0, 64, 64, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE).reshape(64, 64)
    glStencilMask(0xFF)
    glClear(GL_STENCIL_BUFFER_BIT)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    draw()
    cover = glReadPixels(0, 0, 64, 64, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE).reshape(64, 64)
    return parity, cover


CLOSED = {
    "cube": lambda: glutSolidCube(2.0),
    "tetrahedron": glutSolidTetrahedron,
    "octahedron": glutSolidOctahedron,
    "icosahedron": glutSolidIcosahedron,
    "dodecahedron": lambda: (glScalef(0.9, 0.9, 0.9), glutSolidDodecahedron()),
    "sphere": lambda: glutSolidSphere(1.5, 16, 9),
    "torus": lambda: glutSolidTorus(0.4, 1.2, 8, 12),
}


@pytest.mark.parametrize("rotate", [(30, 1, 0.5, 0.2), (75, 0.3, 1, 0.6)], ids=["a", "b"])
@pytest.mark.parametrize("shape", list(CLOSED))
def test_solids_are_closed(shape, rotate):
    """Every line of sight enters a closed surface as often as it leaves it: with stencil
    INVERT on bit 0, every pixel's parity is even (a crack, a missing or doubled face shows)."""
    parity, cover = _parity_and_coverage(CLOSED[shape], rotate)
    assert (cover >= 2).sum() > 200, "the solid covers the window"
    assert (parity & 1).sum() == 0, f"{(parity & 1).sum()} pixels with odd coverage"


def test_cone_with_base_is_closed():
    """GLUT's cone has no base; with a gluDisk under it (as programs draw one) it closes."""
    def draw():
        glutSolidCone(1.5, 2.0, 12, 3)
        q = gluNewQuadric()
        gluQuadricOrientation(q, GLU_INSIDE)
        gluDisk(q, 0.0, 1.5, 12, 1)
    parity, cover = _parity_and_coverage(draw, (50, 1, 0.3, 0))
    assert (cover >= 2).sum() > 200 and (parity & 1).sum() == 0


# ---------------------------------------------------------------- teapot

def test_teapot_patch_data():
    patches = shapes.teapot_control_patches()
    assert len(patches) == 32 and all(p.shape == (4, 4, 3) for p in patches)
    assert shapes.TEAPOT_POINTS.shape == (127, 3) and shapes.TEAPOT_PATCHES.shape == (10, 16)


def test_teapot_grid_interpolates_patch_corners():
    for p in shapes.teapot_control_patches():
        pos, nrm, tex = shapes.eval_patch_grid(p, 7)
        assert pos.shape == (8, 8, 3)
        for (b, a), (j, k) in (((0, 0), (0, 0)), ((0, 7), (0, 3)), ((7, 0), (3, 0)), ((7, 7), (3, 3))):
            assert np.allclose(pos[b, a], p[j, k], atol=1e-6)      # Bezier patches pass through corners
        assert tex[0, 7].tolist() == [1.0, 0.0] and tex[7, 0].tolist() == [0.0, 1.0]
        ln = np.linalg.norm(nrm, axis=-1)
        assert np.all((np.abs(ln - 1) < 1e-5) | (ln == 0))        # unit, or zero at a degenerate pole


def test_solid_teapot_structure(monkeypatch):
    """glEvalMesh2(GL_FILL, 0, 7, 0, 7) per patch: 7 quad strips of 16 vertices; 32 patches."""
    rec = recorded(monkeypatch, glutSolidTeapot, 1.0)
    assert [(m, len(vs)) for m, vs in rec.prims] == [(GL_QUAD_STRIP, 16)] * (32 * 7)
    wire = recorded(monkeypatch, glutWireTeapot, 1.0)
    assert [(m, len(vs)) for m, vs in wire.prims] == [(GL_LINE_STRIP, 11)] * (32 * 22)


def test_teapot_restores_state(ctx):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    before = glGetFloatv(GL_MODELVIEW_MATRIX)
    glutSolidTeapot(0.5)
    assert np.array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), before)
    assert not glIsEnabled(GL_NORMALIZE)
    glEnable(GL_NORMALIZE)
    glutWireTeapot(0.5)
    assert glIsEnabled(GL_NORMALIZE)


def _mesa_teapot(g, grid, scale, mode):
    """GLUT 3.7's teapot() on Mesa's evaluators (glMap2f's points as [u][v][xyz])."""
    g.glPushAttrib(g.GL_ENABLE_BIT | g.GL_EVAL_BIT)
    g.glEnable(g.GL_AUTO_NORMAL)
    g.glEnable(g.GL_NORMALIZE)
    g.glEnable(g.GL_MAP2_VERTEX_3)
    g.glPushMatrix()
    g.glRotatef(270.0, 1.0, 0.0, 0.0)
    g.glScalef(0.5 * scale, 0.5 * scale, 0.5 * scale)
    g.glTranslatef(0.0, 0.0, -1.5)
    for p in shapes.teapot_control_patches():
        g.glMap2f(g.GL_MAP2_VERTEX_3, 0, 1, 0, 1, np.ascontiguousarray(p.transpose(1, 0, 2)))
        g.glMapGrid2f(grid, 0.0, 1.0, grid, 0.0, 1.0)
        g.glEvalMesh2(mode, 0, grid, 0, grid)
    g.glPopMatrix()
    g.glPopAttrib()


def _teapot_scene(wire, rotate):
    def scene(g):
        g.glClearColor(0, 0, 0, 0)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT | g.GL_STENCIL_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_STENCIL_TEST)
        g.glStencilFunc(g.GL_ALWAYS, 0, 255)
        g.glStencilOp(g.GL_INCR, g.GL_INCR, g.GL_INCR)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.gluPerspective(40, 64 / 48, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.glTranslatef(0, 0, -4)
        g.glRotatef(*rotate)
        g.glColor3f(1, 1, 1)
        if hasattr(g, "glutSolidTeapot"):
            (g.glutWireTeapot if wire else g.glutSolidTeapot)(1.0)
        else:
            _mesa_teapot(g, 10 if wire else 7, 1.0, g.GL_LINE if wire else g.GL_FILL)
    return scene


@pytest.mark.parametrize("rotate", [(30, 1, 0.5, 0), (100, 0.2, 1, 0.3)], ids=["a", "b"])
def test_solid_teapot_matches_mesa_evaluators(rotate):
    """Fragment counts equal Mesa's glEvalMesh2 of the same patches. Depth is not compared:
    Mesa draws the mesh as triangle strips, GL's definition of glEvalMesh2 (used here) as
    quad strips, and a curved quad split along the other diagonal has another depth inside."""
    from oracle import mesa_available, run_glemu, run_mesa
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    mesa = run_mesa(_teapot_scene(False, rotate))
    ours = run_glemu(_teapot_scene(False, rotate))
    assert (mesa.stencil > 0).sum() > 500
    assert np.array_equal(mesa.stencil, ours.stencil)
    assert np.array_equal(mesa.color, ours.color)


def test_wire_teapot_matches_mesa_evaluators():
    """The same lines as Mesa's glEvalMesh2(GL_LINE): line end points from float32 Horner
    evaluation (Mesa) and float64 evaluation (here) differ in the last bits, which may move a
    diamond-exit fragment of a line, so a few fragment counts may differ; coverage is equal."""
    from oracle import mesa_available, run_glemu, run_mesa
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    rotate = (30, 1, 0.5, 0)
    mesa = run_mesa(_teapot_scene(True, rotate))
    ours = run_glemu(_teapot_scene(True, rotate))
    assert (mesa.stencil > 0).sum() > 500
    assert ((mesa.stencil > 0) != (ours.stencil > 0)).sum() <= 4
    assert (mesa.stencil != ours.stencil).sum() <= 0.03 * (mesa.stencil > 0).sum()
