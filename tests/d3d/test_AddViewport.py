"""IDirect3DDevice3::AddViewport, DeleteViewport, SetCurrentViewport, GetCurrentViewport."""
from d3dhelpers import Setup, tl_vertices
from d3demu import *  # noqa: F401,F403


def test_current_viewport():
    s = Setup()
    assert s.dev.GetCurrentViewport() == (D3D_OK, s.vp)
    hr, other = s.d3d.CreateViewport(None)
    assert s.dev.SetCurrentViewport(other) == DDERR_INVALIDPARAMS      # not added
    assert s.dev.AddViewport(other) == D3D_OK
    assert s.dev.AddViewport(other) == DDERR_INVALIDPARAMS             # already added
    assert s.dev.SetCurrentViewport(other) == D3D_OK
    # Its data is not set: drawing needs a viewport that has it.
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, tl_vertices([(0, 0), (1, 0), (0, 1)]), 3,
                               0) == D3DERR_INVALIDCURRENTVIEWPORT
    s.dev.EndScene()
    assert s.dev.DeleteViewport(other) == D3D_OK
    assert s.dev.GetCurrentViewport() == (D3DERR_NOCURRENTVIEWPORT, None)
    assert s.dev.DeleteViewport(other) == DDERR_INVALIDPARAMS
