"""IDirectDraw4::CreateSurface: render targets, Z buffers in every format, the primary
surface and its flipping chain."""
import pytest

from surfhelp import D24S8, RGB565, XRGB8888, ddraw4, desc, get_desc, rgb_pf, z_pf
from d3demu import *  # noqa: F401,F403

Z_FORMATS = [  # total bits, Z mask, stencil bits, stencil mask (the facts file)
    (16, 0x7FFF, 1, 0x8000), (16, 0xFFFF, 0, 0), (32, 0x00FFFFFF, 0, 0),
    (32, 0x00FFFFFF, 4, 0x0F000000), D24S8, (32, 0xFFFFFFFF, 0, 0),
]


@pytest.mark.parametrize("fmt", Z_FORMATS)
def test_z_buffer_in_every_format(fmt):
    dd4 = ddraw4()
    hr, z = dd4.CreateSurface(desc(DDSCAPS_ZBUFFER, 16, 8, z_pf(*fmt)), None)
    assert hr == DD_OK
    d = get_desc(z)
    pf = d.ddpfPixelFormat
    assert (pf.dwZBufferBitDepth, pf.dwZBitMask, pf.dwStencilBitDepth, pf.dwStencilBitMask) == fmt
    assert bool(pf.dwFlags & DDPF_STENCILBUFFER) == bool(fmt[2])
    assert d.lPitch == 16 * fmt[0] // 8
    assert d.ddsCaps.dwCaps & DDSCAPS_ZBUFFER


def test_z_buffer_by_bit_depth_alone():
    dd4 = ddraw4()
    ddsd = desc(DDSCAPS_ZBUFFER, 8, 8)
    ddsd.dwFlags |= DDSD_ZBUFFERBITDEPTH
    ddsd.dwMipMapCount = 16          # the union member that holds dwZBufferBitDepth
    hr, z = dd4.CreateSurface(ddsd, None)
    assert hr == DD_OK
    assert get_desc(z).ddpfPixelFormat.dwZBitMask == 0xFFFF


def test_unknown_z_format_is_invalid_pixel_format():
    dd4 = ddraw4()
    hr, z = dd4.CreateSurface(desc(DDSCAPS_ZBUFFER, 8, 8, z_pf(24, 0xFFFFFF, 8, 0xFF000000)), None)
    assert hr == DDERR_INVALIDPIXELFORMAT and z is None


@pytest.mark.parametrize("fmt", [XRGB8888, RGB565, (32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)])
def test_render_target_formats(fmt):
    dd4 = ddraw4()
    hr, t = dd4.CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE, 10, 6, rgb_pf(*fmt)), None)
    assert hr == DD_OK
    d = get_desc(t)
    pf = d.ddpfPixelFormat
    assert (pf.dwRGBBitCount, pf.dwRBitMask, pf.dwGBitMask, pf.dwBBitMask) == fmt[:4]
    assert d.lPitch == 10 * fmt[0] // 8
    assert d.ddsCaps.dwCaps & DDSCAPS_3DDEVICE and d.ddsCaps.dwCaps & DDSCAPS_VIDEOMEMORY


def test_without_pixel_format_a_surface_takes_the_display_format():
    dd4 = ddraw4()
    hr, t = dd4.CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN, 4, 4), None)
    assert hr == DD_OK
    assert get_desc(t).ddpfPixelFormat.dwRGBBitCount == 32


def test_system_memory_is_kept():
    dd4 = ddraw4()
    hr, t = dd4.CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_SYSTEMMEMORY, 4, 4), None)
    caps = get_desc(t).ddsCaps.dwCaps
    assert caps & DDSCAPS_SYSTEMMEMORY and not caps & DDSCAPS_VIDEOMEMORY


@pytest.mark.parametrize("w,h", [(0, 4), (4, 0)])
def test_empty_size_is_invalid(w, h):
    assert ddraw4().CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN, w, h), None)[0] == DDERR_INVALIDPARAMS


def test_missing_size_is_invalid():
    assert ddraw4().CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN), None)[0] == DDERR_INVALIDPARAMS


def test_huge_surface_is_out_of_memory():
    assert ddraw4().CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN, 100000, 100000), None)[0] == DDERR_OUTOFMEMORY


def test_wrong_dwsize_is_invalid():
    ddsd = desc(DDSCAPS_OFFSCREENPLAIN, 4, 4)
    ddsd.dwSize = 108
    assert ddraw4().CreateSurface(ddsd, None)[0] == DDERR_INVALIDPARAMS


def test_primary_surface_has_the_display_size():
    dd4 = ddraw4()
    hr, p = dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)
    assert hr == DD_OK
    d = get_desc(p)
    assert (d.dwWidth, d.dwHeight) == (640, 480)
    assert d.ddsCaps.dwCaps & DDSCAPS_PRIMARYSURFACE
    # One primary per DirectDraw object; a size is not the program's to choose.
    assert dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)[0] == DDERR_PRIMARYSURFACEALREADYEXISTS
    assert ddraw4().CreateSurface(desc(DDSCAPS_PRIMARYSURFACE, 8, 8), None)[0] == DDERR_INVALIDPARAMS


def test_flipping_chain_needs_exclusive_mode_and_a_back_buffer():
    caps = DDSCAPS_PRIMARYSURFACE | DDSCAPS_FLIP | DDSCAPS_COMPLEX | DDSCAPS_3DDEVICE
    ddsd = desc(caps)
    ddsd.dwFlags |= DDSD_BACKBUFFERCOUNT
    ddsd.dwBackBufferCount = 1
    assert ddraw4().CreateSurface(ddsd, None)[0] == DDERR_NOEXCLUSIVEMODE
    dd4 = ddraw4(DDSCL_EXCLUSIVE | DDSCL_FULLSCREEN)
    hr, front = dd4.CreateSurface(ddsd, None)
    assert hr == DD_OK
    assert get_desc(front).dwBackBufferCount == 1
    bc = DDSCAPS2()
    bc.dwCaps = DDSCAPS_BACKBUFFER
    hr, back = front.GetAttachedSurface(bc)
    assert hr == DD_OK
    assert get_desc(back).ddsCaps.dwCaps & DDSCAPS_3DDEVICE
    no_back = desc(caps)
    assert ddraw4(DDSCL_EXCLUSIVE | DDSCL_FULLSCREEN).CreateSurface(no_back, None)[0] == DDERR_INVALIDCAPS
