"""IDirect3D3::CreateDevice: on a 3D render target; ZENABLE follows the Z buffer attached then."""
from d3dhelpers import Setup
from surfhelp import desc, rgb_pf, XRGB8888, zbuffer
from d3demu import *  # noqa: F401,F403


def test_zenable_follows_the_attached_z_buffer():
    with_z = Setup()
    assert with_z.dev.GetRenderState(D3DRENDERSTATE_ZENABLE) == (D3D_OK, D3DZB_TRUE)
    without = Setup(z=False)
    assert without.dev.GetRenderState(D3DRENDERSTATE_ZENABLE) == (D3D_OK, D3DZB_FALSE)


def test_attaching_after_creation_rebinds_but_leaves_zenable():
    s = Setup(z=False)
    z = zbuffer(s.dd4, s.width, s.height)
    assert s.target.AddAttachedSurface(z) == DD_OK
    assert s.dev.GetRenderState(D3DRENDERSTATE_ZENABLE) == (D3D_OK, D3DZB_FALSE)
    # The stencil now lives in the new surface.
    s.z = z
    s.clear(stencil=9)
    assert (s.stencil() == 9).all()


def test_caps_and_memory_rules():
    s = Setup()
    hr, sysmem = s.dd4.CreateSurface(desc(DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE | DDSCAPS_SYSTEMMEMORY,
                                          8, 8, rgb_pf(*XRGB8888)), None)
    assert hr == DD_OK
    # Wine: a HAL device wants video memory; the software device takes system memory.
    assert s.d3d.CreateDevice(IID_IDirect3DHALDevice, sysmem, None) == (D3DERR_SURFACENOTINVIDMEM, None)
    assert s.d3d.CreateDevice(IID_IDirect3DRGBDevice, sysmem, None)[0] == D3D_OK
    assert s.d3d.CreateDevice(IID_IDirect3DHALDevice, s.z, None) == (DDERR_INVALIDCAPS, None)
    assert s.d3d.CreateDevice(IID_IDirectDraw4, s.target, None) == (DDERR_INVALIDPARAMS, None)
    assert s.d3d.CreateDevice(IID_IDirect3DHALDevice, None, None) == (DDERR_INVALIDPARAMS, None)


def test_two_devices_on_one_directdraw():
    """Wine refuses a second device per DirectDraw object (a Wine bug, not copied)."""
    s = Setup()
    hr, dev2 = s.d3d.CreateDevice(IID_IDirect3DHALDevice, s.target, None)
    assert hr == D3D_OK and dev2 is not s.dev
