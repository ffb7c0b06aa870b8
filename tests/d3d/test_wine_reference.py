"""d3demu against a real DirectX 6: the scenes of tests/d3d/wine (README.md, scenes.c)
drawn again through the façade and compared, buffer for buffer, with what Wine 8.0's
ddraw on Mesa llvmpipe produced; and the HRESULTs and default render states it recorded.

Each scene gets a fresh Setup (new DirectDraw, target, D24S8 Z buffer, device and
viewport), starts as scenes.c's begin_scene does, and draws what the scene function
says, in scenes.c's order. Comparisons:
- stencil: identical (but for LINE_START_RESIDUE below);
- depth: within 1 unit of the 24-bit buffer; where Wine's float32 rounding puts it
  further off, ours must be within 1 unit of the exact depth instead (depth_problems);
- colour: identical, except where a scene interpolates colour (INTERPOLATED below).
The reference files are read here, at test time: buffers from ref/*.npy, HRESULTs and
defaults from hresults.txt, matrices from info.txt.
"""
import pathlib

import numpy as np
import pytest

from d3demu import *  # noqa: F401,F403
from d3dhelpers import Setup, rgb_format, z_format

WINE = pathlib.Path(__file__).parent / "wine"
W, H = 64, 48
WHITE = 0xFFFFFFFF
ALL = D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL


# -- the reference files --------------------------------------------------------------------

def wine_hresults():
    """hresults.txt as {name: int}."""
    out = {}
    for line in (WINE / "hresults.txt").read_text().splitlines():
        name, value = line.split()
        out[name] = int(value, 16)
    return out


def wine_matrix(name):
    """A matrix of info.txt (16 floats, _11 _12 ... _44) as a D3DMATRIX."""
    for line in (WINE / "info.txt").read_text().splitlines():
        words = line.split()
        if words and words[0] == name:
            return D3DMATRIX(*map(float, words[1:17]))
    raise KeyError(name)


def wine_buffers(scene):
    return {kind: np.load(WINE / "ref" / f"{scene}_{kind}.npy") for kind in ("stencil", "depth", "color")}


# -- scenes.c's helpers ---------------------------------------------------------------------
# The drawing helpers also note, beside the DX6 call, the window-space triangles they draw
# (`DRAWN`) and the transforms set (`TRANSFORMS`): the exact depth judge below needs them.

DRAWN = []
TRANSFORMS = {}


def rs(dev, state, value):
    assert dev.SetRenderState(state, value) == D3D_OK


def tlv(sx, sy, sz=0.5, rhw=1.0, color=WHITE):
    return D3DTLVERTEX(sx, sy, sz, rhw, color, 0, 0.0, 0.0)


def lv(x, y, z, color):
    return D3DLVERTEX(x, y, z, 0, color, 0, 0.0, 0.0)


def triangles(ptype, n):
    """Vertex index triples of a DrawPrimitive's triangles (none for points and lines)."""
    if ptype == D3DPT_TRIANGLELIST:
        return [(i, i + 1, i + 2) for i in range(0, n - 2, 3)]
    if ptype == D3DPT_TRIANGLESTRIP:
        return [(i, i + 1, i + 2) for i in range(n - 2)]
    if ptype == D3DPT_TRIANGLEFAN:
        return [(0, i, i + 1) for i in range(1, n - 1)]
    return []


def note_tl(ptype, v, index=None):
    index = list(range(len(v))) if index is None else list(index)
    for t in triangles(ptype, len(index)):
        DRAWN.append([(v[index[k]].sx, v[index[k]].sy, v[index[k]].sz) for k in t])


def note_l(ptype, v):
    """Untransformed vertices through WORLD, VIEW, PROJECTION in float64, onto the 64x48
    viewport (clip volume -1..1, y up, z 0..1)."""
    m = TRANSFORMS[D3DTRANSFORMSTATE_WORLD] @ TRANSFORMS[D3DTRANSFORMSTATE_VIEW] @ \
        TRANSFORMS[D3DTRANSFORMSTATE_PROJECTION]
    for t in triangles(ptype, len(v)):
        clip = [np.array([v[k].x, v[k].y, v[k].z, 1.0]) @ m for k in t]
        if all(c[3] > 0 for c in clip):
            DRAWN.append([((c[0] / c[3] + 1) * W / 2, (1 - c[1] / c[3]) * H / 2, c[2] / c[3]) for c in clip])


def draw_tl(dev, ptype, v):
    assert dev.DrawPrimitive(ptype, D3DFVF_TLVERTEX, (D3DTLVERTEX * len(v))(*v), len(v), 0) == D3D_OK
    note_tl(ptype, v)


def draw_l(dev, ptype, v):
    assert dev.DrawPrimitive(ptype, D3DFVF_LVERTEX, (D3DLVERTEX * len(v))(*v), len(v), 0) == D3D_OK
    note_l(ptype, v)


def quad(dev, x0, y0, x1, y1, z=0.5, color=WHITE):
    """TRIANGLELIST (x0,y0) (x1,y0) (x0,y1), (x1,y0) (x1,y1) (x0,y1)."""
    draw_tl(dev, D3DPT_TRIANGLELIST, [tlv(x0, y0, z, 1, color), tlv(x1, y0, z, 1, color), tlv(x0, y1, z, 1, color),
                                      tlv(x1, y0, z, 1, color), tlv(x1, y1, z, 1, color), tlv(x0, y1, z, 1, color)])


def tri(dev, a, b, c):
    draw_tl(dev, D3DPT_TRIANGLELIST, [tlv(*a), tlv(*b), tlv(*c)])


def clear_rect(vp, flags, x1, y1, x2, y2, color, z, stencil):
    return vp.Clear2(1, D3DRECT(x1, y1, x2, y2), flags, color, z, stencil)


def set_viewport(vp, x, y, w, h):
    v2 = D3DVIEWPORT2()
    v2.dwSize = sizeof(v2)
    v2.dwX, v2.dwY, v2.dwWidth, v2.dwHeight = x, y, w, h
    v2.dvClipX, v2.dvClipY, v2.dvClipWidth, v2.dvClipHeight = -1.0, 1.0, 2.0, 2.0
    v2.dvMinZ, v2.dvMaxZ = 0.0, 1.0
    assert vp.SetViewport2(v2) == D3D_OK


def set_transform(dev, kind, m):
    assert dev.SetTransform(kind, m) == D3D_OK
    TRANSFORMS[kind] = np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)])


def reset_states(dev):
    """The states every scene starts from, set explicitly."""
    for state, value in ((D3DRENDERSTATE_ZENABLE, D3DZB_TRUE), (D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL),
                         (D3DRENDERSTATE_ZWRITEENABLE, TRUE), (D3DRENDERSTATE_ZBIAS, 0),
                         (D3DRENDERSTATE_CULLMODE, D3DCULL_NONE), (D3DRENDERSTATE_SHADEMODE, D3DSHADE_GOURAUD),
                         (D3DRENDERSTATE_FILLMODE, D3DFILL_SOLID), (D3DRENDERSTATE_ALPHABLENDENABLE, FALSE),
                         (D3DRENDERSTATE_SRCBLEND, D3DBLEND_ONE), (D3DRENDERSTATE_DESTBLEND, D3DBLEND_ZERO),
                         (D3DRENDERSTATE_ALPHATESTENABLE, FALSE), (D3DRENDERSTATE_FOGENABLE, FALSE),
                         (D3DRENDERSTATE_DITHERENABLE, FALSE), (D3DRENDERSTATE_SPECULARENABLE, FALSE),
                         (D3DRENDERSTATE_STENCILENABLE, FALSE), (D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP),
                         (D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP),
                         (D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP),
                         (D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS), (D3DRENDERSTATE_STENCILREF, 0),
                         (D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF), (D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)):
        rs(dev, state, value)
    assert dev.SetTexture(0, None) == D3D_OK


def counting(dev):
    """The stencil counts how often each pixel was covered."""
    rs(dev, D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(dev, D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
    rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_INCR)
    rs(dev, D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
    rs(dev, D3DRENDERSTATE_ZWRITEENABLE, FALSE)


def identity():
    return D3DMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)


# Box faces as corner quads (a,b,c,d), each drawn as (a,b,c) (a,c,d); corner i is
# (i&1 ? x1 : x0, i&2 ? y1 : y0, i&4 ? z1 : z0).
BOX_FACES = ((0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5))


def box_triangles(xs, ys, zs, colors):
    corners = [(xs[i & 1], ys[(i >> 1) & 1], zs[(i >> 2) & 1]) for i in range(8)]
    return [lv(*corners[i], color) for (a, b, c, d), color in zip(BOX_FACES, colors) for i in (a, b, c, a, c, d)]


# -- the scenes (README.md, "Scenes") -------------------------------------------------------

def scene_fill_convention(dev, vp):
    counting(dev)
    assert dev.BeginScene() == D3D_OK
    ring = [(12, 12), (20, 12), (28, 12), (28, 20), (28, 28), (20, 28), (12, 28), (12, 20), (12, 12)]
    draw_tl(dev, D3DPT_TRIANGLEFAN, [tlv(20, 20)] + [tlv(x, y) for x, y in ring])
    quad(dev, 30, 5, 40, 15)
    quad(dev, 30.5, 20.5, 40.5, 30.5)
    tri(dev, (45.25, 2), (62.75, 3.5), (46.125, 40))
    tri(dev, (2, 40), (20, 40), (20, 46))
    tri(dev, (2, 40), (20, 46), (2, 46))
    assert dev.EndScene() == D3D_OK


def scene_stencil_ops(dev, vp):
    prefill = (0xFE, 0x81, 0x01)
    assert clear_rect(vp, D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0, 0x81) == D3D_OK
    for r in range(3):
        for k in (0, 2):
            y = 15 * r + 5 * k
            assert clear_rect(vp, D3DCLEAR_STENCIL, 0, y, W, y + 5, 0, 1.0, prefill[k]) == D3D_OK
    rs(dev, D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(dev, D3DRENDERSTATE_STENCILREF, 0x3C)
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0xFF)
    rs(dev, D3DRENDERSTATE_ZWRITEENABLE, FALSE)
    assert dev.BeginScene() == D3D_OK
    for r in range(3):
        for op in range(D3DSTENCILOP_KEEP, D3DSTENCILOP_DECR + 1):
            rs(dev, D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
            rs(dev, D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
            rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP)
            if r == 0:
                rs(dev, D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
                rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
                rs(dev, D3DRENDERSTATE_STENCILPASS, op)
            elif r == 1:
                rs(dev, D3DRENDERSTATE_STENCILFUNC, D3DCMP_NEVER)
                rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
                rs(dev, D3DRENDERSTATE_STENCILFAIL, op)
            else:
                rs(dev, D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
                rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_NEVER)
                rs(dev, D3DRENDERSTATE_STENCILZFAIL, op)
            for k in range(3):
                x0, y0 = 8 * (op - 1), 15 * r + 5 * k
                quad(dev, x0, y0, x0 + 6, y0 + 4)
                quad(dev, x0 + 2, y0 + 1, x0 + 8, y0 + 5)
    assert dev.EndScene() == D3D_OK


def scene_stencil_masks(dev, vp):
    for i, value in enumerate((0x03, 0x13, 0x23, 0xFF, 0x00)):
        x1 = W if i == 4 else 12 * i + 12
        assert clear_rect(vp, D3DCLEAR_STENCIL, 12 * i, 0, x1, H, 0, 1.0, value) == D3D_OK
    rs(dev, D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(dev, D3DRENDERSTATE_STENCILREF, 0x13)
    rs(dev, D3DRENDERSTATE_STENCILMASK, 0x0F)
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0xF0)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
    rs(dev, D3DRENDERSTATE_ZWRITEENABLE, FALSE)
    rs(dev, D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
    rs(dev, D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
    assert dev.BeginScene() == D3D_OK
    for f, func in enumerate((D3DCMP_EQUAL, D3DCMP_LESS, D3DCMP_GREATER)):
        for o, op in enumerate((D3DSTENCILOP_REPLACE, D3DSTENCILOP_INVERT, D3DSTENCILOP_INCRSAT)):
            band = 3 * f + o
            rs(dev, D3DRENDERSTATE_STENCILFUNC, func)
            rs(dev, D3DRENDERSTATE_STENCILPASS, op)
            quad(dev, 0, 5 * band, W, 5 * band + 5)
    assert dev.EndScene() == D3D_OK


def clear_three_rects(vp):
    """One Clear2 of 3 rects: inside the viewport (8,4,40,30), partly outside, inverted."""
    rects = (D3DRECT * 3)(D3DRECT(12, 8, 20, 16), D3DRECT(40, 28, 60, 44), D3DRECT(30, 10, 24, 20))
    return vp.Clear2(3, rects, ALL, 0x00336699, 0.5, 0x77)


def scene_clear_rects(dev, vp):
    set_viewport(vp, 8, 4, 40, 30)
    assert clear_three_rects(vp) == WINE_HR["scene_clear_rects_Clear2_3rects"]
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0x0F)
    assert clear_rect(vp, D3DCLEAR_STENCIL, 8, 4, 48, 34, 0, 1.0, 0xAA) == \
        WINE_HR["scene_clear_rects_Clear2_stencil_writemask0F"]
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)


def scene_clear_rects_only(dev, vp):
    set_viewport(vp, 8, 4, 40, 30)
    assert clear_three_rects(vp) == D3D_OK


def scene_clear_writemask_after_draw(dev, vp):
    assert clear_rect(vp, D3DCLEAR_STENCIL, 0, 0, W, H, 0, 1.0, 0x66) == D3D_OK
    counting(dev)
    assert dev.BeginScene() == D3D_OK
    quad(dev, 0, 0, 32, H)
    assert dev.EndScene() == D3D_OK
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0x0F)
    assert clear_rect(vp, D3DCLEAR_STENCIL, 16, 8, 48, 40, 0, 1.0, 0xAA) == \
        WINE_HR["scene_clear_writemask_after_draw_Clear2"]
    rs(dev, D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)


def scene_zbias(dev, vp):
    assert dev.BeginScene() == D3D_OK
    quad(dev, 0, 0, W, H, 0.5, 0xFFFF0000)
    rs(dev, D3DRENDERSTATE_ZBIAS, 8)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_LESS)
    rs(dev, D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE)
    rs(dev, D3DRENDERSTATE_STENCILREF, 1)
    quad(dev, 0, 0, W, H, 0.5, 0xFF00FF00)
    rs(dev, D3DRENDERSTATE_STENCILENABLE, FALSE)
    rs(dev, D3DRENDERSTATE_ZBIAS, 16)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
    quad(dev, 32, 0, W, H, 0.5, 0xFF0000FF)
    assert dev.EndScene() == D3D_OK


def scene_zbias_offsets(dev, vp):
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
    assert dev.BeginScene() == D3D_OK
    for b, bias in enumerate((0, 1, 8, 16)):
        y0, y1 = 12 * b, 12 * b + 12
        rs(dev, D3DRENDERSTATE_ZBIAS, bias)
        quad(dev, 0, y0, 32, y1, 0.5)
        draw_tl(dev, D3DPT_TRIANGLELIST, [tlv(32, y0, 0.25), tlv(64, y0, 0.75), tlv(32, y1, 0.25),
                                          tlv(64, y0, 0.75), tlv(64, y1, 0.75), tlv(32, y1, 0.25)])
    assert dev.EndScene() == D3D_OK


def scene_depth_values(dev, vp):
    red, green, blue = 0xFFFF0000, 0xFF00FF00, 0xFF0000FF
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_ALWAYS)
    assert dev.BeginScene() == D3D_OK
    tl, tr, bl, br = tlv(0, 0, 0.0, 1.0, red), tlv(32, 0, 1.0, 1.0, green), \
        tlv(0, 24, 0.123, 1.0, blue), tlv(32, 24, 0.777, 1.0, WHITE)
    draw_tl(dev, D3DPT_TRIANGLELIST, [tl, tr, bl, tr, br, bl])
    tl, tr, bl, br = tlv(32, 0, 0.0, 0.5, red), tlv(64, 0, 1.0, 1.0, green), \
        tlv(32, 24, 0.123, 2.0, blue), tlv(64, 24, 0.777, 1.0, WHITE)
    draw_tl(dev, D3DPT_TRIANGLELIST, [tl, tr, bl, tr, br, bl])
    for i, z in enumerate((0.0, 0.123, 0.25, 0.5, 0.75, 0.777, 0.999, 1.0)):
        x0, x1 = 8 * i, 8 * i + 8
        quad(dev, x0, 24, x1, 36, z)
        draw_tl(dev, D3DPT_TRIANGLELIST, [tlv(x0, 36, z, 0.5), tlv(x1, 36, z, 2.0), tlv(x0, 48, z, 0.5),
                                          tlv(x1, 36, z, 2.0), tlv(x1, 48, z, 2.0), tlv(x0, 48, z, 0.5)])
    assert dev.EndScene() == D3D_OK


def scene_transformed(dev, vp):
    set_transform(dev, D3DTRANSFORMSTATE_WORLD, wine_matrix("transformed_WORLD_cube"))
    set_transform(dev, D3DTRANSFORMSTATE_VIEW, wine_matrix("transformed_VIEW"))
    set_transform(dev, D3DTRANSFORMSTATE_PROJECTION, wine_matrix("PROJECTION"))
    cube = box_triangles((-1, 1), (-1, 1), (-1, 1),
                         (0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFF00, 0xFF00FFFF, 0xFFFF00FF))
    counting(dev)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL)
    rs(dev, D3DRENDERSTATE_ZWRITEENABLE, TRUE)
    assert dev.BeginScene() == D3D_OK
    draw_l(dev, D3DPT_TRIANGLELIST, cube)
    set_transform(dev, D3DTRANSFORMSTATE_WORLD, identity())
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_LESS)
    rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE)
    rs(dev, D3DRENDERSTATE_STENCILREF, 0x80)
    rs(dev, D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_INCR)
    draw_l(dev, D3DPT_TRIANGLELIST, [lv(-2.5, -2, 0, 0xFF808080), lv(0, 2, 0, 0xFF808080), lv(2.5, -2, 0, 0xFF808080),
                                     lv(-2.5, 1.5, -1.5, 0xFF404040), lv(2.5, 1.5, -1.5, 0xFF404040),
                                     lv(0, -2, 1.5, 0xFF404040)])
    assert dev.EndScene() == D3D_OK


def scene_culling(dev, vp):
    counting(dev)
    assert dev.BeginScene() == D3D_OK
    for i, mode in enumerate((D3DCULL_NONE, D3DCULL_CW, D3DCULL_CCW)):
        x0 = 21 * i + 1
        rs(dev, D3DRENDERSTATE_CULLMODE, mode)
        tri(dev, (x0, 2), (x0 + 18, 2), (x0, 20))      # clockwise on screen
        tri(dev, (x0, 26), (x0, 44), (x0 + 18, 26))    # counterclockwise
    assert dev.EndScene() == D3D_OK


def scene_strip_fan_lists(dev, vp):
    counting(dev)
    assert dev.BeginScene() == D3D_OK
    draw_tl(dev, D3DPT_TRIANGLESTRIP, [tlv(2, 2), tlv(4, 16), tlv(12, 3), tlv(14, 15), tlv(24, 2), tlv(29, 16)])
    draw_tl(dev, D3DPT_TRIANGLEFAN, [tlv(48, 9), tlv(36, 2), tlv(60, 2), tlv(62, 14), tlv(46, 17), tlv(34, 12)])
    draw_tl(dev, D3DPT_TRIANGLELIST, [tlv(2, 20), tlv(28, 20), tlv(2, 34), tlv(10, 22), tlv(30, 34), tlv(4, 34)])
    v = (D3DTLVERTEX * 5)(tlv(34, 20), tlv(62, 20), tlv(62, 34), tlv(34, 34), tlv(48, 27))
    idx = (WORD * 15)(0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 1, 4)
    assert dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, v, 5, idx, 15, 0) == D3D_OK
    note_tl(D3DPT_TRIANGLELIST, v, idx)
    draw_tl(dev, D3DPT_LINELIST, [tlv(2, 37), tlv(12, 37), tlv(2, 39.5), tlv(12, 39.5),
                                  tlv(14, 37), tlv(14, 46), tlv(16, 37), tlv(25, 46)])
    draw_tl(dev, D3DPT_LINESTRIP, [tlv(30, 38), tlv(40, 38), tlv(40, 46), tlv(30, 46), tlv(30, 38)])
    draw_tl(dev, D3DPT_POINTLIST, [tlv(44, 38), tlv(46.5, 40.5), tlv(50, 42), tlv(52.25, 44.75),
                                   tlv(55.5, 38.5), tlv(58, 46), tlv(60.75, 40.25), tlv(50, 42)])
    assert dev.EndScene() == D3D_OK


def scene_line_directions(dev, vp):
    dir8 = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))
    steep = ((3, 1), (1, 3), (-1, 3), (-3, 1), (-3, -1), (-1, -3), (1, -3), (3, -1))
    counting(dev)
    assert dev.BeginScene() == D3D_OK
    for row in range(3):
        for i in range(8):
            cx, cy = 8 * i + 4, 8
            dx, dy = 3 * dir8[i][0], 3 * dir8[i][1]
            if row == 1:
                cx, cy = cx + 0.5, 24.5
            elif row == 2:
                cy = 40
                dx, dy = steep[i]
            draw_tl(dev, D3DPT_LINELIST, [tlv(cx - dx, cy - dy), tlv(cx + dx, cy + dy)])
    assert dev.EndScene() == D3D_OK


def scene_shadow_volume(dev, vp):
    set_transform(dev, D3DTRANSFORMSTATE_VIEW, wine_matrix("shadow_volume_VIEW"))
    set_transform(dev, D3DTRANSFORMSTATE_PROJECTION, wine_matrix("PROJECTION"))
    set_transform(dev, D3DTRANSFORMSTATE_WORLD, identity())
    grey = 0xFF808080
    assert dev.BeginScene() == D3D_OK
    draw_l(dev, D3DPT_TRIANGLELIST, [lv(-4, -1, -2, grey), lv(-4, -1, 4, grey), lv(4, -1, 4, grey),
                                     lv(-4, -1, -2, grey), lv(4, -1, 4, grey), lv(4, -1, -2, grey)])
    set_transform(dev, D3DTRANSFORMSTATE_WORLD, wine_matrix("shadow_volume_WORLD_box"))
    box = box_triangles((-1, 1), (-2, 0.5), (-1, 1), (WHITE,) * 6)
    rs(dev, D3DRENDERSTATE_ZWRITEENABLE, FALSE)
    rs(dev, D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL)
    rs(dev, D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)     # no colour change: ZERO, ONE
    rs(dev, D3DRENDERSTATE_SRCBLEND, D3DBLEND_ZERO)
    rs(dev, D3DRENDERSTATE_DESTBLEND, D3DBLEND_ONE)
    rs(dev, D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(dev, D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
    rs(dev, D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
    rs(dev, D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)      # front faces (clockwise on screen)
    rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_INCR)
    draw_l(dev, D3DPT_TRIANGLELIST, box)
    rs(dev, D3DRENDERSTATE_CULLMODE, D3DCULL_CW)       # back faces
    rs(dev, D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_DECR)
    draw_l(dev, D3DPT_TRIANGLELIST, box)
    assert dev.EndScene() == D3D_OK


SCENES = {name[len("scene_"):]: f for name, f in globals().items() if name.startswith("scene_")}

# Where colour is interpolated it may differ by 1 step per channel: llvmpipe interpolates
# in float32, core in float64, and a value near k + 1/2 of the 8-bit scale rounds either
# way (81 pixels of depth_values differ by 1). Everywhere else (flat white, flat face
# colours, the clear colour) colour must be identical.
INTERPOLATED = {
    # the two top quads: Gouraud colours, the right one perspective-corrected by rhw
    "depth_values": (slice(0, 24), slice(0, W)),
}

# Wine leaves out the first pixel of three upward (-y), y-major lines that start exactly
# on a pixel centre, and draws it for a fourth line of the same kind ((52,11)->(52,5) in
# line_directions): no rule decides it. llvmpipe's line setup (lp_setup_line.c) decides
# such a start pixel by the sign of the start's offset from the pixel centre, which is 0
# here; a float32 rounding residue of +2e-6 in the window y makes it drop the pixel (a
# model of that setup shows it), and wined3d's y transform (scale 2/48, not a power of
# two, while x's 2/64 is exact) leaves such residues. The diamond-exit rule draws the
# pixel (the segment starts inside the diamond and leaves it), and so does d3demu. There
# ours may be Wine's stencil plus this line's one fragment, in the line's colour (white).
LINE_START_RESIDUE = {
    "line_directions": ((45, 43), (51, 43)),     # (45,43)->(43,37) and (51,43)->(53,37)
    "strip_fan_lists": ((30, 46),),              # the strip's last segment (30,46)->(30,38)
}

WINE_HR = wine_hresults()


# -- comparison -----------------------------------------------------------------------------

DEPTH_UNITS = float((1 << 24) - 1)
# Where Wine's depth and ours differ by more than 1 unit, the pixel is judged by the exact
# (float64) depth of the triangles drawn, as tests/mesa/diffutil.py judges llvmpipe: ours
# must be within 1 unit of an exact value, and Wine within llvmpipe's float32 error of the
# same value. llvmpipe keeps transforms, plane setup and interpolation in float32: the
# README finds Wine's depth of one quad 2 units apart when drawn with rhw 1 and with rhw
# 0.5..2, and tests/mesa/exactdepth.py finds llvmpipe 2-3 units off the exact depth in
# ordinary perspective scenes. Here Wine is at most 2.9 units off (depth_values,
# transformed, shadow_volume), d3demu at most 0.71.
WINE_FLOAT32_DEPTH_ERROR = 4


def begin_scene():
    """scenes.c's begin_scene: fresh objects, the explicit states, the full clear."""
    DRAWN.clear()
    TRANSFORMS.clear()
    TRANSFORMS.update({t: np.eye(4) for t in (D3DTRANSFORMSTATE_WORLD, D3DTRANSFORMSTATE_VIEW,
                                               D3DTRANSFORMSTATE_PROJECTION)})
    s = Setup(W, H, depth_bits=24, stencil_bits=8)
    reset_states(s.dev)
    set_viewport(s.vp, 0, 0, W, H)
    assert clear_rect(s.vp, ALL, 0, 0, W, H, 0x00000000, 1.0, 0) == D3D_OK
    return s


def exact_depths():
    """(n, H, W): the exact depth in buffer units of every triangle drawn (and of the
    clear, 1.0) at every pixel centre (integers in D3D); NaN outside 0..1."""
    ys, xs = np.mgrid[0:H, 0:W].astype(np.float64)
    layers = [np.full((H, W), DEPTH_UNITS)]
    for p in DRAWN:
        a = np.array([[x, y, 1.0] for x, y, _ in p])
        if abs(np.linalg.det(a)) < 1e-9:
            continue
        pa, pb, pc = np.linalg.solve(a, [z for _, _, z in p])
        z = pa * xs + pb * ys + pc
        layers.append(np.where((z >= 0) & (z <= 1), z * DEPTH_UNITS, np.nan))
    return np.array(layers)


def where(mask, ours, wine, limit=6):
    ys, xs = np.nonzero(mask)
    return ", ".join(f"(x {x}, y {y}): ours 0x{int(ours[y, x]):X}, Wine 0x{int(wine[y, x]):X}"
                     for y, x in list(zip(ys, xs))[:limit])


def depth_problems(scene, depth, wine):
    diff = np.abs(depth.astype(np.int64) - wine.astype(np.int64))
    judged = diff > 1
    if not judged.any():
        return []
    planes = exact_depths()
    err = np.abs(planes - depth[None].astype(np.float64))
    err = np.where(np.isnan(err), np.inf, err)
    nearest = np.take_along_axis(planes, err.argmin(axis=0)[None], axis=0)[0]
    ok = (err.min(axis=0) <= 1.0) & (np.abs(nearest - wine) <= WINE_FLOAT32_DEPTH_ERROR)
    bad = judged & ~ok
    if not bad.any():
        return []
    items = ", ".join(f"(x {x}, y {y}): ours {depth[y, x]}, Wine {wine[y, x]}, exact {nearest[y, x]:.2f}"
                      for y, x in np.argwhere(bad)[:6][:, ::-1])
    return [f"depth differs from Wine by up to {diff.max()} units ({judged.sum()} pixels by more than 1) and "
            f"at {bad.sum()} of them ours is not within 1 unit of the exact depth with Wine within "
            f"{WINE_FLOAT32_DEPTH_ERROR} of it: {items}"]


def compare_with_wine(scene, s):
    ref = wine_buffers(scene)
    stencil, depth, color = s.stencil(), s.depth(), s.color()
    problems = []
    line_start = np.zeros((H, W), bool)
    for x, y in LINE_START_RESIDUE.get(scene, ()):
        line_start[y, x] = stencil[y, x] == ref["stencil"][y, x] + 1 and color[y, x] == 0xFFFFFF
    differ = (stencil != ref["stencil"]) & ~line_start
    if differ.any():
        problems.append(f"stencil differs at {differ.sum()} pixels: {where(differ, stencil, ref['stencil'])}")
    problems += depth_problems(scene, depth, ref["depth"])
    tol = np.zeros((H, W), np.int64)
    if scene in INTERPOLATED:
        tol[INTERPOLATED[scene]] = 1
    cdiff = np.zeros((H, W), np.int64)
    for shift in (0, 8, 16):
        cdiff = np.maximum(cdiff, np.abs((color.astype(np.int64) >> shift & 255)
                                         - (ref["color"].astype(np.int64) >> shift & 255)))
    bad = (cdiff > tol) & ~line_start
    if bad.any():
        problems.append(f"colour differs at {bad.sum()} pixels (max {cdiff.max()} per channel): "
                        f"{where(bad, color, ref['color'])}")
    assert not problems, f"{scene}: " + "; ".join(problems)


def test_every_reference_scene_is_drawn():
    on_disk = {p.name[:-len("_stencil.npy")] for p in (WINE / "ref").glob("*_stencil.npy")}
    assert on_disk == set(SCENES)


@pytest.mark.parametrize("scene", SCENES)
def test_scene(scene):
    s = begin_scene()
    SCENES[scene](s.dev, s.vp)
    compare_with_wine(scene, s)


# -- HRESULTs and default render states (hresults.txt) ---------------------------------------

def test_default_render_states():
    """GetRenderState of states 1..59 on a new device with the D24S8 buffer attached."""
    dev = Setup(W, H, depth_bits=24, stencil_bits=8).dev
    # The DX6 SDK gives ROP2 the default R2_COPYPEN (13) and PLANEMASK ~0; Wine 8's
    # wined3d never initialises these unsupported states and reads 0 for both (older
    # Wine, with its own ddraw state, set the SDK values). d3demu keeps the SDK's.
    sdk = {D3DRENDERSTATE_ROP2: 13, D3DRENDERSTATE_PLANEMASK: 0xFFFFFFFF}
    wrong = []
    for name, wine_value in WINE_HR.items():
        if not name.startswith("default_rs_") or name.endswith("_hr"):
            continue
        state = int(name.split("_")[2])
        hr, value = dev.GetRenderState(state)
        wine_hr = WINE_HR.get(name + "_hr", D3D_OK)
        want = (wine_hr, sdk.get(state, wine_value) if wine_hr == D3D_OK else None)
        if (hr, value if hr == D3D_OK else None) != want:
            wrong.append(f"{name}: ours hr 0x{hr:08X} value {value}, want hr 0x{want[0]:08X} value {want[1]}")
    assert not wrong, "; ".join(wrong)


# Where d3demu departs from Wine on purpose (d3demu/device.py and viewport.py say why), the
# HRESULT it returns instead; hresults.txt has Wine's under the same name.
DELIBERATE = {
    # The DX6 SDK draws only inside BeginScene/EndScene and knows primitive types 1..6;
    # Wine returns 0 for all three.
    "DrawPrimitive_outside_scene": D3DERR_SCENE_NOT_IN_SCENE,
    "DrawPrimitive_type0": D3DERR_INVALIDPRIMITIVETYPE,
    "DrawPrimitive_type7": D3DERR_INVALIDPRIMITIVETYPE,
    # Wine allows one Direct3D device per DirectDraw object (DDERR_INVALIDPARAMS,
    # 0x80070057, for the second); DX6 has no such limit.
    "CreateDevice_second_on_same_ddraw": D3D_OK,
    # Clearing Z or stencil with no Z surface: DX6's code; Wine leaks wined3d's
    # WINED3DERR_INVALIDCALL, 0x8876086C.
    "Clear2_ZBUFFER_on_noZ": D3DERR_ZBUFFER_NOTPRESENT,
    "Clear2_STENCIL_on_noZ": D3DERR_ZBUFFER_NOTPRESENT,
}


def make_rt(dd4, caps=DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE):
    sd = DDSURFACEDESC2()
    sd.dwSize = sizeof(sd)
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT
    sd.dwWidth, sd.dwHeight = W, H
    sd.ddsCaps.dwCaps = caps
    sd.ddpfPixelFormat = rgb_format(32)
    hr, s = dd4.CreateSurface(sd, None)
    assert hr == DD_OK
    return s


def make_z(dd4, d3d):
    sd = DDSURFACEDESC2()
    sd.dwSize = sizeof(sd)
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT
    sd.dwWidth, sd.dwHeight = W, H
    sd.ddsCaps.dwCaps = DDSCAPS_ZBUFFER
    sd.ddpfPixelFormat = z_format(d3d, 24, 8)
    hr, s = dd4.CreateSurface(sd, None)
    assert hr == DD_OK
    return s


def test_error_path_hresults():
    """scenes.c's hresult_tests, call for call, against hresults.txt."""
    got = {}
    rr = D3DRECT(0, 0, W, H)
    s = Setup(W, H, depth_bits=24, stencil_bits=8)
    dev, vp, dd4, d3d = s.dev, s.vp, s.dd4, s.d3d

    got["SetRenderState_0"] = dev.SetRenderState(0, 0)
    got["SetRenderState_255"] = dev.SetRenderState(255, 0)
    got["SetRenderState_256"] = dev.SetRenderState(256, 0)
    got["GetRenderState_256"], got["GetRenderState_256_value"] = dev.GetRenderState(256)
    got["GetRenderState_0"], got["GetRenderState_0_value"] = dev.GetRenderState(0)

    t = (D3DTLVERTEX * 3)(tlv(0, 0), tlv(10, 0), tlv(0, 10))
    got["DrawPrimitive_outside_scene"] = dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, t, 3, 0)
    got["EndScene_without_BeginScene"] = dev.EndScene()
    got["BeginScene_1"] = dev.BeginScene()
    got["BeginScene_2"] = dev.BeginScene()
    got["DrawPrimitive_type0"] = dev.DrawPrimitive(0, D3DFVF_TLVERTEX, t, 3, 0)
    got["DrawPrimitive_type7"] = dev.DrawPrimitive(7, D3DFVF_TLVERTEX, t, 3, 0)
    got["EndScene_1"] = dev.EndScene()
    got["EndScene_2"] = dev.EndScene()

    got["Clear2_count0_rectsNULL"] = vp.Clear2(0, None, ALL, 0, 1.0, 0)
    got["Clear2_count1_rectsNULL"] = vp.Clear2(1, None, D3DCLEAR_TARGET, 0, 1.0, 0)
    got["Clear2_flags0"] = vp.Clear2(1, rr, 0, 0, 1.0, 0)

    v2 = D3DVIEWPORT2()
    v2.dwWidth, v2.dwHeight = W, H
    v2.dvClipX, v2.dvClipY, v2.dvClipWidth, v2.dvClipHeight, v2.dvMaxZ = -1.0, 1.0, 2.0, 2.0, 1.0
    for name, size in (("SetViewport2_dwSize0", 0), ("SetViewport2_dwSize48", sizeof(v2) + 4),
                       ("SetViewport2_dwSize40", sizeof(v2) - 4), ("SetViewport2_dwSize44_ok", sizeof(v2))):
        v2.dwSize = size
        got[name] = vp.SetViewport2(v2)

    sd = DDSURFACEDESC2()
    sd.dwSize = sizeof(sd)
    got["Lock_1"] = s.target.Lock(None, sd, DDLOCK_WAIT, None)
    got["Lock_2_second"] = s.target.Lock(None, sd, DDLOCK_WAIT, None)
    got["Unlock_1"] = s.target.Unlock(None)
    got["Unlock_not_locked"] = s.target.Unlock(None)

    r2, z2 = make_rt(dd4), make_z(dd4, d3d)
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    got["GetAttachedSurface_ZBUFFER_none_attached"], _ = r2.GetAttachedSurface(caps)
    got["AddAttachedSurface_z_1"] = r2.AddAttachedSurface(z2)
    got["AddAttachedSurface_z_2_twice"] = r2.AddAttachedSurface(z2)
    got["AddAttachedSurface_z_to_itself"] = z2.AddAttachedSurface(z2)
    got["AddAttachedSurface_rt_to_itself"] = r2.AddAttachedSurface(r2)
    got["GetAttachedSurface_ZBUFFER_attached"], _ = r2.GetAttachedSurface(caps)
    got["DeleteAttachedSurface_1"] = r2.DeleteAttachedSurface(0, z2)
    got["DeleteAttachedSurface_2_twice"] = r2.DeleteAttachedSurface(0, z2)

    sd = DDSURFACEDESC2()
    sd.dwSize = 0
    sd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT
    sd.dwWidth, sd.dwHeight = W, H
    sd.ddsCaps.dwCaps = DDSCAPS_OFFSCREENPLAIN
    got["CreateSurface_dwSize0"], _ = dd4.CreateSurface(sd, None)
    got["EnumZBufferFormats_NULL_callback"] = d3d.EnumZBufferFormats(IID_IDirect3DHALDevice, None, None)
    got["CreateDevice_no_3DDEVICE_caps"], _ = d3d.CreateDevice(IID_IDirect3DHALDevice,
                                                               make_rt(dd4, DDSCAPS_OFFSCREENPLAIN), None)
    got["CreateDevice_second_on_same_ddraw"], _ = d3d.CreateDevice(IID_IDirect3DHALDevice, make_rt(dd4), None)

    d16 = Setup(W, H, depth_bits=16, stencil_bits=0)
    got["Clear2_STENCIL_on_D16"] = d16.vp.Clear2(1, rr, D3DCLEAR_STENCIL, 0, 1.0, 0x12)
    got["Clear2_ZBUFFER_STENCIL_on_D16"] = d16.vp.Clear2(1, rr, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0, 0x12)
    got["Clear2_ZBUFFER_on_D16"] = d16.vp.Clear2(1, rr, D3DCLEAR_ZBUFFER, 0, 1.0, 0)

    no_z = Setup(W, H, z=False)
    got["GetRenderState_ZENABLE_noZ_hr"], got["GetRenderState_ZENABLE_noZ_value"] = \
        no_z.dev.GetRenderState(D3DRENDERSTATE_ZENABLE)
    got["Clear2_ZBUFFER_on_noZ"] = no_z.vp.Clear2(1, rr, D3DCLEAR_ZBUFFER, 0, 1.0, 0)
    got["Clear2_STENCIL_on_noZ"] = no_z.vp.Clear2(1, rr, D3DCLEAR_STENCIL, 0, 1.0, 0)

    assert all(WINE_HR[n] != hr for n, hr in DELIBERATE.items()), "a departure from Wine that is none"
    recorded = {n for n in WINE_HR if not n.startswith(("default_rs_", "scene_"))}
    assert set(got) == recorded, f"calls not made here: {sorted(recorded - set(got))}"
    wrong = [f"{n}: ours 0x{got[n]:08X}, want 0x{DELIBERATE.get(n, WINE_HR[n]):08X} (Wine 0x{WINE_HR[n]:08X})"
             for n in sorted(got) if got[n] != DELIBERATE.get(n, WINE_HR[n])]
    assert not wrong, "; ".join(wrong)
