"""Evaluators (GL 1.1, section 5.1): glMap1/glMap2, glEvalCoord, glMapGrid, glEvalMesh,
glEvalPoint, glGetMap, and GL_AUTO_NORMAL.

A map is its order(s), domain and control points (float64 arrays, copied at glMap time:
PyOpenGL's glMap1/glMap2 take the points as an array and derive order and stride from its
shape, as here). Evaluation is batched: the Bernstein bases of all parameters of a call
are arrays, and the values come from one einsum per enabled map.

glEvalCoord between glBegin and glEnd issues the colour, normal and texture coordinate of
the enabled maps and then the vertex through the public glColor4f/glNormal3f/glTexCoord4f/
glVertex4f, and then puts the current values back: the evaluated values are used as if
those commands were issued, but do not become current (as Mesa restores them). Without an
enabled vertex map nothing happens. Of MAP*_VERTEX_3/4 the 4 wins, of the texture maps the
highest dimension (Mesa's order); MAP*_INDEX is stored and queried but unused (RGBA only).

glEvalMesh evaluates the whole grid at once and hands one batch per call to the pipeline
(GLState.submit, the path glDrawArrays uses), as the spec's equivalent code would draw it:
GL_POINT one GL_POINTS, GL_LINE line strips along u and then along v, GL_FILL one quad
strip per row of v. The current values are left unchanged, as the equivalent glEvalCoord
calls would. How a quad is split is the implementation's choice: Mesa draws these strips
as triangle strips, and so does glemu (the same triangles, so the same pixels, and
glPolygonMode(GL_LINE) shows the diagonals, as on Mesa); flat shading still takes each
quad's colour from its last vertex, as the spec's quad strip says (Mesa's triangle strip
takes it per triangle).

GL_AUTO_NORMAL (2D maps with a vertex map only): the normal is dp/du x dp/dv normalized,
zero where that is zero. Derivatives are taken in the normalized parameters (u - u1) /
(u2 - u1), as Mesa does (a reversed domain does not flip the normal). For VERTEX_4 the
derivatives of p/w are used up to the positive factor w^2, as Mesa does.

Display lists: every call here but glGetMap is compiled (spec 5.4), glMap with its points
already copied; glEvalMesh/glEvalCoord use the maps current when the list runs.
"""
import math

import numpy as np

from . import enums as E
from ._call import Fail, check_enum, gl_call

MAX_EVAL_ORDER = 30     # what Mesa reports

# target: number of values per control point
_MAP1_DIM = {E.GL_MAP1_VERTEX_3: 3, E.GL_MAP1_VERTEX_4: 4, E.GL_MAP1_INDEX: 1, E.GL_MAP1_COLOR_4: 4,
             E.GL_MAP1_NORMAL: 3, E.GL_MAP1_TEXTURE_COORD_1: 1, E.GL_MAP1_TEXTURE_COORD_2: 2,
             E.GL_MAP1_TEXTURE_COORD_3: 3, E.GL_MAP1_TEXTURE_COORD_4: 4}
_MAP2_DIM = {t - E.GL_MAP1_COLOR_4 + E.GL_MAP2_COLOR_4: k for t, k in _MAP1_DIM.items()}
# Initial control point of each kind (GL 1.1 table 6.22): order 1, domain [0, 1].
_DEFAULT = {E.GL_MAP1_VERTEX_3: (0, 0, 0), E.GL_MAP1_VERTEX_4: (0, 0, 0, 1), E.GL_MAP1_INDEX: (1,),
            E.GL_MAP1_COLOR_4: (1, 1, 1, 1), E.GL_MAP1_NORMAL: (0, 0, 1), E.GL_MAP1_TEXTURE_COORD_1: (0,),
            E.GL_MAP1_TEXTURE_COORD_2: (0, 0), E.GL_MAP1_TEXTURE_COORD_3: (0, 0, 0),
            E.GL_MAP1_TEXTURE_COORD_4: (0, 0, 0, 1)}

# Map offsets from the MAP1 (or MAP2) base, in the order they are looked at.
_VERTEX = (E.GL_MAP1_VERTEX_4 - E.GL_MAP1_COLOR_4, E.GL_MAP1_VERTEX_3 - E.GL_MAP1_COLOR_4)
_TEXTURE = tuple(t - E.GL_MAP1_COLOR_4 for t in (E.GL_MAP1_TEXTURE_COORD_4, E.GL_MAP1_TEXTURE_COORD_3,
                                                  E.GL_MAP1_TEXTURE_COORD_2, E.GL_MAP1_TEXTURE_COORD_1))
_COLOR = 0
_NORMAL = E.GL_MAP1_NORMAL - E.GL_MAP1_COLOR_4

# (n, u1, u2) and (un, u1, u2, vn, v1, v2): the glMapGrid state (GL_EVAL_BIT).
DEFAULT_GRID = ((1, 0.0, 1.0), (1, 0.0, 1.0, 1, 0.0, 1.0))


class _Map:
    __slots__ = ("orders", "domain", "points")

    def __init__(self, orders, domain, points):
        self.orders = orders        # (uorder,) or (uorder, vorder)
        self.domain = domain        # (u1, u2) or (u1, u2, v1, v2)
        self.points = points        # float64 (uorder, [vorder,] k)


class EvalState:
    def __init__(self):
        self.maps = {}
        for t, p in _DEFAULT.items():
            self.maps[t] = _Map((1,), (0.0, 1.0), np.array([p], np.float64))
            self.maps[t - E.GL_MAP1_COLOR_4 + E.GL_MAP2_COLOR_4] = _Map(
                (1, 1), (0.0, 1.0, 0.0, 1.0), np.array([[p]], np.float64))


def eval_state(st):
    es = getattr(st, "_evaluators", None)
    if es is None:
        es = st._evaluators = EvalState()
    return es


def grid_state(st):
    """The glMapGrid values, saved and restored by glPushAttrib(GL_EVAL_BIT)."""
    g = getattr(st, "_eval_grid", None)
    if g is None:
        g = st._eval_grid = DEFAULT_GRID
    return g


# --- Bernstein bases ---------------------------------------------------------------------
def _basis(t, order):
    """B_i(t) of degree order-1 for every t: (len(t), order)."""
    n = order - 1
    i = np.arange(order)
    comb = np.array([math.comb(n, k) for k in range(order)], np.float64)
    t = t[:, None]
    return comb * t ** i * (1.0 - t) ** (n - i)


def _dbasis(t, order):
    """dB_i/dt: n (B_{i-1}^{n-1} - B_i^{n-1})."""
    d = np.zeros((len(t), order))
    if order > 1:
        b = _basis(t, order - 1)
        d[:, 1:] += b
        d[:, :-1] -= b
        d *= order - 1
    return d


def _param(x, a, b):
    return (np.asarray(x, np.float64) - a) / (b - a)


def _eval1(m, u):
    return _basis(_param(u, *m.domain), m.orders[0]) @ m.points


def _eval2(m, u, v, derivs=False):
    """Values at the points (u[k], v[k]); with derivs also d/du and d/dv."""
    tu, tv = _param(u, *m.domain[:2]), _param(v, *m.domain[2:])
    bu, bv = _basis(tu, m.orders[0]), _basis(tv, m.orders[1])
    val = np.einsum("ki,kj,ijc->kc", bu, bv, m.points)
    if not derivs:
        return val
    du = np.einsum("ki,kj,ijc->kc", _dbasis(tu, m.orders[0]), bv, m.points)
    dv = np.einsum("ki,kj,ijc->kc", bu, _dbasis(tv, m.orders[1]), m.points)
    return val, du, dv


def _auto_normal(p, du, dv):
    if p.shape[1] == 4:
        # Derivatives of p/w, times w^2 (only the direction matters).
        w, dwu, dwv = p[:, 3:], du[:, 3:], dv[:, 3:]
        du = du[:, :3] * w - dwu * p[:, :3]
        dv = dv[:, :3] * w - dwv * p[:, :3]
    n = np.cross(du[:, :3], dv[:, :3])
    ln = np.linalg.norm(n, axis=1, keepdims=True)
    return np.where(ln > 0, n / np.where(ln > 0, ln, 1.0), 0.0)


def patch_grid(points, n):
    """A 2D map over [0, 1]^2 with control points (uorder, vorder, k) at the grid
    (a/n, b/n), a, b = 0..n: positions and GL_AUTO_NORMAL normals, indexed [b (v), a (u)]."""
    pts = np.asarray(points, np.float64)
    m = _Map(pts.shape[:2], (0.0, 1.0, 0.0, 1.0), pts)
    g = np.arange(n + 1) / n
    uu, vv = np.meshgrid(g, g)
    p, du, dv = _eval2(m, uu.reshape(-1), vv.reshape(-1), True)
    shape = (n + 1, n + 1)
    return p.reshape(shape + (-1,)), _auto_normal(p, du, dv).reshape(shape + (3,))


def _first_enabled(st, base, offsets):
    for off in offsets:
        if st.enabled[base + off]:
            return base + off
    return None


def evaluate(st, u, v=None):
    """Vertices (n, 4) and colours, normals, texture coordinates (arrays, or None where the
    current value is used) at the parameters u (1D maps) or (u, v) (2D maps). None if no
    vertex map is enabled: then nothing is generated."""
    es = eval_state(st)
    two = v is not None
    base = E.GL_MAP2_COLOR_4 if two else E.GL_MAP1_COLOR_4
    vt = _first_enabled(st, base, _VERTEX)
    if vt is None:
        return None
    u = np.atleast_1d(np.asarray(u, np.float64))
    if two:
        v = np.atleast_1d(np.asarray(v, np.float64))

    def ev(target, derivs=False):
        m = es.maps[target]
        return _eval2(m, u, v, derivs) if two else _eval1(m, u)

    normals = None
    if two and st.enabled[E.GL_AUTO_NORMAL]:
        p, du, dv = ev(vt, True)
        normals = _auto_normal(p, du, dv)
    else:
        p = ev(vt)
    verts = np.ones((len(u), 4))
    verts[:, :p.shape[1]] = p
    if normals is None and st.enabled[base + _NORMAL]:
        normals = ev(base + _NORMAL)
    colors = ev(base) if st.enabled[base + _COLOR] else None
    texcoords = None
    tt = _first_enabled(st, base, _TEXTURE)
    if tt is not None:
        t = ev(tt)
        texcoords = np.zeros((len(u), 4))
        texcoords[:, 3] = 1.0
        texcoords[:, :t.shape[1]] = t
    return verts, colors, normals, texcoords


# --- glMap -------------------------------------------------------------------------------
def _control_points(points):
    try:
        return np.array(points, np.float64)     # a copy: the map keeps the values of now
    except (TypeError, ValueError):
        return np.zeros(0)                      # no usable points: GL_INVALID_VALUE below


@gl_call()
def _map1(st, target, u1, u2, stride, order, points):
    check_enum(target, _MAP1_DIM)
    k = _MAP1_DIM[target]
    u1, u2 = float(u1), float(u2)
    if u1 == u2 or stride < k or order < 1 or order > MAX_EVAL_ORDER:
        raise Fail(E.GL_INVALID_VALUE)
    flat = points.reshape(-1)
    need = (order - 1) * stride + k
    if flat.size < need:
        raise Fail(E.GL_INVALID_VALUE)    # C would read past the array
    rows = np.arange(order)[:, None] * stride + np.arange(k)
    eval_state(st).maps[target] = _Map((order,), (u1, u2), flat[rows].copy())


@gl_call()
def _map2(st, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points):
    check_enum(target, _MAP2_DIM)
    k = _MAP2_DIM[target]
    u1, u2, v1, v2 = float(u1), float(u2), float(v1), float(v2)
    if u1 == u2 or v1 == v2 or ustride < k or vstride < k:
        raise Fail(E.GL_INVALID_VALUE)
    if not (1 <= uorder <= MAX_EVAL_ORDER and 1 <= vorder <= MAX_EVAL_ORDER):
        raise Fail(E.GL_INVALID_VALUE)
    flat = points.reshape(-1)
    need = (uorder - 1) * ustride + (vorder - 1) * vstride + k
    if flat.size < need:
        raise Fail(E.GL_INVALID_VALUE)
    idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
           + np.arange(k))
    eval_state(st).maps[target] = _Map((uorder, vorder), (u1, u2, v1, v2), flat[idx].copy())


def glMap1f(target, u1, u2, points):
    """PyOpenGL's form: points is (order, k) (or longer rows: stride = row length)."""
    a = _control_points(points)
    if a.ndim < 2:
        a = a.reshape(-1, 1)
    a = a.reshape(a.shape[0], int(np.prod(a.shape[1:])))
    return _map1(target, u1, u2, a.shape[1], a.shape[0], a)


def glMap2f(target, u1, u2, v1, v2, points):
    """PyOpenGL's form: points is (uorder, vorder, k): vstride k, ustride vorder * k."""
    a = _control_points(points)
    if a.ndim == 2:
        a = a[:, :, None]
    elif a.ndim < 2:
        a = a.reshape(-1, 1, 1)
    a = a.reshape(a.shape[0], a.shape[1], int(np.prod(a.shape[2:])))
    return _map2(target, u1, u2, a.shape[2] * a.shape[1], a.shape[0], v1, v2, a.shape[2], a.shape[1], a)


glMap1d = glMap1f
glMap2d = glMap2f


# --- glEvalCoord, glEvalPoint ------------------------------------------------------------
def _emit_evaluated(st, u, v=None):
    r = evaluate(st, u, v)
    if r is None:
        return
    from . import immediate as im
    verts, colors, normals, texcoords = r
    saved = st.color, st.normal, st.texcoord
    try:
        if colors is not None:
            im.glColor4f(*colors[0])
        if normals is not None:
            im.glNormal3f(*normals[0])
        if texcoords is not None:
            im.glTexCoord4f(*texcoords[0])
        im.glVertex4f(*(float(x) for x in verts[0]))
    finally:
        st.color, st.normal, st.texcoord = saved


@gl_call(kind="transform", in_begin=True)
def glEvalCoord1f(st, u):
    _emit_evaluated(st, float(u))


@gl_call(kind="transform", in_begin=True)
def glEvalCoord2f(st, u, v):
    _emit_evaluated(st, float(u), float(v))


def glEvalCoord1fv(u):
    glEvalCoord1f(np.asarray(u, np.float64).reshape(-1)[0])


def glEvalCoord2fv(u):
    a = np.asarray(u, np.float64).reshape(-1)
    glEvalCoord2f(a[0], a[1])


glEvalCoord1d = glEvalCoord1f
glEvalCoord2d = glEvalCoord2f
glEvalCoord1dv = glEvalCoord1fv
glEvalCoord2dv = glEvalCoord2fv


def _grid_u(n, a, b, i):
    return np.asarray(i, np.float64) * ((b - a) / n) + a


@gl_call(kind="transform", in_begin=True)
def glEvalPoint1(st, i):
    n, u1, u2 = grid_state(st)[0]
    _emit_evaluated(st, float(_grid_u(n, u1, u2, int(i))))


@gl_call(kind="transform", in_begin=True)
def glEvalPoint2(st, i, j):
    un, u1, u2, vn, v1, v2 = grid_state(st)[1]
    _emit_evaluated(st, float(_grid_u(un, u1, u2, int(i))), float(_grid_u(vn, v1, v2, int(j))))


# --- glMapGrid, glEvalMesh ---------------------------------------------------------------
@gl_call(kind="transform")
def glMapGrid1f(st, un, u1, u2):
    if int(un) < 1:
        raise Fail(E.GL_INVALID_VALUE)
    st._eval_grid = ((int(un), float(u1), float(u2)), grid_state(st)[1])


@gl_call(kind="transform")
def glMapGrid2f(st, un, u1, u2, vn, v1, v2):
    if int(un) < 1 or int(vn) < 1:
        raise Fail(E.GL_INVALID_VALUE)
    st._eval_grid = (grid_state(st)[0], (int(un), float(u1), float(u2), int(vn), float(v1), float(v2)))


glMapGrid1d = glMapGrid1f
glMapGrid2d = glMapGrid2f


def _submit(st, mode, r, strips, provoking_mode=None):
    """Draw evaluated vertices r as the primitives `mode` over consecutive runs of the
    given lengths, in one batch; the current values fill what no map gave. provoking_mode:
    the primitive whose provoking vertices the triangles take instead."""
    from .immediate import decompose
    from .polygon import edge_masks
    verts, colors, normals, texcoords = r
    n = len(verts)
    idx, prov, edges, start = [], [], [], 0
    kind = None
    for length in strips:
        kind, i, p = decompose(mode, length)
        if provoking_mode is not None:
            p = decompose(provoking_mode, length)[2]
        if len(i):
            idx.append(i + start)
            prov.append(p + start)
            if kind == "triangles":
                edges.append(edge_masks(mode, length, i, None))
        start += length
    if not idx:
        return

    def fill(a, current):
        if a is not None:
            return a
        out = np.empty((n, len(current)))
        out[:] = current
        return out
    st.submit(kind, verts, fill(colors, st.color), fill(normals, st.normal), fill(texcoords, st.texcoord),
              np.concatenate(idx).astype(np.int32), np.concatenate(prov).astype(np.int32),
              edges=np.concatenate(edges) if edges else None)


_MESH1_MODES = (E.GL_POINT, E.GL_LINE)
_MESH2_MODES = (E.GL_POINT, E.GL_LINE, E.GL_FILL)


@gl_call(kind="transform")
def glEvalMesh1(st, mode, i1, i2):
    check_enum(mode, _MESH1_MODES)
    n, u1, u2 = grid_state(st)[0]
    i = np.arange(int(i1), int(i2) + 1)
    if not len(i):
        return
    r = evaluate(st, _grid_u(n, u1, u2, i))
    if r is not None:
        _submit(st, E.GL_POINTS if mode == E.GL_POINT else E.GL_LINE_STRIP, r, [len(i)])


@gl_call(kind="transform")
def glEvalMesh2(st, mode, i1, i2, j1, j2):
    check_enum(mode, _MESH2_MODES)
    un, u1, u2, vn, v1, v2 = grid_state(st)[1]
    i = np.arange(int(i1), int(i2) + 1)
    j = np.arange(int(j1), int(j2) + 1)
    if mode == E.GL_FILL:
        if not len(i) or len(j) < 2:
            return
        # Row q of v: (u_p, v_q), (u_p, v_q+1) for every p: one quad strip, drawn as
        # Mesa's triangle strip with the quads' provoking vertices (module note).
        jj = np.stack([j[:-1], j[1:]], axis=1)                  # (rows, 2)
        ii = np.broadcast_to(i[None, :, None], (len(jj), len(i), 2))
        jj = np.broadcast_to(jj[:, None, :], ii.shape)
        r = evaluate(st, _grid_u(un, u1, u2, ii.reshape(-1)), _grid_u(vn, v1, v2, jj.reshape(-1)))
        if r is not None:
            _submit(st, E.GL_TRIANGLE_STRIP, r, [2 * len(i)] * (len(j) - 1), E.GL_QUAD_STRIP)
        return
    if not len(i) or not len(j):
        return
    ii, jj = np.meshgrid(i, j)                                  # [v row, u column]
    if mode == E.GL_POINT:
        r = evaluate(st, _grid_u(un, u1, u2, ii.reshape(-1)), _grid_u(vn, v1, v2, jj.reshape(-1)))
        if r is not None:
            _submit(st, E.GL_POINTS, r, [ii.size])
        return
    # Lines of constant v first (one per row), then of constant u.
    us = np.concatenate([ii.reshape(-1), ii.T.reshape(-1)])
    vs = np.concatenate([jj.reshape(-1), jj.T.reshape(-1)])
    r = evaluate(st, _grid_u(un, u1, u2, us), _grid_u(vn, v1, v2, vs))
    if r is not None:
        _submit(st, E.GL_LINE_STRIP, r, [len(i)] * len(j) + [len(j)] * len(i))


# --- glGetMap ----------------------------------------------------------------------------
def _map_values(st, target, query):
    if target not in _MAP1_DIM and target not in _MAP2_DIM:
        raise Fail(E.GL_INVALID_ENUM)
    m = eval_state(st).maps[target]
    if query == E.GL_COEFF:
        return m.points.reshape(-1)
    if query == E.GL_ORDER:
        return np.array(m.orders, np.float64)
    if query == E.GL_DOMAIN:
        return np.array(m.domain, np.float64)
    raise Fail(E.GL_INVALID_ENUM)


def _get_map(st, target, query, v, dtype):
    values = _map_values(st, target, query)
    if dtype == np.int32:
        # Integer queries round (GL 1.1 6.1.2).
        values = np.clip(np.rint(values), -2 ** 31, 2 ** 31 - 1)
    out = values.astype(dtype)
    if v is not None:
        # PyOpenGL passes the output array; fill it as C would.
        dst = np.asarray(v).reshape(-1)
        k = min(dst.size, out.size)       # never past the caller's array
        dst[:k] = out[:k]
        return v
    return out


@gl_call(kind="read", immediate=True)
def glGetMapfv(st, target, query, v=None):
    return _get_map(st, target, query, v, np.float32)


@gl_call(kind="read", immediate=True)
def glGetMapdv(st, target, query, v=None):
    return _get_map(st, target, query, v, np.float64)


@gl_call(kind="read", immediate=True)
def glGetMapiv(st, target, query, v=None):
    return _get_map(st, target, query, v, np.int32)


# glGet names (glemu/queries.py): kind, getter.
GETTERS = {
    E.GL_MAX_EVAL_ORDER: ("i", lambda st: (MAX_EVAL_ORDER,)),
    E.GL_MAP1_GRID_DOMAIN: ("f", lambda st: grid_state(st)[0][1:]),
    E.GL_MAP1_GRID_SEGMENTS: ("i", lambda st: grid_state(st)[0][:1]),
    E.GL_MAP2_GRID_DOMAIN: ("f", lambda st: (grid_state(st)[1][1], grid_state(st)[1][2],
                                             grid_state(st)[1][4], grid_state(st)[1][5])),
    E.GL_MAP2_GRID_SEGMENTS: ("i", lambda st: (grid_state(st)[1][0], grid_state(st)[1][3])),
}

__all__ = [n for n in dir() if n.startswith("gl")]
