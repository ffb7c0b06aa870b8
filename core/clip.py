"""Homogeneous clipping and the viewport transform, shared by all primitive kernels.

x and y are clipped against a guard band (|x| <= G w) rather than the view volume: the
rasterizers already restrict fragments to the viewport rectangle, so clipping x/y exactly
would only move edges (an interpolated vertex snaps to a slightly different subpixel
position) without changing what is drawn. G keeps window coordinates inside +-2^21
pixels, which bounds the fixed-point edge products below 2^62. z is clipped exactly
(near and far planes), as the specification requires, unless depth clamping is on
(ARB_depth_clamp): then the near and far planes are dropped and the near plane's slot
holds w >= W_MIN instead, so the divide stays finite for primitives that cross the eye
plane (w = 0). Every kernel clamps window depth to the depth range anyway. The near
plane's coefficient zmin that the kernels pass around (near_far_zmin) is NaN under depth
clamp.

Array copies are written as loops throughout core: Numba compiles slice assignment
through its general broadcasting code, which cost seconds of cold start per function.

User clip planes (glClipPlane) come as rows of clip-space coefficients (the façade maps
its eye-space planes through the inverse projection, which is equivalent); they follow
the six view-volume planes in the outcode bits and are clipped the same way.

Intersections are always computed from the inside vertex towards the outside one, so an
edge shared by two primitives is cut at the bit-identical point in both (watertightness).
"""
import numpy as np
from numba import njit

from . import state as S

GUARD_PIXELS = float(1 << 20)
# Each clip plane adds at most one vertex to a convex polygon: 3 + 6 view-volume + 6 user.
MAX_CLIP_VERTS = 16


@njit(cache=True)
def guard_band(fst):
    """Guard-band factors (gx, gy) in NDC units for the current viewport."""
    gx = GUARD_PIXELS / max(abs(fst[S.F_VP_W]) * 0.5, 1.0) - 1.0
    gy = GUARD_PIXELS / max(abs(fst[S.F_VP_H]) * 0.5, 1.0) - 1.0
    return max(gx, 1.0), max(gy, 1.0)


@njit(cache=True)
def load_vertex(dst, row, clip, attrs, idx):
    """dst[row] = (clip position, attributes) of vertex idx."""
    for c in range(4):
        dst[row, c] = clip[idx, c]
    for c in range(attrs.shape[1]):
        dst[row, 4 + c] = attrs[idx, c]


# The w plane under depth clamp. The guard band already confines a clipped primitive to
# |x|, |y| <= G w, which keeps w > 0 except at the eye point itself (x = y = w = 0): W_MIN
# only has to exclude that point. The visible points it cuts (|x|, |y| <= w < W_MIN) lie
# within W_MIN of the eye (clip units: eye-space units for glFrustum), where a surface is
# seen edge-on; 1e-9 keeps the cut vertices' x/w to about 1e-7 relative for w up to 1e2.
W_MIN = 1e-9
DEPTH_CLAMPED = np.nan


@njit(cache=True)
def near_far_zmin(ist, fst):
    """The near plane's zmin for plane_distance_user: F_Z_CLIP_MIN, or NaN (DEPTH_CLAMPED)
    when depth clamping drops the near and far planes."""
    if ist[S.I_DEPTH_CLAMP] != 0:
        return np.nan
    return fst[S.F_Z_CLIP_MIN]


NO_USER_PLANES = np.zeros((0, 4))
N_FIXED_PLANES = 6
ALL_PLANES = (1 << (N_FIXED_PLANES + S.MAX_USER_PLANES)) - 1


@njit(cache=True)
def user_planes(ist, fst):
    """The enabled user clip planes (rows a b c d in clip space: inside where
    a x + b y + c z + d w >= 0), compacted; shape (n, 4)."""
    mask = ist[S.I_CLIP_PLANES]
    n = 0
    for p in range(S.MAX_USER_PLANES):
        n += (mask >> p) & 1
    up = np.empty((n, 4))
    r = 0
    for p in range(S.MAX_USER_PLANES):
        if (mask >> p) & 1:
            for c in range(4):
                up[r, c] = fst[S.F_CLIP_PLANE + 4 * p + c]
            r += 1
    return up


@njit(cache=True)
def plane_distance_user(v, p, gx, gy, zmin, up):
    """Signed distance of homogeneous vertex v to clip plane p; >= 0 is inside. Planes 0..5
    are the view volume's (x and y at the guard band), 6.. the rows of up (user planes).
    zmin NaN (depth clamp): plane 0 is w >= W_MIN and plane 1 is absent (always inside)."""
    x, y, z, w = v[0], v[1], v[2], v[3]
    if p == 0:
        if zmin != zmin:
            return w - W_MIN
        return z - zmin * w
    if p == 1:
        if zmin != zmin:
            return 1.0
        return w - z
    if p == 2:
        return gx * w + x
    if p == 3:
        return gx * w - x
    if p == 4:
        return gy * w + y
    if p == 5:
        return gy * w - y
    q = p - N_FIXED_PLANES
    return up[q, 0] * x + up[q, 1] * y + up[q, 2] * z + up[q, 3] * w


@njit(cache=True)
def plane_distance(v, p, gx, gy, zmin):
    return plane_distance_user(v, p, gx, gy, zmin, NO_USER_PLANES)


@njit(cache=True)
def outcode_user(v, gx, gy, zmin, up):
    code = 0
    for p in range(N_FIXED_PLANES + up.shape[0]):
        d = plane_distance_user(v, p, gx, gy, zmin, up)
        if not (d >= 0.0):  # NaN counts as outside
            code |= 1 << p
    return code


@njit(cache=True)
def outcode(v, gx, gy, zmin):
    return outcode_user(v, gx, gy, zmin, NO_USER_PLANES)


@njit(cache=True)
def clip_polygon_user(poly, nv, tmp, gx, gy, zmin, codes_or, up):
    """Sutherland-Hodgman against the planes named in codes_or; poly rows are (x y z w attrs...).

    Returns the new vertex count; the result is in poly.
    """
    ncomp = poly.shape[1]
    for p in range(N_FIXED_PLANES + up.shape[0]):
        if not (codes_or >> p) & 1:
            continue
        if nv < 3:
            return 0
        out = 0
        for a in range(nv):
            b = a + 1 if a + 1 < nv else 0
            da = plane_distance_user(poly[a], p, gx, gy, zmin, up)
            db = plane_distance_user(poly[b], p, gx, gy, zmin, up)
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
                # From the inside vertex towards the outside one.
                if a_in:
                    ii, oo, di, do = a, b, da, db
                else:
                    ii, oo, di, do = b, a, db, da
                if p == 0 and zmin != zmin and -do < di:
                    # Depth clamp's w plane, the outside vertex the nearer: from it towards the
                    # inside one, or t would round to 1 and bring back its w <= 0 (a vertex at
                    # the eye). Still one order per edge, so shared edges stay watertight.
                    ii, oo, di, do = oo, ii, do, di
                t = di / (di - do)
                for c in range(ncomp):
                    tmp[out, c] = poly[ii, c] + t * (poly[oo, c] - poly[ii, c])
                if p == 0 and zmin != zmin and not tmp[out, 3] > 0.0:
                    tmp[out, 3] = W_MIN     # rounding on huge w: finite at least
                out += 1
        nv = out
        for v in range(nv):
            for c in range(ncomp):
                poly[v, c] = tmp[v, c]
    return nv


@njit(cache=True)
def clip_polygon(poly, nv, tmp, gx, gy, zmin, codes_or):
    return clip_polygon_user(poly, nv, tmp, gx, gy, zmin, codes_or, NO_USER_PLANES)


@njit(cache=True)
def to_window(v, fst):
    """Perspective divide and viewport: (x_win, y_win, z_win, 1/w) in storage coordinates.

    The one vertex with w = 0 that clipping keeps is the eye point (0, 0, 0, 0), on every
    plane at once. It has no window position: NaN, which every caller drops (a primitive
    through the eye is seen edge-on and covers nothing), where 1/0 raised ZeroDivisionError."""
    inv_w = 1.0 / v[3] if v[3] != 0.0 else np.nan
    xn = v[0] * inv_w
    yn = v[1] * inv_w
    zn = v[2] * inv_w
    # Scale and translate, as gallium applies its viewport: (VP_W/2) xn + (VP_X + VP_W/2).
    # With VP = (-1, 2) the map is the identity bit for bit, so a façade can hand over
    # window positions that are already final (D3D's pre-transformed vertices).
    hw = fst[S.F_VP_W] * 0.5
    hh = fst[S.F_VP_H] * 0.5
    xw = hw * xn + (fst[S.F_VP_X] + hw)
    yw = (hh * fst[S.F_Y_SIGN]) * yn + (fst[S.F_VP_Y] + hh)
    z01 = zn * fst[S.F_Z_SCALE] + fst[S.F_Z_BIAS]
    zw = fst[S.F_DEPTH_NEAR] + (fst[S.F_DEPTH_FAR] - fst[S.F_DEPTH_NEAR]) * z01
    return xw, yw, zw, inv_w


def new_clip_buffers(ncomp):
    return np.empty((MAX_CLIP_VERTS, ncomp)), np.empty((MAX_CLIP_VERTS, ncomp))
