"""Numba kernels of the GLU tessellator (glemu/tess.py): the intersection search and three
sweeps over a planar set of non-crossing segments, in the lexicographic (s, then t) order
that libGLU's sweep uses too (so a vertical edge runs from its lower end to its upper end).

The sweeps keep the active edges in an array ordered bottom to top; the gap above an active
edge is described by values stored under that edge's id (the gap below the lowest edge is
the unbounded outside). A vertex's left edges (those ending at it) are found by scanning the
active array, its right edges (starting at it) come sorted bottom to top; it then replaces
the first by the second. The active array is short next to the vertex count for the
outlines and silhouettes GLU is fed, so the scan costs little.

1. sweep_windings: the winding number of every gap, hence of both sides of every segment.
2. monotone_diagonals: de Berg et al.'s partition of the kept region (bounded by the
   boundary edges, inside on alternate sides) into s-monotone pieces, generalised to
   vertices with any number of edges (contours touching at a vertex): a vertex inside a kept
   gap with no left edge, and the next vertex after a vertex that merged two kept gaps, get
   a diagonal to the gap's helper (its last vertex).
3. triangulate_monotone: the stack triangulation of each monotone piece, run for all pieces
   at once in one sweep (each kept gap carries its piece's reflex chain).
Orientation signs are exact (_side), so that the sweeps agree with themselves on the nearly
collinear vertices that rounded crossing points make.
"""
import math

import numpy as np
from numba import njit

from core import compile_notice

compile_notice.install("glemu.")   # the tessellator's kernels compile on a first run too

_LOWER, _UPPER, _START = 0, 1, 2


@njit(cache=True, inline="always")
def _orient(ax, ay, bx, by, cx, cy):
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@njit(cache=True, inline="always")
def _two_sum(a, b):
    x = a + b
    bv = x - a
    return x, (a - (x - bv)) + (b - bv)


@njit(cache=True, inline="always")
def _two_prod(a, b):
    """a * b = x + y exactly (Dekker's split; no FMA needed)."""
    x = a * b
    c = 134217729.0 * a
    ahi = c - (c - a)
    alo = a - ahi
    c = 134217729.0 * b
    bhi = c - (c - b)
    blo = b - bhi
    return x, alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo)


@njit(cache=True)
def _side(ax, ay, bx, by, cx, cy):
    """The exact sign of _orient (1: c left of a -> b, 0: on the line, -1: right). The sweeps
    need consistent answers for the nearly collinear vertices that rounded crossing points
    make; the float result is used when its error bound (Shewchuk's ccwerrboundA) allows,
    otherwise the six products of the expanded determinant are summed exactly."""
    l = (bx - ax) * (cy - ay)
    r = (by - ay) * (cx - ax)
    det = l - r
    if abs(det) > 3.3306690738754716e-16 * (abs(l) + abs(r)):
        return 1 if det > 0 else -1
    terms = np.empty(12)
    k = 0
    for a, b in ((bx, cy), (bx, -ay), (ax, -cy), (by, -cx), (by, ax), (ay, cx)):
        x, y = _two_prod(a, b)
        terms[k], terms[k + 1] = x, y
        k += 2
    # Grow a non-overlapping expansion term by term; its sign is its largest component's.
    ex = np.zeros(13)
    n = 0
    for t in terms:
        q = t
        for i in range(n):
            q, h = _two_sum(q, ex[i])
            ex[i] = h
        ex[n] = q
        n += 1
    for i in range(n - 1, -1, -1):
        if ex[i] != 0:
            return 1 if ex[i] > 0 else -1
    return 0


# Compile-time habits here (a first run compiles every kernel below): copies are loops, not
# slice assignments (Numba compiles those through its broadcasting code, seconds each); the
# sorts are _argsort_stable, not np.argsort(kind="mergesort") (a whole sort compiled per
# array type at each call site, never cached); counters passed to helpers start as
# np.int64(0): a helper first passed a literal 0 compiles a second time, for Literal[int](0).

@njit(cache=True)
def _grow(a, n):
    """a, or a copy of vector a with room for more, when a[n] would not fit."""
    if n < a.shape[0]:
        return a
    b = np.empty(2 * a.shape[0] + 16, a.dtype)
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


@njit(cache=True)
def _grow_rows(a, n):
    """a, or a copy of matrix a with room for more rows, when row n would not fit."""
    if n < a.shape[0]:
        return a
    b = np.empty((2 * a.shape[0] + 16, a.shape[1]), a.dtype)
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            b[i, j] = a[i, j]
    return b


@njit(cache=True)
def _lt(a, b):
    """numpy's order of floats: NaN after everything."""
    return a < b or (b != b and a == a)


@njit(cache=True)
def _argsort_stable(x):
    """np.argsort(x, kind="mergesort") of a float vector: insertion-sorted runs merged
    bottom-up, each merge taking from the left run on ties (stable, so the same result)."""
    n = x.shape[0]
    a = np.empty(n, np.int64)
    for i in range(n):
        a[i] = i
    run = 16
    for lo in range(0, n, run):
        for i in range(lo + 1, min(lo + run, n)):
            v = a[i]
            j = i - 1
            while j >= lo and _lt(x[v], x[a[j]]):
                a[j + 1] = a[j]
                j -= 1
            a[j + 1] = v
    b = np.empty(n, np.int64)
    while run < n:
        for lo in range(0, n, 2 * run):
            mid, hi = min(lo + run, n), min(lo + 2 * run, n)
            i, j = lo, mid
            for k in range(lo, hi):
                if j >= hi or (i < mid and not _lt(x[a[j]], x[a[i]])):
                    b[k] = a[i]
                    i += 1
                else:
                    b[k] = a[j]
                    j += 1
        a, b = b, a
        run *= 2
    return a


@njit(cache=True)
def _bounds(P):
    """P[:, 0].min(), P[:, 0].max(), P[:, 1].min(), P[:, 1].max(), each NaN if its column
    holds one (as numpy's)."""
    x0 = x1 = P[0, 0]
    y0 = y1 = P[0, 1]
    for i in range(1, P.shape[0]):
        x, y = P[i, 0], P[i, 1]
        if x != x:
            x0 = x1 = x
        elif x < x0:
            x0 = x
        elif x > x1:
            x1 = x
        if y != y:
            y0 = y1 = y
        elif y < y0:
            y0 = y
        elif y > y1:
            y1 = y
    return x0, x1, y0, y1


@njit(cache=True)
def _search_left(a, lo, hi, v):
    """lo + np.searchsorted(a[lo:hi], v) (a[lo:hi] sorted)."""
    while lo < hi:
        mid = lo + ((hi - lo) >> 1)
        if _lt(a[mid], v):
            lo = mid + 1
        else:
            hi = mid
    return lo


# ---------------------------------------------------------------- intersection search

@njit(cache=True)
def _cell_range(lo, hi, x0, cs, g):
    a = min(max(int((lo - x0) / cs), 0), g - 1)
    b = min(max(int((hi - x0) / cs), 0), g - 1)
    return a, b


@njit(cache=True)
def _line_meets_cell(ax, ay, bx, by, x0, y0, x1, y1):
    """The line through a and b meets the rectangle (the segment's bounding box is known to)."""
    o1 = _orient(ax, ay, bx, by, x0, y0)
    o2 = _orient(ax, ay, bx, by, x1, y0)
    o3 = _orient(ax, ay, bx, by, x0, y1)
    o4 = _orient(ax, ay, bx, by, x1, y1)
    return not ((o1 > 0 and o2 > 0 and o3 > 0 and o4 > 0) or (o1 < 0 and o2 < 0 and o3 < 0 and o4 < 0))


@njit(cache=True)
def segment_hits(P, E):
    """Vertices inside segments and proper crossings of segments E (pairs of rows of P).

    Returns (on, on_t, cross, cross_t): `on` rows (segment, vertex) with the vertex's position
    along the segment in on_t; `cross` rows (e, f), e < f, sorted, with the crossing's
    position along e and along f in cross_t. Candidates come from a uniform grid of
    cells about a segment's size, each segment listed in the cells its line passes (grown by
    a margin, so that a rounded crossing point still falls in a cell of both); a crossing is
    kept in the one cell its point falls in, so the work follows the crossings."""
    m, nv = E.shape[0], P.shape[0]
    ax, ay, bx, by = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    lox, hix, loy, hiy = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    size = 0.0
    for e in range(m):
        ax[e], ay[e] = P[E[e, 0], 0], P[E[e, 0], 1]
        bx[e], by[e] = P[E[e, 1], 0], P[E[e, 1], 1]
        lox[e], hix[e] = min(ax[e], bx[e]), max(ax[e], bx[e])
        loy[e], hiy[e] = min(ay[e], by[e]), max(ay[e], by[e])
        size += max(hix[e] - lox[e], hiy[e] - loy[e])
    x0, x1, y0, y1 = _bounds(P)
    ext = max(x1 - x0, y1 - y0)
    cs = max(size / max(m, 1), ext / 512.0)
    if not cs > 0:
        cs = 1.0
    g = min(int(ext / cs) + 1, 513)
    mg = 1e-3 * cs
    # Each segment's cells, in order of i then j (CSR: seg_cells[seg_start[e]:seg_start[e + 1]]).
    seg_start = np.zeros(m + 1, np.int64)
    seg_cells = np.empty(4 * m + 16, np.int64)
    start = np.zeros(g * g + 1, np.int64)
    n_sc = np.int64(0)
    for e in range(m):
        cx0, cx1 = _cell_range(lox[e], hix[e], x0, cs, g)
        cy0, cy1 = _cell_range(loy[e], hiy[e], y0, cs, g)
        for i in range(cx0, cx1 + 1):
            for j in range(cy0, cy1 + 1):
                if _line_meets_cell(ax[e], ay[e], bx[e], by[e], x0 + i * cs - mg, y0 + j * cs - mg,
                                     x0 + (i + 1) * cs + mg, y0 + (j + 1) * cs + mg):
                    seg_cells = _grow(seg_cells, n_sc)
                    seg_cells[n_sc] = i * g + j
                    n_sc += 1
                    start[i * g + j + 1] += 1
        seg_start[e + 1] = n_sc
    for c in range(g * g):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    cell_seg = np.empty(start[-1], np.int64)
    # Each cell lists its segments by increasing s, so a pair scan stops at the first one
    # starting right of the current segment's end.
    for e in _argsort_stable(lox):
        for q in range(seg_start[e], seg_start[e + 1]):
            c = seg_cells[q]
            cell_seg[fill[c]] = e
            fill[c] += 1
    # Vertices inside a segment (T-junctions, collinear overlaps).
    vstart = np.zeros(g * g + 1, np.int64)
    vcell = np.empty(nv, np.int64)
    for v in range(nv):
        i, _ = _cell_range(P[v, 0], P[v, 0], x0, cs, g)
        j, _ = _cell_range(P[v, 1], P[v, 1], y0, cs, g)
        vcell[v] = i * g + j
        vstart[vcell[v] + 1] += 1
    for c in range(g * g):
        vstart[c + 1] += vstart[c]
    vfill = vstart[:-1].copy()
    cell_v = np.empty(nv, np.int64)
    cell_vx = np.empty(nv)
    px_ = np.empty(nv)
    for v in range(nv):
        px_[v] = P[v, 0]
    # Each cell lists its vertices by increasing s: a segment looks only at those within
    # its s-range (crossings can crowd thousands of vertices into one cell).
    for v in _argsort_stable(px_):
        cell_v[vfill[vcell[v]]] = v
        cell_vx[vfill[vcell[v]]] = P[v, 0]
        vfill[vcell[v]] += 1
    on = np.empty((16, 2), np.int64)
    on_t = np.empty(16)
    n_on = np.int64(0)
    for e in range(m):
        dx, dy = bx[e] - ax[e], by[e] - ay[e]
        len2 = dx * dx + dy * dy
        for qc in range(seg_start[e], seg_start[e + 1]):
            c = seg_cells[qc]
            if vstart[c] != vstart[c + 1]:
                q0, q1 = vstart[c], vstart[c + 1]
                for q in range(_search_left(cell_vx, q0, q1, lox[e]), q1):
                    v = cell_v[q]
                    px, py = P[v, 0], P[v, 1]
                    if px > hix[e]:
                        break
                    if py < loy[e] or py > hiy[e] or v == E[e, 0] or v == E[e, 1]:
                        continue
                    if _side(ax[e], ay[e], bx[e], by[e], px, py) != 0:
                        continue
                    proj = (px - ax[e]) * dx + (py - ay[e]) * dy
                    if proj > 0 and proj < len2:
                        on = _grow_rows(on, n_on)
                        on_t = _grow(on_t, n_on)
                        on[n_on, 0], on[n_on, 1] = e, v
                        on_t[n_on] = proj / len2
                        n_on += 1
    # Proper crossings.
    cross = np.empty((16, 2), np.int64)
    cross_t = np.empty((16, 2))
    n_x = np.int64(0)
    for c in range(g * g):
        ci, cj = c // g, c % g
        for qa in range(start[c], start[c + 1]):
            i = cell_seg[qa]
            for qb in range(qa + 1, start[c + 1]):
                j = cell_seg[qb]
                if lox[j] > hix[i]:
                    break
                if loy[j] > hiy[i] or loy[i] > hiy[j]:
                    continue
                e, f = min(i, j), max(i, j)
                if _side(ax[e], ay[e], bx[e], by[e], ax[f], ay[f]) * _side(ax[e], ay[e], bx[e], by[e], bx[f], by[f]) >= 0:
                    continue
                if _side(ax[f], ay[f], bx[f], by[f], ax[e], ay[e]) * _side(ax[f], ay[f], bx[f], by[f], bx[e], by[e]) >= 0:
                    continue
                # Where along e and f (the float orientations, kept within the segments).
                o1 = _orient(ax[e], ay[e], bx[e], by[e], ax[f], ay[f])
                o2 = _orient(ax[e], ay[e], bx[e], by[e], bx[f], by[f])
                o3 = _orient(ax[f], ay[f], bx[f], by[f], ax[e], ay[e])
                o4 = _orient(ax[f], ay[f], bx[f], by[f], bx[e], by[e])
                ta = min(max(o3 / (o3 - o4), 0.0), 1.0) if o3 != o4 else 0.5
                tb = min(max(o1 / (o1 - o2), 0.0), 1.0) if o1 != o2 else 0.5
                # The point as the caller computes it (along e), to find its one cell.
                pi, _ = _cell_range(ax[e] + ta * (bx[e] - ax[e]), 0.0, x0, cs, g)
                pj, _ = _cell_range(ay[e] + ta * (by[e] - ay[e]), 0.0, y0, cs, g)
                if pi != ci or pj != cj:
                    continue
                cross = _grow_rows(cross, n_x)
                cross_t = _grow_rows(cross_t, n_x)
                cross[n_x, 0], cross[n_x, 1] = e, f
                cross_t[n_x, 0], cross_t[n_x, 1] = ta, tb
                n_x += 1
    # By (e, f): the pairs are distinct, and e * m + f is exact in a float.
    key = np.empty(n_x)
    for q in range(n_x):
        key[q] = float(cross[q, 0] * m + cross[q, 1])
    s = _argsort_stable(key)
    cross_s = np.empty((n_x, 2), np.int64)
    cross_ts = np.empty((n_x, 2))
    for q in range(n_x):
        cross_s[q, 0], cross_s[q, 1] = cross[s[q], 0], cross[s[q], 1]
        cross_ts[q, 0], cross_ts[q, 1] = cross_t[s[q], 0], cross_t[s[q], 1]
    return on[:n_on].copy(), on_t[:n_on].copy(), cross_s, cross_ts


# ---------------------------------------------------------------- sweep skeleton

@njit(cache=True)
def _sweep_setup(P, order, ends):
    """Edges as (left, right) in `order` (the vertices sorted by s, then t), whether each
    was flipped for that, and each vertex's right edges sorted bottom to top (CSR:
    rstart[v]:rstart[v + 1] into redge)."""
    nv, m = P.shape[0], ends.shape[0]
    rank = np.empty(nv, np.int64)
    for k in range(nv):
        rank[order[k]] = k
    E = np.empty((m, 2), np.int64)
    flipped = np.zeros(m, np.bool_)
    for e in range(m):
        a, b = ends[e, 0], ends[e, 1]
        if rank[a] < rank[b]:
            E[e, 0], E[e, 1] = a, b
        else:
            E[e, 0], E[e, 1] = b, a
            flipped[e] = True
    rstart = np.zeros(nv + 1, np.int64)
    for e in range(m):
        rstart[E[e, 0] + 1] += 1
    for v in range(nv):
        rstart[v + 1] += rstart[v]
    fill = rstart[:-1].copy()
    redge = np.empty(m, np.int64)
    for e in range(m):
        redge[fill[E[e, 0]]] = e
        fill[E[e, 0]] += 1
    # Right edges all point into the half-plane ahead of the sweep, so "b turns
    # counter-clockwise from a" orders them consistently (insertion sort: few per vertex).
    for v in range(nv):
        vx, vy = P[v, 0], P[v, 1]
        for i in range(rstart[v] + 1, rstart[v + 1]):
            e = redge[i]
            j = i - 1
            while j >= rstart[v]:
                f = redge[j]
                if _side(vx, vy, P[E[f, 1], 0], P[E[f, 1], 1], P[E[e, 1], 0], P[E[e, 1], 1]) >= 0:
                    break
                redge[j + 1] = f
                j -= 1
            redge[j + 1] = e
    has = np.zeros(nv, np.bool_)
    for e in range(m):
        has[E[e, 0]] = True
        has[E[e, 1]] = True
    return order, E, flipped, rstart, redge, has


@njit(cache=True)
def _locate(active, na, P, E, v):
    """Bring v's left edges together in `active` (they are adjacent unless rounding disagrees)
    and return (pos, k): they are active[pos:pos + k]; with none, pos is where v lies."""
    first, k = -1, 0
    for i in range(na):
        if E[active[i], 1] == v:
            if first < 0:
                first = i
            k += 1
    if k:
        w = first
        for i in range(first, na):
            if E[active[i], 1] == v:
                if i != w:
                    # Move a stray left edge down next to the others.
                    e = active[i]
                    for j in range(i, w, -1):
                        active[j] = active[j - 1]
                    active[w] = e
                w += 1
                if w - first == k:
                    break
        return first, k
    lo, hi = 0, na
    px, py = P[v, 0], P[v, 1]
    while lo < hi:
        mid = (lo + hi) // 2
        e = active[mid]
        if _side(P[E[e, 0], 0], P[E[e, 0], 1], P[E[e, 1], 0], P[E[e, 1], 1], px, py) > 0:
            lo = mid + 1
        else:
            hi = mid
    return lo, 0


@njit(cache=True)
def _replace(active, na, pos, k, redge, r0, r1):
    """active[pos:pos + k] <- redge[r0:r1]; returns the new length."""
    m = r1 - r0
    if m < k:
        for i in range(pos + k, na):
            active[i - k + m] = active[i]
    elif m > k:
        for i in range(na - 1, pos + k - 1, -1):
            active[i - k + m] = active[i]
    for i in range(m):
        active[pos + i] = redge[r0 + i]
    return na - k + m


# ---------------------------------------------------------------- 1. windings

@njit(cache=True)
def sweep_windings(P, order, ends, counts):
    """Winding numbers below and above (to the right and left, going left to right) of each
    segment ends[e] crossed `counts[e]` times from ends[e, 0] to ends[e, 1]. Crossing an edge
    directed left to right upwards adds its count (a counter-clockwise loop winds +1)."""
    order, E, flipped, rstart, redge, has = _sweep_setup(P, order, ends)
    m = ends.shape[0]
    w_below = np.zeros(m, np.int64)
    w_above = np.zeros(m, np.int64)
    active = np.empty(m, np.int64)
    na = np.int64(0)
    for v in order:
        if not has[v]:
            continue
        pos, k = _locate(active, na, P, E, v)
        w = w_above[active[pos - 1]] if pos > 0 else 0
        for i in range(rstart[v], rstart[v + 1]):
            e = redge[i]
            w_below[e] = w
            w += -counts[e] if flipped[e] else counts[e]
            w_above[e] = w
        na = _replace(active, na, pos, k, redge, rstart[v], rstart[v + 1])
    return w_below, w_above, flipped


# ---------------------------------------------------------------- 2. monotone pieces

@njit(cache=True)
def monotone_diagonals(P, order, ends):
    """Diagonals splitting the region left of the directed boundary edges ends[e] (0 -> 1)
    into s-monotone pieces. Returns (n, 2) vertex pairs."""
    order, E, flipped, rstart, redge, has = _sweep_setup(P, order, ends)
    m, nv = ends.shape[0], P.shape[0]
    inside_above = np.empty(m, np.bool_)     # directed left to right: the region lies above
    for e in range(m):
        inside_above[e] = not flipped[e]
    helper = np.full(m, -1, np.int64)
    pending = np.zeros(m, np.bool_)   # the helper merged two kept gaps
    diag = np.empty((nv + 8, 2), np.int64)
    nd = np.int64(0)
    active = np.empty(m, np.int64)
    na = np.int64(0)
    for v in order:
        if not has[v]:
            continue
        pos, k = _locate(active, na, P, E, v)
        mr = rstart[v + 1] - rstart[v]
        below = active[pos - 1] if pos > 0 else -1
        # Kept gaps that v touches from the left: above `below`, then above each left edge
        # but the last (they close at v), then above the last one.
        for i in range(-1, k):
            g = below if i < 0 else active[pos + i]
            if g < 0 or not inside_above[g]:
                continue
            if pending[g] or k == 0:
                # After a merge vertex, or v is a split vertex inside the gap.
                diag = _grow_rows(diag, nd)
                diag[nd, 0], diag[nd, 1] = helper[g], v
                nd += 1
        if below >= 0 and inside_above[below]:
            helper[below] = v
            # v closes the gap between its left edges and joins the gaps beside them.
            pending[below] = mr == 0 and k > 0
        for i in range(rstart[v], rstart[v + 1]):
            helper[redge[i]] = v
            pending[redge[i]] = False
        na = _replace(active, na, pos, k, redge, rstart[v], rstart[v + 1])
    return diag[:nd].copy()


# ---------------------------------------------------------------- 3. triangles

@njit(cache=True)
def _emit(tris, nt, P, a, b, c, tol):
    """Add triangle abc counter-clockwise; one thinner than tol (the degenerate pieces that
    nearly collinear crossing points leave) covers nothing and is left out."""
    o = _orient(P[a, 0], P[a, 1], P[b, 0], P[b, 1], P[c, 0], P[c, 1])
    d = max(math.hypot(P[b, 0] - P[a, 0], P[b, 1] - P[a, 1]), math.hypot(P[c, 0] - P[a, 0], P[c, 1] - P[a, 1]),
            math.hypot(P[c, 0] - P[b, 0], P[c, 1] - P[b, 1]))
    if abs(o) <= tol * d:
        return tris, nt
    tris = _grow_rows(tris, nt)
    if o > 0:
        tris[nt, 0], tris[nt, 1], tris[nt, 2] = a, b, c
    else:
        tris[nt, 0], tris[nt, 1], tris[nt, 2] = a, c, b
    return tris, nt + 1


@njit(cache=True)
def _line_tolerance(P):
    """How thin a triangle may be and still be emitted, and how far from a line a chain
    vertex may be and still count as on it: the vertices made by COMBINE reach the caller
    with coordinates built from libGLU's GLfloat weights, a few float32 steps from (s, t);
    a triangle thinner than that could come out turned the wrong way."""
    scale = 0.0
    for i in range(P.shape[0]):
        scale = max(scale, abs(P[i, 0]), abs(P[i, 1]))
    return 1e-6 * scale


@njit(cache=True)
def _in_line(P, a, b, c, tol):
    """b lies within tol of the line a-c, between a and c (a chain can double back)."""
    o = _orient(P[a, 0], P[a, 1], P[b, 0], P[b, 1], P[c, 0], P[c, 1])
    if abs(o) > tol * math.hypot(P[c, 0] - P[a, 0], P[c, 1] - P[a, 1]):
        return False
    return ((P[b, 0] - P[a, 0]) * (P[c, 0] - P[b, 0]) + (P[b, 1] - P[a, 1]) * (P[c, 1] - P[b, 1])) > 0


@njit(cache=True)
def _fan(tris, nt, P, v, h, node_v, node_next, tol):
    """Triangles from v to each consecutive pair of the chain from node h."""
    while h >= 0 and node_next[h] >= 0:
        tris, nt = _emit(tris, nt, P, v, node_v[h], node_v[node_next[h]], tol)
        h = node_next[h]
    return tris, nt


@njit(cache=True)
def _push(node_v, node_next, nn, v, nxt):
    """Node nn of the chains: vertex v, next node nxt (the arrays, grown if need be)."""
    node_v = _grow(node_v, nn)
    node_next = _grow(node_next, nn)
    node_v[nn], node_next[nn] = v, nxt
    return node_v, node_next


@njit(cache=True)
def triangulate_monotone(P, order, ends, inside_both):
    """Counter-clockwise triangles of the region left of edges ends[e] (0 -> 1); edges with
    inside_both[e] (the diagonals) have the region on both sides. Every piece must be
    s-monotone. Returns (n, 3) vertex triples."""
    order, E, flipped, rstart, redge, has = _sweep_setup(P, order, ends)
    m = ends.shape[0]
    inside_above = np.empty(m, np.bool_)
    for e in range(m):
        inside_above[e] = not flipped[e] or inside_both[e]
    tol = _line_tolerance(P)
    # Each kept gap's reflex chain: a linked stack (head[g], node_v, node_next) and the
    # chain its top lies on.
    head = np.full(m, -1, np.int64)
    chain = np.zeros(m, np.int64)
    node_v = np.empty(2 * m + 8, np.int64)
    node_next = np.empty(2 * m + 8, np.int64)
    nn = np.int64(0)
    nil = np.int64(-1)
    tris = np.empty((m + 8, 3), np.int64)
    nt = np.int64(0)
    active = np.empty(m, np.int64)
    na = np.int64(0)
    for v in order:
        if not has[v]:
            continue
        pos, k = _locate(active, na, P, E, v)
        r0, r1 = rstart[v], rstart[v + 1]
        below = active[pos - 1] if pos > 0 else -1
        top_stack, top_chain = -1, _START
        for i in range(-1, k):
            g = below if i < 0 else active[pos + i]
            if g < 0 or not inside_above[g]:
                continue
            h = head[g]
            if 0 <= i < k - 1 or r0 == r1:
                # v ends the piece: a fan from v over the whole chain, but a run of chain
                # vertices in line with v is fanned from the vertex before the run (v's
                # triangles there would be slivers).
                q = h
                while node_next[q] >= 0 and _in_line(P, node_v[node_next[q]], node_v[q], v, tol):
                    q = node_next[q]
                if q != h:
                    p = node_next[q]
                    if p < 0:
                        head[g] = -1
                        continue
                    x = q
                    while x != h:
                        # The run from its far end q back to the top, then v.
                        y = h
                        while node_next[y] != x:
                            y = node_next[y]
                        tris, nt = _emit(tris, nt, P, node_v[p], node_v[x], node_v[y], tol)
                        x = y
                    tris, nt = _emit(tris, nt, P, node_v[p], node_v[h], v, tol)
                    h = p
                tris, nt = _fan(tris, nt, P, v, h, node_v, node_next, tol)
                head[g] = -1
                continue
            # v continues the piece: on its upper chain seen from `below`, its lower chain
            # seen from the last left edge.
            c = _UPPER if i < 0 else _LOWER
            if chain[g] != _START and chain[g] != c:
                # Opposite chain: v sees the whole chain; the old top stays as the new base.
                tris, nt = _fan(tris, nt, P, v, h, node_v, node_next, tol)
                node_v, node_next = _push(node_v, node_next, nn, node_v[h], nil)
                h = nn
                nn += 1
            else:
                # Same chain: cut off the ears v makes with the convex part of the chain.
                u = h
                h = node_next[h]
                while h >= 0:
                    w = node_v[h]
                    # An ear in line with v (within tol) stays, to be fanned from across the
                    # piece (its thin triangle would leave a T-junction at it), unless the
                    # chain doubles back there: that spike must go, decided exactly.
                    x = node_v[u]
                    o = _side(P[w, 0], P[w, 1], P[v, 0], P[v, 1], P[x, 0], P[x, 1])
                    if ((o > 0) if c == _UPPER else (o < 0)) and not _in_line(P, w, x, v, tol):
                        tris, nt = _emit(tris, nt, P, w, v, node_v[u], tol)
                        u = h
                        h = node_next[h]
                    else:
                        break
                h = u
            node_v, node_next = _push(node_v, node_next, nn, v, h)
            h = nn
            nn += 1
            if i < 0:
                head[g], chain[g] = h, c
            else:
                top_stack, top_chain = h, c
        for i in range(r0, r1):
            e = redge[i]
            if not inside_above[e]:
                continue
            if i == r1 - 1 and k:
                # The gap above v's top right edge goes on from above its last left edge.
                head[e], chain[e] = top_stack, top_chain
            else:
                node_v, node_next = _push(node_v, node_next, nn, v, nil)
                head[e], chain[e] = nn, _START
                nn += 1
        na = _replace(active, na, pos, k, redge, r0, r1)
    return tris[:nt].copy()
