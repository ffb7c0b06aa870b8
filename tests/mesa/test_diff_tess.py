"""The GLU tessellator against Mesa's libGLU (through PyOpenGL), on the same contours.

The two tessellators may triangulate a region differently (the spec leaves the choice of
primitives and diagonals to the implementation), so what is compared is what the spec
fixes: the region. Both triangle sets are drawn on Mesa with stencil INCR, and the stencil
planes must be identical bit for bit (a watertight rasterizer covers a region the same way
however it is cut into triangles that share their vertices; INCR makes an overlap show as
2, and every pixel must be 0 or 1). Our set is also drawn by glemu. Boundary contours
(GLU_TESS_BOUNDARY_ONLY) are compared as loops of points with their orientation; edge
flags as the set of flagged segments.
"""
import math

import numpy as np
import pytest

from diffutil import ortho_window
from oracle import requires_mesa, run_glemu, run_mesa

W, H = 64, 48
GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_LINE_LOOP = 4, 5, 6, 2


def star(cx, cy, r, n=5, step=2, phase=0.3):
    return [(cx + r * math.cos(phase + 2 * math.pi * step * k / n),
             cy + r * math.sin(phase + 2 * math.pi * step * k / n), 0.0) for k in range(n)]


def rect(x0, y0, x1, y1, ccw=True):
    pts = [(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)]
    return pts if ccw else pts[::-1]


CONVEX = [[(10.3, 5.2, 0), (40.1, 4.7, 0), (55.6, 20.3, 0), (45.2, 40.9, 0), (12.7, 43.1, 0), (4.4, 25.5, 0)]]
CONCAVE = [[(5.3, 5.1, 0), (58.2, 6.3, 0), (57.7, 18.4, 0), (22.6, 19.1, 0), (21.9, 42.6, 0), (6.1, 41.8, 0)]]
ARROW = [[(4.2, 24.1, 0), (30.3, 3.3, 0), (30.7, 15.2, 0), (59.1, 15.9, 0), (58.6, 32.2, 0),
          (30.9, 32.7, 0), (31.3, 44.8, 0)]]
STAR = [star(32.2, 24.1, 21.7)]
STAR7 = [star(32.2, 24.1, 22.3, n=7, step=3)]
HOLE_CW = [rect(4.3, 3.7, 59.6, 44.2), rect(18.1, 14.6, 44.9, 33.3, ccw=False)]
HOLE_CCW = [rect(4.3, 3.7, 59.6, 44.2), rect(18.1, 14.6, 44.9, 33.3)]
# shadowfun-like: the union of overlapping silhouettes, one contour each.
UNION = [rect(5.2, 6.1, 30.4, 30.3), rect(20.6, 15.2, 50.3, 40.7),
         [(35.1, 3.2, 0), (60.3, 10.6, 0), (44.4, 30.1, 0)], rect(8.4, 33.2, 24.6, 45.1),
         star(50.2, 36.1, 9.3)]
DINO_BODY = [[(x * 2.9 + 4.1, y * 2.6 + 2.3, 0.0) for x, y in [
    (0, 3), (1, 1), (5, 1), (8, 4), (10, 4), (11, 5), (11, 11.5), (13, 12), (13, 13), (10, 13.5),
    (13, 14), (13, 15), (11, 16), (8, 16), (7, 15), (7, 13), (8, 12), (7, 11), (6, 6), (4, 3),
    (3, 2), (1, 2)]]]

RULES = ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
         "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO"]


def glu_modules():
    import glemu
    from OpenGL import GLU
    return GLU, glemu


class Run:
    """One tessellation: primitives [(type, [xyz, ...])], edge flags per vertex, errors."""

    def __init__(self, glu, contours, rule="GLU_TESS_WINDING_ODD", boundary=False, normal=None,
                 edge_flags=False, combine=True):
        self.prims, self.flags, self.errors, self.combines = [], [], [], 0
        tess = glu.gluNewTess()
        cur_flag = [None]

        def begin(ty):
            self.prims.append((ty, []))

        def vertex(d):
            self.prims[-1][1].append(tuple(float(c) for c in d))
            self.flags.append(cur_flag[0])

        def comb(c, d, w):
            self.combines += 1
            return (float(c[0]), float(c[1]), float(c[2]))

        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, begin)
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, vertex)
        glu.gluTessCallback(tess, glu.GLU_TESS_END, lambda: None)
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda e: self.errors.append(int(e)))
        if combine:
            glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, comb)
        if edge_flags:
            glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, lambda f: cur_flag.__setitem__(0, bool(f)))
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
        glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1 if boundary else 0)
        if normal is not None:
            glu.gluTessNormal(tess, *normal)
        glu.gluTessBeginPolygon(tess, None)
        for c in contours:
            glu.gluTessBeginContour(tess)
            for p in c:
                glu.gluTessVertex(tess, p, tuple(float(x) for x in p))
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
        glu.gluDeleteTess(tess)

    def triangles(self):
        out = []
        for ty, vs in self.prims:
            if ty == GL_TRIANGLES:
                out += [vs[k:k + 3] for k in range(0, len(vs) - 2, 3)]
            elif ty == GL_TRIANGLE_FAN:
                out += [[vs[0], vs[k], vs[k + 1]] for k in range(1, len(vs) - 1)]
            elif ty == GL_TRIANGLE_STRIP:
                out += [[vs[k], vs[k + 1], vs[k + 2]] if k % 2 == 0 else [vs[k + 1], vs[k], vs[k + 2]]
                        for k in range(len(vs) - 2)]
            else:
                raise AssertionError(f"unexpected primitive {ty} in a filled tessellation")
        return np.array(out, np.float64).reshape(-1, 3, 3)

    def loops(self):
        """Boundary loops as (points (n, 3), orientation sign)."""
        out = []
        for ty, vs in self.prims:
            assert ty == GL_LINE_LOOP
            p = np.array(vs)
            area = np.sum(p[:, 0] * np.roll(p[:, 1], -1) - p[:, 1] * np.roll(p[:, 0], -1))
            out.append((p, int(np.sign(area))))
        return out


# Crossing vertices agree to libGLU's GLfloat weights (about 1e-6 here): points are the same
# when this close, far below the rasterizer's 1/256-pixel grid.
POINT_TOL = 1e-4


def same_points(a, b):
    if len(a) != len(b):
        return False
    d = np.abs(a[:, None, :] - b[None, :, :]).max(axis=2)
    return bool((d.min(axis=1) < POINT_TOL).all() and (d.min(axis=0) < POINT_TOL).all())


def assert_same_loops(mesa_loops, our_loops):
    assert len(our_loops) == len(mesa_loops), f"{len(our_loops)} loops, Mesa has {len(mesa_loops)}"
    unmatched = list(our_loops)
    for pts, sign in mesa_loops:
        hit = [k for k, (q, s) in enumerate(unmatched) if s == sign and same_points(pts, q)]
        assert hit, f"Mesa's loop of {len(pts)} points (orientation {sign}) has no match: {pts[:, :2].round(3).tolist()}"
        unmatched.pop(hit[0])


def segment_set_matches(a, b):
    """Two sets of segments ((p, q) pairs of 3-vectors, unordered) are the same within POINT_TOL."""
    if len(a) != len(b):
        return False
    left = list(b)
    for p, q in a:
        k = next((k for k, (r, s) in enumerate(left)
                  if (np.abs(p - r).max() < POINT_TOL and np.abs(q - s).max() < POINT_TOL)
                  or (np.abs(p - s).max() < POINT_TOL and np.abs(q - r).max() < POINT_TOL)), None)
        if k is None:
            return False
        left.pop(k)
    return True


def draw_scene(tris, modelview=None):
    def scene(gl):
        gl.glClearStencil(0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        ortho_window(gl, W, H)
        if modelview is not None:
            modelview(gl)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for t in tris:
            for v in t:
                gl.glVertex3d(*v)
        gl.glEnd()
    return scene


def assert_same_coverage(mesa_tris, our_tris, modelview=None, empty=False, min_pixels=50):
    ref = run_mesa(draw_scene(mesa_tris, modelview), width=W, height=H).stencil
    ours_on_mesa = run_mesa(draw_scene(our_tris, modelview), width=W, height=H).stencil
    ours_on_glemu = run_glemu(draw_scene(our_tris, modelview), width=W, height=H).stencil
    if empty:
        assert ref.max() == 0 and ours_on_mesa.max() == 0
        return
    assert ref.max() == 1 and (ref == 1).sum() >= min_pixels, "scene is trivial or Mesa's tessellation overlaps"
    assert ours_on_mesa.max() <= 1, f"our triangles overlap at {np.argwhere(ours_on_mesa > 1)[:5].tolist()}"
    bad = np.argwhere(ref != ours_on_mesa)
    assert bad.size == 0, f"coverage differs at {len(bad)} pixels (row, col): {bad[:8].tolist()}"
    bad = np.argwhere(ref != ours_on_glemu)
    assert bad.size == 0, f"glemu's raster of our triangles differs at {len(bad)} pixels: {bad[:8].tolist()}"


def signed_areas(tris):
    a, b, c = tris[:, 0, :2], tris[:, 1, :2], tris[:, 2, :2]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


CW_CONCAVE = [CONCAVE[0][::-1]]
CW_UNION = [c[::-1] for c in UNION]

CASES = {"cw_concave": CW_CONCAVE, "cw_union": CW_UNION, "convex": CONVEX, "concave": CONCAVE, "arrow": ARROW, "star": STAR, "star7": STAR7,
         "hole_cw": HOLE_CW, "hole_ccw": HOLE_CCW, "union": UNION, "dino_body": DINO_BODY}


@requires_mesa
@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("case", list(CASES))
def test_filled_coverage_matches_mesa(case, rule):
    GLU, glemu = glu_modules()
    mesa = Run(GLU, CASES[case], rule)
    ours = Run(glemu, CASES[case], rule)
    assert mesa.errors == ours.errors == []
    mt, ot = mesa.triangles(), ours.triangles()
    if len(mt) == 0:
        assert len(ot) == 0
        return
    # Counter-clockwise about the computed normal, as Mesa's (the normal is +z here unless
    # the contours wind clockwise in total).
    sign = np.sign(sum(signed_areas(np.array([[c[0], c[k], c[k + 1]] for k in range(1, len(c) - 1)], float)).sum()
                       for c in CASES[case]))
    assert (signed_areas(mt) * sign > 0).all() and (signed_areas(ot) * sign > 0).all()
    # Same total area (the region, whatever the triangulation; crossing vertices carry libGLU's
    # GLfloat weights, so they agree to float32 precision).
    assert abs(signed_areas(mt).sum() - signed_areas(ot).sum()) < 1e-6 * abs(signed_areas(mt).sum())
    assert_same_coverage(mt, ot)


@requires_mesa
@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO",
                                  "GLU_TESS_WINDING_ABS_GEQ_TWO"])
@pytest.mark.parametrize("case", ["star", "star7", "hole_cw", "hole_ccw", "union", "concave"])
def test_boundary_only_matches_mesa(case, rule):
    GLU, glemu = glu_modules()
    mesa = Run(GLU, CASES[case], rule, boundary=True)
    ours = Run(glemu, CASES[case], rule, boundary=True)
    assert mesa.errors == ours.errors == []
    assert_same_loops(mesa.loops(), ours.loops())


@requires_mesa
@pytest.mark.parametrize("case", ["concave", "star", "hole_cw", "union"])
def test_edge_flags_match_mesa(case):
    GLU, glemu = glu_modules()
    runs = [Run(m, CASES[case], "GLU_TESS_WINDING_NONZERO", edge_flags=True) for m in glu_modules()]
    segs = []
    for r in runs:
        assert [ty for ty, _ in r.prims] == [GL_TRIANGLES] * len(r.prims)
        tris = r.triangles()
        flags = np.array(r.flags).reshape(-1, 3)
        s = []
        for t, f in zip(tris, flags):
            for k in range(3):
                if f[k]:
                    s.append((t[k], t[(k + 1) % 3]))
        segs.append(s)
    assert len(segs[0]) >= 4 and segment_set_matches(segs[0], segs[1])
    assert_same_coverage(runs[0].triangles(), runs[1].triangles())


@requires_mesa
@pytest.mark.parametrize("normal", [(0, 0, 1), (0, 0, -1)])
@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_POSITIVE", "GLU_TESS_WINDING_NEGATIVE"])
def test_given_normal_matches_mesa(normal, rule):
    GLU, glemu = glu_modules()
    mesa = Run(GLU, UNION, rule, normal=normal)
    ours = Run(glemu, UNION, rule, normal=normal)
    mt, ot = mesa.triangles(), ours.triangles()
    assert len(mt) == len(ot) == 0 or (len(mt) and len(ot))
    if len(mt):
        sign = normal[2]
        assert (signed_areas(mt) * sign > 0).all() and (signed_areas(ot) * sign > 0).all()
        assert_same_coverage(mt, ot)


@requires_mesa
def test_polygon_in_yz_plane_matches_mesa():
    """The normal along x: the tessellation is projected on (y, z), drawn rotated into view."""
    GLU, glemu = glu_modules()
    contours = [[(0.0, x - 32.0, y - 24.0) for x, y, _ in c] for c in STAR]

    def view(gl):
        gl.glTranslatef(32.0, 24.0, 0.0)
        gl.glRotatef(-90.0, 0.0, 1.0, 0.0)
        gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    for rule in ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO"):
        mesa = Run(GLU, contours, rule)
        ours = Run(glemu, contours, rule)
        assert_same_coverage(mesa.triangles(), ours.triangles(), modelview=view)


@requires_mesa
def test_missing_combine_callback_matches_mesa():
    """A crossing without COMBINE: GLU_TESS_NEED_COMBINE_CALLBACK once, and nothing drawn."""
    GLU, glemu = glu_modules()
    mesa = Run(GLU, STAR, combine=False)
    ours = Run(glemu, STAR, combine=False)
    assert mesa.errors == ours.errors == [GLU.GLU_TESS_NEED_COMBINE_CALLBACK]
    assert ours.prims == mesa.prims == []


# Degenerate input: repeated vertices, collinear runs, shared edges, T-junctions, spikes.
SHARED_EDGE = [rect(6.3, 6.2, 30.1, 40.4), rect(30.1, 12.7, 55.9, 30.8)]
T_JUNCTION = [rect(6.3, 6.2, 30.1, 40.4), [(30.1, 20.2, 0), (50.5, 20.2, 0), (40.3, 35.3, 0), (30.1, 30.0, 0)]]
REPEATS = [[(5.1, 5.3, 0), (5.1, 5.3, 0), (40.2, 6.1, 0), (50.7, 6.3, 0), (58.2, 6.5, 0), (58.2, 6.5, 0),
            (50.1, 40.2, 0), (30.3, 40.2, 0), (10.7, 40.2, 0), (30.3, 40.2, 0), (20.1, 30.4, 0)]]
SPIKE = [[(5.1, 5.3, 0), (50.2, 5.3, 0), (50.2, 30.1, 0), (58.6, 44.7, 0), (50.2, 30.1, 0), (5.1, 30.1, 0)]]
OVERLAP_EDGES = [rect(6.3, 6.2, 40.1, 40.4), rect(20.2, 6.2, 55.9, 25.5)]
DEGENERATE = {"shared_edge": SHARED_EDGE, "t_junction": T_JUNCTION, "repeats": REPEATS,
              "spike": SPIKE, "overlap_edges": OVERLAP_EDGES}


@requires_mesa
@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO",
                                  "GLU_TESS_WINDING_ABS_GEQ_TWO"])
@pytest.mark.parametrize("case", list(DEGENERATE))
def test_degenerate_input_matches_mesa(case, rule):
    GLU, glemu = glu_modules()
    mesa = Run(GLU, DEGENERATE[case], rule)
    ours = Run(glemu, DEGENERATE[case], rule)
    assert mesa.errors == ours.errors == []
    mt, ot = mesa.triangles(), ours.triangles()
    assert (len(mt) == 0) == (len(ot) == 0)
    if len(mt):
        assert (signed_areas(ot) > 0).all()
        assert_same_coverage(mt, ot)
    mesa = Run(GLU, DEGENERATE[case], rule, boundary=True)
    ours = Run(glemu, DEGENERATE[case], rule, boundary=True)
    assert_same_loops(mesa.loops(), ours.loops())


@requires_mesa
@pytest.mark.parametrize("contours", [[], [[]], [[(1, 1, 0)]], [[(1, 1, 0), (5, 5, 0)]],
                                      [[(1, 1, 0), (5, 5, 0), (9, 9, 0)]],
                                      [[(1, 1, 0), (9, 1, 0), (9, 9, 0)], [(1, 1, 0), (9, 9, 0), (9, 1, 0)]]])
def test_empty_results_match_mesa(contours):
    """Nothing to draw (no contour, fewer than three vertices, zero area, cancelling contours)."""
    GLU, glemu = glu_modules()
    mesa = Run(GLU, contours, "GLU_TESS_WINDING_NONZERO")
    ours = Run(glemu, contours, "GLU_TESS_WINDING_NONZERO")
    assert ours.prims == mesa.prims == []
    assert ours.errors == mesa.errors == []


def dino_calls(glu, pieces):
    """The GLU 1.1 calls of dinoshade.c's extrudeSolidFromPolygon (one gluBeginPolygon per piece),
    then one polygon of all pieces through gluNextContour. One Run per polygon."""
    runs = []
    tobj = glu.gluNewTess()
    glu.gluTessCallback(tobj, glu.GLU_BEGIN, lambda ty: runs[-1].prims.append((ty, [])))
    glu.gluTessCallback(tobj, glu.GLU_VERTEX, lambda v: runs[-1].prims[-1][1].append(tuple(float(c) for c in v)))
    glu.gluTessCallback(tobj, glu.GLU_END, lambda: None)
    glu.gluTessCallback(tobj, glu.GLU_TESS_COMBINE, lambda c, d, w: (float(c[0]), float(c[1]), float(c[2])))

    def new_run():
        r = Run.__new__(Run)
        r.prims = []
        runs.append(r)
    for piece in pieces:
        new_run()
        glu.gluBeginPolygon(tobj)
        for x, y in piece:
            v = (x * 2.9 + 4.1, y * 2.6 + 2.3, 0.0)
            glu.gluTessVertex(tobj, v, v)
        glu.gluEndPolygon(tobj)
    new_run()
    glu.gluBeginPolygon(tobj)
    for k, piece in enumerate(pieces):
        if k:
            glu.gluNextContour(tobj, glu.GLU_INTERIOR)
        for x, y in piece:
            v = (x * 2.9 + 4.1, y * 2.6 + 2.3, 0.0)
            glu.gluTessVertex(tobj, v, v)
    glu.gluEndPolygon(tobj)
    glu.gluDeleteTess(tobj)
    return runs


DINO = [
    [(0, 3), (1, 1), (5, 1), (8, 4), (10, 4), (11, 5), (11, 11.5), (13, 12), (13, 13), (10, 13.5), (13, 14),
     (13, 15), (11, 16), (8, 16), (7, 15), (7, 13), (8, 12), (7, 11), (6, 6), (4, 3), (3, 2), (1, 2)],
    [(8, 10), (9, 9), (10, 9), (13, 8), (14, 9), (16, 9), (15, 9.5), (16, 10), (15, 10), (15.5, 11),
     (14.5, 10), (14, 11), (14, 10), (13, 9), (11, 11), (9, 11)],
    [(8, 6), (8, 4), (9, 3), (9, 2), (8, 1), (8, 0.5), (9, 0), (12, 0), (10, 1), (10, 2), (12, 4), (11, 6),
     (10, 7), (9, 7)],
    [(8.75, 15), (9, 14.7), (9.6, 14.7), (10.1, 15), (9.6, 15.25), (9, 15.25)]]


@requires_mesa
def test_glu11_dinosaur_matches_mesa():
    GLU, glemu = glu_modules()
    mesa, ours = dino_calls(GLU, DINO), dino_calls(glemu, DINO)
    assert len(mesa) == len(ours) == len(DINO) + 1
    for m, o in zip(mesa, ours):
        assert len(m.prims) and len(o.prims)
        assert_same_coverage(m.triangles(), o.triangles(), min_pixels=3)  # the eye is small


def error_script(glu):
    """Calls out of order; the ERROR_DATA callback gets the polygon data of the current polygon."""
    errs = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda e: errs.append(("plain", int(e))))
    glu.gluTessVertex(tess, (1.0, 2.0, 0.0), None)            # no polygon, no contour
    glu.gluTessEndPolygon(tess)                                 # ... ends the contour first
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginPolygon(tess, None)                         # polygon still open
    glu.gluTessEndContour(tess)                                 # no contour
    glu.gluTessBeginContour(tess)
    glu.gluTessBeginContour(tess)                               # contour still open
    glu.gluTessEndPolygon(tess)
    # (An integer that names no rule is left out: libGLU falls through into the BOUNDARY_ONLY
    # case and sets boundary-only without an error; the spec says GLU_INVALID_VALUE, which
    # test_gluTess.py checks.)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NONZERO + 0.5)
    glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, 2.0)
    glu.gluTessProperty(tess, 12345, 1.0)
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR_DATA, lambda e, d: errs.append(("data", int(e), d)))
    glu.gluTessBeginPolygon(tess, "poly")
    glu.gluTessVertex(tess, (1.0, 2.0, 0.0), None)
    glu.gluTessEndPolygon(tess)
    props = [glu.gluGetTessProperty(tess, w) for w in
             (glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_BOUNDARY_ONLY, glu.GLU_TESS_TOLERANCE)]
    glu.gluTessBeginPolygon(tess, "left open")
    glu.gluTessBeginContour(tess)
    glu.gluDeleteTess(tess)
    return errs, props


@requires_mesa
def test_error_codes_match_mesa():
    GLU, glemu = glu_modules()
    mesa, ours = error_script(GLU), error_script(glemu)
    assert len(mesa[0]) >= 8
    assert ours == mesa


def callback_script(glu):
    """_DATA callbacks and COMBINE's arguments on two crossing segments (a bow tie)."""
    log = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda ty: log.append(("plain begin",)))
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, lambda ty, d: log.append(("begin", d)))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA, lambda v, d: log.append(("vertex", v[0], d)))
    glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, lambda d: log.append(("end", d)))

    def combine(c, vd, w, d):
        # Which edge libGLU names first depends on its sweep: compare (data, weight) pairs.
        log.append(("combine", tuple(np.round(np.asarray(c, float), 5)),
                    tuple(sorted(zip((x[0] for x in vd), np.round(np.asarray(w, float), 5)))), d))
        return ("new",) + tuple(float(x) for x in c)
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE_DATA, combine)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NONZERO)
    glu.gluTessBeginPolygon(tess, "P")
    glu.gluTessBeginContour(tess)
    for name, p in (("a", (0.0, 0.0, 0.0)), ("b", (10.0, 6.0, 2.0)), ("c", (10.0, 0.0, 4.0)), ("d", (0.0, 8.0, 0.0))):
        glu.gluTessVertex(tess, p, (name,) + p)
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    glu.gluDeleteTess(tess)
    return log


@requires_mesa
def test_combine_and_data_callbacks_match_mesa():
    GLU, glemu = glu_modules()
    mesa, ours = callback_script(GLU), callback_script(glemu)
    comb = [e for e in mesa if e[0] == "combine"]
    assert len(comb) == 1
    assert [e for e in ours if e[0] == "combine"] == comb
    # The same calls apart from how triangles are grouped into primitives.
    key = lambda log: (sorted(e for e in log if e[0] == "vertex"), {e for e in log if e[0] != "vertex"})
    assert key(ours) == key(mesa)


def sphere_silhouette_tris(n_lat=8, n_lon=12, cx=31.7, cy=23.3, r=17.1, tilt=0.4):
    """The projected triangles of a tilted sphere, each made counter-clockwise: what shadowfun.c
    unites (NONZERO) into a silhouette. Many shared edges and vertices."""
    def at(i, j):
        th, ph = math.pi * i / n_lat, 2 * math.pi * j / n_lon
        x, y, z = math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)
        y = y * math.cos(tilt) - z * math.sin(tilt)
        return (round(cx + r * x, 6), round(cy + r * y, 6), 0.0)
    out = []
    for i in range(n_lat):
        for j in range(n_lon):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            for tri in ([a, b, d], [b, c, d]):
                ar = (tri[1][0] - tri[0][0]) * (tri[2][1] - tri[0][1]) - (tri[1][1] - tri[0][1]) * (tri[2][0] - tri[0][0])
                if ar != 0:
                    out.append(tri if ar > 0 else tri[::-1])
    return out


RANDOM_TRIS = [[tuple(p) + (0.0,) for p in np.random.default_rng(k).uniform(4, 60, (3, 2)).round(3)]
               for k in range(15)]


@requires_mesa
@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_ODD"])
@pytest.mark.parametrize("case", ["sphere", "random_tris"])
def test_many_contours_match_mesa(case, rule):
    contours = sphere_silhouette_tris() if case == "sphere" else RANDOM_TRIS
    GLU, glemu = glu_modules()
    mesa, ours = Run(GLU, contours, rule, boundary=True), Run(glemu, contours, rule, boundary=True)
    assert_same_loops(mesa.loops(), ours.loops())
    mesa, ours = Run(GLU, contours, rule), Run(glemu, contours, rule)
    if case == "sphere" and rule == "GLU_TESS_WINDING_ODD":
        assert_same_coverage(mesa.triangles(), ours.triangles(), empty=True)  # every point covered twice
    else:
        assert_same_coverage(mesa.triangles(), ours.triangles())


def random_shapes(n, seed):
    """n overlapping rectangles and triangles, counter-clockwise, inside the window."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        if k % 2:
            x, y = rng.uniform(4, 50), rng.uniform(4, 36)
            w, h = rng.uniform(2, 10, 2)
            out.append(rect(x, y, x + w, y + h))
        else:
            p = rng.uniform((4, 4), (60, 44), (3, 2))
            tri = [(float(a), float(b), 0.0) for a, b in p]
            out.append(tri if signed_areas(np.array([tri]))[0] > 0 else tri[::-1])
    return out


# Inputs large enough for the sweep and the intersection grid to matter (the silhouette of
# a finer sphere, a many-contour union with hundreds of crossings, a star with 41 points).
LARGE = {"sphere_16x24": lambda: sphere_silhouette_tris(16, 24),
         "shapes_80": lambda: random_shapes(80, 7),
         "shapes_150": lambda: random_shapes(150, 11),
         "star41": lambda: [star(32.2, 24.1, 21.7, n=41, step=19)]}


@requires_mesa
@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_ODD",
                                  "GLU_TESS_WINDING_ABS_GEQ_TWO"])
@pytest.mark.parametrize("case", list(LARGE))
def test_large_inputs_match_mesa(case, rule):
    contours = LARGE[case]()
    GLU, glemu = glu_modules()
    mesa, ours = Run(GLU, contours, rule, boundary=True), Run(glemu, contours, rule, boundary=True)
    assert mesa.errors == ours.errors == []
    assert_same_loops(mesa.loops(), ours.loops())
    mesa, ours = Run(GLU, contours, rule), Run(glemu, contours, rule)
    mt, ot = mesa.triangles(), ours.triangles()
    if case.startswith("sphere") and rule != "GLU_TESS_WINDING_NONZERO":
        # The sphere's front and back cover every point twice: ODD draws nothing.
        assert (len(mt) == 0) == (len(ot) == 0)
        if len(mt):
            assert_same_coverage(mt, ot)
        return
    assert (signed_areas(ot) > 0).all()
    assert abs(signed_areas(mt).sum() - signed_areas(ot).sum()) < 1e-5 * abs(signed_areas(mt).sum())
    assert_same_coverage(mt, ot)
