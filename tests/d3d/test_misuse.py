"""Misuse gets the HRESULT Wine's ddraw returns (measured, tests/d3d/wine/hresults.txt), or
the DX6 SDK's where d3demu follows the SDK instead; in every case nothing is drawn or
changed, and the objects stay usable."""
import ctypes

import numpy as np
import pytest

from d3dhelpers import Setup, tl_vertices
from d3demu import *  # noqa: F401,F403

TRI = [(2, 2), (30, 2), (2, 30)]


def _new_surface(s, caps, width=16, height=16, **fields):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    ddsd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT
    ddsd.ddsCaps.dwCaps = caps
    ddsd.dwWidth, ddsd.dwHeight = width, height
    for k, v in fields.items():
        setattr(ddsd, k, v)
    return s.dd4.CreateSurface(ddsd, None)


def _draw(s, ptype=D3DPT_TRIANGLELIST, fvf=D3DFVF_TLVERTEX, verts=None, count=3):
    return s.dev.DrawPrimitive(ptype, fvf, tl_vertices(TRI) if verts is None else verts, count, 0)


# Each case: (name, call(setup) -> HRESULT, expected). Calls that need a scene open it.
def _in_scene(call):
    def run(s):
        assert s.dev.BeginScene() == D3D_OK
        try:
            return call(s)
        finally:
            s.dev.EndScene()
    return run


def _create_surface_bad_size(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = 0
    ddsd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT
    ddsd.ddsCaps.dwCaps = DDSCAPS_OFFSCREENPLAIN
    ddsd.dwWidth = ddsd.dwHeight = 8
    return s.dd4.CreateSurface(ddsd, None)[0]


def _begin_twice(s):
    assert s.dev.BeginScene() == D3D_OK
    hr = s.dev.BeginScene()
    assert s.dev.EndScene() == D3D_OK       # the first scene is still open
    return hr


def _device_without_3d_caps(s):
    hr, plain = _new_surface(s, DDSCAPS_OFFSCREENPLAIN)
    assert hr == DD_OK
    return s.d3d.CreateDevice(IID_IDirect3DHALDevice, plain, None)[0]


def _attach_z_twice(s):
    return s.target.AddAttachedSurface(s.z)


def _attach_to_itself(s):
    return s.target.AddAttachedSurface(s.target)


def _lock_twice(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert s.z.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    hr = s.z.Lock(None, ddsd, DDLOCK_WAIT, None)
    assert s.z.Unlock(None) == DD_OK
    return hr


def _unlock_unlocked(s):
    return s.z.Unlock(None)


def _lock_outside(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    return s.z.Lock(RECT(0, 0, s.width + 1, 4), ddsd, DDLOCK_WAIT, None)


def _enum_z_without_callback(s):
    return s.d3d.EnumZBufferFormats(IID_IDirect3DHALDevice, None, None)


def _detach_twice(s):
    assert s.target.DeleteAttachedSurface(0, s.z) == DD_OK
    hr = s.target.DeleteAttachedSurface(0, s.z)
    assert s.target.AddAttachedSurface(s.z) == DD_OK
    return hr


def _get_attached_missing(s):
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    return s.z.GetAttachedSurface(caps)[0]


def _viewport_bad_size(s):
    v = D3DVIEWPORT2()
    v.dwSize = sizeof(v) + 4
    return s.vp.SetViewport2(v)


def _short_vertex_memory(s):
    return _draw(s, verts=tl_vertices(TRI[:2]), count=3)


def _index_out_of_range(s):
    idx = (ctypes.c_uint16 * 3)(0, 1, 3)
    return s.dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, tl_vertices(TRI), 3, idx, 3, 0)


def _draw_while_locked(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert s.target.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    hr = _draw(s)
    assert s.target.Unlock(None) == DD_OK
    return hr


def _draw_while_z_locked(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert s.z.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    hr = _draw(s)
    assert s.z.Unlock(None) == DD_OK
    return hr


def _bad_transform_state(s):
    return s.dev.SetTransform(4, D3DMATRIX())


CASES = [
    ("CreateSurface with dwSize 0", _create_surface_bad_size, DDERR_INVALIDPARAMS),
    ("SetRenderState 256", lambda s: s.dev.SetRenderState(256, 1), DDERR_INVALIDPARAMS),
    ("SetRenderState 1000", lambda s: s.dev.SetRenderState(1000, 1), DDERR_INVALIDPARAMS),
    ("SetRenderState BORDERCOLOR", lambda s: s.dev.SetRenderState(D3DRENDERSTATE_BORDERCOLOR, 1), E_NOTIMPL),
    # The SDK's rule, where Wine returns D3D_OK (see d3demu/device.py).
    ("DrawPrimitive outside a scene", _draw, D3DERR_SCENE_NOT_IN_SCENE),
    ("BeginScene twice", _begin_twice, D3DERR_SCENE_IN_SCENE),
    ("EndScene without BeginScene", lambda s: s.dev.EndScene(), D3DERR_SCENE_NOT_IN_SCENE),
    ("primitive type 0", _in_scene(lambda s: _draw(s, ptype=0)), D3DERR_INVALIDPRIMITIVETYPE),
    ("primitive type 7", _in_scene(lambda s: _draw(s, ptype=7)), D3DERR_INVALIDPRIMITIVETYPE),
    ("an FVF DX6 does not define", _in_scene(lambda s: _draw(s, fvf=D3DFVF_XYZRHW | D3DFVF_NORMAL)),
     D3DERR_INVALIDVERTEXFORMAT),
    ("vertex memory shorter than the count", _in_scene(_short_vertex_memory), DDERR_INVALIDPARAMS),
    ("an index past the vertices", _in_scene(_index_out_of_range), DDERR_INVALIDPARAMS),
    ("drawing into a locked target", _in_scene(_draw_while_locked), DDERR_SURFACEBUSY),
    ("drawing with the Z buffer locked", _in_scene(_draw_while_z_locked), DDERR_SURFACEBUSY),
    ("CreateDevice without DDSCAPS_3DDEVICE", _device_without_3d_caps, DDERR_INVALIDCAPS),
    ("AddAttachedSurface twice", _attach_z_twice, DDERR_SURFACEALREADYATTACHED),
    ("AddAttachedSurface to itself", _attach_to_itself, DDERR_CANNOTATTACHSURFACE),
    ("DeleteAttachedSurface twice", _detach_twice, DDERR_CANNOTDETACHSURFACE),
    ("GetAttachedSurface with nothing attached", _get_attached_missing, DDERR_NOTFOUND),
    ("Lock twice", _lock_twice, DDERR_SURFACEBUSY),
    ("Unlock what is not locked", _unlock_unlocked, DDERR_NOTLOCKED),
    ("Lock of a rect reaching outside", _lock_outside, DDERR_INVALIDPARAMS),
    ("EnumZBufferFormats without a callback", _enum_z_without_callback, DDERR_INVALIDPARAMS),
    ("SetViewport2 with a wrong dwSize", _viewport_bad_size, DDERR_INVALIDPARAMS),
    ("SetTransform of an unknown matrix", _bad_transform_state, DDERR_INVALIDPARAMS),
    ("SetLightState 0", lambda s: s.dev.SetLightState(0, 1), DDERR_INVALIDPARAMS),
    ("SetLightState MATERIAL with no such handle", lambda s: s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, 77),
     DDERR_INVALIDPARAMS),
    ("GetSurfaceDesc with a wrong dwSize", lambda s: s.z.GetSurfaceDesc(DDSURFACEDESC()), DDERR_INVALIDPARAMS),
]


def _snapshot(s):
    states = [s.dev.GetRenderState(n)[1] for n in range(1, 60)]
    return s.stencil().copy(), s.depth().copy(), s.color().copy(), states


@pytest.mark.parametrize("name,call,expected", CASES, ids=[c[0] for c in CASES])
def test_misuse_returns_the_hresult_and_changes_nothing(name, call, expected):
    s = Setup()
    s.clear(color=0x00204060, z=0.75, stencil=0x5A)
    s.state(STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, CULLMODE=D3DCULL_NONE)
    before = _snapshot(s)
    hr = call(s)
    assert hr == expected, f"{name}: {hresult_name(hr)} (0x{hr:08X}), expected {hresult_name(expected)}"
    after = _snapshot(s)
    for a, b, what in zip(before, after, ("stencil", "depth", "colour", "render states")):
        assert np.array_equal(np.asarray(a), np.asarray(b)), f"{name} changed the {what}"
    # The objects stay usable: a good draw goes through and counts.
    assert s.draw_tl(D3DPT_TRIANGLELIST, TRI) == D3D_OK
    assert s.stencil()[10, 10] == 0x5B


def test_unknown_states_below_256_are_kept():
    """Wine stores any state below 256 (0 included) and returns D3D_OK."""
    s = Setup()
    for state in (0, 200, 255):
        assert s.dev.SetRenderState(state, 0x1234) == D3D_OK
        assert s.dev.GetRenderState(state) == (D3D_OK, 0x1234)


def test_get_render_state_256_reads_zero():
    """Measured under Wine: GetRenderState(256) is D3D_OK with 0, though setting it fails."""
    s = Setup()
    assert s.dev.GetRenderState(256) == (D3D_OK, 0)


def test_an_enum_value_out_of_range_is_stored_but_draws_as_before():
    """ZFUNC 9 reads back as 9, while drawing keeps the last valid function (as Wine's GL
    backend keeps GL's state when it cannot translate an enum)."""
    s = Setup()
    s.clear(z=0.25)
    s.state(ZFUNC=D3DCMP_GREATER)
    assert s.dev.SetRenderState(D3DRENDERSTATE_ZFUNC, 9) == D3D_OK
    assert s.dev.GetRenderState(D3DRENDERSTATE_ZFUNC) == (D3D_OK, 9)
    s.state(STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, CULLMODE=D3DCULL_NONE)
    s.draw_tl(D3DPT_TRIANGLELIST, [(2, 2, 0.5), (30, 2, 0.5), (2, 30, 0.5)])
    assert s.stencil()[10, 10] == 1        # 0.5 > 0.25: GREATER still applies
