"""DirectDrawCreate and QueryInterface: the entry point and the interfaces it leads to."""
from d3demu import *  # noqa: F401,F403


def test_returns_an_idirectdraw():
    hr, dd = DirectDrawCreate(None, None)
    assert hr == DD_OK and SUCCEEDED(hr)
    assert dd.QueryInterface(IID_IDirectDraw)[0] == DD_OK


def test_a_driver_guid_is_accepted():
    assert DirectDrawCreate(IID_IDirect3DHALDevice, None)[0] == DD_OK


def test_aggregation_is_refused():
    hr, dd = DirectDrawCreate(None, object())
    assert hr == CLASS_E_NOAGGREGATION and FAILED(hr) and dd is None


def test_query_interface_leads_to_directdraw4_and_direct3d3():
    _, dd = DirectDrawCreate(None, None)
    hr, dd4 = dd.QueryInterface(IID_IDirectDraw4)
    assert hr == DD_OK
    hr, d3d = dd4.QueryInterface(IID_IDirect3D3)
    assert hr == DD_OK
    assert hasattr(d3d, "EnumZBufferFormats")
    # One Direct3D object per DirectDraw object, whichever interface asks.
    assert dd.QueryInterface(IID_IDirect3D3)[1] is d3d


def test_unknown_interface_is_e_nointerface():
    _, dd = DirectDrawCreate(None, None)
    hr, obj = dd.QueryInterface(IID_IDirect3DDevice3)
    assert hr == E_NOINTERFACE and obj is None


def test_reference_counts():
    _, dd = DirectDrawCreate(None, None)
    assert dd.AddRef() == 2
    assert dd.Release() == 1
    assert dd.Release() == 0


def test_hresults_have_their_c_values():
    assert DDERR_INVALIDPARAMS == 0x80070057
    assert D3DERR_SCENE_IN_SCENE == 0x887602F8
    assert FAILED(DDERR_GENERIC) and SUCCEEDED(DD_OK) and SUCCEEDED(DD_FALSE)
