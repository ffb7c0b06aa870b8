"""glPolygonMode and glEdgeFlag (GL 1.5, 2.6.2 and 3.5.4), and polygon offset for polygons
rasterized as lines or points (3.5.5).

Where: in glemu, at flush time, on the batch's clip-space vertices and final (lit) colours.
Facing and culling are decided per polygon before it becomes lines or points (3.5.4), and
that needs window-space positions, which exist only after the batch is transformed; doing
it here keeps core's kernels ignorant of polygons-as-lines (core draws triangles, lines and
points, and culls only triangles). A decomposed polygon's triangles all have its facing
(the fan of a convex polygon), so facing is judged per triangle, with the homogeneous
area det[x y w] / (w0 w1 w2), whose sign is the window-space area's for any w != 0, in
the same convention as core (positive = counter-clockwise in GL's y-up window).

Boundary edges: each triangle of a batch carries a 3-bit mask of which of its edges
(v0v1, v1v2, v2v0) are edges of the original polygon, and-ed with the edge flag of the
edge's first vertex for GL_TRIANGLES, GL_QUADS and GL_POLYGON (strips and fans ignore edge
flags, 2.6.2). Fan diagonals of decomposed quads and polygons are never edges. In point
mode the vertices that start a boundary edge are drawn.

Order: the spec leaves the order of a polygon's edges and vertices open; it shows where
lines or points overlap and in feedback. The mask's upper bits name the primitive class
(bits 3-4: independent triangle/strip/fan, quad, polygon, quad strip) and the first
triangle of each polygon (bit 5), from which `mesa_order` ranks each triangle's edges as
Mesa emits them (measured with feedback): gallium cuts a quad (0 1 2 3) into (0 1 3)
(1 2 3), a quad-strip quad into (2 0 3) (0 1 3), a polygon into (i+1 i+2 0), and per
triangle (a b c) emits the lines c-a, a-b, b-c and the points a, b, c of its edges.

Clipping: a polygon that a user clip plane cuts is clipped here before it becomes lines
or points, so the edges along the cut are boundary edges and drawn (2.13; Mesa draws them);
cuts by the near and far planes are left to core, which clips the edges as lines.

Offset: in line and point mode (GL_POLYGON_OFFSET_LINE / _POINT) the polygon's offset
factor * max(|dz/dx|, |dz/dy|) + units * r is added to the window depth of its edges'
and vertices' end points, as clip z += 2 o w / (far - near) (window depth is linear in
z_ndc). It differs from offsetting fragments only where a line crosses the near or far
plane, which then clips at the offset depth. Plain points and lines are never offset.
"""
import copy
import functools

import numpy as np

from core import pipeline
from core import state as S

from . import enums as E
from ._call import check_enum, gl_call, recording
from . import context

_MODES = (E.GL_POINT, E.GL_LINE, E.GL_FILL)
ALL_EDGES = 7
# Upper bits of an edge mask (see the module note on order).
CLASS_SHIFT = 3
CLASS_TRIANGLE, CLASS_QUAD, CLASS_POLYGON, CLASS_QUAD_STRIP = 0, 1, 2, 3
POLYGON_START = 1 << 5


@gl_call()
def glPolygonMode(st, face, mode):
    check_enum(face, (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK))
    check_enum(mode, _MODES)
    front, back = st.polygon_mode
    if face in (E.GL_FRONT, E.GL_FRONT_AND_BACK):
        front = mode
    if face in (E.GL_BACK, E.GL_FRONT_AND_BACK):
        back = mode
    st.polygon_mode = (front, back)


def glEdgeFlag(flag):
    """Allowed between glBegin and glEnd; sets the flag of the vertices that follow."""
    ctx = context.current()
    if ctx is None:
        return
    st = ctx.state
    f = bool(flag)
    if st.list_ops is None or not recording(st, "edge_flag", f):
        st.edge_flag = f


def glEdgeFlagv(flag):
    glEdgeFlag(flag[0])


@functools.lru_cache(maxsize=512)
def boundary_edges(mode, n):
    """(m,) uint8 masks of the polygon edges among the decomposed triangles' edges
    (bit e: edge from vertex e to vertex (e + 1) % 3), in glemu.immediate.decompose's order,
    with the class and polygon-start bits (module note). Read-only (cached)."""
    first = POLYGON_START
    if mode == E.GL_QUADS:
        q = n // 4
        c = CLASS_QUAD << CLASS_SHIFT
        m = np.tile(np.array([0b011 | c | first, 0b110 | c], np.uint8), q)
    elif mode == E.GL_QUAD_STRIP:
        q = max((n - 2) // 2, 0)
        c = CLASS_QUAD_STRIP << CLASS_SHIFT
        m = np.tile(np.array([0b011 | c | first, 0b110 | c], np.uint8), q)
    elif mode == E.GL_POLYGON:
        t = max(n - 2, 0)
        m = np.full(t, 0b010 | CLASS_POLYGON << CLASS_SHIFT, np.uint8)
        if t:
            m[0] |= 0b001 | first
            m[-1] |= 0b100
    elif mode == E.GL_TRIANGLES:
        m = np.full(n // 3, ALL_EDGES | first, np.uint8)
    else:   # strips and fans: every triangle is its own polygon
        m = np.full(max(n - 2, 0), ALL_EDGES | first, np.uint8)
    m.flags.writeable = False
    return m


def edge_masks(mode, n, idx, flags):
    """Per-triangle boundary masks of n vertices decomposed into idx, with the vertices'
    edge flags applied (flags: per-vertex bools, or None when all are TRUE)."""
    m = boundary_edges(mode, n)
    if flags is None or mode not in (E.GL_TRIANGLES, E.GL_QUADS, E.GL_POLYGON):
        return m
    f = np.asarray(flags, bool)[idx]          # flag of each edge's first vertex
    return m & (f[:, 0] * 1 | f[:, 1] * 2 | f[:, 2] * 4 | ~ALL_EDGES & 0xFF).astype(np.uint8)


# Rank of edge k of a triangle, by class and (for quads) by the triangle's place in its
# quad: lines c-a, a-b, b-c per gallium triangle; points a, b, c (module note).
_LINE_RANKS = {CLASS_TRIANGLE: ((1, 2, 0),), CLASS_QUAD: ((1, 2, 9), (9, 3, 0)),
               CLASS_QUAD_STRIP: ((2, 3, 9), (9, 0, 1))}
_POINT_RANKS = {CLASS_TRIANGLE: ((0, 1, 2),), CLASS_QUAD: ((0, 2, 9), (9, 3, 1)),
                CLASS_QUAD_STRIP: ((2, 3, 9), (9, 1, 0))}


def mesa_order(edges, as_lines):
    """(pid, rank): per triangle the index of its polygon (m,), and per edge k the rank
    (m, 3) at which Mesa emits that edge (lines) or the vertex starting it (points) within
    the polygon. Sorting a batch's drawn edges by (pid, rank) gives Mesa's order."""
    e = np.asarray(edges, np.int64)
    m = len(e)
    cls = (e >> CLASS_SHIFT) & 3
    start = ((e & POLYGON_START) != 0) | (cls == CLASS_TRIANGLE)
    if m:
        start[0] = True
    pid = np.cumsum(start) - 1
    first = np.flatnonzero(start)
    j = np.arange(m) - first[pid]                    # place of the triangle in its polygon
    last = np.append(start[1:], True)
    rank = np.zeros((m, 3), np.int64)
    table = _LINE_RANKS if as_lines else _POINT_RANKS
    for c, rows in table.items():
        for place, row in enumerate(rows):
            sel = (cls == c) & (np.minimum(j, len(rows) - 1) == place)
            rank[sel] = row
    poly = cls == CLASS_POLYGON
    if poly.any():
        # Triangle j is (0, j+1, j+2); its edges start at vertices 0, j + 1, j + 2.
        jp = j[poly]
        v = np.stack([np.zeros_like(jp), jp + 1, jp + 2], axis=1)
        if as_lines:
            rank[poly] = v                          # 0-1, 1-2, ..., (n-1)-0
        else:
            # Points 1, 0, 2, 3, ..., n-1; a triangle alone (n = 3): 1, 2, 0.
            n3 = (jp == 0) & last[poly]
            r = np.where(v == 1, 0, np.where(v == 0, 1, v))
            r[n3] = (2, 0, 1)
            rank[poly] = r
    return pid, rank


def ordered_edges(edges, pid, rank):
    """The drawn (triangle, edge) pairs of triangles with masks `edges` and mesa_order's
    pid, rank, in Mesa's order, and for each whether it is the first of its polygon:
    arrays tri (p,), k (p,), first (p,) bool."""
    e = np.asarray(edges, np.int64)
    on = np.stack([(e >> k) & 1 for k in range(3)], axis=1).astype(bool)
    tri, k = np.nonzero(on)
    order = np.lexsort((rank[tri, k], pid[tri]))
    tri, k = tri[order], k[order]
    p = pid[tri]
    first = np.ones(len(p), bool)
    first[1:] = p[1:] != p[:-1]
    return tri, k, first


def offset_clip_z(st, ps, clip, tris, win_z_slope, enabled):
    """clip with z moved by the polygon offset of each vertex's polygon (rows per triangle
    corner: clip[tris].reshape(-1, 4))."""
    out = clip[tris].reshape(-1, 4).copy()
    if not enabled:
        return out
    near, far = st.depth_range
    if far == near:
        return out
    factor, units = st.polygon_offset
    dbits = st.ctx.fb.depth_bits
    r = 2.0 / ((1 << dbits) - 1) if dbits else 0.0     # as core/triangles.py (Mesa's r)
    o = factor * win_z_slope + units * r
    out[:, 2] += np.repeat(2.0 * o / (far - near), 3) * out[:, 3]
    return out


def draw_polygons(st, fb, ps, color, clip, attrs, tris, prov, edges):
    """Draw a batch of decomposed polygons under glPolygonMode; edges: (m,) masks or None."""
    tris = np.asarray(tris, np.int64)
    prov = np.asarray(prov, np.int64)
    if edges is None:
        edges = np.full(len(tris), ALL_EDGES, np.uint8)
    keep, front, mode = classify(st, clip, tris)
    fill = keep & (mode == E.GL_FILL)
    if fill.any():
        pipeline.draw_triangles(fb, ps, color, clip, attrs, tris[fill], prov[fill])
    lines = keep & (mode == E.GL_LINE)
    points = keep & (mode == E.GL_POINT)
    if not (lines.any() or points.any()):
        return
    attrs = face_colours(st, ps, attrs, tris, prov, front)      # (m, 3, k)
    slope = window_depth_slope(st, clip, tris)
    for sel, as_lines in ((lines, True), (points, False)):
        if not sel.any():
            continue
        t = tris[sel]
        pid, rank = (r[sel] for r in mesa_order(edges, as_lines))
        enabled = st.enabled[E.GL_POLYGON_OFFSET_LINE if as_lines else E.GL_POLYGON_OFFSET_POINT]
        c = np.ascontiguousarray(offset_clip_z(st, ps, clip, t, slope[sel], enabled))
        a = np.ascontiguousarray(attrs[sel].reshape(len(t) * 3, -1))
        e = edges[sel]
        if ps.i[S.I_CLIP_PLANES]:
            keep_t = _draw_cut_by_user_planes(fb, ps, color, c, a, e, as_lines)
            c = np.ascontiguousarray(c.reshape(-1, 3, 4)[keep_t].reshape(-1, 4))
            a = np.ascontiguousarray(a.reshape(-1, 3, a.shape[1])[keep_t].reshape(-1, a.shape[1]))
            e, pid, rank = e[keep_t], pid[keep_t], rank[keep_t]
        ti, k, first = ordered_edges(e, pid, rank)
        if as_lines:
            segs = np.stack([3 * ti + k, 3 * ti + (k + 1) % 3], axis=1).astype(np.int32)
            if len(segs):
                # Flat shading: the triangle's attributes are its provoking vertex's (set
                # in every corner by face_colours), so either end serves. The line stipple
                # restarts once per polygon and runs on over its triangles' edges (Mesa).
                pipeline.draw_lines_batch(fb, ps, color, c, a, segs, segs[:, 0].copy(), restarts=first)
        else:
            pc, pa = edge_start_points(c, a, 3 * ti + k, 3 * ti + (k + 1) % 3)
            if len(pc):
                pipeline.draw_points_batch(fb, ps, color, pc, pa, np.arange(len(pc), dtype=np.int32))


def edge_start_points(c, a, start, end):
    """Point mode's vertices of the clipped polygons: for each boundary edge start -> end
    (rows of clip positions c and attributes a), the start of its part inside the view
    volume; none for an edge wholly outside. A vertex where an edge enters the volume is a
    vertex of the clipped polygon starting a boundary edge, drawn as a point (as Mesa);
    where an edge leaves, the cut along the volume's face is no boundary edge. Returns
    (clip rows, attribute rows) of the points."""
    p0, p1 = c[start], c[end]
    d0, d1 = _frustum_distances(p0), _frustum_distances(p1)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = d0 / (d0 - d1)
    entering = (d0 < 0) & (d1 >= 0)
    leaving = (d0 >= 0) & (d1 < 0)
    t0 = np.max(np.where(entering, u, 0.0), axis=1, initial=0.0)
    t1 = np.min(np.where(leaving, u, 1.0), axis=1, initial=1.0)
    outside = ((d0 < 0) & (d1 < 0)).any(axis=1) | (t0 > t1)
    starts_in = (d0 >= 0).all(axis=1)
    keep = ~outside
    # Moved a hair along the edge, past the face it enters through: the rounding of the
    # intersection must not put the point back outside (where it would be discarded).
    t = np.where(starts_in, 0.0, np.minimum(t0 + 1e-12, t1))[keep, None]
    pc = p0[keep] + t * (p1[keep] - p0[keep])
    pa = a[start][keep] + t * (a[end][keep] - a[start][keep])
    return np.ascontiguousarray(pc), np.ascontiguousarray(pa)


def _frustum_distances(v):
    """(n, 6) signed distances of clip-space rows v to GL's view volume faces (>= 0 inside)."""
    x, y, z, w = v[:, 0], v[:, 1], v[:, 2], v[:, 3]
    return np.stack([w + x, w - x, w + y, w - y, w + z, w - z], axis=1)


def classify(st, clip, tris):
    """Per triangle: kept (not culled, not degenerate), front-facing, and the polygon mode
    of its face, decided on the polygon before it becomes lines or points (3.5.4)."""
    p = clip[tris]                                     # (m, 3, 4)
    x, y, w = p[..., 0], p[..., 1], p[..., 3]
    det = (x[:, 0] * (y[:, 1] * w[:, 2] - y[:, 2] * w[:, 1])
           - x[:, 1] * (y[:, 0] * w[:, 2] - y[:, 2] * w[:, 0])
           + x[:, 2] * (y[:, 0] * w[:, 1] - y[:, 1] * w[:, 0]))
    with np.errstate(all="ignore"):
        area = det / (w[:, 0] * w[:, 1] * w[:, 2])
    ccw_front = st.front_face == E.GL_CCW
    front = (area > 0) == ccw_front
    keep = np.isfinite(area) & (area != 0)
    if st.enabled[E.GL_CULL_FACE]:
        cf = st.cull_face
        keep &= ~((cf == E.GL_FRONT_AND_BACK) | ((cf == E.GL_FRONT) & front) | ((cf == E.GL_BACK) & ~front))
    mode = np.where(front, st.polygon_mode[0], st.polygon_mode[1])
    return keep, front, mode


def _draw_cut_by_user_planes(fb, ps, color, c, a, e, as_lines):
    """Polygons (triangle corners c, attributes a, edge masks e) that a user clip plane
    cuts are clipped here, one by one (only those along a cut), so that the edges the
    cut creates are boundary edges (spec 2.13) and drawn; returns the mask of the others,
    which core clips as lines and points. The pieces are drawn with the user planes off
    (they are clipped already; a cut edge lies on its plane, where rounding could reject
    it)."""
    cut, pieces = user_plane_pieces(ps, c, a, e)
    if pieces:
        cc, aa, segs, _, _ = piece_edges(pieces, as_lines)
        ps2 = without_user_planes(ps)
        if as_lines and len(segs):
            pipeline.draw_lines_batch(fb, ps2, color, cc, aa, segs, segs[:, 0].copy())
        elif not as_lines and len(segs):
            pipeline.draw_points_batch(fb, ps2, color, cc, aa, segs[:, 0].copy())
    return ~cut


def without_user_planes(ps):
    ps2 = copy.copy(ps)
    ps2.i = ps.i.copy()
    ps2.i[S.I_CLIP_PLANES] = 0
    return ps2


def user_plane_pieces(ps, c, a, e):
    """The triangles (corners c, attributes a, masks e) that the enabled user clip planes
    cut, clipped: returns (cut mask, [(triangle, rows (nv, 4 + k), edge flags (nv,))]),
    triangles wholly outside a plane giving no piece. A vertex where the polygon leaves a
    plane starts the cut edge (a boundary edge); one where it enters starts the rest of the
    original edge. Intersections are computed from the inside vertex, as core/clip.py does."""
    up = np.array([ps.f[S.F_CLIP_PLANE + 4 * p:S.F_CLIP_PLANE + 4 * p + 4]
                   for p in range(S.MAX_USER_PLANES) if int(ps.i[S.I_CLIP_PLANES]) >> p & 1])
    d = (c @ up.T).reshape(-1, 3, len(up))
    cut = ~(d >= 0).all(axis=(1, 2))
    outside = (d < 0).all(axis=1).any(axis=1)         # wholly outside one plane: nothing drawn
    pieces = []
    k = a.shape[1]
    rows = np.concatenate([c, a], axis=1).reshape(-1, 3, 4 + k)
    for t in np.flatnonzero(cut & ~outside):
        poly = [(rows[t, i], bool(e[t] >> i & 1)) for i in range(3)]
        for plane in up:
            if len(poly) < 3:
                break
            out = []
            for i, (va, fa) in enumerate(poly):
                vb = poly[(i + 1) % len(poly)][0]
                da, db = va[:4] @ plane, vb[:4] @ plane
                if da >= 0:
                    out.append((va, fa))
                if (da >= 0) != (db >= 0):
                    if da >= 0:     # leaving: the new vertex starts the cut edge
                        u = da / (da - db)
                        out.append((va + u * (vb - va), True))
                    else:           # entering: the rest of the original edge a -> b
                        u = db / (db - da)
                        out.append((vb + u * (va - vb), fa))
            poly = out
        if len(poly) >= 3:
            pieces.append((t, np.array([v for v, _ in poly]), np.array([f for _, f in poly], bool)))
    return cut, pieces


def piece_edges(pieces, as_lines):
    """The flagged edges of clipped pieces as segments into stacked rows, in Mesa's order
    for a clipped triangle (drawn as a polygon: lines from its first vertex round, points
    1, 0, 2, 3, ...). Returns (clip rows, attribute rows, segs (p, 2) int32, triangle of
    each segment (p,), first segment of its piece (p,) bool)."""
    vs, segs, tri, first = [], [], [], []
    n0 = 0
    for t, rows, flags in pieces:
        nv = len(rows)
        vs.append(rows)
        order = np.arange(nv)
        if not as_lines:
            # The polygon point ranks of mesa_order: vertex 1, 0, then 2, 3, ...; n = 3: 1, 2, 0.
            order = np.array([1, 2, 0]) if nv == 3 else np.array([1, 0] + list(range(2, nv)))
        lead = True
        for i in order:
            if flags[i]:
                segs.append((n0 + i, n0 + (i + 1) % nv))
                tri.append(t)
                first.append(lead)
                lead = False
        n0 += nv
    v = np.concatenate(vs)
    return (np.ascontiguousarray(v[:, :4]), np.ascontiguousarray(v[:, 4:]),
            np.array(segs, np.int32).reshape(-1, 2), np.array(tri, np.int64), np.array(first, bool))


def face_colours(st, ps, attrs, tris, prov, front, ncol=None):
    """Per-corner attributes (m, 3, k): back faces take the back colour (two-sided lighting)
    and, under flat shading, every corner takes the provoking vertex's colour columns (the
    first ncol; default: those before the state's smooth columns)."""
    a = attrs[tris].copy()
    k = attrs.shape[1]
    if st.two_sided_color and k >= 8:
        b = a[~front]
        a[~front] = np.concatenate([b[..., 4:8], b[..., 0:4], b[..., 8:]], axis=-1)
    if ps.i[S.I_FLAT]:
        if ncol is None:
            ncol = int(min(k, ps.i[S.I_SMOOTH_FROM]))
        pv = attrs[prov]
        if st.two_sided_color and k >= 8:
            pv = pv.copy()
            pv[~front, 0:4] = attrs[prov][~front, 4:8]
        a[..., :ncol] = pv[:, None, :ncol]
    return a


def window_depth_slope(st, clip, tris):
    """max(|dz/dx|, |dz/dy|) of each triangle's window-space depth plane (0 where any w <= 0)."""
    p = clip[tris]
    w = p[..., 3]
    with np.errstate(all="ignore"):
        vx, vy, vw, vh = st.viewport
        near, far = st.depth_range
        xw = vw * 0.5 * (p[..., 0] / w)
        yw = vh * 0.5 * (p[..., 1] / w)
        zw = (far - near) * 0.5 * (p[..., 2] / w)
        dx1, dy1, dz1 = xw[:, 1] - xw[:, 0], yw[:, 1] - yw[:, 0], zw[:, 1] - zw[:, 0]
        dx2, dy2, dz2 = xw[:, 2] - xw[:, 0], yw[:, 2] - yw[:, 0], zw[:, 2] - zw[:, 0]
        det = dx1 * dy2 - dx2 * dy1
        dzdx = (dz1 * dy2 - dz2 * dy1) / det
        dzdy = (dz2 * dx1 - dz1 * dx2) / det
        s = np.maximum(np.abs(dzdx), np.abs(dzdy))
    return np.where(np.isfinite(s) & (w > 0).all(axis=1), s, 0.0)


__all__ = ["glPolygonMode", "glEdgeFlag", "glEdgeFlagv"]
