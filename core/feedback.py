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
from .points_lines import _clip_segment_user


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
def feedback_lines(clip, attrs, ncol, segs, prov, ist, fst):
    """Clip each segment against the view volume and project it.

    Returns (keep, verts): keep[s] is 1 when segment s survives clipping; verts[2s] and
    verts[2s + 1] are its clipped end points (x_win, y_win, z_win, w_clip, colour)."""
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
        t0, t1 = _clip_segment_user(ends[0], ends[1], 1.0, 1.0, zmin, up)
        if t0 > t1:
            continue
        for c in range(ncomp):
            d = ends[1, c] - ends[0, c]
            cut[0, c] = ends[0, c] + t0 * d if t0 > 0.0 else ends[0, c]
            cut[1, c] = ends[0, c] + t1 * d if t1 < 1.0 else ends[1, c]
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
def _clip_polygon_mesa(poly, nv, tmp, zmin, codes_or, up):
    """Sutherland-Hodgman in Mesa's plane order (gallium draw_pipe_clip.c do_clip_tri):
    each pass starts at the polygon's vertex 0 and keeps it in place, so the clipped
    polygon's vertex 0 is the first kept original vertex or cut point. Returns the vertex
    count; the polygon is left in poly."""
    ncomp = poly.shape[1]
    for k in range(N_FIXED_PLANES + up.shape[0]):
        p = _mesa_plane(k)
        if not (codes_or >> p) & 1:
            continue
        if nv < 3:
            return 0
        out = 0
        for a in range(nv):
            b = a + 1 if a + 1 < nv else 0
            da = plane_distance_user(poly[a], p, 1.0, 1.0, zmin, up)
            db = plane_distance_user(poly[b], p, 1.0, 1.0, zmin, up)
            a_in = da >= 0.0
            b_in = db >= 0.0
            if a_in:
                if out >= MAX_CLIP_VERTS:
                    return 0
                for c in range(ncomp):
                    tmp[out, c] = poly[a, c]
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
                out += 1
        nv = out
        for v in range(nv):
            for c in range(ncomp):
                poly[v, c] = tmp[v, c]
    return nv


@njit(cache=True)
def feedback_triangles_mesa(clip, attrs, ncol, tris, prov, need_det, ist, fst):
    """Feedback triangles as Mesa's draw pipeline emits them (gallium draw_pipe_clip.c,
    draw_pipe_cull.c): tris in Mesa's vertex order (glemu/feedback.py mesa_vertex_order).

    A triangle inside the view volume comes out as it is. One that a plane cuts is
    clipped (_clip_polygon_mesa) and its polygon v0..vn-1 comes out as the triangles
    (v[i-1], v[i], v0), i = 2..n-1, degenerate ones included. need_det: Mesa's cull stage
    is in the pipeline (culling, two-sided colour or a polygon offset on), which judges
    facing per emitted triangle and drops those of zero area.

    Returns (n, verts, src): rows 3j..3j+2 of verts are emitted triangle j's vertices
    (x_win, y_win, z_win, w_clip, RGBA, further attributes), src[j] its input triangle."""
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
    verts = np.zeros((3 * m * (MAX_CLIP_VERTS - 2), nout))
    src = np.zeros(m * (MAX_CLIP_VERTS - 2), np.int64)
    poly = np.empty((MAX_CLIP_VERTS, ncomp))
    tmp = np.empty((MAX_CLIP_VERTS, ncomp))
    win = np.empty((MAX_CLIP_VERTS, ncomp))
    n_out = 0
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
            nv = _clip_polygon_mesa(poly, nv, tmp, zmin, c_or, up)
            if nv < 3:
                continue
        ok = True
        for v in range(nv):
            _window_row(win, v, poly[v], fst, ncomp)
            if not (win[v, 0] == win[v, 0] and win[v, 1] == win[v, 1] and win[v, 2] == win[v, 2]):
                ok = False
        if not ok:
            continue
        # Facing of the whole (convex) polygon, for when no cull stage judges each piece.
        area = 0.0
        for v in range(1, nv - 1):
            area += ((win[v, 0] - win[0, 0]) * (win[v + 1, 1] - win[0, 1])
                     - (win[v + 1, 0] - win[0, 0]) * (win[v, 1] - win[0, 1]))
        for j in range(nv - 2):
            if c_or == 0:
                i0, i1, i2 = 0, 1, 2
            else:
                i0, i1, i2 = j + 1, j + 2, 0
            front = (area > 0.0) == front_pos
            if need_det:
                a = ((win[i1, 0] - win[i0, 0]) * (win[i2, 1] - win[i0, 1])
                     - (win[i2, 0] - win[i0, 0]) * (win[i1, 1] - win[i0, 1]))
                if a == 0.0:
                    continue
                front = (a > 0.0) == front_pos
                if cull == C.CULL_ALL or (cull == C.CULL_FRONT and front) or (cull == C.CULL_BACK and not front):
                    continue
            # Two-sided colour: a back face reports the back colour (attribute columns 4..7).
            col0 = 8 if two_sided and not front else 4
            for r in range(3):
                v = i0 if r == 0 else (i1 if r == 1 else i2)
                row = 3 * n_out + r
                for c in range(4):
                    verts[row, c] = win[v, c]
                for c in range(4):
                    verts[row, 4 + c] = win[v, col0 + c]
                for c in range(k - ncol):
                    verts[row, 8 + c] = win[v, 4 + ncol + c]
            src[n_out] = t
            n_out += 1
    return n_out, verts, src
