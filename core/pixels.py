"""Rectangles of fragments from pixel images (glDrawPixels, glCopyPixels, glBitmap).

The façade unpacks the image and converts it to fragment values (colours in [0, 1],
depths in [0, 1], or stencil indices); this module maps the image onto the window with
the zoom factors and runs each covered pixel through the per-fragment operations.

Zoom (GL 1.5 section 3.6.4): image column n covers window x in [xr + zx * n, xr + zx * (n + 1))
(or the reverse interval for zx < 0), and a fragment is produced for every pixel whose
centre x + 0.5 lies in it; rows likewise with yr and zy. So pixel x takes column
floor((x + 0.5 - xr) / zx), which holds for negative zoom (flipped images) as well.

Colour and depth pixels are fragments: scissor, alpha test, stencil test, depth test,
blending or the logic op, and the masks, with fragment.py's helpers in shade_fragment's
order. Stencil pixels skip every test but the scissor and pixel ownership and go to the stencil plane
through its write mask.
"""
import numpy as np
from numba import njit

from . import state as S
from .fragment import (clamp01, color_update, compare, depth_stencil_update, masked, quantise_depth,
                       stencil_face_state)
from .pipeline import bind_framebuffer


def zoom_map(origin, zoom, n, limit):
    """(window pixels, image indices) along one axis: the pixels in [0, limit) whose centres
    an image of n pixels at `origin` zoomed by `zoom` covers, and the image index of each.
    Vectorised over the axis (one numpy call per axis, not per pixel)."""
    if n <= 0 or zoom == 0.0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    a, b = sorted((origin, origin + zoom * n))
    lo = max(int(np.floor(a - 0.5)), 0)
    hi = min(int(np.ceil(b + 0.5)), limit)
    if lo >= hi:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    px = np.arange(lo, hi, dtype=np.int64)
    idx = np.floor((px + 0.5 - origin) / zoom).astype(np.int64)
    keep = (idx >= 0) & (idx < n)
    return px[keep], idx[keep]


@njit(cache=True)
def draw_fragment_rect(xs, cols, ys, rows, rgba, depth, present, zq_const, ist, fst, color, ds):
    """Fragments at window pixels xs x ys (ascending), each taking image pixel
    (rows[j], cols[i]), through the per-fragment operations of fragment.shade_fragment
    with the state hoisted out of the loops (the same helpers, in the same order).

    rgba (h, w, 4) float64 colours; depth (h, w) float64 window depths in [0, 1], or an
    empty (0, 0) array to give every fragment the quantised depth zq_const (colour pixels
    take the raster position's z); present (h, w) uint8: 0 where the image has no
    fragment (a bitmap's zero bits). Pixels outside the raster rectangle are skipped
    (pixel ownership and scissor)."""
    x0, y0 = ist[S.I_RECT_X0], ist[S.I_RECT_Y0]
    x1, y1 = ist[S.I_RECT_X1], ist[S.I_RECT_Y1]
    dbits = ist[S.I_DEPTH_BITS]
    sbits = ist[S.I_STENCIL_BITS]
    dmax_i = (np.int64(1) << dbits) - 1
    dmax = float(dmax_i)
    per_pixel_depth = depth.shape[0] > 0
    alpha_on = ist[S.I_ALPHA_TEST] != 0
    afunc = ist[S.I_ALPHA_FUNC]
    aref = fst[S.F_ALPHA_REF]
    stencil_on = ist[S.I_STENCIL_TEST] != 0 and sbits > 0
    depth_on = ist[S.I_DEPTH_TEST] != 0 and dbits > 0
    sfunc, ref, vmask, sfail, zfail, zpass, wmask = stencil_face_state(ist, False)
    smax = (np.int64(1) << sbits) - 1
    sshift = ist[S.I_STENCIL_SHIFT]
    dshift = ist[S.I_DEPTH_SHIFT]
    dfunc = ist[S.I_DEPTH_FUNC]
    dwrite = ist[S.I_DEPTH_WRITE] != 0
    cmask = ist[S.I_COLOR_WRITE]
    blend = ist[S.I_BLEND] != 0
    bsrgb, bdrgb = ist[S.I_BLEND_SRC_RGB], ist[S.I_BLEND_DST_RGB]
    bsa, bda = ist[S.I_BLEND_SRC_A], ist[S.I_BLEND_DST_A]
    cr, cg, cb, ca = fst[S.F_BLEND_COLOR], fst[S.F_BLEND_COLOR + 1], fst[S.F_BLEND_COLOR + 2], fst[S.F_BLEND_COLOR + 3]
    logic = ist[S.I_LOGIC_OP]
    for jj in range(ys.shape[0]):
        j = ys[jj]
        if j < y0 or j >= y1:
            continue
        r = rows[jj]
        for ii in range(xs.shape[0]):
            i = xs[ii]
            if i < x0 or i >= x1:
                continue
            c = cols[ii]
            if present[r, c] == 0:
                continue
            a = rgba[r, c, 3]
            # Alpha test: fragment alpha FUNC reference.
            if alpha_on and not compare(afunc, clamp01(a), aref):
                continue
            # Stencil test, then depth test, the stencil op chosen by the outcome.
            if stencil_on or depth_on:
                zq = zq_const
                if per_pixel_depth:
                    zq = quantise_depth(min(max(depth[r, c], 0.0), 1.0), dmax)
                word = np.int64(ds[j, i])
                new_word, alive = depth_stencil_update(
                    word, zq, stencil_on, depth_on, sfunc, ref, vmask, sfail, zfail, zpass, wmask,
                    smax, sshift, dfunc, dwrite, dmax_i, dshift)
                if new_word != word:
                    ds[j, i] = new_word
                if not alive:
                    continue
            # Blending and the colour write mask.
            if cmask != 0:
                color_update(color, j, i, rgba[r, c, 0], rgba[r, c, 1], rgba[r, c, 2], a, cmask, blend,
                             bsrgb, bdrgb, bsa, bda, cr, cg, cb, ca, logic)


@njit(cache=True)
def draw_stencil_rect(xs, cols, ys, rows, index, ist, ds):
    """Stencil indices (h, w) int64 written at window pixels xs x ys (inside the raster
    rectangle) through the front stencil write mask; no test applies (GL 1.5 4.3.1)."""
    sbits = ist[S.I_STENCIL_BITS]
    if sbits == 0:
        return
    smax = (np.int64(1) << sbits) - 1
    sshift = ist[S.I_STENCIL_SHIFT]
    wmask = (ist[S.I_STENCIL_WRITE_MASK] & smax) << sshift
    x0, y0 = ist[S.I_RECT_X0], ist[S.I_RECT_Y0]
    x1, y1 = ist[S.I_RECT_X1], ist[S.I_RECT_Y1]
    for jj in range(ys.shape[0]):
        j = ys[jj]
        if j < y0 or j >= y1:
            continue
        r = rows[jj]
        for ii in range(xs.shape[0]):
            i = xs[ii]
            if i < x0 or i >= x1:
                continue
            word = np.int64(ds[j, i])
            ds[j, i] = masked(word, (index[r, cols[ii]] & smax) << sshift, wmask)


def pixel_state(ps, rect):
    """A copy of the pipeline state whose raster rectangle is `rect` (x0, y0, x1, y1):
    pixel rectangles are cut by the window and the scissor box, not by the viewport."""
    out = S.PipelineState()
    out.i[:] = ps.i
    out.f[:] = ps.f
    out.i[S.I_RECT_X0], out.i[S.I_RECT_Y0], out.i[S.I_RECT_X1], out.i[S.I_RECT_Y1] = rect
    return out


def draw_fragments(fb, ps, color, rect, origin, zoom, *, rgba, depth=None, present=None, z=0.0):
    """Colour (depth None: every fragment at window depth z) or depth fragments of an
    image of (h, w) pixels placed at origin (xr, yr) with zoom (zx, zy)."""
    h, w = rgba.shape[:2]
    xs, cols = zoom_map(origin[0], zoom[0], w, fb.width)
    ys, rows = zoom_map(origin[1], zoom[1], h, fb.height)
    if len(xs) == 0 or len(ys) == 0:
        return
    st = pixel_state(ps, rect)
    bind_framebuffer(st, fb)
    dmax = float(fb.ds_format.depth_max) if fb.depth_bits else 0.0
    zq = int(quantise_depth(min(max(float(z), 0.0), 1.0), dmax))
    if depth is None:
        depth = np.zeros((0, 0), np.float64)
    if present is None:
        present = np.ones((h, w), np.uint8)
    draw_fragment_rect(xs, cols, ys, rows, np.ascontiguousarray(rgba, np.float64),
                       np.ascontiguousarray(depth, np.float64), np.ascontiguousarray(present, np.uint8),
                       zq, st.i, st.f, color, fb.depth_stencil)


def draw_stencil(fb, ps, rect, origin, zoom, index):
    h, w = index.shape
    xs, cols = zoom_map(origin[0], zoom[0], w, fb.width)
    ys, rows = zoom_map(origin[1], zoom[1], h, fb.height)
    if len(xs) == 0 or len(ys) == 0 or not fb.stencil_bits:
        return
    st = pixel_state(ps, rect)
    bind_framebuffer(st, fb)
    draw_stencil_rect(xs, cols, ys, rows, np.ascontiguousarray(index, np.int64), st.i, fb.depth_stencil)
