"""IDirect3DDevice3::SetRenderState: what each state does to the buffers."""
import itertools

import numpy as np
import pytest

from d3dhelpers import Setup
from d3demu import *  # noqa: F401,F403

QUAD = [(0, 0), (16, 0), (0, 8), (16, 8)]          # covers an 16x8 target
CMP = {D3DCMP_NEVER: lambda a, b: False, D3DCMP_LESS: lambda a, b: a < b, D3DCMP_EQUAL: lambda a, b: a == b,
       D3DCMP_LESSEQUAL: lambda a, b: a <= b, D3DCMP_GREATER: lambda a, b: a > b,
       D3DCMP_NOTEQUAL: lambda a, b: a != b, D3DCMP_GREATEREQUAL: lambda a, b: a >= b,
       D3DCMP_ALWAYS: lambda a, b: True}


def _op(op, s, ref):
    """D3DSTENCILOP on an 8-bit value: the SAT ops clamp, INCR and DECR wrap."""
    return {D3DSTENCILOP_KEEP: s, D3DSTENCILOP_ZERO: 0, D3DSTENCILOP_REPLACE: ref,
            D3DSTENCILOP_INCRSAT: min(s + 1, 255), D3DSTENCILOP_DECRSAT: max(s - 1, 0),
            D3DSTENCILOP_INVERT: ~s & 255, D3DSTENCILOP_INCR: (s + 1) & 255,
            D3DSTENCILOP_DECR: (s - 1) & 255}[op]


def _fullscreen(s, z=0.5):
    s.state(CULLMODE=D3DCULL_NONE)
    assert s.draw_tl(D3DPT_TRIANGLESTRIP, [(x, y, z) for x, y in QUAD]) == D3D_OK


@pytest.mark.parametrize("func", sorted(CMP))
def test_stencil_functions_compare_ref_with_the_stored_value(func):
    s = Setup(16, 8)
    s.clear(stencil=0)
    values = np.arange(16 * 8, dtype=np.uint8).reshape(8, 16) * 2
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    s.z.Lock(None, ddsd, DDLOCK_WAIT, None)
    words = ddsd.lpSurface.view(np.uint32).reshape(8, 16)
    words[...] = (words & 0xFFFFFF) | (values.astype(np.uint32) << 24)
    s.z.Unlock(None)
    ref = 101
    s.state(STENCILENABLE=1, STENCILFUNC=func, STENCILREF=ref, STENCILPASS=D3DSTENCILOP_ZERO,
            STENCILFAIL=D3DSTENCILOP_KEEP)
    _fullscreen(s)
    expect = np.where(np.vectorize(lambda v: CMP[func](ref, int(v)))(values), 0, values)
    assert np.array_equal(s.stencil(), expect)


@pytest.mark.parametrize("op,start", list(itertools.product(range(1, 9), (0, 1, 0x7F, 0xFE, 0xFF))))
def test_stencil_ops_at_eight_bits(op, start):
    s = Setup(16, 8)
    s.clear(stencil=start)
    s.state(STENCILENABLE=1, STENCILREF=0x3C, STENCILPASS=op)
    _fullscreen(s)
    assert (s.stencil() == _op(op, start, 0x3C)).all()


@pytest.mark.parametrize("slot", ["FAIL", "ZFAIL", "PASS"])
def test_the_op_follows_the_outcome(slot):
    s = Setup(16, 8)
    s.clear(stencil=5, z=0.25)
    s.state(STENCILENABLE=1, STENCILREF=9, STENCILFAIL=D3DSTENCILOP_INCR, STENCILZFAIL=D3DSTENCILOP_DECR,
            STENCILPASS=D3DSTENCILOP_REPLACE,
            STENCILFUNC=D3DCMP_NEVER if slot == "FAIL" else D3DCMP_ALWAYS)
    _fullscreen(s, z=0.75 if slot == "ZFAIL" else 0.1)
    assert (s.stencil() == {"FAIL": 6, "ZFAIL": 4, "PASS": 9}[slot]).all()


def test_masks():
    s = Setup(16, 8)
    s.clear(stencil=0x13)
    # (ref & mask) EQUAL (stored & mask) with mask 0x0F: 0x03 == 0x03; the write keeps the low nibble.
    s.state(STENCILENABLE=1, STENCILFUNC=D3DCMP_EQUAL, STENCILREF=0xA3, STENCILMASK=0x0F,
            STENCILWRITEMASK=0xF0, STENCILPASS=D3DSTENCILOP_REPLACE)
    _fullscreen(s)
    assert (s.stencil() == 0xA3).all()
    s.state(STENCILWRITEMASK=0xF0, STENCILPASS=D3DSTENCILOP_INVERT)
    _fullscreen(s)
    assert (s.stencil() == 0x53).all()


def test_stencil_ref_is_clamped_to_the_buffer_as_wine_hands_it_to_gl():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(STENCILENABLE=1, STENCILREF=0x1FF, STENCILPASS=D3DSTENCILOP_REPLACE)
    _fullscreen(s)
    assert (s.stencil() == 0xFF).all()


def test_zenable_false_neither_tests_nor_writes_depth():
    s = Setup(16, 8)
    s.clear(z=0.25)
    s.state(ZENABLE=D3DZB_FALSE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    _fullscreen(s, z=0.75)
    assert (s.stencil() == 1).all()
    assert (s.depth() == 0x400000).all()


def test_zwriteenable_and_zfunc():
    s = Setup(16, 8)
    s.clear(z=0.5)
    s.state(ZWRITEENABLE=FALSE, ZFUNC=D3DCMP_LESS)
    _fullscreen(s, z=0.25)
    assert (s.depth() == 0x800000).all() and (s.color() == 0xFFFFFF).all()
    s.state(ZWRITEENABLE=TRUE, ZFUNC=D3DCMP_GREATER)
    _fullscreen(s, z=0.75)
    assert (s.depth() == int(np.rint(np.float32(0.75) * np.float32(0xFFFFFF)))).all()


@pytest.mark.parametrize("mode,drawn", [(D3DCULL_NONE, {"cw", "ccw"}), (D3DCULL_CW, {"ccw"}),
                                        (D3DCULL_CCW, {"cw"})])
def test_cullmode_judges_the_winding_on_the_screen(mode, drawn):
    s = Setup(16, 8)
    s.clear()
    s.state(CULLMODE=mode)
    cw = [(0, 0), (8, 0), (0, 8)]            # y down: right, then down-left = clockwise
    ccw = [(8, 0), (8, 8), (16, 0)]
    s.dev.BeginScene()
    from d3dhelpers import tl_vertices
    for tri in (cw, ccw):
        s.dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, tl_vertices(tri), 3, 0)
    s.dev.EndScene()
    col = s.color()
    assert (col[2, 1] != 0) == ("cw" in drawn)
    assert (col[2, 10] != 0) == ("ccw" in drawn)


def test_alpha_blend_and_alpha_test():
    s = Setup(16, 8)
    s.clear(color=0x00FFFFFF)
    s.state(ALPHABLENDENABLE=TRUE, SRCBLEND=D3DBLEND_SRCALPHA, DESTBLEND=D3DBLEND_INVSRCALPHA, CULLMODE=D3DCULL_NONE)
    from d3dhelpers import tl_vertices
    s.dev.BeginScene()
    s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_TLVERTEX, tl_vertices(QUAD, 0x80000000), 4, 0)
    s.dev.EndScene()
    assert (s.color() == 0x7F7F7F).all()       # half of white, each pixel blended once
    s.state(ALPHABLENDENABLE=FALSE, ALPHATESTENABLE=TRUE, ALPHAFUNC=D3DCMP_GREATER, ALPHAREF=0x80)
    s.dev.BeginScene()
    s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_TLVERTEX, tl_vertices(QUAD, 0x80FF0000), 4, 0)
    s.dev.EndScene()
    assert (s.color() == 0x7F7F7F).all()       # alpha 0x80 is not greater than 0x80


def test_bothsrcalpha_sets_both_factors():
    s = Setup(16, 8)
    s.clear(color=0x00FFFFFF)
    s.state(ALPHABLENDENABLE=TRUE, SRCBLEND=D3DBLEND_BOTHSRCALPHA, DESTBLEND=D3DBLEND_ZERO, CULLMODE=D3DCULL_NONE)
    from d3dhelpers import tl_vertices
    s.dev.BeginScene()
    s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_TLVERTEX, tl_vertices(QUAD, 0x80000000), 4, 0)
    s.dev.EndScene()
    assert (s.color() == 0x7F7F7F).all()


def test_flat_shading_takes_the_first_vertex():
    s = Setup(16, 8)
    s.clear()
    s.state(SHADEMODE=D3DSHADE_FLAT, CULLMODE=D3DCULL_NONE)
    from d3dhelpers import tl_vertices
    v = tl_vertices([(0, 0), (16, 0), (0, 8)])
    v[0].color, v[1].color, v[2].color = 0xFF00FF00, 0xFFFF0000, 0xFF0000FF
    s.dev.BeginScene()
    s.dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, v, 3, 0)
    s.dev.EndScene()
    col = s.color()
    assert set(np.unique(col)) == {0, 0x00FF00}


def test_wireframe_draws_edges_only():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(FILLMODE=D3DFILL_WIREFRAME, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, CULLMODE=D3DCULL_NONE)
    s.draw_tl(D3DPT_TRIANGLELIST, [(1, 1), (14, 1), (1, 6)])
    st = s.stencil()
    assert st[1, 5] >= 1 and st[3, 3] == 0 and st[1:7, 1].all()
    s.clear(stencil=0)
    s.state(FILLMODE=D3DFILL_POINT)
    s.draw_tl(D3DPT_TRIANGLELIST, [(1, 1), (14, 1), (1, 6)])
    assert s.stencil().sum() == 3


def test_zbias_pulls_coplanar_geometry_forward():
    s = Setup(16, 8)
    s.clear(z=1.0, stencil=0)
    _fullscreen(s, 0.5)
    s.state(ZFUNC=D3DCMP_LESS, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    _fullscreen(s, 0.5)
    assert not s.stencil().any()            # coplanar and LESS: fails
    s.state(ZBIAS=1)
    _fullscreen(s, 0.5)
    assert (s.stencil() == 1).all()
    # Two depth units per ZBIAS step on a flat polygon, as Wine on llvmpipe.
    assert (s.depth() == 0x800000 - 2).all()
