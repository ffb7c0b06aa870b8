"""IDirect3D3::EnumZBufferFormats: every Z format core packs, in Wine's relative order."""
from d3dhelpers import Setup, z_formats
from d3demu import *  # noqa: F401,F403


def test_formats_and_their_fields():
    s = Setup()
    fmts = [(f.dwFlags, f.dwZBufferBitDepth, f.dwStencilBitDepth, f.dwZBitMask, f.dwStencilBitMask)
            for f in z_formats(s.d3d)]
    Z, S = DDPF_ZBUFFER, DDPF_ZBUFFER | DDPF_STENCILBUFFER
    assert fmts == [(S, 16, 1, 0x7FFF, 0x8000), (Z, 16, 0, 0xFFFF, 0), (Z, 32, 0, 0xFFFFFF, 0),
                    (S, 32, 4, 0xFFFFFF, 0x0F000000), (S, 32, 8, 0xFFFFFF, 0xFF000000),
                    (Z, 32, 0, 0xFFFFFFFF, 0)]
    # Wine's three shared formats come in Wine's order: D16, D24X8, D24S8.
    wine = [(Z, 16, 0, 0xFFFF, 0), (Z, 32, 0, 0xFFFFFF, 0), (S, 32, 8, 0xFFFFFF, 0xFF000000)]
    assert [fmts.index(f) for f in wine] == sorted(fmts.index(f) for f in wine)


def test_every_format_is_a_surface_a_device_draws_with():
    s = Setup()
    for pf in z_formats(s.d3d):
        ddsd = DDSURFACEDESC2()
        ddsd.dwSize = sizeof(ddsd)
        ddsd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT
        ddsd.ddsCaps.dwCaps = DDSCAPS_ZBUFFER
        ddsd.dwWidth, ddsd.dwHeight = s.width, s.height
        ddsd.ddpfPixelFormat = pf
        assert s.dd4.CreateSurface(ddsd, None)[0] == DD_OK


def test_cancel_and_errors():
    s = Setup()
    seen = []
    assert s.d3d.EnumZBufferFormats(IID_IDirect3DHALDevice, lambda pf, c: (c.append(1), D3DENUMRET_CANCEL)[1],
                                    seen) == D3D_OK
    assert seen == [1]
    assert s.d3d.EnumZBufferFormats(IID_IDirect3DHALDevice, None, None) == DDERR_INVALIDPARAMS
    assert s.d3d.EnumZBufferFormats(IID_IDirectDraw4, lambda pf, c: 1, None) == DDERR_INVALIDPARAMS
