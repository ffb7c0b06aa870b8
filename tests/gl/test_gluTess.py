"""The GLU tessellator (glemu/tess.py), GLU 1.2 and 1.1 forms, checked against the spec's
rules without Mesa: the emitted triangles cover exactly the points whose winding number the
rule selects (counted at sample points: every point is in one triangle or none), counter-
clockwise about the normal; boundary loops wind once around the region; edge flags mark
exactly the region's boundary; errors arrive through the ERROR callback with GLU's codes.
Mesa's libGLU is compared in tests/mesa/test_diff_tess.py.
"""
import math

import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

RULES = {GLU_TESS_WINDING_ODD: lambda w: w % 2 == 1, GLU_TESS_WINDING_NONZERO: lambda w: w != 0,
         GLU_TESS_WINDING_POSITIVE: lambda w: w > 0, GLU_TESS_WINDING_NEGATIVE: lambda w: w < 0,
         GLU_TESS_WINDING_ABS_GEQ_TWO: lambda w: abs(w) >= 2}


def star(cx, cy, r, n=5, step=2, phase=0.3):
    return [(cx + r * math.cos(phase + 2 * math.pi * step * k / n),
             cy + r * math.sin(phase + 2 * math.pi * step * k / n), 0.0) for k in range(n)]


def rect(x0, y0, x1, y1, ccw=True):
    pts = [(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)]
    return pts if ccw else pts[::-1]


CASES = {
    "star": [star(0, 0, 10)],
    "star7": [star(0, 0, 10, n=7, step=3)],
    "hole": [rect(-10, -10, 10, 10), rect(-4, -3, 5, 6, ccw=False)],
    "nested_same_way": [rect(-10, -10, 10, 10), rect(-4, -3, 5, 6)],
    "union": [rect(-10, -10, 2, 3), rect(-3, -5, 9, 8), star(3, 3, 6), [(-8, 4, 0), (0, -9, 0), (7, 9, 0)]],
    "cw_concave": [[(0, 0, 0), (0, 10, 0), (10, 10, 0), (10, 5, 0), (4, 5, 0), (4, 0, 0)]],
}


def tessellate(contours, rule=GLU_TESS_WINDING_ODD, boundary=False, normal=None, edge_flag=False):
    prims, flags, errors = [], [], []
    cur = [None]
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_BEGIN, lambda ty: prims.append((ty, [])))
    gluTessCallback(t, GLU_TESS_VERTEX, lambda d: (prims[-1][1].append(d), flags.append(cur[0])))
    gluTessCallback(t, GLU_TESS_END, lambda: None)
    gluTessCallback(t, GLU_TESS_ERROR, errors.append)
    gluTessCallback(t, GLU_TESS_COMBINE, lambda c, d, w: tuple(float(x) for x in c))
    if edge_flag:
        gluTessCallback(t, GLU_TESS_EDGE_FLAG, lambda f: cur.__setitem__(0, f))
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule)
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, boundary)
    if normal:
        gluTessNormal(t, *normal)
    gluTessBeginPolygon(t, None)
    for c in contours:
        gluTessBeginContour(t)
        for p in c:
            gluTessVertex(t, p, p)
        gluTessEndContour(t)
    gluTessEndPolygon(t)
    gluDeleteTess(t)
    return prims, flags, errors


def winding(contours, pts):
    """Winding numbers of closed contours about points (the spec's definition, by angles)."""
    w = np.zeros(len(pts))
    for c in contours:
        p = np.array(c, float)[:, :2]
        a = np.arctan2(p[None, :, 1] - pts[:, None, 1], p[None, :, 0] - pts[:, None, 0])
        d = np.diff(np.concatenate([a, a[:, :1]], axis=1), axis=1)
        w += ((d + np.pi) % (2 * np.pi) - np.pi).sum(axis=1) / (2 * np.pi)
    return np.rint(w).astype(int)


def samples(contours, n=4000, seed=0):
    """Random points in the bounding box, away from every contour edge (1e-6)."""
    allp = np.array([p for c in contours for p in c], float)[:, :2]
    rng = np.random.default_rng(seed)
    pts = rng.uniform(allp.min(axis=0) - 1, allp.max(axis=0) + 1, (n, 2))
    far = np.ones(n, bool)
    for c in contours:
        a = np.array(c, float)[:, :2]
        b = np.roll(a, -1, axis=0)
        d = b - a
        t = np.clip(((pts[:, None] - a[None]) * d[None]).sum(-1) / (d * d).sum(-1)[None], 0, 1)
        dist = np.linalg.norm(pts[:, None] - (a[None] + t[..., None] * d[None]), axis=-1)
        far &= dist.min(axis=1) > 1e-6
    return pts[far]


def triangles_of(prims):
    out = []
    for ty, vs in prims:
        assert ty == GL_TRIANGLES
        out += [vs[k:k + 3] for k in range(0, len(vs), 3)]
    return np.array(out, float).reshape(-1, 3, 3)


def cover_count(tris, pts):
    """How many triangles contain each point (triangles taken counter-clockwise)."""
    a, b, c = (tris[:, k, None, :2] for k in range(3))
    p = pts[None]

    def side(u, v):
        return (v[..., 0] - u[..., 0]) * (p[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (p[..., 0] - u[..., 0])
    return ((side(a, b) > 0) & (side(b, c) > 0) & (side(c, a) > 0)).sum(axis=0)


def areas(tris):
    a, b, c = tris[:, 0, :2], tris[:, 1, :2], tris[:, 2, :2]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])


@pytest.mark.parametrize("rule", list(RULES))
@pytest.mark.parametrize("case", list(CASES))
def test_triangles_cover_exactly_the_selected_region(case, rule):
    contours = CASES[case]
    prims, _, errors = tessellate(contours, rule)
    assert errors == []
    tris = triangles_of(prims)
    pts = samples(contours)
    w = winding(contours, pts)
    # The normal is computed: its sign makes the contours' total signed area positive (the
    # spec's rule), so a clockwise (in x, y) input has the normal -z, winds +1 about it, and
    # gets triangles counter-clockwise about -z: clockwise in x, y.
    sign = 1
    if sum(areas(np.array([[c[0], c[k], c[k + 1]] for k in range(1, len(c) - 1)], float)).sum()
           for c in contours) < 0:
        w, sign = -w, -1
    want = np.array([RULES[rule](x) for x in w], int)
    if len(tris):
        assert (areas(tris) * sign > 0).all()
        if sign < 0:
            tris = tris[:, ::-1]
    got = cover_count(tris, pts) if len(tris) else np.zeros(len(pts), int)
    assert (got == want).all(), f"{int((got != want).sum())} of {len(pts)} sample points wrong"


def random_polygons(seed, n_contours=4):
    """Self-intersecting contours on a coarse grid (coordinates with 0-2 decimals): collinear
    edges, repeated and nearly collinear crossing points, vertical runs."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n_contours):
        pts = rng.uniform(-10, 10, (int(rng.integers(3, 25)), 2)).round(int(rng.integers(0, 3)))
        out.append([(float(x), float(y), 0.0) for x, y in pts])
    return out


def random_shapes(n, seed):
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        x, y = rng.uniform(-10, 8, 2)
        w, h = rng.uniform(0.5, 4, 2)
        out.append(rect(x, y, x + w, y + h) if k % 2 else
                   [(float(a), float(b), 0.0) for a, b in rng.uniform(-10, 10, (3, 2))])
    return out


LARGE = {
    "star37": [star(0, 0, 10, n=37, step=18)],
    "shapes60": random_shapes(60, 3),
    **{f"grid_polygons_{k}": random_polygons(k) for k in (5, 6, 10, 22)},
}


@pytest.mark.parametrize("rule", list(RULES))
@pytest.mark.parametrize("case", list(LARGE))
def test_large_and_degenerate_inputs_cover_exactly_the_selected_region(case, rule):
    """Many crossings; crossing points that round next to a line (the sweep's hard cases)."""
    contours = LARGE[case]
    prims, _, errors = tessellate(contours, rule)
    assert errors == []
    tris = triangles_of(prims)
    pts = samples(contours, n=3000)
    w = winding(contours, pts)
    sign = 1
    if sum(areas(np.array([[c[0], c[k], c[k + 1]] for k in range(1, len(c) - 1)], float)).sum()
           for c in contours) < 0:
        w, sign = -w, -1
    want = np.array([RULES[rule](x) for x in w], int)
    if len(tris):
        assert (areas(tris) * sign > 0).all()
        if sign < 0:
            tris = tris[:, ::-1]
    got = cover_count(tris, pts) if len(tris) else np.zeros(len(pts), int)
    assert (got == want).all(), f"{int((got != want).sum())} of {len(pts)} sample points wrong"


def test_given_normal_sets_orientation_and_sign():
    """With the normal -z, a counter-clockwise (in x, y) contour winds -1: POSITIVE draws nothing,
    NEGATIVE draws it with clockwise (in x, y) triangles."""
    sq = [rect(0, 0, 4, 3)]
    assert tessellate(sq, GLU_TESS_WINDING_POSITIVE, normal=(0, 0, -1))[0] == []
    tris = triangles_of(tessellate(sq, GLU_TESS_WINDING_NEGATIVE, normal=(0, 0, -1))[0])
    assert len(tris) == 2 and (areas(tris) < 0).all() and abs(areas(tris).sum() + 24) < 1e-12
    tris = triangles_of(tessellate(sq, GLU_TESS_WINDING_POSITIVE, normal=(0, 0, 1))[0])
    assert (areas(tris) > 0).all() and abs(areas(tris).sum() - 24) < 1e-12


def test_polygon_off_the_xy_plane():
    """A square in the plane x = 2: triangles cover it and face along the computed normal."""
    sq = [[(2.0, 0.0, 0.0), (2.0, 5.0, 0.0), (2.0, 5.0, 3.0), (2.0, 0.0, 3.0)]]
    tris = triangles_of(tessellate(sq)[0])
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    assert len(tris) == 2 and (n[:, 0] > 0).all() and abs(n[:, 0].sum() - 30) < 1e-12


@pytest.mark.parametrize("rule", [GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_ABS_GEQ_TWO])
@pytest.mark.parametrize("case", ["star", "hole", "union", "nested_same_way"])
def test_boundary_loops_wind_once_around_the_region(case, rule):
    contours = CASES[case]
    prims, _, _ = tessellate(contours, rule, boundary=True)
    assert all(ty == GL_LINE_LOOP for ty, _ in prims)
    loops = [[tuple(v) for v in vs] for _, vs in prims]
    pts = samples(contours + loops, seed=1)
    w = winding(contours, pts)
    want = np.array([RULES[rule](x) for x in w], int)
    assert want.any() == bool(prims)
    assert (winding(loops, pts) == want).all()


@pytest.mark.parametrize("case", ["star", "hole", "union"])
def test_edge_flags_mark_the_boundary(case):
    prims, flags, _ = tessellate(CASES[case], GLU_TESS_WINDING_NONZERO, edge_flag=True)
    assert all(ty == GL_TRIANGLES for ty, _ in prims)
    tris = [tuple(map(tuple, t)) for t in triangles_of(prims)]
    f = np.array(flags).reshape(-1, 3)
    directed = {(t[k], t[(k + 1) % 3]) for t in tris for k in range(3)}
    for t, fl in zip(tris, f):
        for k in range(3):
            inner = (t[(k + 1) % 3], t[k]) in directed
            assert bool(fl[k]) == (not inner)
    assert f.any() and not f.all()


def test_edge_flag_called_only_on_change():
    calls = []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, calls.append)
    gluTessCallback(t, GLU_TESS_VERTEX, lambda d: None)
    gluBeginPolygon(t)
    for p in rect(0, 0, 1, 1):
        gluTessVertex(t, p, p)
    gluEndPolygon(t)
    assert calls and all(a != b for a, b in zip(calls, calls[1:]))


def test_glu11_polygon_with_hole_and_callbacks():
    """gluBeginPolygon / gluNextContour / gluEndPolygon with the GLU 1.1 callback names."""
    prims = []
    t = gluNewTess()
    gluTessCallback(t, GLU_BEGIN, lambda ty: prims.append((ty, [])))
    gluTessCallback(t, GLU_VERTEX, lambda v: prims[-1][1].append(v))
    gluTessCallback(t, GLU_END, lambda: prims.append("end"))
    gluBeginPolygon(t)
    for p in rect(0, 0, 10, 10):
        gluTessVertex(t, p, p)
    gluNextContour(t, GLU_INTERIOR)
    for p in rect(3, 3, 6, 6):
        gluTessVertex(t, p, p)
    gluEndPolygon(t)
    gluDeleteTess(t)
    assert prims[-1] == "end"
    tris = triangles_of(prims[:-1])
    assert abs(areas(tris).sum() / 2 - 91) < 1e-9
    pts = np.array([[4.5, 4.7], [1.3, 2.1], [8.2, 5.3]])
    assert cover_count(tris, pts).tolist() == [0, 1, 1]


def test_data_callbacks_take_precedence_and_get_polygon_data():
    log = []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_BEGIN, lambda ty: log.append("plain"))
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, lambda ty, d: log.append(("begin", ty, d)))
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, lambda v, d: log.append(("v", v, d)))
    gluTessCallback(t, GLU_TESS_END_DATA, lambda d: log.append(("end", d)))
    gluTessBeginPolygon(t, "poly")
    gluTessBeginContour(t)
    for k, p in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        gluTessVertex(t, p, k)
    gluTessEndContour(t)
    gluTessEndPolygon(t)
    assert "plain" not in log
    assert log[0] == ("begin", GL_TRIANGLES, "poly") and log[-1] == ("end", "poly")
    assert sorted(e[1] for e in log[1:-1]) == [0, 1, 2] and all(e[2] == "poly" for e in log[1:-1])
    # Clearing the _DATA form brings the plain one back.
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, None)
    log.clear()
    gluTessBeginPolygon(t, None)
    gluTessBeginContour(t)
    for k, p in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        gluTessVertex(t, p, k)
    gluTessEndContour(t)
    gluTessEndPolygon(t)
    assert log[0] == "plain"


def test_combine_gets_the_four_vertices_and_weights():
    calls, seen = [], []
    t = gluNewTess()

    def combine(coords, data, weights):
        calls.append((np.array(coords), list(data), np.array(weights)))
        return "X"
    gluTessCallback(t, GLU_TESS_COMBINE, combine)
    gluTessCallback(t, GLU_TESS_VERTEX, seen.append)
    pts = {"a": (0.0, 0.0, 0.0), "b": (10.0, 6.0, 2.0), "c": (10.0, 0.0, 4.0), "d": (0.0, 8.0, 0.0)}
    gluBeginPolygon(t)
    for name, p in pts.items():
        gluTessVertex(t, p, name)
    gluEndPolygon(t)
    assert len(calls) == 1
    coords, data, w = calls[0]
    assert sorted(data) == ["a", "b", "c", "d"] and abs(w.sum() - 1) < 1e-6 and w.dtype == np.float32
    # The new vertex lies where a-b crosses c-d, and its coords are the weighted sum.
    assert np.allclose(coords[:2], [40 / 7, 24 / 7], atol=1e-5)
    assert np.allclose(coords, sum(wk * np.array(pts[dk]) for wk, dk in zip(w, data)), atol=1e-12)
    assert seen.count("X") == 2 and len(seen) == 6


def test_coincident_vertices_are_merged_through_combine():
    calls = []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_COMBINE, lambda c, d, w: calls.append((d, list(w))) or "merged")
    out = []
    gluTessCallback(t, GLU_TESS_VERTEX, out.append)
    gluBeginPolygon(t)
    for name, p in [("a", (0, 0, 0)), ("b", (4, 0, 0)), ("b2", (4, 0, 0)), ("c", (4, 4, 0))]:
        gluTessVertex(t, p, name)
    gluEndPolygon(t)
    assert calls == [(["b", "b2", None, None], [0.5, 0.5, 0.0, 0.0])]
    assert sorted(out) == ["a", "c", "merged"]


def test_missing_combine_callback_is_an_error_and_draws_nothing():
    errs, drawn = [], []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_ERROR, errs.append)
    gluTessCallback(t, GLU_TESS_BEGIN, drawn.append)
    gluBeginPolygon(t)
    for p in star(0, 0, 10):
        gluTessVertex(t, p, p)
    gluEndPolygon(t)
    assert errs == [GLU_TESS_NEED_COMBINE_CALLBACK] and drawn == []


def test_state_errors_supply_the_missing_calls():
    errs, verts = [], []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_ERROR, errs.append)
    gluTessCallback(t, GLU_TESS_VERTEX, verts.append)
    gluTessVertex(t, (0, 0, 0), 0)          # begins the polygon and contour itself
    gluTessVertex(t, (1, 0, 0), 1)
    gluTessVertex(t, (0, 1, 0), 2)
    gluTessEndPolygon(t)                    # ends the contour itself, then tessellates
    assert errs == [GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR,
                    GLU_TESS_MISSING_END_CONTOUR]
    assert sorted(verts) == [0, 1, 2]
    errs.clear()
    gluTessBeginPolygon(t, None)
    gluTessBeginPolygon(t, None)            # the open polygon is dropped
    assert errs == [GLU_TESS_MISSING_END_POLYGON]
    errs.clear()
    gluTessBeginContour(t)
    gluTessBeginContour(t)
    assert errs == [GLU_TESS_MISSING_END_CONTOUR]
    errs.clear()
    gluDeleteTess(t)
    assert errs == [GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON]


def test_properties_and_their_errors():
    errs = []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_ERROR, errs.append)
    assert gluGetTessProperty(t, GLU_TESS_WINDING_RULE) == GLU_TESS_WINDING_ODD
    assert gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY) == 0.0
    assert gluGetTessProperty(t, GLU_TESS_TOLERANCE) == 0.0
    for rule in RULES:
        gluTessProperty(t, GLU_TESS_WINDING_RULE, rule)
        assert gluGetTessProperty(t, GLU_TESS_WINDING_RULE) == rule
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 1)
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25)
    assert errs == []
    assert gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY) == 1.0
    assert gluGetTessProperty(t, GLU_TESS_TOLERANCE) == 0.25
    # The spec: a value that names no winding rule is GLU_INVALID_VALUE and changes nothing.
    # (libGLU falls through into the BOUNDARY_ONLY case there and sets boundary-only instead.)
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0)
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 5)
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD + 0.5)
    gluTessProperty(t, GLU_TESS_TOLERANCE, 1.5)
    gluTessProperty(t, GLU_TESS_TOLERANCE, -0.5)
    assert errs == [GLU_INVALID_VALUE] * 4
    assert gluGetTessProperty(t, GLU_TESS_WINDING_RULE) == GLU_TESS_WINDING_ABS_GEQ_TWO
    assert gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY) == 0.0
    errs.clear()
    gluTessProperty(t, 12345, 1.0)
    assert gluGetTessProperty(t, 12345) == 0.0
    gluTessCallback(t, 12345, lambda: None)
    assert errs == [GLU_INVALID_ENUM] * 3


def test_coordinates_too_large_are_clamped_and_reported():
    errs = []
    t = gluNewTess()
    gluTessCallback(t, GLU_TESS_ERROR, errs.append)
    gluBeginPolygon(t)
    gluTessVertex(t, (1e200, 0, 0), 0)
    gluEndPolygon(t)
    assert errs == [GLU_TESS_COORD_TOO_LARGE]


@pytest.mark.parametrize("contours", [[], [[]], [[(1, 1, 0)]], [[(1, 1, 0), (5, 5, 0)]],
                                      [[(1, 1, 0), (5, 5, 0), (9, 9, 0)]],
                                      [rect(0, 0, 1, 1), rect(0, 0, 1, 1, ccw=False)]])
def test_degenerate_input_draws_nothing(contours):
    prims, _, errors = tessellate(contours, GLU_TESS_WINDING_NONZERO)
    assert prims == [] and errors == []


def test_enum_values_are_pyopengls():
    GLU = pytest.importorskip("OpenGL.GLU")
    names = [n for n in dir(glemu.tess) if n.startswith("GLU_")]
    assert len(names) > 40
    for n in names:
        assert getattr(glemu.tess, n) == getattr(GLU, n), n
