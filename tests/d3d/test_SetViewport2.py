"""IDirect3DViewport3::SetViewport2: the viewport rectangle, its clip volume and depth range."""
import numpy as np

from d3dhelpers import Setup
from xformhelp import lvertices
from d3demu import *  # noqa: F401,F403

FULL = [(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5), (1, -1, 0.5)]


def _draw(s, pts=FULL):
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_LVERTEX, lvertices(pts), 4, 0) == D3D_OK
    s.dev.EndScene()


def test_clip_volume_fills_the_viewport_rectangle():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    s.set_viewport(4, 2, 8, 4)
    _draw(s)
    st = s.stencil()
    assert (st[2:6, 4:12] == 1).all() and st.sum() == 32


def test_pre_transformed_vertices_are_clipped_to_the_viewport():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    s.set_viewport(4, 2, 8, 4)
    s.draw_tl(D3DPT_TRIANGLESTRIP, [(0, 0), (16, 0), (0, 8), (16, 8)])
    st = s.stencil()
    assert (st[2:6, 4:12] == 1).all() and st.sum() == 32


def test_a_smaller_clip_volume_magnifies():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    v = D3DVIEWPORT2()
    v.dwSize = sizeof(v)
    v.dwX, v.dwY, v.dwWidth, v.dwHeight = 0, 0, 16, 8
    # The clip volume x 0..1, y 0..-1 (top 0): the quad's lower right quarter fills it.
    v.dvClipX, v.dvClipY, v.dvClipWidth, v.dvClipHeight, v.dvMinZ, v.dvMaxZ = 0.0, 0.0, 1.0, 1.0, 0.0, 1.0
    assert s.vp.SetViewport2(v) == D3D_OK
    _draw(s, [(0, 0, 0.5), (0.5, 0, 0.5), (0, -0.5, 0.5), (0.5, -0.5, 0.5)])
    st = s.stencil()
    assert (st[0:4, 0:8] == 1).all() and st.sum() == 32


def test_depth_range_maps_z():
    s = Setup(16, 8)
    s.clear(z=1.0)
    s.state(CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_ALWAYS)
    s.set_viewport(0, 0, 16, 8, min_z=0.25, max_z=0.75)
    _draw(s)
    expect = int(np.rint(np.float32(0.5) * np.float32(0xFFFFFF)))
    assert (s.depth() == expect).all()
    _draw(s, [(x, y, 0.0) for x, y, _ in FULL])
    assert (s.depth() == int(np.rint(np.float32(0.25) * np.float32(0xFFFFFF)))).all()


def test_get_viewport2_and_errors():
    s = Setup(16, 8)
    v = D3DVIEWPORT2()
    v.dwSize = sizeof(v)
    assert s.vp.GetViewport2(v) == D3D_OK
    assert (v.dwWidth, v.dwHeight, v.dvClipY) == (16, 8, 1.0)
    hr, lone = s.d3d.CreateViewport(None)
    assert lone.SetViewport2(v) == D3DERR_VIEWPORTHASNODEVICE
    assert lone.GetViewport2(v) == D3DERR_VIEWPORTDATANOTSET
