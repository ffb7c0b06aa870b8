"""IDirect3DDevice3::SetLightState and GetLightState."""
from d3dhelpers import Setup
from lighthelp import material
from d3demu import *  # noqa: F401,F403


def test_defaults_and_values():
    s = Setup()
    assert s.dev.GetLightState(D3DLIGHTSTATE_MATERIAL) == (D3D_OK, 0)
    assert s.dev.GetLightState(D3DLIGHTSTATE_COLORMODEL) == (D3D_OK, D3DCOLOR_RGB)
    assert s.dev.GetLightState(D3DLIGHTSTATE_COLORVERTEX) == (D3D_OK, TRUE)
    assert s.dev.GetLightState(D3DLIGHTSTATE_FOGEND) == (D3D_OK, 0x3F800000)
    _, h = material(s)
    assert s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h) == D3D_OK
    assert s.dev.GetLightState(D3DLIGHTSTATE_MATERIAL) == (D3D_OK, h)


def test_vertex_fog_states_are_the_table_fog_render_states():
    s = Setup()
    assert s.dev.SetLightState(D3DLIGHTSTATE_FOGSTART, 0x3F000000) == D3D_OK
    assert s.dev.GetRenderState(D3DRENDERSTATE_FOGTABLESTART) == (D3D_OK, 0x3F000000)


def test_errors():
    s = Setup()
    assert s.dev.SetLightState(0, 0) == DDERR_INVALIDPARAMS
    assert s.dev.SetLightState(9, 0) == DDERR_INVALIDPARAMS
    assert s.dev.GetLightState(9) == (DDERR_INVALIDPARAMS, None)
    assert s.dev.SetLightState(D3DLIGHTSTATE_COLORMODEL, 7) == DDERR_INVALIDPARAMS
    assert s.dev.SetLightState(D3DLIGHTSTATE_COLORMODEL, D3DCOLOR_MONO) == D3D_OK
    assert s.dev.GetLightState(D3DLIGHTSTATE_COLORMODEL) == (D3D_OK, D3DCOLOR_RGB)
