"""IDirect3DDevice3::DrawPrimitive: every primitive type, pre-transformed and untransformed vertices."""
import numpy as np
import pytest

from d3dhelpers import Setup, tl_vertices
from xformhelp import lvertices
from d3demu import *  # noqa: F401,F403


def _counting(s):
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, ZFUNC=D3DCMP_ALWAYS,
            ZWRITEENABLE=FALSE)


def _draw(s, ptype, verts, n, fvf=D3DFVF_TLVERTEX):
    assert s.dev.BeginScene() == D3D_OK
    hr = s.dev.DrawPrimitive(ptype, fvf, verts, n, 0)
    assert s.dev.EndScene() == D3D_OK
    return hr


GRID = [(0, 0), (8, 0), (0, 8), (8, 8), (0, 16), (8, 16)]


def test_list_strip_and_fan_cover_each_pixel_once():
    for ptype, pts in ((D3DPT_TRIANGLESTRIP, GRID),
                       (D3DPT_TRIANGLELIST, [GRID[i] for i in (0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4)]),
                       (D3DPT_TRIANGLEFAN, [(4, 8), (0, 0), (8, 0), (8, 16), (0, 16), (0, 0)])):
        s = Setup(8, 16)
        _counting(s)
        assert _draw(s, ptype, tl_vertices(pts), len(pts)) == D3D_OK
        assert (s.stencil() == 1).all(), ptype


def test_strip_keeps_its_winding_for_culling():
    s = Setup(8, 16)
    _counting(s)
    s.state(CULLMODE=D3DCULL_CCW)
    _draw(s, D3DPT_TRIANGLESTRIP, tl_vertices(GRID), len(GRID))
    assert (s.stencil() == 1).all()         # every triangle of the strip is clockwise
    s.state(CULLMODE=D3DCULL_CW)
    _draw(s, D3DPT_TRIANGLESTRIP, tl_vertices(GRID), len(GRID))
    assert (s.stencil() == 1).all()


def test_leftover_vertices_draw_nothing():
    s = Setup(8, 16)
    _counting(s)
    assert _draw(s, D3DPT_TRIANGLELIST, tl_vertices(GRID[:5]), 5) == D3D_OK
    # One triangle: centres with i + j <= 7 (its top and left edges owned); two vertices left over.
    assert s.stencil().sum() == 36
    assert _draw(s, D3DPT_TRIANGLELIST, tl_vertices(GRID), 0) == D3D_OK


def test_lines_light_their_first_pixel_not_their_last():
    s = Setup(16, 8)
    _counting(s)
    _draw(s, D3DPT_LINELIST, tl_vertices([(2, 2), (10, 2), (12, 6), (12, 1)]), 4)
    st = s.stencil()
    assert st[2, 2:10].all() and st[2, 10] == 0 and st[2, 1] == 0
    assert st[2:7, 12].tolist() == [1, 1, 1, 1, 1] and st[1, 12] == 0
    assert st.sum() == 8 + 5


def test_line_strip_and_points():
    s = Setup(16, 8)
    _counting(s)
    _draw(s, D3DPT_LINESTRIP, tl_vertices([(1, 1), (6, 1), (6, 5)]), 3)
    st = s.stencil()
    assert st[1, 1:6].all() and st[1:5, 6].all() and st.sum() == 9
    _counting(s)
    _draw(s, D3DPT_POINTLIST, tl_vertices([(3, 3), (9.4, 6.6), (15, 7)]), 3)
    st = s.stencil()
    assert st[3, 3] == 1 and st[7, 9] == 1 and st[7, 15] == 1 and st.sum() == 3


def test_numpy_structured_vertices_are_the_same_memory():
    s = Setup(16, 8)
    _counting(s)
    arr = np.zeros(3, D3DTLVERTEX_DTYPE)
    arr["sx"], arr["sy"], arr["sz"], arr["rhw"] = [1, 15, 1], [1, 1, 7], 0.5, 1
    arr["color"] = 0xFFFFFFFF
    _draw(s, D3DPT_TRIANGLELIST, arr, 3)
    by_numpy = s.stencil()
    _counting(s)
    _draw(s, D3DPT_TRIANGLELIST, tl_vertices([(1, 1), (15, 1), (1, 7)]), 3)
    assert np.array_equal(by_numpy, s.stencil()) and by_numpy.sum() > 0


def test_rhw_makes_colour_perspective_correct_and_leaves_depth_linear():
    s = Setup(64, 8)
    s.clear()
    s.state(CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_ALWAYS)
    v = tl_vertices([(0, 0, 0.0, 1.0), (64, 0, 1.0, 0.25), (0, 8, 0.0, 1.0), (64, 8, 1.0, 0.25)])
    v[0].color = v[2].color = 0xFF000000
    v[1].color = v[3].color = 0xFFFFFFFF
    _draw(s, D3DPT_TRIANGLESTRIP, v, 4)
    x = 32
    t = x / 64
    # colour c/w interpolated with 1/w: c = t*0.25 / ((1-t)*1 + t*0.25) of white.
    expect = round(255 * (t * 0.25) / ((1 - t) + t * 0.25))
    assert abs(int(s.color()[4, x] & 0xFF) - expect) <= 1
    assert abs(int(s.depth()[4, x]) - round(t * 0xFFFFFF)) <= 1


def test_pre_transformed_z_is_clipped_only_with_the_depth_test():
    """wined3d: with ZENABLE on, sz outside 0..1 is clipped; with it off nothing is."""
    s = Setup(16, 8)
    _counting(s)
    quad = [(0, 0, 1.5), (16, 0, 1.5), (0, 8, 1.5), (16, 8, 1.5)]
    _draw(s, D3DPT_TRIANGLESTRIP, tl_vertices(quad), 4)
    assert not s.stencil().any()
    s.state(ZENABLE=D3DZB_FALSE)
    _draw(s, D3DPT_TRIANGLESTRIP, tl_vertices(quad), 4)
    assert (s.stencil() == 1).all()


def test_negative_rhw_drops_what_uses_it():
    s = Setup(16, 8)
    _counting(s)
    v = tl_vertices([(0, 0, 0.5, 1), (16, 0, 0.5, -1), (0, 8, 0.5, 1), (16, 8, 0.5, 1), (0, 8, 0.5, 1),
                     (16, 0, 0.5, 1)])
    _draw(s, D3DPT_TRIANGLELIST, v, 6)
    st = s.stencil()
    assert st[7, 15] == 1 and st[0, 0] == 0


def test_untransformed_vertices_through_the_viewport():
    s = Setup(16, 8)
    _counting(s)
    quad = lvertices([(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5), (1, -1, 0.5)])
    assert _draw(s, D3DPT_TRIANGLESTRIP, quad, 4, D3DFVF_LVERTEX) == D3D_OK
    assert (s.stencil() == 1).all()
    s.state(ZFUNC=D3DCMP_LESSEQUAL, ZWRITEENABLE=TRUE)
    s.clear(stencil=0)
    _draw(s, D3DPT_TRIANGLESTRIP, quad, 4, D3DFVF_LVERTEX)
    assert (s.depth() == int(np.rint(np.float32(0.5) * np.float32(0xFFFFFF)))).all()


@pytest.mark.parametrize("fvf", [D3DFVF_XYZ, D3DFVF_XYZ | D3DFVF_DIFFUSE, D3DFVF_XYZ | D3DFVF_TEX1,
                                 D3DFVF_XYZRHW | D3DFVF_SPECULAR, D3DFVF_XYZ | D3DFVF_NORMAL])
def test_every_dx6_fvf_reads_its_layout(fvf):
    """Vertices packed by hand in the FVF's order draw where their positions say."""
    from d3demu.vertices import layout
    lay = layout(fvf)
    s = Setup(16, 8)
    _counting(s)
    raw = np.zeros((3, lay.stride), np.uint8)
    pos = [(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5)] if not fvf & D3DFVF_XYZRHW else \
        [(0, 0, 0.5, 1), (16, 0, 0.5, 1), (0, 8, 0.5, 1)]
    for i, p in enumerate(pos):
        raw[i, :4 * len(p)] = np.array(p, np.float32).view(np.uint8)
    assert _draw(s, D3DPT_TRIANGLELIST, raw, 3, fvf) == D3D_OK
    assert s.stencil()[1, 1] == 1 and s.stencil()[7, 15] == 0
