"""Homogeneous clipping and the viewport transform, shared by all primitive kernels.

x and y are clipped against a guard band (|x| <= G w) rather than the view volume: the
rasterizers already restrict fragments to the viewport rectangle, so clipping x/y exactly
would only move edges (an interpolated vertex snaps to a slightly different subpixel
position) without changing what is drawn. G keeps window coordinates inside +-2^21
pixels, which bounds the fixed-point edge products below 2^62. z is clipped exactly
(near and far planes), as the specification requires.

Array copies are written as loops throughout core: Numba compiles slice assignment
through its general broadcasting code, which cost seconds of cold start per function.

Intersections are always computed from the inside vertex towards the outside one, so an
edge shared by two primitives is cut at the bit-identical point in both (watertightness).
"""
import numpy as np
from numba import njit

from . import state as S

GUARD_PIXELS = float(1 << 20)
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


@njit(cache=True)
def plane_distance(v, p, gx, gy, zmin):
    """Signed distance of homogeneous vertex v to clip plane p; >= 0 is inside."""
    x, y, z, w = v[0], v[1], v[2], v[3]
    if p == 0:
        return z - zmin * w
    if p == 1:
        return w - z
    if p == 2:
        return gx * w + x
    if p == 3:
        return gx * w - x
    if p == 4:
        return gy * w + y
    return gy * w - y


@njit(cache=True)
def outcode(v, gx, gy, zmin):
    code = 0
    for p in range(6):
        d = plane_distance(v, p, gx, gy, zmin)
        if not (d >= 0.0):  # NaN counts as outside
            code |= 1 << p
    return code


@njit(cache=True)
def clip_polygon(poly, nv, tmp, gx, gy, zmin, codes_or):
    """Sutherland-Hodgman against the planes named in codes_or; poly rows are (x y z w attrs...).

    Returns the new vertex count; the result is in poly.
    """
    ncomp = poly.shape[1]
    for p in range(6):
        if not (codes_or >> p) & 1:
            continue
        if nv < 3:
            return 0
        out = 0
        for a in range(nv):
            b = a + 1 if a + 1 < nv else 0
            da = plane_distance(poly[a], p, gx, gy, zmin)
            db = plane_distance(poly[b], p, gx, gy, zmin)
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
def to_window(v, fst):
    """Perspective divide and viewport: (x_win, y_win, z_win, 1/w) in storage coordinates."""
    inv_w = 1.0 / v[3]
    xn = v[0] * inv_w
    yn = v[1] * inv_w
    zn = v[2] * inv_w
    xw = fst[S.F_VP_X] + fst[S.F_VP_W] * 0.5 * (1.0 + xn)
    yw = fst[S.F_VP_Y] + fst[S.F_VP_H] * 0.5 * (1.0 + fst[S.F_Y_SIGN] * yn)
    z01 = zn * fst[S.F_Z_SCALE] + fst[S.F_Z_BIAS]
    zw = fst[S.F_DEPTH_NEAR] + (fst[S.F_DEPTH_FAR] - fst[S.F_DEPTH_NEAR]) * z01
    return xw, yw, zw, inv_w


def new_clip_buffers(ncomp):
    return np.empty((MAX_CLIP_VERTS, ncomp)), np.empty((MAX_CLIP_VERTS, ncomp))
