"""IDirect3DDevice3::SetTexture and SetTextureStageState: one texture stage, modulated."""
import numpy as np

from d3dhelpers import Setup, tl_vertices
from surfhelp import XRGB8888, desc, rgb_pf
from d3demu import *  # noqa: F401,F403


def _texture(s):
    """A 2x2 texture: red, green on the top row; blue, white below."""
    hr, surf = s.dd4.CreateSurface(desc(DDSCAPS_TEXTURE, 2, 2, rgb_pf(*XRGB8888)), None)
    assert hr == DD_OK
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert surf.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    ddsd.lpSurface.view(np.uint32)[:4] = [0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF]
    surf.Unlock(None)
    hr, tex = surf.QueryInterface(IID_IDirect3DTexture2)
    assert hr == D3D_OK
    return tex


def _quad(s, color=0xFFFFFFFF):
    v = tl_vertices([(0, 0), (16, 0), (0, 8), (16, 8)], color)
    for vert, (u, t) in zip(v, [(0, 0), (1, 0), (0, 1), (1, 1)]):
        vert.tu, vert.tv = u, t
    s.state(CULLMODE=D3DCULL_NONE)
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_TLVERTEX, v, 4, 0) == D3D_OK
    s.dev.EndScene()
    return s.color()


def test_texture_modulates_the_diffuse_colour_with_v_down():
    s = Setup(16, 8)
    s.clear()
    assert s.dev.SetTexture(0, _texture(s)) == D3D_OK
    c = _quad(s, 0xFF808080)
    assert c[1, 2] == 0x800000 and c[1, 12] == 0x008000 and c[6, 2] == 0x000080 and c[6, 12] == 0x808080


def test_stage_states():
    s = Setup(16, 8)
    s.clear()
    s.dev.SetTexture(0, _texture(s))
    assert s.dev.GetTextureStageState(0, D3DTSS_COLOROP) == (D3D_OK, D3DTOP_MODULATE)
    assert s.dev.GetTextureStageState(1, D3DTSS_COLOROP) == (D3D_OK, D3DTOP_DISABLE)
    assert s.dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG2) == D3D_OK
    assert (_quad(s, 0xFF808080) == 0x808080).all()      # the diffuse colour alone
    s.dev.SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1)
    c = _quad(s, 0xFF808080)
    assert c[1, 2] == 0xFF0000 and c[6, 12] == 0xFFFFFF  # the texel alone
    assert s.dev.SetTextureStageState(8, D3DTSS_COLOROP, 0) == DDERR_INVALIDPARAMS


def test_no_texture_and_texture_handles():
    s = Setup(16, 8)
    s.clear()
    tex = _texture(s)
    assert s.dev.SetTexture(0, None) == D3D_OK
    assert (_quad(s) == 0xFFFFFF).all()
    hr, handle = tex.GetHandle(s.dev)
    assert hr == D3D_OK
    assert s.dev.SetRenderState(D3DRENDERSTATE_TEXTUREHANDLE, handle) == D3D_OK
    assert _quad(s)[1, 2] == 0xFF0000
    assert s.dev.SetRenderState(D3DRENDERSTATE_TEXTUREHANDLE, handle + 1000) == DDERR_INVALIDPARAMS
