"""IDirect3D3::EnumDevices: an RGB and a HAL-like device, both on core, with truthful caps."""
from d3dhelpers import Setup
from d3demu import *  # noqa: F401,F403


def _devices():
    s = Setup()
    found = []

    def cb(guid, description, name, hal, hel, context):
        context.append((guid, description, name, D3DDEVICEDESC.from_buffer_copy(hal),
                        D3DDEVICEDESC.from_buffer_copy(hel)))
        return D3DENUMRET_OK

    assert s.d3d.EnumDevices(cb, found) == D3D_OK
    return s, found


def test_rgb_then_hal_as_wine():
    _, found = _devices()
    assert [f[0] for f in found] == [IID_IDirect3DRGBDevice, IID_IDirect3DHALDevice]
    assert [f[2] for f in found] == ["Direct3D HEL", "Direct3D HAL"]
    rgb_hal = found[0][3]
    assert rgb_hal.dwSize == 252 and rgb_hal.dwFlags == 0     # a software device has no hardware caps


def test_hal_caps_say_what_core_does():
    _, found = _devices()
    hal = found[1][3]
    assert hal.dwSize == sizeof(D3DDEVICEDESC) == 252
    assert hal.dcmColorModel == D3DCOLOR_RGB
    assert hal.dwStencilCaps == 0xFF            # KEEP .. DECR, wrapping and saturating
    tri = hal.dpcTriCaps
    assert tri.dwZCmpCaps == 0xFF and tri.dwAlphaCmpCaps == 0xFF
    assert tri.dwRasterCaps & D3DPRASTERCAPS_ZTEST and tri.dwRasterCaps & D3DPRASTERCAPS_ZBIAS
    assert not tri.dwRasterCaps & D3DPRASTERCAPS_WBUFFER        # core has no W buffer
    assert not tri.dwRasterCaps & D3DPRASTERCAPS_DITHER
    assert tri.dwMiscCaps & D3DPMISCCAPS_CULLCCW and tri.dwMiscCaps & D3DPMISCCAPS_CULLCW
    assert hal.dwDeviceZBufferBitDepth & DDBD_16 and hal.dwDeviceZBufferBitDepth & DDBD_32
    assert hal.dwDeviceRenderBitDepth == DDBD_16 | DDBD_32
    assert hal.wMaxTextureBlendStages == 1


def test_cancel_stops_and_a_callback_is_needed():
    s = Setup()
    seen = []
    assert s.d3d.EnumDevices(lambda *a: (seen.append(a[0]), D3DENUMRET_CANCEL)[1], None) == D3D_OK
    assert len(seen) == 1
    assert s.d3d.EnumDevices(None, None) == DDERR_INVALIDPARAMS


def test_device_getcaps_matches_the_enumeration():
    s, found = _devices()
    hal, hel = D3DDEVICEDESC(), D3DDEVICEDESC()
    hal.dwSize = hel.dwSize = sizeof(D3DDEVICEDESC)
    assert s.dev.GetCaps(hal, hel) == D3D_OK
    assert bytes(hal) == bytes(found[1][3])
