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
    """(m, 3) uint8 masks of the polygon edges among the decomposed triangles' edges
    (bit e: edge from vertex e to vertex (e + 1) % 3), in glemu.immediate.decompose's order.
    Read-only (cached)."""
    if mode == E.GL_QUADS:
        q = n // 4
        m = np.tile(np.array([0b011, 0b110], np.uint8), q)
    elif mode == E.GL_QUAD_STRIP:
        q = max((n - 2) // 2, 0)
        m = np.tile(np.array([0b011, 0b110], np.uint8), q)
    elif mode == E.GL_POLYGON:
        t = max(n - 2, 0)
        m = np.full(t, 0b010, np.uint8)
        if t:
            m[0] |= 0b001
            m[-1] |= 0b100
    elif mode == E.GL_TRIANGLES:
        m = np.full(n // 3, ALL_EDGES, np.uint8)
    else:   # strips and fans: every triangle is its own polygon
        m = np.full(max(n - 2, 0), ALL_EDGES, np.uint8)
    m.flags.writeable = False
    return m


def edge_masks(mode, n, idx, flags):
    """Per-triangle boundary masks of n vertices decomposed into idx, with the vertices'
    edge flags applied (flags: per-vertex bools, or None when all are TRUE)."""
    m = boundary_edges(mode, n)
    if flags is None or mode not in (E.GL_TRIANGLES, E.GL_QUADS, E.GL_POLYGON):
        return m
    f = np.asarray(flags, bool)[idx]          # flag of each edge's first vertex
    return m & (f[:, 0] * 1 | f[:, 1] * 2 | f[:, 2] * 4).astype(np.uint8)


def _offset_clip_z(st, ps, clip, tris, win_z_slope, enabled):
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
    fill = keep & (mode == E.GL_FILL)
    if fill.any():
        pipeline.draw_triangles(fb, ps, color, clip, attrs, tris[fill], prov[fill])
    lines = keep & (mode == E.GL_LINE)
    points = keep & (mode == E.GL_POINT)
    if not (lines.any() or points.any()):
        return
    attrs = _face_colours(st, ps, attrs, tris, prov, front)      # (m, 3, k)
    slope = _window_depth_slope(st, clip, tris)
    for sel, as_lines in ((lines, True), (points, False)):
        if not sel.any():
            continue
        t = tris[sel]
        enabled = st.enabled[E.GL_POLYGON_OFFSET_LINE if as_lines else E.GL_POLYGON_OFFSET_POINT]
        c = np.ascontiguousarray(_offset_clip_z(st, ps, clip, t, slope[sel], enabled))
        a = np.ascontiguousarray(attrs[sel].reshape(len(t) * 3, -1))
        e = edges[sel]
        if ps.i[S.I_CLIP_PLANES]:
            keep_t = _draw_cut_by_user_planes(fb, ps, color, c, a, e, as_lines)
            c = np.ascontiguousarray(c.reshape(-1, 3, 4)[keep_t].reshape(-1, 4))
            a = np.ascontiguousarray(a.reshape(-1, 3, a.shape[1])[keep_t].reshape(-1, a.shape[1]))
            e = e[keep_t]
            t = t[keep_t]
        base = np.arange(len(t)) * 3
        picks = [(base + k, (e >> k) & 1) for k in range(3)]
        if as_lines:
            segs = np.concatenate([np.stack([b, base + (k + 1) % 3], axis=1)[m.astype(bool)]
                                   for k, (b, m) in enumerate(picks)]).astype(np.int32)
            if len(segs):
                # Flat shading: the triangle's attributes are its provoking vertex's (set
                # in every corner by _face_colours), so either end serves.
                pipeline.draw_lines_batch(fb, ps, color, c, a, segs, segs[:, 0].copy())
        else:
            pts = np.sort(np.concatenate([b[m.astype(bool)] for b, m in picks])).astype(np.int32)
            if len(pts):
                pipeline.draw_points_batch(fb, ps, color, c, a, pts)


def _draw_cut_by_user_planes(fb, ps, color, c, a, e, as_lines):
    """Polygons (triangle corners c, attributes a, edge masks e) that a user clip plane
    cuts are clipped here, one by one (only those along a cut), so that the edges the
    cut creates are boundary edges (spec 2.13) and drawn; returns the mask of the others,
    which core clips as lines and points. Intersections are computed from the inside
    vertex, as core/clip.py does; the pieces are drawn with the user planes off (they
    are clipped already; a cut edge lies on its plane, where rounding could reject it)."""
    up = np.array([ps.f[S.F_CLIP_PLANE + 4 * p:S.F_CLIP_PLANE + 4 * p + 4]
                   for p in range(S.MAX_USER_PLANES) if int(ps.i[S.I_CLIP_PLANES]) >> p & 1])
    d = (c @ up.T).reshape(-1, 3, len(up))
    cut = ~(d >= 0).all(axis=(1, 2))
    outside = (d < 0).all(axis=1).any(axis=1)         # wholly outside one plane: nothing drawn
    todo = np.flatnonzero(cut & ~outside)
    if len(todo):
        k = a.shape[1]
        rows = np.concatenate([c, a], axis=1).reshape(-1, 3, 4 + k)
        vs, segs, pts = [], [], []
        for t in todo:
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
            if len(poly) < 3:
                continue
            n0 = len(vs)
            for i, (v, f) in enumerate(poly):
                vs.append(v)
                if f:
                    segs.append((n0 + i, n0 + (i + 1) % len(poly)))
                    pts.append(n0 + i)
        if vs:
            v = np.array(vs)
            cc = np.ascontiguousarray(v[:, :4])
            aa = np.ascontiguousarray(v[:, 4:])
            ps2 = copy.copy(ps)
            ps2.i = ps.i.copy()
            ps2.i[S.I_CLIP_PLANES] = 0
            if as_lines and segs:
                sg = np.array(segs, np.int32)
                pipeline.draw_lines_batch(fb, ps2, color, cc, aa, sg, sg[:, 0].copy())
            elif not as_lines and pts:
                pipeline.draw_points_batch(fb, ps2, color, cc, aa, np.array(pts, np.int32))
    return ~cut


def _face_colours(st, ps, attrs, tris, prov, front):
    """Per-corner attributes (m, 3, k): back faces take the back colour (two-sided lighting)
    and, under flat shading, every corner takes the provoking vertex's colour columns."""
    a = attrs[tris].copy()
    k = attrs.shape[1]
    if st.two_sided_color and k >= 8:
        b = a[~front]
        a[~front] = np.concatenate([b[..., 4:8], b[..., 0:4], b[..., 8:]], axis=-1)
    if ps.i[S.I_FLAT]:
        ncol = int(min(k, ps.i[S.I_SMOOTH_FROM])) if hasattr(S, "I_SMOOTH_FROM") else k
        pv = attrs[prov]
        if st.two_sided_color and k >= 8:
            pv = pv.copy()
            pv[~front, 0:4] = attrs[prov][~front, 4:8]
        a[..., :ncol] = pv[:, None, :ncol]
    return a


def _window_depth_slope(st, clip, tris):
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
