"""IDirect3D3::CreateMaterial, CreateLight, CreateViewport: objects and their data."""
from d3dhelpers import Setup
from lighthelp import material
from d3demu import *  # noqa: F401,F403


def test_material_round_trip_and_handles():
    s = Setup()
    mat, h = material(s, diffuse=(0.25, 0.5, 0.75, 1.0), power=3.0)
    m = D3DMATERIAL()
    m.dwSize = sizeof(m)
    assert mat.GetMaterial(m) == D3D_OK
    assert (m.diffuse.r, m.diffuse.b, m.power) == (0.25, 0.75, 3.0)
    assert mat.GetHandle(s.dev) == (D3D_OK, h)          # one handle per material
    mat2, h2 = material(s)
    assert h2 != h
    bad = D3DMATERIAL()
    assert mat.SetMaterial(bad) == DDERR_INVALIDPARAMS   # dwSize 0


def test_light_round_trip():
    s = Setup()
    hr, lt = s.d3d.CreateLight(None)
    assert hr == D3D_OK
    d = D3DLIGHT2()
    d.dwSize = sizeof(d)
    d.dltType = D3DLIGHT_SPOT
    d.dvPhi = 0.75
    assert lt.SetLight(d) == D3D_OK
    out = D3DLIGHT2()
    out.dwSize = sizeof(out)
    assert lt.GetLight(out) == D3D_OK
    assert out.dltType == D3DLIGHT_SPOT and out.dvPhi == 0.75
    d.dltType = 9
    assert lt.SetLight(d) == DDERR_INVALIDPARAMS


def test_aggregation_is_refused():
    s = Setup()
    for create in (s.d3d.CreateMaterial, s.d3d.CreateLight, s.d3d.CreateViewport):
        assert create(object()) == (CLASS_E_NOAGGREGATION, None)
