"""From decoded vertices to core: transform, lighting, the viewport, and the batch.

Direct3D's conventions become core's parameters here, never copies of core:
- storage rows top first (y down), pixel centres on integers: the edge tie rule in
  storage coordinates (low-x and low-row edges inclusive) is then D3D's top-left rule;
- clip-space z from 0 to w, and D3DVIEWPORT2's dvMinZ..dvMaxZ as the depth range;
- the viewport's clip volume (dvClipX, dvClipY, dvClipWidth, dvClipHeight) folded into
  the projection, so core maps it onto dwX, dwY, dwWidth, dwHeight;
- pre-transformed vertices arrive with w = 1 and their rhw as the perspective weight
  (core's I_RHW_COL), so their screen positions and sz reach the rasterizer unchanged.
"""
import numpy as np

from core import codes as C
from core import pipeline
from core import state as S

from . import constants as K
from .vertices import assemble


def viewport_state(ps, vp, width, height, transformed):
    """Raster rectangle, viewport mapping and depth range for a draw."""
    i, f = ps.i, ps.f
    x0, y0 = max(vp.x, 0), max(vp.y, 0)
    x1, y1 = min(vp.x + vp.width, width), min(vp.y + vp.height, height)
    i[S.I_RECT_X0], i[S.I_RECT_Y0], i[S.I_RECT_X1], i[S.I_RECT_Y1] = x0, y0, max(x1, x0), max(y1, y0)
    f[S.F_PIXEL_CENTER] = 0.0
    f[S.F_Z_SCALE], f[S.F_Z_BIAS], f[S.F_Z_CLIP_MIN] = 1.0, 0.0, 0.0
    i[S.I_POINT_CLIP_XY] = 0 if transformed else 1
    i[S.I_TIE_HIGH] = 0
    if transformed:
        f[S.F_VP_X], f[S.F_VP_Y], f[S.F_VP_W], f[S.F_VP_H], f[S.F_Y_SIGN] = -1.0, -1.0, 2.0, 2.0, 1.0
        f[S.F_DEPTH_NEAR], f[S.F_DEPTH_FAR] = 0.0, 1.0
    else:
        f[S.F_VP_X], f[S.F_VP_Y], f[S.F_VP_W], f[S.F_VP_H] = vp.x, vp.y, vp.width, vp.height
        f[S.F_Y_SIGN] = -1.0
        f[S.F_DEPTH_NEAR], f[S.F_DEPTH_FAR] = vp.min_z, vp.max_z


def clip_volume_matrix(vp):
    """Row-vector matrix taking the viewport's clip volume to -1..1 in x and y (y up)."""
    m = np.eye(4)
    cw = vp.clip_w if vp.clip_w else 1.0
    ch = vp.clip_h if vp.clip_h else 1.0
    m[0, 0] = 2.0 / cw
    m[3, 0] = -2.0 * vp.clip_x / cw - 1.0
    m[1, 1] = 2.0 / ch
    m[3, 1] = -2.0 * (vp.clip_y - vp.clip_h) / ch - 1.0
    return m


def clip_positions(verts, world, view, proj, vp):
    """Clip-space positions (n, 4) of untransformed vertices, row vectors: v W V P."""
    n = len(verts.position)
    v = np.empty((n, 4))
    v[:, :3] = verts.position
    v[:, 3] = 1.0
    # NaN and infinite positions are the program's to give (inf * 0 is NaN): core drops the
    # primitives they reach, so numpy's warnings about them do not reach the user.
    with np.errstate(invalid="ignore", over="ignore"):
        return v @ (world @ view @ proj @ clip_volume_matrix(vp))


def eye_depth(verts, world, view):
    """Eye-space z of untransformed vertices (vertex fog)."""
    n = len(verts.position)
    v = np.empty((n, 4))
    v[:, :3] = verts.position
    v[:, 3] = 1.0
    with np.errstate(invalid="ignore", over="ignore"):    # as clip_positions
        return (v @ (world @ view))[:, 2]


def transformed_positions(verts, depth_test):
    """Pre-transformed vertices as positions with w = 1 and their perspective weights.

    As wined3d: sz outside 0..1 is clipped while the depth test is on; with it off, z is
    0 and nothing is clipped in z. rhw = 0 weighs as 1. A negative rhw puts the vertex
    behind the eye, where Wine's clipping removes what touches it; here the primitives
    using such a vertex are dropped whole (`behind`, a boolean per vertex)."""
    p = verts.position
    clip = np.empty((len(p), 4))
    clip[:, :3] = p[:, :3]
    if not depth_test:
        clip[:, 2] = 0.0
    clip[:, 3] = 1.0
    rhw = p[:, 3]
    behind = rhw < 0
    rhw = np.where(np.isfinite(rhw) & (rhw > 0), rhw, 1.0)
    return clip, rhw, behind


def attributes(colors, tex, fog, rhw, ps):
    """The attribute array: RGBA, then texture coordinates, the fog coordinate and the rhw
    weight; sets the state's column slots to match."""
    cols = [colors]
    ncol = 4
    ps.i[S.I_SMOOTH_FROM] = 4
    if fog is not None:
        ps.i[S.I_FOG_COL] = ncol
        cols.append(fog[:, None])
        ncol += 1
    if tex is not None:
        ps.i[S.I_TEX_COL] = ncol
        # s, t and q (core's texture columns), q = 1.
        stq = np.ones((len(colors), 3))
        stq[:, :2] = tex
        cols.append(stq)
        ncol += 3
    if rhw is not None:
        ps.i[S.I_RHW_COL] = ncol
        cols.append(rhw[:, None])
        ncol += 1
    else:
        ps.i[S.I_RHW_COL] = -1
    return np.ascontiguousarray(np.concatenate(cols, axis=1))


def draw(fb, ps, ptype, clip, attrs, idx, fill_mode, dropped=None):
    """Assemble the primitives of ptype over vertex indices idx and hand them to core.
    FILLMODE WIREFRAME/POINT draw the triangles' edges or vertices (after culling).
    dropped: optional boolean per vertex; primitives using such a vertex are not drawn."""
    color = fb.colors[0]
    kind, prims, prov = assemble(ptype, idx.astype(np.int64))
    if dropped is not None and dropped.any():
        keep = ~dropped[prims].reshape(len(prims), -1).any(axis=1)
        prims, prov = prims[keep], prov[keep]
    if kind == "triangles" and fill_mode != "solid" and len(prims):
        prims, prov = _cull(prims, prov, clip, ps)
        if fill_mode == "wireframe":
            segs = np.stack([prims, np.roll(prims, -1, axis=1)], axis=2).reshape(-1, 2)
            pipeline.draw_lines_batch(fb, ps, color, clip, attrs, np.ascontiguousarray(segs),
                                      np.repeat(prov, 3), np.ones(len(segs), np.int8))
        else:
            pts = np.ascontiguousarray(prims.reshape(-1))
            pipeline.draw_points_batch(fb, ps, color, clip, attrs, pts)
        return
    if kind == "triangles":
        pipeline.draw_triangles(fb, ps, color, clip, attrs, np.ascontiguousarray(prims), prov)
    elif kind == "lines":
        pipeline.draw_lines_batch(fb, ps, color, clip, attrs, np.ascontiguousarray(prims), prov,
                                  None if ptype == K.D3DPT_LINESTRIP else np.ones(len(prims), np.int8))
    else:
        pipeline.draw_points_batch(fb, ps, color, clip, attrs, np.ascontiguousarray(prims))


def _cull(tris, prov, clip, ps):
    """The triangles CULLMODE keeps, judged in window space (for the edge and point fill modes)."""
    cull = ps.i[S.I_CULL]
    if cull == C.CULL_NONE:
        return tris, prov
    w = clip[:, 3:4]
    win = clip[:, :2] / np.where(w == 0, 1.0, w)
    win[:, 1] *= ps.f[S.F_Y_SIGN]
    a, b, c = win[tris[:, 0]], win[tris[:, 1]], win[tris[:, 2]]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    # The viewport's y flip (Y_SIGN -1) maps y up to storage rows down; F_VP_H > 0.
    front = area > 0
    keep = ~front if cull == C.CULL_FRONT else front
    return tris[keep], prov[keep]

