"""IDirectDraw4::SetCooperativeLevel and SetDisplayMode (no screen: a mode is remembered)."""
from d3demu import *  # noqa: F401,F403


def _dd4():
    _, dd = DirectDrawCreate(None, None)
    return dd.QueryInterface(IID_IDirectDraw4)[1]


def _primary_desc():
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    ddsd.dwFlags = DDSD_CAPS
    ddsd.ddsCaps.dwCaps = DDSCAPS_PRIMARYSURFACE
    return ddsd


def test_surfaces_need_a_cooperative_level():
    dd4 = _dd4()
    assert dd4.CreateSurface(_primary_desc(), None)[0] == DDERR_NOCOOPERATIVELEVELSET
    assert dd4.SetCooperativeLevel(None, DDSCL_NORMAL) == DD_OK
    assert dd4.CreateSurface(_primary_desc(), None)[0] == DD_OK


def test_exclusive_needs_fullscreen():
    dd4 = _dd4()
    assert dd4.SetCooperativeLevel(None, DDSCL_EXCLUSIVE) == DDERR_INVALIDPARAMS
    assert dd4.SetCooperativeLevel(None, DDSCL_EXCLUSIVE | DDSCL_FULLSCREEN) == DD_OK


def test_display_mode_sizes_the_primary_surface():
    dd4 = _dd4()
    dd4.SetCooperativeLevel(None, DDSCL_EXCLUSIVE | DDSCL_FULLSCREEN)
    assert dd4.SetDisplayMode(320, 240, 16, 0, 0) == DD_OK
    hr, primary = dd4.CreateSurface(_primary_desc(), None)
    assert hr == DD_OK
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert primary.GetSurfaceDesc(ddsd) == DD_OK
    assert (ddsd.dwWidth, ddsd.dwHeight, ddsd.ddpfPixelFormat.dwRGBBitCount) == (320, 240, 16)
    assert ddsd.ddpfPixelFormat.dwRBitMask == 0xF800


def test_unknown_mode_is_refused():
    dd4 = _dd4()
    dd4.SetCooperativeLevel(None, DDSCL_NORMAL)
    assert dd4.SetDisplayMode(320, 240, 24, 0, 0) == DDERR_INVALIDMODE
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert dd4.GetDisplayMode(ddsd) == DD_OK
    assert (ddsd.dwWidth, ddsd.dwHeight) == (640, 480)
