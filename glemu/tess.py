"""The GLU tessellator: GLU 1.2 (gluTessBeginPolygon ...) and the GLU 1.1 calls on top of it.

Callbacks follow PyOpenGL's conventions: Python callables; the vertex callback gets the
data object given to gluTessVertex (or returned by the combine callback); combine gets
(coords, vertex_data[4], weights[4][, polygon_data]) and returns the new vertex's data;
the _DATA forms get the polygon data of gluTessBeginPolygon as their last argument and
take precedence over the plain forms, as in libGLU.

The polygon work (the numeric kernels are in glemu/tess_sweep.py, compiled by Numba):
1. project the contours on the plane of the normal, as libGLU does (drop the normal's
   largest axis; with a computed normal, flip t so the total signed area is positive);
2. merge exactly coincident vertices (libGLU merges only exact duplicates too), split every
   edge at the vertices lying on it and at every proper crossing (COMBINE creates each
   crossing vertex, with libGLU's weights), and sum the directed edge counts per segment.
   Candidate pairs come from a uniform grid, so the work follows the crossings. A rounded
   crossing vertex can leave pieces that cross again; those are split too, until no two
   segments cross;
3. sweep the segments in libGLU's order (s, then t) for the winding number on both sides
   of each; the rule keeps one side only of the boundary segments, which are directed with
   the region on their left. With GLU_TESS_BOUNDARY_ONLY they are traced into loops
   (GL_LINE_LOOP: outer loops counter-clockwise about the normal, holes clockwise);
4. otherwise two more sweeps cut the region into monotone pieces and triangulate them
   (de Berg et al.), emitted as GL_TRIANGLES counter-clockwise about the normal, with edge
   flags marking the boundary segments when an EDGE_FLAG callback is set. Only the
   region's boundary vertices are used (libGLU also keeps edges inside the region), and
   triangles thinner than float32 precision are left out.
The work is about O(n log n + crossings) for the outlines and silhouettes of the classic
programs (benchmarks/bench_tess.py compares it with libGLU).
"""
import math

import numpy as np

from .tess_sweep import monotone_diagonals, segment_hits, sweep_windings, triangulate_monotone

GL_LINE_LOOP = 0x0002
GL_TRIANGLES = 0x0004

# Values as in glu.h (checked against PyOpenGL's OpenGL.GLU).
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902

GLU_TESS_BEGIN = 100100
GLU_TESS_VERTEX = 100101
GLU_TESS_END = 100102
GLU_TESS_ERROR = 100103
GLU_TESS_EDGE_FLAG = 100104
GLU_TESS_COMBINE = 100105
GLU_TESS_BEGIN_DATA = 100106
GLU_TESS_VERTEX_DATA = 100107
GLU_TESS_END_DATA = 100108
GLU_TESS_ERROR_DATA = 100109
GLU_TESS_EDGE_FLAG_DATA = 100110
GLU_TESS_COMBINE_DATA = 100111
# GLU 1.1 names of the same callbacks.
GLU_BEGIN = GLU_TESS_BEGIN
GLU_VERTEX = GLU_TESS_VERTEX
GLU_END = GLU_TESS_END
GLU_ERROR = GLU_TESS_ERROR
GLU_EDGE_FLAG = GLU_TESS_EDGE_FLAG
# GLU 1.1 contour types (gluNextContour): accepted and ignored, as libGLU does.
GLU_CW = 100120
GLU_CCW = 100121
GLU_INTERIOR = 100122
GLU_EXTERIOR = 100123
GLU_UNKNOWN = 100124

GLU_TESS_WINDING_RULE = 100140
GLU_TESS_BOUNDARY_ONLY = 100141
GLU_TESS_TOLERANCE = 100142
GLU_TESS_WINDING_ODD = 100130
GLU_TESS_WINDING_NONZERO = 100131
GLU_TESS_WINDING_POSITIVE = 100132
GLU_TESS_WINDING_NEGATIVE = 100133
GLU_TESS_WINDING_ABS_GEQ_TWO = 100134

GLU_TESS_ERROR1 = 100151
GLU_TESS_ERROR2 = 100152
GLU_TESS_ERROR3 = 100153
GLU_TESS_ERROR4 = 100154
GLU_TESS_ERROR5 = 100155
GLU_TESS_ERROR6 = 100156
GLU_TESS_ERROR7 = 100157
GLU_TESS_ERROR8 = 100158
GLU_TESS_MISSING_BEGIN_POLYGON = GLU_TESS_ERROR1
GLU_TESS_MISSING_BEGIN_CONTOUR = GLU_TESS_ERROR2
GLU_TESS_MISSING_END_POLYGON = GLU_TESS_ERROR3
GLU_TESS_MISSING_END_CONTOUR = GLU_TESS_ERROR4
GLU_TESS_COORD_TOO_LARGE = GLU_TESS_ERROR5
GLU_TESS_NEED_COMBINE_CALLBACK = GLU_TESS_ERROR6
GLU_TESS_MAX_COORD = 1.0e150

_WINDING_RULES = {
    GLU_TESS_WINDING_ODD: lambda w: (w & 1) == 1,
    GLU_TESS_WINDING_NONZERO: lambda w: w != 0,
    GLU_TESS_WINDING_POSITIVE: lambda w: w > 0,
    GLU_TESS_WINDING_NEGATIVE: lambda w: w < 0,
    GLU_TESS_WINDING_ABS_GEQ_TWO: lambda w: np.abs(w) >= 2,
}
_CALLBACKS = (GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR, GLU_TESS_EDGE_FLAG,
              GLU_TESS_COMBINE, GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA,
              GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE_DATA)
_DATA_FORM = {GLU_TESS_BEGIN: GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX: GLU_TESS_VERTEX_DATA,
              GLU_TESS_END: GLU_TESS_END_DATA, GLU_TESS_ERROR: GLU_TESS_ERROR_DATA,
              GLU_TESS_EDGE_FLAG: GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE: GLU_TESS_COMBINE_DATA}

# libGLU's states: a call that needs a later state supplies the missing begin calls (reporting
# MISSING_BEGIN_*), one that needs an earlier state the missing end calls (MISSING_END_*).
_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2


class GLUtesselator:
    """One tessellation object (gluNewTess)."""

    def __init__(self):
        self.state = _DORMANT
        self.callbacks = {}
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.polygon_data = None
        self.contours = []
        self._contour_index = []

    # -- callbacks, the _DATA form first (libGLU's CALL_*_OR_*_DATA)
    def _has(self, which):
        return self.callbacks.get(_DATA_FORM[which]) is not None or self.callbacks.get(which) is not None

    def _call(self, which, *args):
        f = self.callbacks.get(_DATA_FORM[which])
        if f is not None:
            return f(*args, self.polygon_data)
        f = self.callbacks.get(which)
        if f is not None:
            return f(*args)
        return None

    def _error(self, code):
        self._call(GLU_TESS_ERROR, code)

    def _require(self, new):
        while self.state != new:
            if self.state < new:
                if self.state == _DORMANT:
                    self._error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    gluTessBeginPolygon(self, None)
                else:
                    self._error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    gluTessBeginContour(self)
            else:
                if self.state == _IN_CONTOUR:
                    self._error(GLU_TESS_MISSING_END_CONTOUR)
                    gluTessEndContour(self)
                else:
                    self._error(GLU_TESS_MISSING_END_POLYGON)
                    self._make_dormant()

    def _make_dormant(self):
        self.contours = []
        self.state = _DORMANT


def gluNewTess():
    return GLUtesselator()


def gluDeleteTess(tess):
    tess._require(_DORMANT)
    tess.callbacks = {}


def gluTessCallback(tess, which, function):
    if which not in _CALLBACKS:
        tess._error(GLU_INVALID_ENUM)
        return
    if function is not None and not callable(function):
        raise TypeError(f"Require a callable callback, got: {function!r}")
    tess.callbacks[which] = function


def gluTessProperty(tess, which, value):
    if which == GLU_TESS_TOLERANCE:
        if 0.0 <= value <= 1.0:
            tess.tolerance = float(value)
            return
    elif which == GLU_TESS_WINDING_RULE:
        rule = int(value)
        if rule == value and rule in _WINDING_RULES:
            tess.winding_rule = rule
            return
    elif which == GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = value != 0
        return
    else:
        tess._error(GLU_INVALID_ENUM)
        return
    tess._error(GLU_INVALID_VALUE)


def gluGetTessProperty(tess, which):
    if which == GLU_TESS_TOLERANCE:
        return float(tess.tolerance)
    if which == GLU_TESS_WINDING_RULE:
        return float(tess.winding_rule)
    if which == GLU_TESS_BOUNDARY_ONLY:
        return 1.0 if tess.boundary_only else 0.0
    tess._error(GLU_INVALID_ENUM)
    return 0.0


def gluTessNormal(tess, x, y, z):
    tess.normal = (float(x), float(y), float(z))


def gluTessBeginPolygon(tess, data=None):
    tess._require(_DORMANT)
    tess.state = _IN_POLYGON
    tess.polygon_data = data
    tess.contours = []


def gluTessBeginContour(tess):
    tess._require(_IN_POLYGON)
    tess.state = _IN_CONTOUR
    tess.contours.append([])


def gluTessVertex(tess, location, data=None):
    tess._require(_IN_CONTOUR)
    try:
        # The common case (a sequence of three numbers) without numpy's per-call cost.
        x, y, z = location
        xyz = (float(x), float(y), float(z))
    except (TypeError, ValueError):
        a = np.asarray(location, np.float64).reshape(-1)
        if a.size != 3:
            raise ValueError(f"Require 3 doubles for array location, got: {location!r}")
        xyz = tuple(float(c) for c in a)
    if max(abs(xyz[0]), abs(xyz[1]), abs(xyz[2])) > GLU_TESS_MAX_COORD:
        xyz = tuple(min(max(c, -GLU_TESS_MAX_COORD), GLU_TESS_MAX_COORD) for c in xyz)
        tess._error(GLU_TESS_COORD_TOO_LARGE)
    tess.contours[-1].append((xyz, data))


def gluTessEndContour(tess):
    tess._require(_IN_CONTOUR)
    tess.state = _IN_POLYGON


def gluTessEndPolygon(tess):
    tess._require(_IN_POLYGON)
    tess.state = _DORMANT
    contours, tess.contours = tess.contours, []
    _tessellate(tess, contours)


# -- GLU 1.1, as libGLU maps it onto 1.2
def gluBeginPolygon(tess):
    gluTessBeginPolygon(tess, None)
    gluTessBeginContour(tess)


def gluNextContour(tess, type):
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess):
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)


# ---------------------------------------------------------------- the polygon work

def _projection(tess, xyz):
    """(s, t) coordinates of the vertices, as libGLU's ComputeNormal/CheckOrientation."""
    n = np.array(tess.normal)
    computed = not n.any()
    if computed:
        n = _compute_normal(xyz)
    i = 0
    if abs(n[1]) > abs(n[0]):
        i = 1
    if abs(n[2]) > abs(n[i]):
        i = 2
    s = xyz[:, (i + 1) % 3].copy()
    t = xyz[:, (i + 2) % 3] * (1.0 if n[i] > 0 else -1.0)
    st = np.stack([s, t], axis=1)
    if computed:
        area = 0.0
        for c in tess._contour_index:
            p, q = st[c], st[np.roll(c, -1)]
            area += float(np.sum(p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0]))
        if area < 0:
            st[:, 1] = -st[:, 1]
    return st


def _compute_normal(xyz):
    """libGLU's ComputeNormal: the two extreme vertices along the widest axis, and the third
    vertex making the largest triangle with them (first one found wins ties)."""
    if len(xyz) == 0:
        return np.array([0.0, 0.0, 1.0])
    lo, hi = xyz.argmin(axis=0), xyz.argmax(axis=0)
    ext = xyz.max(axis=0) - xyz.min(axis=0)
    i = 0
    if ext[1] > ext[0]:
        i = 1
    if ext[2] > ext[i]:
        i = 2
    if ext[i] <= 0:
        return np.array([0.0, 0.0, 1.0])
    v1, v2 = xyz[lo[i]], xyz[hi[i]]
    d1 = v1 - v2
    tn = np.cross(d1[None, :], xyz - v2[None, :])
    l2 = np.sum(tn * tn, axis=1)
    k = int(np.argmax(l2))
    if l2[k] > 0:
        return tn[k]
    n = np.zeros(3)
    a = np.abs(d1)
    j = 0
    if a[1] < a[0]:
        j = 1
    if a[2] < a[j]:
        j = 2
    n[j] = 1.0
    return n


class _Builder:
    """Vertices (3-D coords, (s, t), data) with exact-duplicate lookup and COMBINE calls."""

    def __init__(self, tess):
        self.tess = tess
        self.xyz, self.st, self.data = [], [], []
        self.index = {}
        self.fatal = False

    def combine(self, coords, data4, weights, needed):
        t = self.tess
        result = None
        if t._has(GLU_TESS_COMBINE):
            result = t._call(GLU_TESS_COMBINE, np.array(coords, np.float64), list(data4),
                             np.array(weights, np.float32))
        if result is None:
            if not needed:
                return data4[0]
            if not self.fatal:
                t._error(GLU_TESS_NEED_COMBINE_CALLBACK)
                self.fatal = True
        return result

    def add_all(self, xyz, st, datas):
        """Index of each input vertex; libGLU merges coincident vertices, letting COMBINE
        make the merged data."""
        vid = []
        index = self.index
        for k, key in enumerate(map(tuple, st.tolist())):
            j = index.get(key)
            if j is None:
                index[key] = j = len(self.st)
                self.xyz.append(xyz[k])
                self.st.append(key)
                self.data.append(datas[k])
            else:
                self.data[j] = self.combine(self.xyz[j], [self.data[j], datas[k], None, None],
                                            [0.5, 0.5, 0.0, 0.0], False)
            vid.append(j)
        return np.array(vid, np.int64)


def _vertex_weights(p, org, dst):
    """libGLU's VertexWeights, for rows of points: L1 distances in (s, t); each pair's
    weights sum to 1/2."""
    t1 = np.abs(org[:, 0] - p[:, 0]) + np.abs(org[:, 1] - p[:, 1])
    t2 = np.abs(dst[:, 0] - p[:, 0]) + np.abs(dst[:, 1] - p[:, 1])
    s = t1 + t2
    zero = s == 0
    s = np.where(zero, 1.0, s)
    return np.stack([np.where(zero, 0.25, 0.5 * t2 / s), np.where(zero, 0.25, 0.5 * t1 / s)], axis=1)


def _net_counts(a, c, sgn):
    """Segments (min, max) with their net directed count from min to max, zero ones dropped."""
    lo, hi = np.minimum(a, c), np.maximum(a, c)
    sgn = np.where(a < c, sgn, -sgn)
    keep = lo != hi
    lo, hi, sgn = lo[keep], hi[keep], sgn[keep]
    code = lo * (int(max(hi.max(initial=0), lo.max(initial=0))) + 1) + hi
    uniq, first, inv = np.unique(code, return_index=True, return_inverse=True)
    cnt = np.bincount(inv, weights=sgn, minlength=len(uniq)).round().astype(np.int64)
    keys = np.stack([lo[first], hi[first]], axis=1)
    nz = cnt != 0
    return keys[nz], cnt[nz]


def _arrangement(tess, contours):
    """Planar segments: (builder, keys (m, 2) with keys[:, 0] < keys[:, 1], net count of
    each from keys[:, 0] to keys[:, 1])."""
    xyz = np.array([v[0] for c in contours for v in c], np.float64).reshape(-1, 3)
    datas = [v[1] for c in contours for v in c]
    idx, start = [], 0
    for c in contours:
        idx.append(np.arange(start, start + len(c)))
        start += len(c)
    tess._contour_index = idx
    st = _projection(tess, xyz)
    b = _Builder(tess)
    vid = b.add_all(xyz, st, datas)
    cyc = [c for c in idx if len(c) >= 2]
    if not cyc:
        return b, np.zeros((0, 2), np.int64), np.zeros(0, np.int64)
    u = np.concatenate([vid[c] for c in cyc])
    v = np.concatenate([vid[np.roll(c, -1)] for c in cyc])
    keys, cnt = _net_counts(u, v, np.ones(len(u), np.int64))
    # A crossing vertex is rounded, so the pieces it leaves may cross again, barely: split
    # until no two segments cross (a few rounds at most).
    for _ in range(16):
        keys, cnt, crossed = _split_segments(b, keys, cnt)
        if not crossed:
            break
    return b, keys, cnt


def _split_segments(b, keys, cnt):
    """One round of splitting: segments at the vertices inside them and at their proper
    crossings (made through COMBINE). Returns the new segments and whether anything crossed."""
    if not len(keys):
        return keys, cnt, False
    P = np.array(b.st, np.float64)
    on, on_t, cross, cross_t = segment_hits(P, keys)
    if not len(on) and not len(cross):
        return keys, cnt, False
    se, st_, sv = [on[:, 0]], [on_t], [on[:, 1]]
    xe, xt, xv = [], [], []
    if len(cross):
        ef = cross
        ue, ve, uf, vf = keys[ef[:, 0], 0], keys[ef[:, 0], 1], keys[ef[:, 1], 0], keys[ef[:, 1], 1]
        ta, tb = cross_t[:, 0], cross_t[:, 1]     # positions along e and f
        pts = P[ue] + ta[:, None] * (P[ve] - P[ue])
        # libGLU's weights are GLfloat, and the coordinates it hands COMBINE are made from them.
        w = np.concatenate([_vertex_weights(pts, P[ue], P[ve]), _vertex_weights(pts, P[uf], P[vf])],
                           axis=1).astype(np.float32).astype(np.float64)
        X = np.array(b.xyz, np.float64)
        coords = (w[:, 0:1] * X[ue] + w[:, 1:2] * X[ve]) + w[:, 2:3] * X[uf] + w[:, 3:4] * X[vf]
        index, data = b.index, b.data
        jv = np.empty(len(cross), np.int64)
        for k, (p, a, c, d, g) in enumerate(zip(map(tuple, pts.tolist()), ue.tolist(), ve.tolist(),
                                                uf.tolist(), vf.tolist())):
            j = index.get(p)
            if j is None:
                index[p] = j = len(b.st)
                b.xyz.append(coords[k])
                b.st.append(p)
                data.append(b.combine(coords[k], [data[a], data[c], data[d], data[g]], w[k], True))
            jv[k] = j
        xe, xt, xv = [ef[:, 0], ef[:, 1]], [ta, tb], [jv, jv]
    m = len(keys)
    ar = np.arange(m)
    # Every segment as the chain of its ends and split points, ordered along it.
    e = np.concatenate([ar, ar] + se + xe)
    t = np.concatenate([np.full(m, -1.0), np.full(m, 2.0)] + st_ + xt)
    j = np.concatenate([keys[:, 0], keys[:, 1]] + sv + xv)
    o = np.lexsort((j, t, e))
    e, j = e[o], j[o]
    same = e[1:] == e[:-1]
    a, c = j[:-1][same], j[1:][same]
    keys, cnt = _net_counts(a, c, cnt[e[:-1][same]])
    return keys, cnt, bool(len(cross))


def _tessellate(tess, contours):
    b, keys, cnt = _arrangement(tess, contours)
    if b.fatal or not len(keys):
        return
    P = np.array(b.st, np.float64)
    order = np.lexsort((P[:, 1], P[:, 0]))
    w_below, w_above, flipped = sweep_windings(P, order, keys, cnt)
    rule = _WINDING_RULES[tess.winding_rule]
    in_below, in_above = rule(w_below), rule(w_above)
    # Boundary segments (the rule keeps one side only), directed with the region on the left.
    sel = in_below != in_above
    left = np.where(flipped, keys[:, 1], keys[:, 0])[sel]
    right = np.where(flipped, keys[:, 0], keys[:, 1])[sel]
    up = in_above[sel]
    ends = np.stack([np.where(up, left, right), np.where(up, right, left)], axis=1)
    if not len(ends):
        return
    if tess.boundary_only:
        _emit_boundary(tess, b, P, {(int(u), int(v)) for u, v in ends.tolist()})
        return
    diag = monotone_diagonals(P, order, ends)
    tris = triangulate_monotone(P, order, np.concatenate([ends, diag]),
                                np.arange(len(ends) + len(diag)) >= len(ends))
    if not len(tris):
        return
    flags = tess._has(GLU_TESS_EDGE_FLAG)
    if flags:
        # An edge of a (counter-clockwise) triangle is on the boundary when it is a boundary
        # segment taken with the region on its left.
        n = len(P)
        on_edge = np.isin(tris * n + np.roll(tris, -1, axis=1), ends[:, 0] * n + ends[:, 1]).tolist()
    data = b.data
    call = tess._call
    call(GLU_TESS_BEGIN, GL_TRIANGLES)
    state = None
    for k, t in enumerate(tris.tolist()):
        for i in range(3):
            if flags:
                f = on_edge[k][i]
                if f != state:
                    state = f
                    call(GLU_TESS_EDGE_FLAG, 1 if f else 0)
            call(GLU_TESS_VERTEX, data[t[i]])
    call(GLU_TESS_END)


def _emit_boundary(tess, b, P, boundary):
    out = {}
    for u, v in boundary:
        out.setdefault(u, []).append(v)
    left = set(boundary)
    while left:
        e0 = min(left)
        loop, e = [], e0
        while True:
            left.discard(e)
            u, v = e
            loop.append(u)
            cand = [w for w in out[v] if (v, w) in left or (v, w) == e0]
            back = math.atan2(P[u][1] - P[v][1], P[u][0] - P[v][0])
            # The next edge clockwise from the way back keeps the region on the left.
            w = min(cand, key=lambda w: (back - math.atan2(P[w][1] - P[v][1], P[w][0] - P[v][0]))
                    % (2 * math.pi) or 2 * math.pi)
            e = (v, w)
            if e == e0 or e not in left:
                break
        tess._call(GLU_TESS_BEGIN, GL_LINE_LOOP)
        for u in loop:
            tess._call(GLU_TESS_VERTEX, b.data[u])
        tess._call(GLU_TESS_END)


__all__ = [n for n in dir() if n.startswith(("glu", "GLU_"))] + ["GLUtesselator"]
