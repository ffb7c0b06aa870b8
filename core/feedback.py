"""Feedback (spec 5.3): primitives clipped, projected and culled, returned instead of drawn.

The geometry stages are those of the rasterizers (core/triangles.py setup_triangles,
core/points_lines.py) with one difference: x and y are clipped against the real view
volume (guard factors 1.0), since feedback reports the clipped primitive itself, where
drawing only needs its pixels (core/clip.py explains the guard band). User clip planes
apply as they do when drawing.

Vertices come back as rows (x_win, y_win, z_win, w_clip, attributes...): window x, y and
depth in [n, f] as the rasterizers compute them, and the clip-space w, which the
GL_4D_COLOR_TEXTURE type reports as the fourth coordinate (Mesa does the same: a vertex
with clip w = 2 gives w = 2).

Attributes: columns 0..ncol-1 are colours (RGBA, or front then back RGBA when two-sided
colour is on: ncol = 8), the columns after them (texture coordinates) are carried along.
Output rows hold one RGBA followed by those further columns.

Colours are the per-vertex (lit, clamped) attributes; under flat shading every vertex of
a primitive reports the provoking vertex's colour (spec 2.14.7: flat shading happens
before clipping, and feedback returns the colours after it).
"""
import numpy as np
from numba import njit

from . import codes as C
from . import state as S
from .clip import (ALL_PLANES, MAX_CLIP_VERTS, N_FIXED_PLANES, clip_polygon_user, load_vertex, outcode_user,
                   plane_distance_user, to_window,
                   user_planes)


@njit(cache=True)
def _window_row(dst, row, v, fst, ncomp):
    """dst[row] = (window x, y, z, clip w, attributes) of clip-space row v (x y z w attrs)."""
    xw, yw, zw, _ = to_window(v, fst)
    dst[row, 0] = xw
    dst[row, 1] = yw
    dst[row, 2] = zw
    dst[row, 3] = v[3]
    for c in range(4, ncomp):
        dst[row, c] = v[c]


@njit(cache=True)
def _copy_out(dst, row, w, ncol, k):
    """dst[row] = window position, front RGBA and the attributes after the colours."""
    for c in range(8):
        dst[row, c] = w[c]
    for c in range(k - ncol):
        dst[row, 8 + c] = w[4 + ncol + c]


@njit(cache=True)
def feedback_triangles(clip, attrs, ncol, tris, prov, ist, fst):
    """Clip each triangle against the view volume, project and cull it.

    Returns (counts, verts): counts[t] is the number of vertices of triangle t's clipped
    polygon (0 when it was clipped away or culled); verts[t * MAX_CLIP_VERTS + j] is its
    vertex j (x_win, y_win, z_win, w_clip, RGBA, further attributes), in the order
    Sutherland-Hodgman leaves them (the original vertex order, cut where it leaves the
    volume)."""
    k = attrs.shape[1]
    m = tris.shape[0]
    ncomp = 4 + k
    zmin = fst[S.F_Z_CLIP_MIN]
    up = user_planes(ist, fst)
    flat = ist[S.I_FLAT] != 0
    cull = ist[S.I_CULL]
    front_pos = ist[S.I_FRONT_POSITIVE] != 0
    two_sided = ist[S.I_TWO_SIDED_COLOR] != 0 and ncol >= 8
    nout = 8 + k - ncol
    counts = np.zeros(m, np.int64)
    verts = np.zeros((m * MAX_CLIP_VERTS, nout))
    poly = np.empty((MAX_CLIP_VERTS, ncomp))
    tmp = np.empty((MAX_CLIP_VERTS, ncomp))
    win = np.empty((MAX_CLIP_VERTS, ncomp))
    for t in range(m):
        c_and = ALL_PLANES
        c_or = 0
        for v in range(3):
            load_vertex(poly, v, clip, attrs, tris[t, v])
            if flat:
                for c in range(ncol):
                    poly[v, 4 + c] = attrs[prov[t], c]
            oc = outcode_user(poly[v], 1.0, 1.0, zmin, up)
            c_and &= oc
            c_or |= oc
        if c_and != 0:
            continue
        nv = 3
        if c_or != 0:
            nv = clip_polygon_user(poly, nv, tmp, 1.0, 1.0, zmin, c_or, up)
            if nv < 3:
                continue
        ok = True
        for v in range(nv):
            _window_row(win, v, poly[v], fst, ncomp)
            if not (win[v, 0] == win[v, 0] and win[v, 1] == win[v, 1] and win[v, 2] == win[v, 2]):
                ok = False
        if not ok:
            continue
        # Facing from the signed window area of the clipped polygon (spec 2.14.1).
        area = 0.0
        for v in range(1, nv - 1):
            area += ((win[v, 0] - win[0, 0]) * (win[v + 1, 1] - win[0, 1])
                     - (win[v + 1, 0] - win[0, 0]) * (win[v, 1] - win[0, 1]))
        front = (area > 0.0) == front_pos
        if cull == C.CULL_ALL or (cull == C.CULL_FRONT and front) or (cull == C.CULL_BACK and not front):
            continue
        # Two-sided colour: a back face reports the back colour (attribute columns 4..7).
        col0 = 8 if two_sided and not front else 4
        base = t * MAX_CLIP_VERTS
        for v in range(nv):
            for c in range(4):
                verts[base + v, c] = win[v, c]
            for c in range(4):
                verts[base + v, 4 + c] = win[v, col0 + c]
            for c in range(k - ncol):
                verts[base + v, 8 + c] = win[v, 4 + ncol + c]
        counts[t] = nv
    return counts, verts


@njit(cache=True)
def _clip_segment_mesa(a, b, zmin, up):
    """Mesa's line clip (gallium draw_pipe_clip.c do_clip_line): (t0, t1), the parts cut
    off the segment a->b at a's end and at b's end, as fractions of its length; the
    segment is discarded when t0 + t1 >= 1 (so a piece of zero length left on a plane
    is too), or (1, 1) when a distance is NaN or both ends are outside one plane."""
    t0 = 0.0
    t1 = 0.0
    for p in range(N_FIXED_PLANES + up.shape[0]):
        da = plane_distance_user(a, p, 1.0, 1.0, zmin, up)
        db = plane_distance_user(b, p, 1.0, 1.0, zmin, up)
        if not (da == da and db == db) or (da < 0.0 and db < 0.0):
            return 1.0, 1.0
        if db < 0.0:
            t1 = max(t1, db / (db - da))
        if da < 0.0:
            t0 = max(t0, da / (da - db))
    return t0, t1


@njit(cache=True)
def feedback_lines(clip, attrs, ncol, segs, prov, ist, fst):
    """Clip each segment against the view volume and project it.

    Returns (keep, verts): keep[s] is 1 when segment s survives clipping; verts[2s] and
    verts[2s + 1] are its clipped end points (x_win, y_win, z_win, w_clip, colour). Clipped
    as Mesa clips (_clip_segment_mesa)."""
    k = attrs.shape[1]
    m = segs.shape[0]
    ncomp = 4 + k
    zmin = fst[S.F_Z_CLIP_MIN]
    up = user_planes(ist, fst)
    flat = ist[S.I_FLAT] != 0
    nout = 8 + k - ncol
    keep = np.zeros(m, np.int64)
    verts = np.zeros((2 * m, nout))
    ends = np.empty((2, ncomp))
    cut = np.empty((2, ncomp))
    win = np.empty((2, ncomp))
    for s in range(m):
        for e in range(2):
            load_vertex(ends, e, clip, attrs, segs[s, e])
            if flat:
                for c in range(ncol):
                    ends[e, 4 + c] = attrs[prov[s], c]
        t0, t1 = _clip_segment_mesa(ends[0], ends[1], zmin, up)
        if t0 + t1 >= 1.0:
            continue
        for c in range(ncomp):
            d = ends[1, c] - ends[0, c]
            cut[0, c] = ends[0, c] + t0 * d if t0 > 0.0 else ends[0, c]
            cut[1, c] = ends[1, c] - t1 * d if t1 > 0.0 else ends[1, c]
        for e in range(2):
            _window_row(win, e, cut[e], fst, ncomp)
            _copy_out(verts, 2 * s + e, win[e], ncol, k)
        keep[s] = 1
    return keep, verts


@njit(cache=True)
def feedback_points(clip, attrs, ncol, idx, ist, fst):
    """Points inside the view volume (the others are discarded whole, spec 2.12), projected.

    Returns (keep, verts) as feedback_lines does, one row per point."""
    k = attrs.shape[1]
    m = idx.shape[0]
    ncomp = 4 + k
    zmin = fst[S.F_Z_CLIP_MIN]
    up = user_planes(ist, fst)
    nout = 8 + k - ncol
    keep = np.zeros(m, np.int64)
    verts = np.zeros((m, nout))
    row = np.empty((1, ncomp))
    win = np.empty((1, ncomp))
    for p in range(m):
        load_vertex(row, 0, clip, attrs, idx[p])
        if outcode_user(row[0], 1.0, 1.0, zmin, up) != 0:
            continue
        _window_row(win, 0, row[0], fst, ncomp)
        _copy_out(verts, p, win[0], ncol, k)
        keep[p] = 1
    return keep, verts


# Mesa's draw module clips against the view volume in this order of glemu's plane numbers
# (core/clip.py plane_distance_user): x <= w, x >= -w, y <= w, y >= -w, near, far, then the
# user planes; its clip-mask bits are numbered so (gallium draw_context.c, plane[0..5]).
_MESA_PLANE_ORDER = (3, 2, 5, 4, 0, 1)


@njit(cache=True)
def _mesa_plane(k):
    """glemu's number of the plane Mesa clips against k-th."""
    return _MESA_PLANE_ORDER[k] if k < N_FIXED_PLANES else k


@njit(cache=True)
def _clip_polygon_mesa(poly, nv, tmp, zmin, codes_or, up, ids, pedge, vedge):
    """Sutherland-Hodgman in Mesa's plane order (gallium draw_pipe_clip.c do_clip_tri):
    each pass starts at the polygon's vertex 0 and keeps it in place, so the clipped
    polygon's vertex 0 is the first kept original vertex or cut point. Returns the vertex
    count; the polygon is left in poly.

    Carried along per vertex, as Mesa does: ids (the batch vertex, -1 for a cut point),
    pedge (the polygon edge starting there is a boundary edge) and vedge (the vertex's
    edge flag): a cut where the polygon leaves the volume starts the edge along the cut,
    which is a boundary edge only for a user plane (vedge 0 for the view volume's faces,
    Mesa's NVIDIA-like rule); a cut where it comes back in continues the cut edge."""
    ncomp = poly.shape[1]
    tid = np.empty(MAX_CLIP_VERTS, np.int64)
    tpe = np.empty(MAX_CLIP_VERTS, np.int64)
    tve = np.empty(MAX_CLIP_VERTS, np.int64)
    for k in range(N_FIXED_PLANES + up.shape[0]):
        p = _mesa_plane(k)
        if not (codes_or >> p) & 1:
            continue
        if nv < 3:
            return 0
        user = p >= N_FIXED_PLANES
        out = 0
        for a in range(nv):
            b = a + 1 if a + 1 < nv else 0
            da = plane_distance_user(poly[a], p, 1.0, 1.0, zmin, up)
            db = plane_distance_user(poly[b], p, 1.0, 1.0, zmin, up)
            if not (da == da and db == db and abs(da) < np.inf and abs(db) < np.inf):
                return 0        # Mesa discards a polygon with a NaN or infinite distance
            a_in = da >= 0.0
            b_in = db >= 0.0
            if a_in:
                if out >= MAX_CLIP_VERTS:
                    return 0
                for c in range(ncomp):
                    tmp[out, c] = poly[a, c]
                tid[out], tpe[out], tve[out] = ids[a], pedge[a], vedge[a]
                out += 1
            if a_in != b_in:
                if out >= MAX_CLIP_VERTS:
                    return 0
                # As Mesa: from the end nearer the plane (the inside one on a tie).
                if abs(db) < abs(da) or (abs(db) == abs(da) and b_in):
                    ii, oo, di, do = b, a, db, da
                else:
                    ii, oo, di, do = a, b, da, db
                t = di / (di - do)
                for c in range(ncomp):
                    tmp[out, c] = poly[ii, c] + t * (poly[oo, c] - poly[ii, c])
                tid[out] = -1
                if a_in:            # leaving the volume
                    tpe[out] = 1 if user else pedge[a]
                    tve[out] = 1 if user else 0
                else:               # coming back in
                    tpe[out] = pedge[a]
                    tve[out] = vedge[a]
                out += 1
        nv = out
        for v in range(nv):
            for c in range(ncomp):
                poly[v, c] = tmp[v, c]
            ids[v], pedge[v], vedge[v] = tid[v], tpe[v], tve[v]
    return nv


# Record kinds of feedback_polygons_mesa.
REC_POINT, REC_LINE, REC_LINE_RESET, REC_POLYGON = 0, 1, 2, 3
# Modes of a face.
MODE_FILL, MODE_LINE, MODE_POINT = 0, 1, 2
# Triangle flags (Mesa's DRAW_PIPE_EDGE_FLAG_0..2, DRAW_PIPE_RESET_STIPPLE): bit k, the
# edge from vertex k to vertex k + 1 (mod 3) is a boundary edge; the stipple reset.
FLAG_RESET = 8


@njit(cache=True)
def _emit_row(rows, r, win, v, col0, ncol, k):
    for c in range(4):
        rows[r, c] = win[v, c]
    for c in range(4):
        rows[r, 4 + c] = win[v, col0 + c]
    for c in range(k - ncol):
        rows[r, 8 + c] = win[v, 4 + ncol + c]


@njit(cache=True)
def _offset_depths(z0, z1, z2, a, b, det, factor):
    """The window depths plus factor * max(|dz/dx|, |dz/dy|), with dz/dx = a / det and
    dz/dy = b / det, each clamped to [0, 1] as gallium's draw_pipe_offset.c does in
    float: for a zero-area triangle the slopes are infinite (or NaN where a or b is 0
    too), which puts the depths at 1 (or 0, NaN clamping to 0)."""
    if det != 0.0:
        sx, sy = abs(a / det), abs(b / det)
    else:
        sx = np.inf if a != 0.0 else np.nan
        sy = np.inf if b != 0.0 else np.nan
    mult = sx if sx > sy else sy
    dz = mult * factor if mult == mult and not (mult == np.inf and factor == 0.0) else np.nan
    out = np.empty(3)
    zs = (z0, z1, z2)
    for i in range(3):
        z = zs[i] + dz
        out[i] = 0.0 if z != z else min(max(z, 0.0), 1.0)
    return out[0], out[1], out[2]


@njit(cache=True)
def feedback_polygons_mesa(clip, attrs, ncol, tris, prov, flags, modes, need_det, offset, pending, ist, fst):
    """Feedback of triangles as Mesa's draw pipeline emits them (gallium draw_pipe_clip.c,
    _cull.c, _twoside.c, _offset.c, _unfilled.c, and the feedback stage of
    state_tracker/st_cb_feedback.c); tris in Mesa's vertex order with its flags
    (glemu/feedback.py mesa_vertex_order).

    - A triangle inside the view volume goes on as it is. One that a plane cuts is clipped
      (_clip_polygon_mesa) into v0..vn-1, which goes on as the triangles (v[i-1], v[i], v0),
      i = 2..n-1, degenerate ones included, the first with the stipple reset.
    - need_det: Mesa's cull stage runs (culling, two-sided colour, a polygon offset or a
      polygon mode on): it drops zero-area triangles and decides facing per triangle.
      modes[0], modes[1]: the front and back faces' MODE_*.
    - offset (on for fill, line, point; factor): Mesa offsets the window depth of each
      triangle's copies of its vertices by factor * max(|dz/dx|, |dz/dy|) (no units: the
      feedback context has no depth buffer resolution to scale them by), clamped to [0, 1].
    - Line mode: the edges c-a, a-b, b-c of each triangle (a b c) whose flag is set; the
      first line after a triangle with the stipple reset is a GL_LINE_RESET_TOKEN
      (pending: such a reset not yet consumed, carried in and out). Point mode: the
      vertices a, b, c starting such edges.

    Returns (n_records, kinds, n_rows, rows, pending): record j has kind kinds[j]
    (REC_*) and takes 1, 2 or 3 consecutive rows (x_win, y_win, z_win, w_clip, RGBA,
    further attributes)."""
    k = attrs.shape[1]
    m = tris.shape[0]
    ncomp = 4 + k
    zmin = fst[S.F_Z_CLIP_MIN]
    up = user_planes(ist, fst)
    flat = ist[S.I_FLAT] != 0
    cull = ist[S.I_CULL]
    front_pos = ist[S.I_FRONT_POSITIVE] != 0
    two_sided = ist[S.I_TWO_SIDED_COLOR] != 0 and ncol >= 8
    any_offset = offset[0] != 0.0 or offset[1] != 0.0 or offset[2] != 0.0
    nout = 8 + k - ncol
    cap = m * (MAX_CLIP_VERTS - 2)
    kinds = np.zeros(3 * cap, np.int64)
    rows = np.zeros((6 * cap, nout))
    poly = np.empty((MAX_CLIP_VERTS, ncomp))
    tmp = np.empty((MAX_CLIP_VERTS, ncomp))
    win = np.empty((MAX_CLIP_VERTS, ncomp))
    ids = np.empty(MAX_CLIP_VERTS, np.int64)
    pedge = np.empty(MAX_CLIP_VERTS, np.int64)
    vedge = np.empty(MAX_CLIP_VERTS, np.int64)
    n_rec = 0
    n_rows = 0
    for t in range(m):
        c_and = ALL_PLANES
        c_or = 0
        for v in range(3):
            load_vertex(poly, v, clip, attrs, tris[t, v])
            if flat:
                for c in range(ncol):
                    poly[v, 4 + c] = attrs[prov[t], c]
            ids[v] = tris[t, v]
            pedge[v] = (flags[t] >> v) & 1
            vedge[v] = 1
            oc = outcode_user(poly[v], 1.0, 1.0, zmin, up)
            c_and &= oc
            c_or |= oc
        if c_and != 0:
            continue
        nv = 3
        if c_or != 0:
            nv = _clip_polygon_mesa(poly, nv, tmp, zmin, c_or, up, ids, pedge, vedge)
            if nv < 3:
                continue
        ok = True
        for v in range(nv):
            _window_row(win, v, poly[v], fst, ncomp)
            if not (win[v, 0] == win[v, 0] and win[v, 1] == win[v, 1] and win[v, 2] == win[v, 2]):
                ok = False
        if not ok:
            continue
        tflags = flags[t]
        if c_or != 0:
            # Mesa's emit_poly: the cut polygon's edges as the fan triangles' flags.
            tflags = FLAG_RESET | (4 if pedge[0] else 0) | 1
        for j in range(nv - 2):
            if c_or == 0:
                i0, i1, i2 = 0, 1, 2
            else:
                i0, i1, i2 = j + 1, j + 2, 0
                if j > 0:
                    tflags = 1
                if not pedge[i0]:
                    tflags &= ~1
                if j == nv - 3 and pedge[i1]:
                    tflags |= 2
            ex, ey, ez = win[i0, 0] - win[i2, 0], win[i0, 1] - win[i2, 1], win[i0, 2] - win[i2, 2]
            fx, fy, fz = win[i1, 0] - win[i2, 0], win[i1, 1] - win[i2, 1], win[i1, 2] - win[i2, 2]
            det = ex * fy - ey * fx             # > 0: counter-clockwise in GL's y-up window
            # Facing. A zero-area triangle (Mesa 22, measured) keeps the front colour; with
            # culling on it is a back face (culled so, and in the back face's polygon mode),
            # with culling off it takes the polygon mode of a clockwise triangle.
            front = (det > 0.0) == front_pos
            if det == 0.0 and cull != C.CULL_NONE:
                front = False
            if need_det:
                if cull == C.CULL_ALL or (cull == C.CULL_FRONT and front) or (cull == C.CULL_BACK and not front):
                    continue
            mode = modes[0] if front else modes[1]
            z0, z1, z2 = win[i0, 2], win[i1, 2], win[i2, 2]
            if any_offset and offset[mode] != 0.0:
                win[i0, 2], win[i1, 2], win[i2, 2] = _offset_depths(
                    z0, z1, z2, ey * fz - ez * fy, ez * fx - ex * fz, det, offset[3])
            # Two-sided colour: a back face reports the back colour (attribute columns 4..7).
            col0 = 8 if two_sided and not front and det != 0.0 else 4
            if mode == MODE_FILL:
                kinds[n_rec] = REC_POLYGON
                n_rec += 1
                for v in (i0, i1, i2):
                    _emit_row(rows, n_rows, win, v, col0, ncol, k)
                    n_rows += 1
            elif mode == MODE_LINE:
                if tflags & FLAG_RESET:
                    pending = 1
                for e in range(3):
                    # Mesa's order: c-a (flag 2), a-b (flag 0), b-c (flag 1).
                    f = (e + 2) % 3
                    a = i0 if f == 0 else (i1 if f == 1 else i2)
                    b = i1 if f == 0 else (i2 if f == 1 else i0)
                    if (tflags >> f) & 1 and vedge[a]:
                        kinds[n_rec] = REC_LINE_RESET if pending else REC_LINE
                        pending = 0
                        n_rec += 1
                        _emit_row(rows, n_rows, win, a, col0, ncol, k)
                        _emit_row(rows, n_rows + 1, win, b, col0, ncol, k)
                        n_rows += 2
            else:
                for f in range(3):
                    a = i0 if f == 0 else (i1 if f == 1 else i2)
                    if (tflags >> f) & 1 and vedge[a]:
                        kinds[n_rec] = REC_POINT
                        n_rec += 1
                        _emit_row(rows, n_rows, win, a, col0, ncol, k)
                        n_rows += 1
            # The offset went to this triangle's copies of the vertices only.
            win[i0, 2], win[i1, 2], win[i2, 2] = z0, z1, z2
    return n_rec, kinds, n_rows, rows, pending
