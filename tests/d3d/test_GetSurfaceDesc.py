"""IDirectDrawSurface4::GetSurfaceDesc and GetPixelFormat."""
from surfhelp import ddraw4, get_desc, render_target, zbuffer
from d3demu import *  # noqa: F401,F403


def test_describes_every_field():
    t = render_target(ddraw4(), 12, 5)
    d = get_desc(t)
    assert d.dwSize == 124
    assert d.dwFlags & (DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PITCH | DDSD_PIXELFORMAT) == \
        DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PITCH | DDSD_PIXELFORMAT
    assert (d.dwWidth, d.dwHeight, d.lPitch) == (12, 5, 48)
    assert d.ddpfPixelFormat.dwSize == 32 and d.ddpfPixelFormat.dwFlags == DDPF_RGB


def test_pixel_format_of_a_z_buffer():
    z = zbuffer(ddraw4())
    pf = DDPIXELFORMAT()
    pf.dwSize = sizeof(pf)
    assert z.GetPixelFormat(pf) == DD_OK
    assert pf.dwFlags == DDPF_ZBUFFER | DDPF_STENCILBUFFER
    assert (pf.dwZBufferBitDepth, pf.dwStencilBitDepth, pf.dwZBitMask, pf.dwStencilBitMask) == \
        (32, 8, 0x00FFFFFF, 0xFF000000)
    pf.dwSize = 0
    assert z.GetPixelFormat(pf) == DDERR_INVALIDPARAMS


def test_wrong_size_is_invalid():
    t = render_target(ddraw4())
    d = DDSURFACEDESC2()
    assert t.GetSurfaceDesc(d) == DDERR_INVALIDPARAMS
    assert t.GetSurfaceDesc(None) == DDERR_INVALIDPARAMS
