"""The GLU tessellator: GLU 1.2 (gluTessBeginPolygon ...) and the GLU 1.1 calls on top of it.

Callbacks follow PyOpenGL's conventions: Python callables; the vertex callback gets the
data object given to gluTessVertex (or returned by the combine callback); combine gets
(coords, vertex_data[4], weights[4][, polygon_data]) and returns the new vertex's data;
the _DATA forms get the polygon data of gluTessBeginPolygon as their last argument and
take precedence over the plain forms, as in libGLU.

The polygon work is sweep-free (libGLU uses a sweep line; the result region is the same):
1. project the contours on the plane of the normal, as libGLU does (drop the normal's
   largest axis; with a computed normal, flip t so the total signed area is positive);
2. merge exactly coincident vertices (libGLU merges only exact duplicates too), split every
   edge at the vertices lying on it and at every proper crossing (COMBINE creates each
   crossing vertex, with libGLU's weights), and sum the directed edge counts per segment;
3. give each segment the winding numbers on its two sides (exactly: the other segments'
   winding at its midpoint plus its own count); with GLU_TESS_BOUNDARY_ONLY the segments
   the rule keeps on one side only are traced into loops (GL_LINE_LOOP, region on the left,
   so outer loops run counter-clockwise about the normal and holes clockwise);
4. otherwise complete the segments into a triangulation of their convex hull (shortest
   non-crossing segments first: nearest neighbours, then within the faces that are not
   triangles yet), give each triangle the winding number at its centroid, keep the ones
   the rule selects and emit them as GL_TRIANGLES, counter-clockwise about the normal,
   with edge flags marking the region's boundary when an EDGE_FLAG callback is set.
The work grows as O(n^2) in the vertex count (about 2 s for 900 vertices of overlapping
triangles; libGLU's sweep is faster), written for the polygons of the classic programs.
A rounded crossing vertex can leave pieces that cross again; those are split too, until
no two segments cross.
"""
import math

import numpy as np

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
    xyz = np.asarray(location, np.float64).reshape(-1)
    if xyz.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {location!r}")
    if np.any(np.abs(xyz) > GLU_TESS_MAX_COORD):
        xyz = np.clip(xyz, -GLU_TESS_MAX_COORD, GLU_TESS_MAX_COORD)
        tess._error(GLU_TESS_COORD_TOO_LARGE)
    tess.contours[-1].append((xyz.copy(), data))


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


def _orient(ax, ay, bx, by, cx, cy):
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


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

    def add(self, xyz, st, data):
        key = (float(st[0]), float(st[1]))
        j = self.index.get(key)
        if j is not None:
            # libGLU merges coincident vertices, letting COMBINE make the merged data.
            self.data[j] = self.combine(self.xyz[j], [self.data[j], data, None, None],
                                        [0.5, 0.5, 0.0, 0.0], False)
            return j
        self.index[key] = len(self.xyz)
        self.xyz.append(np.asarray(xyz, np.float64))
        self.st.append(key)
        self.data.append(data)
        return len(self.xyz) - 1


def _vertex_weights(p, org, dst):
    """libGLU's VertexWeights: L1 distances in (s, t); the pair's weights sum to 1/2."""
    t1 = abs(org[0] - p[0]) + abs(org[1] - p[1])
    t2 = abs(dst[0] - p[0]) + abs(dst[1] - p[1])
    if t1 + t2 == 0:
        return 0.25, 0.25
    return 0.5 * t2 / (t1 + t2), 0.5 * t1 / (t1 + t2)


def _arrangement(tess, contours):
    """Planar segments with net directed counts: (builder, dict (a, b) a<b -> count)."""
    xyz = np.array([v[0] for c in contours for v in c], np.float64).reshape(-1, 3)
    datas = [v[1] for c in contours for v in c]
    idx, start = [], 0
    for c in contours:
        idx.append(np.arange(start, start + len(c)))
        start += len(c)
    tess._contour_index = idx
    st = _projection(tess, xyz)
    b = _Builder(tess)
    vid = [b.add(xyz[k], st[k], datas[k]) for k in range(len(xyz))]
    edges = []
    for c in idx:
        if len(c) < 2:
            continue
        for k in range(len(c)):
            u, v = vid[c[k]], vid[c[(k + 1) % len(c)]]
            if u != v:
                edges.append((u, v))
    counts = {}
    for u, v in edges:
        key, sgn = ((u, v), 1) if u < v else ((v, u), -1)
        counts[key] = counts.get(key, 0) + sgn
    counts = {k: c for k, c in counts.items() if c != 0}
    # A crossing vertex is rounded, so the pieces it leaves may cross again, barely: split
    # until no two segments cross (a few rounds at most).
    for _ in range(16):
        counts, crossed = _split_segments(b, counts)
        if not crossed:
            break
    return b, counts


def _split_segments(b, counts):
    """One round of splitting: segments at the vertices inside them and at their proper
    crossings (made through COMBINE). Returns the new counts and whether anything crossed."""
    if not counts:
        return counts, False
    edges = list(counts.keys())
    E = np.array(edges)
    P = np.array(b.st)
    A, B = P[E[:, 0]], P[E[:, 1]]
    splits = [[] for _ in edges]
    lo, hi = np.minimum(A, B), np.maximum(A, B)
    # Vertices lying inside a segment (T-junctions, collinear overlaps) split it; only the
    # vertices inside a segment's bounding box are tested.
    es, vs = np.nonzero((P[None, :, 0] >= lo[:, None, 0]) & (P[None, :, 0] <= hi[:, None, 0]) &
                        (P[None, :, 1] >= lo[:, None, 1]) & (P[None, :, 1] <= hi[:, None, 1]))
    keep = (vs != E[es, 0]) & (vs != E[es, 1])   # a segment's own ends
    es, vs = es[keep], vs[keep]
    o = _orient(A[es, 0], A[es, 1], B[es, 0], B[es, 1], P[vs, 0], P[vs, 1])
    d = B - A
    proj = (P[vs, 0] - A[es, 0]) * d[es, 0] + (P[vs, 1] - A[es, 1]) * d[es, 1]
    len2 = np.sum(d * d, axis=1)[es]
    on = (o == 0) & (proj > 0) & (proj < len2)
    for e, v, t in zip(es[on], vs[on], proj[on] / len2[on]):
        splits[e].append((t, int(v)))
    # Proper crossings make new vertices through COMBINE (tested where bounding boxes overlap).
    es, fs = np.nonzero(np.triu((lo[:, None, 0] <= hi[None, :, 0]) & (lo[None, :, 0] <= hi[:, None, 0]) &
                                (lo[:, None, 1] <= hi[None, :, 1]) & (lo[None, :, 1] <= hi[:, None, 1]), 1))
    o1 = _orient(A[es, 0], A[es, 1], B[es, 0], B[es, 1], A[fs, 0], A[fs, 1])   # f's ends about e
    o2 = _orient(A[es, 0], A[es, 1], B[es, 0], B[es, 1], B[fs, 0], B[fs, 1])
    o3 = _orient(A[fs, 0], A[fs, 1], B[fs, 0], B[fs, 1], A[es, 0], A[es, 1])   # e's ends about f
    o4 = _orient(A[fs, 0], A[fs, 1], B[fs, 0], B[fs, 1], B[es, 0], B[es, 1])
    hit = (o1 * o2 < 0) & (o3 * o4 < 0)
    pairs = list(zip(es[hit], fs[hit], o1[hit], o2[hit], o3[hit], o4[hit]))
    for e, f, a1, a2, a3, a4 in pairs:
        ta = a3 / (a3 - a4)     # position of the crossing along e
        tb = a1 / (a1 - a2)     # ... and along f
        p = A[e] + ta * (B[e] - A[e])
        key = (float(p[0]), float(p[1]))
        j = b.index.get(key)
        if j is None:
            ue, ve = edges[e]
            uf, vf = edges[f]
            # libGLU's weights are GLfloat, and the coordinates it hands COMBINE are made from them.
            w0, w1 = np.float32(_vertex_weights(p, b.st[ue], b.st[ve])).astype(np.float64)
            w2, w3 = np.float32(_vertex_weights(p, b.st[uf], b.st[vf])).astype(np.float64)
            coords = w0 * b.xyz[ue] + w1 * b.xyz[ve] + w2 * b.xyz[uf] + w3 * b.xyz[vf]
            data = b.combine(coords, [b.data[ue], b.data[ve], b.data[uf], b.data[vf]],
                             [w0, w1, w2, w3], True)
            b.index[key] = j = len(b.xyz)
            b.xyz.append(coords)
            b.st.append(key)
            b.data.append(data)
        splits[e].append((ta, j))
        splits[f].append((tb, j))
    out = {}
    for e, (u, v) in enumerate(edges):
        chain = [u] + [j for _, j in sorted(splits[e])] + [v]
        for a, c in zip(chain[:-1], chain[1:]):
            if a == c:
                continue
            key, sgn = ((a, c), 1) if a < c else ((c, a), -1)
            out[key] = out.get(key, 0) + sgn * counts[(u, v)]
    return {k: c for k, c in out.items() if c != 0}, bool(pairs)


def _triangulate(P, segs):
    """Complete non-crossing segments (pairs of indices into P) to a triangulation of the
    hull: shortest segments first, keeping each that crosses none kept and passes through
    no vertex. Returns the triangles (counter-clockwise index triples)."""
    verts = sorted({v for s in segs for v in s})
    vs = np.array(verts)
    Q = P[vs]
    pos = {v: k for k, v in enumerate(verts)}
    sa = [P[a] for a, _ in segs]
    sb = [P[c] for _, c in segs]
    have = set(segs)
    SA = np.array(sa).reshape(-1, 2)
    SB = np.array(sb).reshape(-1, 2)
    n_seg = len(SA)
    cap = n_seg + 3 * len(verts) + 8
    SA = np.concatenate([SA, np.zeros((cap - n_seg, 2))])
    SB = np.concatenate([SB, np.zeros((cap - n_seg, 2))])
    adj = {v: set() for v in verts}
    for a, c in segs:
        adj[a].add(c)
        adj[c].add(a)
    n = len(verts)
    D = np.sum((Q[:, None, :] - Q[None, :, :]) ** 2, axis=2)
    hull = _hull_area(Q)
    state = {"n_seg": n_seg, "SA": SA, "SB": SB}
    # Nearest neighbours first (a triangulation's edges are mostly short), then the pairs of
    # vertices on faces that are not triangles yet, then (never needed so far) all pairs.
    nb = np.argpartition(D, min(8, n - 1), axis=1)[:, :min(8, n - 1) + 1]
    ii, jj = np.repeat(np.arange(n), nb.shape[1]), nb.reshape(-1)
    stages = [(np.minimum(ii, jj), np.maximum(ii, jj))]
    tris = []
    n_have = len(have)
    for stage in range(12):
        ii, jj = stages[-1] if stage == 0 else stages.pop()
        sel = ii != jj
        pairs = np.unique(ii[sel] * n + jj[sel])
        ii, jj = pairs // n, pairs % n
        _greedy_pass(P, Q, vs, pos, ii, jj, D[ii, jj], have, adj, state)
        tris, open_cycles = _faces(P, verts, adj)
        if not open_cycles or (tris and abs(_tri_area(P, tris) - hull) <= 1e-9 * max(hull, 1e-300)):
            break
        added = len(have) != n_have
        n_have = len(have)
        if stage == 0 or added:
            # Pairs within each face that is not a triangle yet.
            groups = [np.array([pos[v] for v in set(c)]) for c in open_cycles]
        else:
            # No progress: a face with a hole (two cycles); pair all their vertices.
            groups = [np.array(sorted({pos[v] for c in open_cycles for v in c}))]
            if stage >= 10:
                groups = [np.arange(n)]
        pa, pc = [], []
        for g in groups:
            a, c = np.meshgrid(g, g, indexing="ij")
            pa.append(a.reshape(-1))
            pc.append(c.reshape(-1))
        stages.append((np.concatenate(pa), np.concatenate(pc)))
    return tris


def _hull_area(Q):
    """Area of the convex hull (Andrew's monotone chain)."""
    pts = sorted(set(map(tuple, Q.tolist())))
    if len(pts) < 3:
        return 0.0

    def half(seq):
        h = []
        for p in seq:
            while len(h) >= 2 and _orient(*h[-2], *h[-1], *p) <= 0:
                h.pop()
            h.append(p)
        return h
    h = half(pts)[:-1] + half(pts[::-1])[:-1]
    h = np.array(h)
    return 0.5 * float(np.sum(h[:, 0] * np.roll(h[:, 1], -1) - h[:, 1] * np.roll(h[:, 0], -1)))


def _tri_area(P, tris):
    T = P[np.array(tris)]
    return 0.5 * float(np.sum(_orient(T[:, 0, 0], T[:, 0, 1], T[:, 1, 0], T[:, 1, 1], T[:, 2, 0], T[:, 2, 1])))


def _greedy_pass(P, Q, vs, pos, ii, jj, lens, have, adj, state):
    n_seg, SA, SB = state["n_seg"], state["SA"], state["SB"]
    for k in np.argsort(lens, kind="stable"):
        a, c = int(vs[ii[k]]), int(vs[jj[k]])
        key = (a, c) if a < c else (c, a)
        if key in have:
            continue
        p, q = P[a], P[c]
        sa_, sb_ = SA[:n_seg], SB[:n_seg]
        o1 = _orient(p[0], p[1], q[0], q[1], sa_[:, 0], sa_[:, 1])
        o2 = _orient(p[0], p[1], q[0], q[1], sb_[:, 0], sb_[:, 1])
        o3 = _orient(sa_[:, 0], sa_[:, 1], sb_[:, 0], sb_[:, 1], p[0], p[1])
        o4 = _orient(sa_[:, 0], sa_[:, 1], sb_[:, 0], sb_[:, 1], q[0], q[1])
        if np.any((o1 * o2 < 0) & (o3 * o4 < 0)):
            continue
        # No vertex inside the open segment.
        o = _orient(p[0], p[1], q[0], q[1], Q[:, 0], Q[:, 1])
        dq = q - p
        pr = (Q[:, 0] - p[0]) * dq[0] + (Q[:, 1] - p[1]) * dq[1]
        inside = (o == 0) & (pr > 0) & (pr < dq @ dq)
        inside[pos[a]] = inside[pos[c]] = False
        if np.any(inside):
            continue
        have.add(key)
        if n_seg == len(SA):
            SA = np.concatenate([SA, np.zeros_like(SA)])
            SB = np.concatenate([SB, np.zeros_like(SB)])
        SA[n_seg], SB[n_seg] = p, q
        n_seg += 1
        adj[a].add(c)
        adj[c].add(a)
    state["n_seg"], state["SA"], state["SB"] = n_seg, SA, SB


def _faces(P, verts, adj):
    """Triangular faces of the planar graph, and the vertex cycles of faces that are not triangles."""
    ring = {}
    for u in verts:
        nb = list(adj[u])
        ang = [math.atan2(P[v][1] - P[u][1], P[v][0] - P[u][0]) for v in nb]
        ring[u] = [nb[k] for k in np.argsort(ang)]
    where = {u: {v: k for k, v in enumerate(r)} for u, r in ring.items()}
    seen, tris, open_cycles = set(), [], []
    for u in verts:
        for v in ring[u]:
            if (u, v) in seen:
                continue
            # Walk the face left of u -> v: at each vertex take the edge next clockwise
            # from the way back.
            cyc, a, b = [], u, v
            while (a, b) not in seen:
                seen.add((a, b))
                cyc.append(a)
                r = ring[b]
                a, b = b, r[(where[b][a] - 1) % len(r)]
            if len(cyc) == 3 and _orient(*P[cyc[0]], *P[cyc[1]], *P[cyc[2]]) > 0:
                if cyc[0] == min(cyc):
                    tris.append(tuple(cyc))
                else:
                    k = cyc.index(min(cyc))
                    tris.append(tuple(cyc[k:] + cyc[:k]))
            else:
                open_cycles.append(cyc)
    return tris, open_cycles


def _winding(P, counts, pts):
    """Winding numbers of the segments (with their counts) about points not on them."""
    keys = np.array(list(counts.keys())).reshape(-1, 2)
    c = np.array(list(counts.values()))
    a, b = P[keys[:, 0]], P[keys[:, 1]]
    px, py = pts[:, None, 0], pts[:, None, 1]
    left = _orient(a[None, :, 0], a[None, :, 1], b[None, :, 0], b[None, :, 1], px, py)
    up = (a[None, :, 1] <= py) & (b[None, :, 1] > py) & (left > 0)
    down = (b[None, :, 1] <= py) & (a[None, :, 1] > py) & (left < 0)
    return (up.astype(np.int64) - down.astype(np.int64)) @ c


def _segment_windings(P, counts):
    """Winding numbers left and right of each segment (taken a -> b), exactly: the winding
    of all other segments at the segment's midpoint, by a ray along +x (along +y for
    segments nearer horizontal, in a frame turned by -90 degrees), plus the segment's own
    count on the side whose ray crosses it."""
    keys = np.array(list(counts.keys())).reshape(-1, 2)
    c = np.array(list(counts.values()), np.int64)
    a, b = P[keys[:, 0]], P[keys[:, 1]]
    d = b - a
    flat = np.abs(d[:, 1]) < np.abs(d[:, 0])
    w_left = np.zeros(len(keys), np.int64)
    w_right = np.zeros(len(keys), np.int64)
    for turn in (False, True):
        sel = np.nonzero(flat == turn)[0]
        if not len(sel):
            continue
        A, B = (a, b) if not turn else (np.stack([a[:, 1], -a[:, 0]], 1), np.stack([b[:, 1], -b[:, 0]], 1))
        for chunk in np.array_split(sel, max(1, len(sel) * len(keys) // 4_000_000 + 1)):
            m = 0.5 * (A[chunk] + B[chunk])
            py = m[:, None, 1]
            # Only segments spanning the ray's height and not wholly west of the point.
            ms, ss = np.nonzero((np.minimum(A[:, 1], B[:, 1])[None, :] <= py) &
                                (np.maximum(A[:, 1], B[:, 1])[None, :] > py) &
                                (np.maximum(A[:, 0], B[:, 0])[None, :] >= m[:, None, 0]))
            keep = ss != chunk[ms]
            ms, ss = ms[keep], ss[keep]
            left = _orient(A[ss, 0], A[ss, 1], B[ss, 0], B[ss, 1], m[ms, 0], m[ms, 1])
            up = (A[ss, 1] <= m[ms, 1]) & (B[ss, 1] > m[ms, 1]) & (left > 0)
            down = (B[ss, 1] <= m[ms, 1]) & (A[ss, 1] > m[ms, 1]) & (left < 0)
            w0 = np.bincount(ms, weights=(up.astype(np.int64) - down) * c[ss],
                             minlength=len(chunk)).round().astype(np.int64)
            rising = B[chunk, 1] > A[chunk, 1]
            # Rising: the left side lies west, its ray crosses the segment (+c); falling: the
            # right side lies west, its ray crosses it downwards (-c).
            w_left[chunk] = np.where(rising, w0 + c[chunk], w0)
            w_right[chunk] = np.where(rising, w0, w0 - c[chunk])
    return keys, w_left, w_right


def _tessellate(tess, contours):
    b, counts = _arrangement(tess, contours)
    if b.fatal or not counts:
        return
    P = np.array(b.st)
    if tess.boundary_only:
        # No triangles needed: a segment is on the boundary when the rule keeps one side.
        keys, wl, wr = _segment_windings(P, counts)
        rule = _WINDING_RULES[tess.winding_rule]
        kl, kr = rule(wl), rule(wr)
        boundary = {(int(u), int(v)) for (u, v), x, y in zip(keys, kl, kr) if x and not y}
        boundary |= {(int(v), int(u)) for (u, v), x, y in zip(keys, kl, kr) if y and not x}
        _emit_boundary(tess, b, P, boundary)
        return
    tris = _triangulate(P, list(counts.keys()))
    if not tris:
        return
    T = np.array(tris)
    w = _winding(P, counts, P[T].mean(axis=1))
    keep = _WINDING_RULES[tess.winding_rule](w)
    kept = [tuple(int(v) for v in t) for t, k in zip(T, keep) if k]
    if not kept:
        return
    # Directed edges of kept triangles (region on their left); the boundary are those
    # whose reverse is not a kept triangle's edge.
    inner = {(t[k], t[(k + 1) % 3]) for t in kept for k in range(3)}
    boundary = {e for e in inner if (e[1], e[0]) not in inner}
    flags = tess._has(GLU_TESS_EDGE_FLAG)
    tess._call(GLU_TESS_BEGIN, GL_TRIANGLES)
    state = None
    for t in kept:
        for k in range(3):
            if flags:
                f = (t[k], t[(k + 1) % 3]) in boundary
                if f != state:
                    state = f
                    tess._call(GLU_TESS_EDGE_FLAG, 1 if f else 0)
            tess._call(GLU_TESS_VERTEX, b.data[t[k]])
    tess._call(GLU_TESS_END)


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
