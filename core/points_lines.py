"""Points and lines, rasterized as the GL 1.x specification describes non-antialiased ones.

Coordinates here are in pixel-index space: u = x_win - pixel_centre, v = y_win - pixel_centre,
so pixel (i, j) has its centre at u = i, v = j in either API's convention.

Points (spec 3.3): a square of side `size` (rounded to an integer >= 1); for odd sizes it
is centred on the pixel containing the point, for even sizes on the nearest pixel corner.
A point whose position lies outside the view volume is discarded whole.

Lines (spec 3.4): the major axis is the one with the larger extent; one fragment per
major-axis pixel whose diamond the segment exits (judged along the major axis), so
consecutive segments of a strip share their joint exactly once; the fragment's minor
coordinate is the pixel centre nearest the line, widened to `width` pixels along the
minor axis for wide lines. Attributes are interpolated perspective-correctly along it.

Texturing and fog (core/texture.py texture_fog_fragment, which reads plane equations as
triangle records hold them): a point's texture coordinates and fog coordinate are its
vertex's, constant over its square (zero derivatives: the level of detail is that of
magnification, as llvmpipe's constant coefficients for non-sprite points). A line's s/w,
t/w, q/w planes change only along its major axis, like its colours: every fragment of a
major-axis column (of a wide line too) takes the value at the line's point in that column
(measured against llvmpipe: near texel edges it agrees with this and not with projecting
the pixel onto the line), and s = (s/w) / (q/w) stays perspective-correct. Untextured,
unfogged points and lines skip all of it (a branch on uniform state per fragment); a
caller may pass tex None for them, and Numba then compiles a version of the kernel without
those paths (it prunes the `tex is not None` branches by type).

Line stipple (spec 3.4.2) counts as Mesa does (see draw_lines): whole pixels of each
segment's major extent, restarting with each primitive.
"""
import math

import numpy as np
from numba import njit

from . import state as S
from .clip import (NO_USER_PLANES, N_FIXED_PLANES, W_MIN, guard_band, load_vertex, outcode_user, plane_distance_user,
                   near_far_zmin, to_window, user_planes)
from .fragment import quantise_depth, shade_fragment
from .texture import texture_fog_fragment


@njit(cache=True)
def _quantise_depth(z, ist, fst):
    dbits = ist[S.I_DEPTH_BITS]
    if dbits <= 0:
        return 0
    zlo = max(min(fst[S.F_DEPTH_NEAR], fst[S.F_DEPTH_FAR]), 0.0)
    zhi = min(max(fst[S.F_DEPTH_NEAR], fst[S.F_DEPTH_FAR]), 1.0)
    z = min(max(z, zlo), zhi)
    dmax = float((np.int64(1) << dbits) - 1)
    return quantise_depth(z, dmax)


@njit(cache=True, inline="always")
def _call_constants():
    """Row 0 and "not a back face" typed int64 and bool. A literal argument (0, False) has
    Numba compile the callee again for the type Literal[0] or Literal[False]: the helpers
    the kernels share with the triangle rasterizer (shade_fragment, texture_fog_fragment,
    load_vertex) then compile twice, seconds each on a first run."""
    return np.int64(0), np.bool_(False)


@njit(cache=True)
def draw_points(clip, attrs, idx, ist, fst, color, ds, tex, tex_levels):
    k = attrs.shape[1]
    cen = fst[S.F_PIXEL_CENTER]
    size = max(1, int(math.floor(fst[S.F_POINT_SIZE] + 0.5)))
    zmin = near_far_zmin(ist, fst)
    rx0, ry0, rx1, ry1 = ist[S.I_RECT_X0], ist[S.I_RECT_Y0], ist[S.I_RECT_X1], ist[S.I_RECT_Y1]
    units = fst[S.F_OFFSET_UNITS] if ist[S.I_OFFSET_POINT] else 0.0
    dbits = ist[S.I_DEPTH_BITS]
    # Polygon offset's r (spec 3.5.5, implementation-defined): two depth units, as Mesa
    # (gallium's offset stage and llvmpipe scale offset_units by 2 * mrd, measured).
    r_unit = 2.0 / ((1 << dbits) - 1) if dbits > 0 else 0.0
    one = float(1 << ist[S.I_SUBPIXEL_BITS])
    col = np.zeros(max(k, 4))
    up = user_planes(ist, fst)
    shade_tex = ist[S.I_TEXTURE] != 0 or ist[S.I_FOG] != 0
    # Constant planes (value, 0, 0) of the point's attributes, laid out as a triangle record.
    planes = np.zeros((1, 3 * (2 + k)))
    tex_out = np.zeros(4)
    tex_tmp = np.zeros(4)
    pgx, pgy = (1.0, 1.0) if ist[S.I_POINT_CLIP_XY] != 0 else guard_band(fst)
    tie_high = ist[S.I_TIE_HIGH] != 0
    zero, is_back = _call_constants()
    for p in range(idx.shape[0]):
        v = clip[idx[p]]
        # A point outside the view volume or a user clip plane is discarded whole.
        if outcode_user(v, pgx, pgy, zmin, up) != 0:
            continue
        xw, yw, zw, iw = to_window(v, fst)
        if not (xw == xw and yw == yw and zw == zw):
            continue    # the eye point (0, 0, 0, 0) passes every clip plane but has no position
        # Snapped to the subpixel grid like triangle vertices, so 24.99999 counts as 25.
        u = np.rint(xw * one) / one - cen
        w = np.rint(yw * one) / one - cen
        if size % 2 == 1:
            if tie_high:
                i0 = int(math.floor(u + 0.5)) - (size - 1) // 2
                j0 = int(math.floor(w + 0.5)) - (size - 1) // 2
            else:
                i0 = int(math.ceil(u - 0.5)) - (size - 1) // 2
                j0 = int(math.ceil(w - 0.5)) - (size - 1) // 2
        else:
            i0 = int(math.floor(u)) + 1 - size // 2
            j0 = int(math.floor(w)) + 1 - size // 2
        zq = _quantise_depth(zw + units * r_unit, ist, fst)
        for a in range(k):
            col[a] = attrs[idx[p], a]
        if tex is not None and shade_tex:
            for a in range(k):
                planes[0, 6 + 3 * a] = col[a]
        r, g, b, al = col[0], col[1], col[2], col[3]
        for j in range(max(j0, ry0), min(j0 + size, ry1)):
            for i in range(max(i0, rx0), min(i0 + size, rx1)):
                if tex is not None and shade_tex:
                    r, g, b, al = texture_fog_fragment(i, j, planes, zero, col, col[0], col[1], col[2], col[3],
                                                       ist, fst, tex, tex_levels, tex_out, tex_tmp)
                shade_fragment(i, j, zq, r, g, b, al, is_back, ist, fst, color, ds)


@njit(cache=True)
def _diamond_exit(delta, slope, tie_high):
    """How far along the travel direction, from the diamond's centre, a line leaves it.

    The line passes the centre's major coordinate at minor offset delta and moves `slope`
    in the minor axis per unit of travel (|slope| <= 1). Returns -1 when the line misses
    the (open) diamond |t| + |delta + slope t| < 1/2.
    """
    h = 0.5
    if abs(delta) == 0.5:
        # The line runs through the corner two diamonds share: it exits the one on the
        # tie side (a hair-larger diamond; the high one as llvmpipe picks for GL, the low
        # one for D3D: I_TIE_HIGH), keeping the spec's one pixel per column.
        if (delta > 0.0) == tie_high:
            return -1.0
        h = 0.5 + 1e-9
    elif not abs(delta) < 0.5:
        return -1.0
    best = -1.0
    if 1.0 + slope > 0.0:
        t = (h - delta) / (1.0 + slope)
        if t >= 0.0 and delta + slope * t >= 0.0:
            best = max(best, t)
    if 1.0 - slope > 0.0:
        t = (h + delta) / (1.0 - slope)
        if t >= 0.0 and delta + slope * t <= 0.0:
            best = max(best, t)
    return best


@njit(cache=True)
def _clip_segment(a, b, gx, gy, zmin):
    return _clip_segment_user(a, b, gx, gy, zmin, NO_USER_PLANES)


@njit(cache=True)
def _clip_segment_user(a, b, gx, gy, zmin, up):
    """Parametric clip of segment a->b against the view volume and the user planes up;
    returns (t0, t1) with t0 > t1 meaning rejected."""
    t0 = 0.0
    t1 = 1.0
    for p in range(N_FIXED_PLANES + up.shape[0]):
        da = plane_distance_user(a, p, gx, gy, zmin, up)
        db = plane_distance_user(b, p, gx, gy, zmin, up)
        if not (da == da and db == db):
            return 1.0, 0.0
        if da < 0.0 and db < 0.0:
            return 1.0, 0.0
        if da < 0.0:
            t0 = max(t0, da / (da - db))
        elif db < 0.0:
            t1 = min(t1, da / (da - db))
    return t0, t1


@njit(cache=True)
def _line_planes(planes, pa, pb, wa, wb, ua, va, du, dv, tc, k):
    """planes[0] gets the s/w, t/w, q/w planes (texture columns tc..tc+2) of the segment
    from (ua, va) to (ua + du, va + dv) with clipped end rows pa, pb and 1/w wa, wb: each
    value changes along the major axis only (see the module note)."""
    x_major = abs(du) >= abs(dv)
    for a in range(tc, min(tc + 3, k)):
        qa = pa[4 + a] * wa
        dq = pb[4 + a] * wb - qa
        gx = dq / du if x_major else 0.0
        gy = 0.0 if x_major else dq / dv
        planes[0, 6 + 3 * a] = qa - gx * ua - gy * va
        planes[0, 7 + 3 * a] = gx
        planes[0, 8 + 3 * a] = gy



# ---- GL lines as llvmpipe draws them ---------------------------------------------------
# llvmpipe (lp_setup_line.c try_setup_line) draws every non-antialiased line, wide or not,
# as a parallelogram: the segment, its ends moved by up to half a pixel along the major
# axis so that the diamond-exit rule decides whether each end pixel is drawn, widened by
# round(width) along the minor axis; corners snapped to 1/256 pixel, then covered as a
# triangle is (pixel centres strictly inside, or on a left or bottom edge). Its y axis runs
# down: glemu's GL rows map to y_g = height - y, row j to row height - 1 - j. Where a
# line's minor position is exactly between two pixel centres (a line on integer
# coordinates, as the red book's lines.c draws them), this is what decides the rows.
# Measured against llvmpipe: widths 1..10 and half-integers, integer, half and quarter
# endpoints, sixteen directions, pixel for pixel.
LP_FIXED_ONE = 256


@njit(cache=True)
def _iround(a):
    """util_iround: to the nearest integer, halves away from zero."""
    return np.int64(math.floor(a + 0.5)) if a >= 0.0 else -np.int64(math.floor(-a + 0.5))


@njit(cache=True)
def _sign(x):
    return x >= 0


@njit(cache=True)
def llvmpipe_line_quad(x1, y1, x2, y2, width, q):
    """The corners of llvmpipe's parallelogram for the line from (x1, y1) to (x2, y2)
    (window coordinates with y down, as llvmpipe's) into q: q[0:4] x, q[4:8] y, fixed
    point (1/256) in pixel-index space (pixel centres at integers). Returns False for a
    line of zero length (llvmpipe drops it). Follows try_setup_line step by step (in
    float64: llvmpipe's float32 is exact on the 1/256 grid, and elsewhere its roundings
    come from a vertex transform glemu does not repeat)."""
    half, zero, one, fone = 0.5, 0.0, 1.0, float(LP_FIXED_ONE)
    dx = x1 - x2
    dy = y1 - y2
    if dx * dx + dy * dy == zero:
        return False
    fw = _iround(max(1.0, width)) * LP_FIXED_ONE
    x_off = y_off = x_off_end = y_off_end = zero
    x1d = x1 - np.floor(x1) - half
    y1d = y1 - np.floor(y1) - half
    x2d = x2 - np.floor(x2) - half
    y2d = y2 - np.floor(y2) - half
    if abs(dx) >= abs(dy):
        dydx = dy / dx
        if y2d == -half and dy < zero:
            y2d = half
        # Diamond-exit tests of the start and end points.
        if abs(x1d) + abs(y1d) < half:
            draw_start = True
        elif _sign(x1d) == _sign(-dx):
            draw_start = False
        elif _sign(-y1d) != _sign(dy):
            draw_start = True
        else:
            yi = (y1 - np.floor(y1)) + x1d * dydx
            draw_start = zero < yi < one
        if abs(x2d) + abs(y2d) < half:
            draw_end = False
        elif _sign(x2d) != _sign(-dx):
            draw_end = False
        elif _sign(-y2d) == _sign(dy):
            draw_end = True
        else:
            yi = (y2 - np.floor(y2)) + x2d * dydx
            draw_end = zero < yi < one
        will_start = _sign(-x1d) != _sign(dx)
        will_end = _sign(x2d) == _sign(-dx) or x2d == zero
        if dx < zero:
            x1, y1, x2, y2 = x2, y2, x1, y1
            if will_start != draw_start:
                x_off_end = -x1d - half
                y_off_end = x_off_end * dydx
            if will_end != draw_end:
                x_off = -x2d - half
                y_off = x_off * dydx
        else:
            if will_start != draw_start:
                x_off = -x1d + half
                y_off = x_off * dydx
            if will_end != draw_end:
                x_off_end = -x2d + half
                y_off_end = x_off_end * dydx
        xa = _iround(fone * (x1 + x_off - half))
        xb = _iround(fone * (x2 + x_off_end - half))
        ya = _iround(fone * (y1 + y_off - half))
        yb = _iround(fone * (y2 + y_off_end - half))
        q[0], q[1], q[2], q[3] = xa, xb, xb, xa
        q[4], q[5], q[6], q[7] = ya - fw // 2, yb - fw // 2, yb + fw // 2, ya + fw // 2
    else:
        dxdy = dx / dy
        if x2d == -half and dx < zero:
            x2d = half
        if abs(x1d) + abs(y1d) < half:
            draw_start = True
        elif _sign(-y1d) == _sign(dy):
            draw_start = False
        elif _sign(x1d) != _sign(-dx):
            draw_start = True
        else:
            xi = (x1 - np.floor(x1)) + y1d * dxdy
            draw_start = zero < xi < one
        if abs(x2d) + abs(y2d) < half:
            draw_end = False
        elif _sign(-y2d) != _sign(dy):
            draw_end = False
        elif _sign(x2d) == _sign(-dx):
            draw_end = True
        else:
            xi = (x2 - np.floor(x2)) + y2d * dxdy
            draw_end = zero <= xi < one
        will_start = _sign(y1d) == _sign(dy)
        will_end = _sign(-y2d) == _sign(dy) or y2d == zero
        if dy > zero:
            x1, y1, x2, y2 = x2, y2, x1, y1
            if will_start != draw_start:
                y_off_end = -y1d + half
                x_off_end = y_off_end * dxdy
            if will_end != draw_end:
                y_off = -y2d + half
                x_off = y_off * dxdy
        else:
            if will_start != draw_start:
                y_off = -y1d - half
                x_off = y_off * dxdy
            if will_end != draw_end:
                y_off_end = -y2d - half
                x_off_end = y_off_end * dxdy
        xa = _iround(fone * (x1 + x_off - half))
        xb = _iround(fone * (x2 + x_off_end - half))
        ya = _iround(fone * (y1 + y_off - half))
        yb = _iround(fone * (y2 + y_off_end - half))
        q[0], q[1], q[2], q[3] = xa - fw // 2, xb - fw // 2, xb + fw // 2, xa + fw // 2
        q[4], q[5], q[6], q[7] = ya, yb, yb, ya
    return True


@njit(cache=True)
def _llvmpipe_window(v, fst, fb_h):
    """Window position of clip-space vertex v as llvmpipe has it: rows top first (y_g =
    fb_h - y), in the draw module's order, (x * (1/w)) * scale + translate."""
    oow = 1.0 / v[3]
    hw = fst[S.F_VP_W] * 0.5
    hh = fst[S.F_VP_H] * 0.5 * fst[S.F_Y_SIGN]
    x = (v[0] * oow) * hw + (fst[S.F_VP_X] + hw)
    y = (v[1] * oow) * -hh + (fb_h - (fst[S.F_VP_Y] + hh))
    return x, y


@njit(cache=True)
def _near_grid(v):
    """v within float rounding (1e-6 pixel) of the 1/256 grid."""
    return abs(v * LP_FIXED_ONE - np.rint(v * LP_FIXED_ONE)) < 1e-6 * LP_FIXED_ONE


@njit(cache=True)
def _on_subpixel_grid(xa, ya, xb, yb):
    """Whether both ends lie on the 1/256 grid (up to the rounding of glemu's float64
    transform: gluOrtho2D(0, 400, 0, 150) puts y = 50 at 50.00000000000001). There
    llvmpipe's float32 arithmetic is exact and llvmpipe_line_quad reproduces it; a thin
    line with other ends (decimals such as 12.3) keeps the diamond-exit columns below,
    which agree with llvmpipe except where an end lies exactly on a diamond's edge
    (|dx| + |dy| = 1/2 in decimals): there llvmpipe's answer hangs on the rounding of its
    float32 vertex transform, which glemu does not repeat, and the columns' rule has
    matched it in the scenes measured."""
    return _near_grid(xa) and _near_grid(ya) and _near_grid(xb) and _near_grid(yb)


@njit(cache=True)
def _snap_near_grid(v):
    return np.rint(v * LP_FIXED_ONE) / LP_FIXED_ONE if _near_grid(v) else v


@njit(cache=True)
def _stipple_run(c0, i, nint, pattern, factor):
    """The first run of "on" stipple counts at or after whole pixel i of a segment whose
    first count is c0: (start, end) pixels, or (-1, -1) when none is left. Count c is on
    where bit floor(c / factor) mod 16 of the pattern is 1."""
    while i < nint and (pattern >> (((c0 + i) // factor) & 15)) & 1 == 0:
        i += 1
    if i >= nint:
        return np.int64(-1), np.int64(-1)
    r0 = i
    while i < nint and (pattern >> (((c0 + i) // factor) & 15)) & 1 != 0:
        i += 1
    return np.int64(r0), np.int64(i)


@njit(cache=True)
def llvmpipe_quad_covers(q, px, py):
    """Whether pixel (px, py) (llvmpipe's y-down pixel indices) is covered by quad q: its
    centre inside all four edges, one on an edge counting where llvmpipe's bottom-left
    fill convention (GL's) puts the edge's +1."""
    X = np.int64(px) * LP_FIXED_ONE
    Y = np.int64(py) * LP_FIXED_ONE
    for i in range(4):
        j = (i + 1) & 3
        dcdx = q[4 + i] - q[4 + j]
        dcdy = q[i] - q[j]
        c = dcdx * q[i] - dcdy * q[4 + i]
        if dcdx < 0 or (dcdx == 0 and dcdy < 0):
            c += 1
        if c + dcdy * Y - dcdx * X <= 0:
            return False
    return True


@njit(cache=True)
def draw_lines(clip, attrs, segs, prov, ist, fst, color, ds, tex, tex_levels, restarts):
    """restarts: per segment, nonzero where the line stipple counter starts again (a new
    primitive); empty: inferred from the indices (see below)."""
    k = attrs.shape[1]
    ncomp = 4 + k
    cen = fst[S.F_PIXEL_CENTER]
    width = max(1, int(math.floor(fst[S.F_LINE_WIDTH] + 0.5)))
    gx, gy = guard_band(fst)
    zmin = near_far_zmin(ist, fst)
    flat = ist[S.I_FLAT] != 0
    rx0, ry0, rx1, ry1 = ist[S.I_RECT_X0], ist[S.I_RECT_Y0], ist[S.I_RECT_X1], ist[S.I_RECT_Y1]
    up = user_planes(ist, fst)
    ends = np.empty((2, ncomp))
    pa = np.empty(ncomp)
    pb = np.empty(ncomp)
    col = np.zeros(max(k, 4))
    shade_tex = ist[S.I_TEXTURE] != 0 or ist[S.I_FOG] != 0
    # Colour columns before smooth_from are flat-shaded under GL_FLAT, the others never.
    nflat = min(k, ist[S.I_SMOOTH_FROM]) if flat else 0
    planes = np.zeros((1, 3 * (2 + k)))
    tex_out = np.zeros(4)
    tex_tmp = np.zeros(4)
    rhw_col = ist[S.I_RHW_COL] if ist[S.I_RHW_COL] < k else -1
    tie_high = ist[S.I_TIE_HIGH] != 0
    stipple = ist[S.I_LINE_STIPPLE] != 0
    sfactor = max(np.int64(1), ist[S.I_LINE_STIPPLE_FACTOR])
    spattern = ist[S.I_LINE_STIPPLE_PATTERN]
    counter = np.int64(0)
    zero, is_back = _call_constants()
    # GL's lines (I_TIE_HIGH: GL's conventions) are llvmpipe's parallelograms (wide ones,
    # and thin ones with ends on the 1/256 grid: _on_subpixel_grid), clipped
    # against the view volume's x and y as gallium's draw module clips them (not a guard
    # band: the end a window edge cuts is an end, a wide line's side beyond it is lost, and
    # the stipple counts from it); D3D's keep the guard band and diamond-exit columns below.
    quad_lines = tie_high
    if quad_lines:
        gx, gy = 1.0, 1.0
    quad = np.zeros(8, np.int64)
    lwidth = fst[S.F_LINE_WIDTH]
    lwidth_fixed = float(_iround(max(1.0, lwidth)) * LP_FIXED_ONE)
    # llvmpipe's rows run top first (_llvmpipe_window).
    fb_h = np.int64(max(color.shape[0], ds.shape[0]))
    for s in range(segs.shape[0]):
        ia = segs[s, 0]
        ib = segs[s, 1]
        # The stipple counter restarts with each primitive: a segment continues a strip or
        # loop exactly when it starts at the vertex the previous one ended at (batches of
        # separate glBegin/glEnd pairs and GL_LINES never share a vertex index).
        if restarts.shape[0] == segs.shape[0]:
            if restarts[s] != 0:
                counter = 0
        elif s == 0 or ia != segs[s - 1, 1]:
            counter = 0
        c0 = counter
        load_vertex(ends, zero, clip, attrs, ia)
        load_vertex(ends, zero + 1, clip, attrs, ib)
        va = ends[0]
        vb = ends[1]
        t0, t1 = 0.0, 1.0
        if outcode_user(va, gx, gy, zmin, up) | outcode_user(vb, gx, gy, zmin, up):
            t0, t1 = _clip_segment_user(va, vb, gx, gy, zmin, up)
            if t0 > t1:
                continue
        for c in range(ncomp):
            pa[c] = va[c] + t0 * (vb[c] - va[c])
            pb[c] = va[c] + t1 * (vb[c] - va[c])
        if zmin != zmin:
            # Depth clamp's w plane (clip.W_MIN): rounding on huge w must not bring back w <= 0.
            if not pa[3] > 0.0:
                pa[3] = W_MIN
            if not pb[3] > 0.0:
                pb[3] = W_MIN
        xa, ya, za, wa = to_window(pa, fst)
        xb, yb, zb, wb = to_window(pb, fst)
        if rhw_col >= 0:
            wa = pa[4 + rhw_col]
            wb = pb[4 + rhw_col]
        if not (xa == xa and ya == ya and xb == xb and yb == yb and za == za and zb == zb):
            continue
        ua, va_, ub, vb_ = xa - cen, ya - cen, xb - cen, yb - cen
        du = ub - ua
        dv = vb_ - va_
        x_major = abs(du) >= abs(dv)
        if x_major:
            start, end, d = ua, ub, du
        else:
            start, end, d = va_, vb_, dv
        if d == 0.0:
            continue
        sdir = 1.0 if d > 0 else -1.0
        # Mesa's stipple (gallium's draw stage) counts whole pixels of the major extent: the
        # segment advances the counter by ceil(|d|), and a fragment takes the bit of the
        # unit interval (n, n + 1] of major distance from the first vertex in which its
        # diamond exit (a wide line: its column's far edge) lies. For a segment from one
        # pixel centre to another this is the spec's one count per fragment.
        counter = c0 + np.int64(math.ceil(abs(d)))
        # Candidate major-axis pixels: those whose diamond's far corner the segment reaches.
        if d > 0:
            m0 = int(math.floor(start - 0.5)) + 1
            m1 = int(math.floor(end - 0.5))
        else:
            m0 = int(math.ceil(end + 0.5))
            m1 = int(math.ceil(start + 0.5)) - 1
        if width == 1:
            m0 -= 1
            m1 += 1
        slope = (dv / du if x_major else du / dv) * sdir  # minor change per unit of travel
        if flat:
            for a in range(nflat):
                col[a] = attrs[prov[s], a]
        if tex is not None and shade_tex and ist[S.I_TEXTURE] != 0:
            _line_planes(planes, pa, pb, wa, wb, ua, va_, du, dv, ist[S.I_TEX_COL], k)
        if quad_lines and (width > 1 or _on_subpixel_grid(xa, ya, xb, yb)):
            lxa, lya = _llvmpipe_window(pa, fst, fb_h)
            lxb, lyb = _llvmpipe_window(pb, fst, fb_h)
            lxa, lya, lxb, lyb = _snap_near_grid(lxa), _snap_near_grid(lya), _snap_near_grid(lxb), _snap_near_grid(lyb)
            # GL: llvmpipe's parallelograms (llvmpipe_line_quad), one per run of the
            # stipple's "on" pixels (gallium draw_pipe_stipple.c: whole pixels of major
            # extent from the first vertex, each run drawn as a line of its own).
            length = abs(d)
            nint = np.int64(math.ceil(length))
            run = np.int64(0)
            while True:
                if stipple:
                    r0, r1 = _stipple_run(c0, run, nint, spattern, sfactor)
                    if r0 < 0:
                        break
                    run = r1
                    f0, f1 = r0 / length, (r1 / length if r1 < nint else 1.0)
                else:
                    f0, f1 = 0.0, 1.0
                # The run's ends as gallium's stipple stage interpolates them.
                sx1, sy1 = lxa + f0 * (lxb - lxa), lya + f0 * (lyb - lya)
                sx2, sy2 = lxa + f1 * (lxb - lxa), lya + f1 * (lyb - lya)
                if llvmpipe_line_quad(sx1, sy1, sx2, sy2, lwidth, quad):
                    # Major pixels within the quad's extent, minor ones within its two long
                    # edges there (one pixel of margin), each tested exactly.
                    o = 0 if x_major else 4
                    mlo, mhi = min(quad[o], quad[o + 1]), max(quad[o], quad[o + 1])
                    for gm in range(-((-mlo) // LP_FIXED_ONE), mhi // LP_FIXED_ONE + 1):
                        span = quad[o + 1] - quad[o]
                        f = (gm * LP_FIXED_ONE - quad[o]) / span if span != 0 else 0.0
                        lo = quad[4 - o] + f * (quad[5 - o] - quad[4 - o])
                        for gn in range(int(math.floor(lo / LP_FIXED_ONE)) - 1,
                                        int(math.ceil((lo + lwidth_fixed) / LP_FIXED_ONE)) + 2):
                            qx, qy = (gm, gn) if x_major else (gn, gm)
                            if not llvmpipe_quad_covers(quad, qx, qy):
                                continue
                            i, j = qx, fb_h - 1 - qy
                            if i < rx0 or i >= rx1 or j < ry0 or j >= ry1:
                                continue
                            t = ((i if x_major else j) - start) / d
                            zq = _quantise_depth(za + t * (zb - za), ist, fst)
                            if nflat < k:
                                iw = wa + t * (wb - wa)
                                for a in range(nflat, k):
                                    col[a] = (pa[4 + a] * wa + t * (pb[4 + a] * wb - pa[4 + a] * wa)) / iw
                            r, g, b, al = col[0], col[1], col[2], col[3]
                            if tex is not None and shade_tex:
                                r, g, b, al = texture_fog_fragment(i, j, planes, zero, col, col[0], col[1],
                                                                   col[2], col[3], ist, fst, tex, tex_levels,
                                                                   tex_out, tex_tmp)
                            shade_fragment(i, j, zq, r, g, b, al, is_back, ist, fst, color, ds)
                if not stipple:
                    break
            continue
        for q in range(m1 - m0 + 1):
            # In the direction of travel: the stipple counter runs from the first vertex.
            m = m0 + q if d > 0 else m1 - q
            t = (m - start) / d
            p_exit = 0.0
            if x_major:
                minor = va_ + t * dv
            else:
                minor = ua + t * du
            n0 = int(math.ceil(minor - width * 0.5))
            if width == 1:
                if minor - n0 == 0.5 and tie_high:
                    n0 += 1  # exactly between two centres: the tie side (see _diamond_exit)
                # Diamond exit (spec 3.4.1): drawn when the segment leaves the diamond
                # |du| + |dv| < 1/2 of pixel (m, n0), n0 the row nearest the line at m.
                t_exit = _diamond_exit(minor - n0, slope, tie_high)
                if t_exit < 0.0:
                    continue
                p_exit = m + sdir * t_exit
                if not ((p_exit - start) * sdir > 0.0 and (end - p_exit) * sdir >= 0.0):
                    continue
            if stipple:
                # Count c is kept where bit floor(c / factor) mod 16 of the pattern is 1.
                if width == 1:
                    e = (p_exit - start) * sdir
                else:
                    # A stippled wide line is the stippled thin line widened (measured:
                    # llvmpipe draws exactly the columns where the thin line has a fragment).
                    nc = int(math.ceil(minor - 0.5))
                    if minor - nc == 0.5 and tie_high:
                        nc += 1
                    tc = _diamond_exit(minor - nc, slope, tie_high)
                    if tc < 0.0:
                        continue
                    e = (m + sdir * tc - start) * sdir
                    if not (e > 0.0 and e <= abs(d)):
                        continue
                c = c0 + max(np.int64(math.ceil(e)) - 1, np.int64(0))
                if (spattern >> ((c // sfactor) & 15)) & 1 == 0:
                    continue
            z = za + t * (zb - za)
            zq = _quantise_depth(z, ist, fst)
            if nflat < k:
                iw = wa + t * (wb - wa)
                for a in range(nflat, k):
                    col[a] = (pa[4 + a] * wa + t * (pb[4 + a] * wb - pa[4 + a] * wa)) / iw
            r, g, b, al = col[0], col[1], col[2], col[3]
            for n in range(n0, n0 + width):
                if x_major:
                    i, j = m, n
                else:
                    i, j = n, m
                if i < rx0 or i >= rx1 or j < ry0 or j >= ry1:
                    continue
                if tex is not None and shade_tex:
                    r, g, b, al = texture_fog_fragment(i, j, planes, zero, col, col[0], col[1], col[2], col[3],
                                                       ist, fst, tex, tex_levels, tex_out, tex_tmp)
                shade_fragment(i, j, zq, r, g, b, al, is_back, ist, fst, color, ds)
