"""Triangle setup and rasterization: edge functions in 64-bit fixed point.

Vertices are snapped to 1/2^SUBPIXEL_BITS pixel (8 bits, as llvmpipe). A pixel is covered
when its centre lies inside; a centre exactly on an edge is covered only for edges whose
interior lies towards +x ("left" edges) or, for edges parallel to x, towards +row
("bottom" in GL's y-up storage, "top" in D3D's y-down storage). Both APIs' tie rules are
this one rule in storage coordinates. Every edge is evaluated from exact integers, so a
shared edge is hit exactly once: stencil parity (INVERT) and counting depend on it.

Per row, the covered span is solved exactly from the three edge functions (integer
floor/ceil division), so the inner loop over a span runs no coverage tests.

Setup produces records (fixed-point vertices plus plane equations for depth, 1/w and
attribute/w); the rasterizer walks them in order, either serially or in parallel over
bands of rows (each band sees every triangle in submission order, so per-pixel order is
kept).
"""
import numpy as np
from numba import njit

from . import codes as C
from . import state as S
from .clip import (ALL_PLANES, MAX_CLIP_VERTS, clip_polygon_user, guard_band, load_vertex, outcode_user,
                   near_far_zmin, to_window, user_planes)
from .color_span import blend_weights, color_span
from .fragment import color_update, quantise_depth, shade_fragment
from .span import depth_stencil_span, face_params
from .texture import texture_fog_fragment

# tri_i columns
T_X0, T_Y0, T_X1, T_Y1, T_X2, T_Y2, T_BACK = range(7)
N_TRI_I = 7


@njit(cache=True)
def snap(v, one):
    return np.int64(np.rint(v * one))


@njit(cache=True)
def _plane(q, v0, v1, v2, x0, y0, x1, y1, x2, y2, inv_det, cen, out, base):
    """Plane value(i, j) = p0 + pdx*i + pdy*j over pixel indices, from three vertex values."""
    dx1 = x1 - x0
    dy1 = y1 - y0
    dx2 = x2 - x0
    dy2 = y2 - y0
    pdx = ((v1 - v0) * dy2 - (v2 - v0) * dy1) * inv_det
    pdy = ((v2 - v0) * dx1 - (v1 - v0) * dx2) * inv_det
    out[base + 3 * q] = v0 + pdx * (cen - x0) + pdy * (cen - y0)
    out[base + 3 * q + 1] = pdx
    out[base + 3 * q + 2] = pdy


# Pixels beyond the raster rectangle from which a plane's origin moves to a nearer vertex.
FAR_PLANE_ORIGIN = 4096.0


@njit(cache=True)
def _outside(win, v, rx0, ry0, rx1, ry1):
    """How far (pixels, max norm) window vertex v lies outside the raster rectangle."""
    x, y = win[v, 0], win[v, 1]
    return max(max(rx0 - x, x - rx1), max(ry0 - y, y - ry1), 0.0)


@njit(cache=True)
def setup_triangles(clip, attrs, tris, prov, ist, fst):
    """Clip, project, snap, cull and build plane equations. Returns (tri_i, tri_f, count)."""
    k = attrs.shape[1]
    nq = 2 + k
    m = tris.shape[0]
    cap = m + 8
    tri_i = np.empty((cap, N_TRI_I), np.int64)
    tri_f = np.empty((cap, 3 * nq), np.float64)
    count = 0
    sub = ist[S.I_SUBPIXEL_BITS]
    one = float(1 << sub)
    cen = fst[S.F_PIXEL_CENTER]
    gx, gy = guard_band(fst)
    zmin = near_far_zmin(ist, fst)
    up = user_planes(ist, fst)
    flat = ist[S.I_FLAT] != 0
    smooth_from = ist[S.I_SMOOTH_FROM]
    cull = ist[S.I_CULL]
    front_pos = ist[S.I_FRONT_POSITIVE] != 0
    offset_on = ist[S.I_OFFSET_FILL] != 0
    dbits = ist[S.I_DEPTH_BITS]
    # Polygon offset's r (spec 3.5.5, implementation-defined): two depth units, as Mesa
    # (gallium's offset stage and llvmpipe scale offset_units by 2 * mrd, measured).
    r_unit = 2.0 / ((1 << dbits) - 1) if dbits > 0 else 0.0
    rx0 = ist[S.I_RECT_X0]
    ry0 = ist[S.I_RECT_Y0]
    rx1 = ist[S.I_RECT_X1]
    ry1 = ist[S.I_RECT_Y1]

    ncomp = 4 + k
    poly = np.empty((MAX_CLIP_VERTS, ncomp))
    tmp = np.empty((MAX_CLIP_VERTS, ncomp))
    win = np.empty((MAX_CLIP_VERTS, 4))     # x y z 1/w (window)
    fx = np.empty(MAX_CLIP_VERTS, np.int64)
    fy = np.empty(MAX_CLIP_VERTS, np.int64)
    flat_attr = np.empty(k)
    src = np.empty(k, np.int64)
    two_sided = ist[S.I_TWO_SIDED_COLOR] != 0 and k >= 8
    rhw_col = ist[S.I_RHW_COL] if ist[S.I_RHW_COL] < k else -1

    # Helper arguments typed int64, never a literal (0, 1): Numba would compile a helper
    # once more for each literal type it is first passed (Literal[0], Literal[1], int64).
    zero = np.int64(0)
    for t in range(m):
        c_and = ALL_PLANES
        c_or = zero
        for v in range(3):
            idx = tris[t, v]
            load_vertex(poly, v, clip, attrs, idx)
            oc = outcode_user(poly[v], gx, gy, zmin, up)
            c_and &= oc
            c_or |= oc
        if c_and != 0:
            continue
        nv = 3
        if c_or != 0:
            nv = clip_polygon_user(poly, nv, tmp, gx, gy, zmin, c_or, up)
            if nv < 3:
                continue
        ok = True
        xmin = 1e300
        xmax = -1e300
        ymin = 1e300
        ymax = -1e300
        for v in range(nv):
            xw, yw, zw, iw = to_window(poly[v], fst)
            if not (xw == xw and yw == yw and zw == zw and iw == iw):
                ok = False
                break
            win[v, 0] = xw
            win[v, 1] = yw
            win[v, 2] = zw
            win[v, 3] = iw if rhw_col < 0 else poly[v, 4 + rhw_col]
            fx[v] = snap(xw, one)
            fy[v] = snap(yw, one)
            xmin = min(xmin, xw)
            xmax = max(xmax, xw)
            ymin = min(ymin, yw)
            ymax = max(ymax, yw)
        if not ok:
            continue
        if xmax < rx0 - 1 or xmin > rx1 + 1 or ymax < ry0 - 1 or ymin > ry1 + 1:
            continue
        # Facing from the signed area of the whole (clipped) polygon.
        area = np.int64(0)
        for v in range(1, nv - 1):
            area += (fx[v] - fx[0]) * (fy[v + 1] - fy[0]) - (fx[v + 1] - fx[0]) * (fy[v] - fy[0])
        if area == 0:
            continue
        front = (area > 0) == front_pos
        if cull == C.CULL_ALL or (cull == C.CULL_FRONT and front) or (cull == C.CULL_BACK and not front):
            continue
        # Two-sided colour: attribute columns 4..7 hold the back colour; a back face swaps
        # them into the first four, which the fragment stage reads.
        swap = two_sided and not front
        for a in range(k):
            src[a] = a
            if swap and a < 8:
                src[a] = a + 4 if a < 4 else a - 4
        if flat:
            pv = prov[t]
            for a in range(k):
                flat_attr[a] = attrs[pv, src[a]]
        for v in range(1, nv - 1):
            a0, a1, a2 = zero, v, v + 1
            area2 = (fx[a1] - fx[a0]) * (fy[a2] - fy[a0]) - (fx[a2] - fx[a0]) * (fy[a1] - fy[a0])
            if area2 == 0:
                continue
            if area2 < 0:
                a1, a2 = a2, a1
            if count == cap:
                cap *= 2
                ni = np.empty((cap, N_TRI_I), np.int64)
                nf = np.empty((cap, 3 * nq), np.float64)
                for r in range(count):
                    for c in range(N_TRI_I):
                        ni[r, c] = tri_i[r, c]
                    for c in range(3 * nq):
                        nf[r, c] = tri_f[r, c]
                tri_i = ni
                tri_f = nf
            tri_i[count, T_X0] = fx[a0]
            tri_i[count, T_Y0] = fy[a0]
            tri_i[count, T_X1] = fx[a1]
            tri_i[count, T_Y1] = fy[a1]
            tri_i[count, T_X2] = fx[a2]
            tri_i[count, T_Y2] = fy[a2]
            tri_i[count, T_BACK] = 0 if front else 1
            # Plane origin: planes are set up as offsets from their first vertex, so a first
            # vertex far outside the raster rectangle (at the guard band, 10^6 pixels away, as
            # a depth-clamped primitive crossing the eye plane gives) scales the gradients'
            # rounding into hundreds of depth units where the triangle is seen. Then the
            # vertex nearest the rectangle goes first (a rotation: the orientation stays).
            p0, p1, p2 = a0, a1, a2
            d0 = _outside(win, a0, rx0, ry0, rx1, ry1)
            if d0 > FAR_PLANE_ORIGIN:
                d1 = _outside(win, a1, rx0, ry0, rx1, ry1)
                d2 = _outside(win, a2, rx0, ry0, rx1, ry1)
                if d1 < d0 and d1 <= d2:
                    p0, p1, p2 = a1, a2, a0
                elif d2 < d0:
                    p0, p1, p2 = a2, a0, a1
            # Planes from the unsnapped positions (as llvmpipe): snapping moves a vertex by up
            # to 1/512 pixel, which on a steep depth slope is hundreds of 24-bit units.
            x0, y0 = win[p0, 0], win[p0, 1]
            x1, y1 = win[p1, 0], win[p1, 1]
            x2, y2 = win[p2, 0], win[p2, 1]
            det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
            if det == 0.0:
                x0, y0 = fx[p0] / one, fy[p0] / one
                x1, y1 = fx[p1] / one, fy[p1] / one
                x2, y2 = fx[p2] / one, fy[p2] / one
                det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
            inv_det = 1.0 / det
            row = tri_f[count]
            _plane(zero, win[p0, 2], win[p1, 2], win[p2, 2], x0, y0, x1, y1, x2, y2, inv_det, cen, row, zero)
            if offset_on:
                # Polygon offset: factor * max(|dz/dx|, |dz/dy|) + units * r (one depth unit).
                mslope = max(abs(row[1]), abs(row[2]))
                row[0] += fst[S.F_OFFSET_FACTOR] * mslope + fst[S.F_OFFSET_UNITS] * r_unit
            if flat and smooth_from >= k:
                row[3] = 1.0
                row[4] = 0.0
                row[5] = 0.0
                for a in range(k):
                    row[6 + 3 * a] = flat_attr[a]
                    row[7 + 3 * a] = 0.0
                    row[8 + 3 * a] = 0.0
            else:
                # Perspective-correct attributes: interpolate a/w and 1/w linearly in the
                # window. Flat colours (with smooth texture/fog coordinates): the flat value
                # c is stored as the plane c/w, which the rasterizer's 1/w divides back out.
                _plane(zero + 1, win[p0, 3], win[p1, 3], win[p2, 3], x0, y0, x1, y1, x2, y2, inv_det, cen, row,
                       zero)
                for a in range(k):
                    if flat and a < smooth_from:
                        row[6 + 3 * a] = flat_attr[a] * row[3]
                        row[7 + 3 * a] = flat_attr[a] * row[4]
                        row[8 + 3 * a] = flat_attr[a] * row[5]
                    else:
                        c = 4 + src[a]
                        _plane(2 + a, poly[p0, c] * win[p0, 3], poly[p1, c] * win[p1, 3],
                               poly[p2, c] * win[p2, 3], x0, y0, x1, y1, x2, y2, inv_det, cen, row, zero)
            count += 1
    return tri_i, tri_f, count


@njit(cache=True)
def bounding_pixels(tri_i, count, sub):
    """Half the bounding-box area of records [0, count), in pixels: an estimate of what
    they cover, which decides whether threads pay (one pass, no temporaries)."""
    total = 0.0
    for t in range(count):
        x0, y0, x1, y1, x2, y2 = (tri_i[t, T_X0], tri_i[t, T_Y0], tri_i[t, T_X1], tri_i[t, T_Y1],
                                  tri_i[t, T_X2], tri_i[t, T_Y2])
        w = max(x0, max(x1, x2)) - min(x0, min(x1, x2))
        h = max(y0, max(y1, y2)) - min(y0, min(y1, y2))
        total += float(w) * float(h)
    return total * 0.5 / float(np.int64(1) << (2 * sub))


@njit(cache=True)
def _span_limits(A, K, t, AS, lo, hi):
    """Narrow [lo, hi] to the pixel indices i with K + A*S*i >= t (AS = A*S)."""
    if A > 0:
        lo = max(lo, -((K - t) // AS))
    elif A < 0:
        hi = min(hi, (K - t) // (-AS))
    elif K < t:
        hi = lo - 1
    return lo, hi


@njit(cache=True, nogil=True)
def raster_rows(tri_i, tri_f, count, k, ist, fst, color, ds, tex, tex_levels, stipple, row0, row1):
    """Rasterize records [0, count) into rows [row0, row1) of the raster rectangle.

    Per span: depth and stencil for the whole span first (span.depth_stencil_span, which
    vectorises), then colour for the surviving pixels. The alpha test comes before the
    stencil test, and the polygon stipple before both, so with either on each fragment
    goes through fragment.shade_fragment's steps one at a time instead. Texturing and
    fog (texture.texture_fog_fragment) come before both, on the colour of each fragment
    that reaches the colour path (the spec places them before the alpha test; no other
    stage before colour reads the colour). State is read once into locals: stores to the
    buffers could otherwise alias the state vectors and force reloads per pixel.

    tex None says that the draw uses none of texturing, fog, the alpha test and the
    polygon stipple; stipple None, that it uses neither of the last two. Otherwise
    stipple holds the polygon stipple's 32 rows (all ones for the alpha test alone: the
    stipple is a rasterization step, no fragment where its bit is 0, so it comes before
    every per-fragment test), and each fragment takes the one-at-a-time path. Numba
    compiles a version per combination used, without the paths a None prunes, so a scene
    never waits for paths it does not use to compile.
    """
    sub = ist[S.I_SUBPIXEL_BITS]
    one_i = np.int64(1) << sub
    cen_i = np.int64(np.rint(fst[S.F_PIXEL_CENTER] * one_i))
    rx0 = ist[S.I_RECT_X0]
    rx1 = ist[S.I_RECT_X1]
    row0 = max(row0, ist[S.I_RECT_Y0])
    row1 = min(row1, ist[S.I_RECT_Y1])
    sbits = ist[S.I_STENCIL_BITS]
    dbits = ist[S.I_DEPTH_BITS]
    dmax_i = (np.int64(1) << dbits) - 1
    dmax = float(dmax_i)
    zlo = max(min(fst[S.F_DEPTH_NEAR], fst[S.F_DEPTH_FAR]), 0.0)
    zhi = min(max(fst[S.F_DEPTH_NEAR], fst[S.F_DEPTH_FAR]), 1.0)
    if ist[S.I_OFFSET_FILL] != 0 and ist[S.I_DEPTH_CLAMP] == 0:
        # GL 1.x 3.5.5: offset depth is limited to [0, 1], not to the depth range (Mesa
        # agrees), so an offset can move a polygon out of a narrow or degenerate range.
        zlo, zhi = 0.0, 1.0
    stencil_on = ist[S.I_STENCIL_TEST] != 0 and sbits > 0
    depth_on = ist[S.I_DEPTH_TEST] != 0 and dbits > 0
    ds_on = stencil_on or depth_on
    dfunc = ist[S.I_DEPTH_FUNC] if depth_on else C.ALWAYS
    dwrite = depth_on and ist[S.I_DEPTH_WRITE] != 0
    cmask = ist[S.I_COLOR_WRITE]
    blend = ist[S.I_BLEND] != 0
    srgb = ist[S.I_BLEND_SRC_RGB]
    drgb = ist[S.I_BLEND_DST_RGB]
    sal = ist[S.I_BLEND_SRC_A]
    dal = ist[S.I_BLEND_DST_A]
    cr = fst[S.F_BLEND_COLOR]
    cg = fst[S.F_BLEND_COLOR + 1]
    cb = fst[S.F_BLEND_COLOR + 2]
    ca = fst[S.F_BLEND_COLOR + 3]
    logic = ist[S.I_LOGIC_OP]
    front = face_params(ist, False)
    back = face_params(ist, True)
    alive = np.zeros(max(rx1 - rx0, 1), np.int64)
    xs = np.arange(max(rx1, 1)).astype(np.float64)     # pixel index i as a float (span.py)
    attr = np.zeros(max(k, 4))
    shade_tex = ist[S.I_TEXTURE] != 0 or ist[S.I_FOG] != 0
    tex_out = np.zeros(4)
    tex_tmp = np.zeros(4)
    # Colour without the logic op, texturing or fog, on every channel, blended or not (but
    # for SRC_ALPHA_SATURATE): color_span.
    blend_ok, bw = blend_weights(ist)
    bconst = np.array([cr, cg, cb, ca])
    plain_color = ((not blend or blend_ok) and logic < 0 and (cmask == 7 or cmask == 15) and k >= 4
                   and (tex is None or not shade_tex))
    for t in range(count):
        X0 = tri_i[t, T_X0]
        Y0 = tri_i[t, T_Y0]
        X1 = tri_i[t, T_X1]
        Y1 = tri_i[t, T_Y1]
        X2 = tri_i[t, T_X2]
        Y2 = tri_i[t, T_Y2]
        is_back = tri_i[t, T_BACK] != 0
        fp = back if is_back else front
        ymin = min(Y0, min(Y1, Y2))
        ymax = max(Y0, max(Y1, Y2))
        jlo = max(row0, -((cen_i - ymin) // one_i))
        jhi = min(row1 - 1, (ymax - cen_i) // one_i)
        if jlo > jhi:
            continue
        # Edges a->b with E = A*(px - Xa) + B*(py - Ya) > 0 inside; A = -(Yb - Ya), B = Xb - Xa.
        A0 = -(Y1 - Y0)
        B0 = X1 - X0
        A1 = -(Y2 - Y1)
        B1 = X2 - X1
        A2 = -(Y0 - Y2)
        B2 = X0 - X2
        # Tie rule: a centre on the edge counts only for edges with interior towards +x or +row.
        t0 = 0 if (A0 > 0 or (A0 == 0 and B0 > 0)) else 1
        t1 = 0 if (A1 > 0 or (A1 == 0 and B1 > 0)) else 1
        t2 = 0 if (A2 > 0 or (A2 == 0 and B2 > 0)) else 1
        xmin = min(X0, min(X1, X2))
        xmax = max(X0, max(X1, X2))
        ilo0 = max(rx0, -((cen_i - xmin) // one_i))
        ihi0 = min(rx1 - 1, (xmax - cen_i) // one_i)
        if ilo0 > ihi0:
            continue
        pz0 = tri_f[t, 0]
        pzx = tri_f[t, 1]
        pzy = tri_f[t, 2]
        pw0 = tri_f[t, 3]
        pwx = tri_f[t, 4]
        pwy = tri_f[t, 5]
        for j in range(jlo, jhi + 1):
            py = j * one_i + cen_i
            K0 = A0 * (cen_i - X0) + B0 * (py - Y0)
            K1 = A1 * (cen_i - X1) + B1 * (py - Y1)
            K2 = A2 * (cen_i - X2) + B2 * (py - Y2)
            lo, hi = _span_limits(A0, K0, t0, A0 * one_i, ilo0, ihi0)
            lo, hi = _span_limits(A1, K1, t1, A1 * one_i, lo, hi)
            lo, hi = _span_limits(A2, K2, t2, A2 * one_i, lo, hi)
            if lo > hi:
                continue
            zrow = pz0 + pzy * j
            wrow = pw0 + pwy * j
            if tex is not None and stipple is not None:
                smask = stipple[j & 31]
                for i in range(lo, hi + 1):
                    if (smask >> (i & 31)) & 1 == 0:
                        continue
                    w_ = 1.0 / (wrow + pwx * i)
                    for a in range(k):
                        b3 = 6 + 3 * a
                        attr[a] = (tri_f[t, b3] + tri_f[t, b3 + 1] * i + tri_f[t, b3 + 2] * j) * w_
                    z = min(max(zrow + pzx * i, zlo), zhi)
                    r, g, b, a_ = attr[0], attr[1], attr[2], attr[3]
                    if shade_tex:
                        r, g, b, a_ = texture_fog_fragment(i, j, tri_f, t, attr, r, g, b, a_, ist, fst,
                                                           tex, tex_levels, tex_out, tex_tmp)
                    shade_fragment(i, j, quantise_depth(z, dmax), r, g, b, a_,
                                   is_back, ist, fst, color, ds)
                continue
            if ds_on:
                depth_stencil_span(ds[j], lo, hi, xs[lo:hi + 1], zrow, pzx, zlo, zhi, fp, dfunc, dwrite, ist, alive)
            if cmask == 0:
                continue
            if plain_color:
                color_span(color[j], lo, hi, xs[lo:hi + 1], j, tri_f[t], wrow, pwx, alive, ds_on, cmask == 15,
                           blend, bw, bconst)
                continue
            for i in range(lo, hi + 1):
                if ds_on and alive[i - lo] == 0:
                    continue
                w_ = 1.0 / (wrow + pwx * i)
                for a in range(k):
                    b3 = 6 + 3 * a
                    attr[a] = (tri_f[t, b3] + tri_f[t, b3 + 1] * i + tri_f[t, b3 + 2] * j) * w_
                r, g, b, a_ = attr[0], attr[1], attr[2], attr[3]
                if tex is not None and shade_tex:
                    r, g, b, a_ = texture_fog_fragment(i, j, tri_f, t, attr, r, g, b, a_, ist, fst,
                                                       tex, tex_levels, tex_out, tex_tmp)
                color_update(color, j, i, r, g, b, a_, cmask, blend,
                             srgb, drgb, sal, dal, cr, cg, cb, ca, logic)
