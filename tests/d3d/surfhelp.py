"""Creating DirectDraw surfaces in tests."""
from d3demu import *  # noqa: F401,F403


def ddraw4(coop=DDSCL_NORMAL):
    _, dd = DirectDrawCreate(None, None)
    dd4 = dd.QueryInterface(IID_IDirectDraw4)[1]
    assert dd4.SetCooperativeLevel(None, coop) == DD_OK
    return dd4


def desc(caps, width=None, height=None, pf=None, caps2=0):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    ddsd.dwFlags = DDSD_CAPS
    ddsd.ddsCaps.dwCaps = caps
    ddsd.ddsCaps.dwCaps2 = caps2
    if width is not None:
        ddsd.dwFlags |= DDSD_WIDTH | DDSD_HEIGHT
        ddsd.dwWidth, ddsd.dwHeight = width, height
    if pf is not None:
        ddsd.dwFlags |= DDSD_PIXELFORMAT
        ddsd.ddpfPixelFormat = pf
    return ddsd


def z_pf(bits, zmask, sbits=0, smask=0):
    pf = DDPIXELFORMAT()
    pf.dwSize = sizeof(pf)
    pf.dwFlags = DDPF_ZBUFFER | (DDPF_STENCILBUFFER if sbits else 0)
    pf.dwZBufferBitDepth = bits
    pf.dwStencilBitDepth = sbits
    pf.dwZBitMask = zmask
    pf.dwStencilBitMask = smask
    return pf


def rgb_pf(bits, r, g, b, a=0):
    pf = DDPIXELFORMAT()
    pf.dwSize = sizeof(pf)
    pf.dwFlags = DDPF_RGB | (DDPF_ALPHAPIXELS if a else 0)
    pf.dwRGBBitCount = bits
    pf.dwRBitMask, pf.dwGBitMask, pf.dwBBitMask, pf.dwRGBAlphaBitMask = r, g, b, a
    return pf


D24S8 = (32, 0x00FFFFFF, 8, 0xFF000000)
XRGB8888 = (32, 0xFF0000, 0xFF00, 0xFF)
RGB565 = (16, 0xF800, 0x07E0, 0x001F)


def surface(dd4, caps, width=8, height=4, pf=None):
    hr, s = dd4.CreateSurface(desc(caps, width, height, pf), None)
    assert hr == DD_OK, hex(hr)
    return s


def render_target(dd4, width=8, height=4, pf=None):
    return surface(dd4, DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE, width, height,
                   pf or rgb_pf(*XRGB8888))


def zbuffer(dd4, width=8, height=4, fmt=D24S8):
    return surface(dd4, DDSCAPS_ZBUFFER, width, height, z_pf(*fmt))


def get_desc(s):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert s.GetSurfaceDesc(ddsd) == DD_OK
    return ddsd
