"""IDirectDrawSurface4::Blt: colour and depth fills, copies, and presenting to the primary."""
import numpy as np

from d3dhelpers import Setup
from surfhelp import RGB565, ddraw4, desc, render_target, rgb_pf
from d3demu import *  # noqa: F401,F403
from d3demu import present


def _fx(**fields):
    fx = DDBLTFX()
    fx.dwSize = sizeof(fx)
    for k, v in fields.items():
        setattr(fx, k, v)
    return fx


def test_colour_fill_is_in_the_surface_format():
    s = Setup(8, 4, bits=16)
    assert s.target.Blt(RECT(2, 1, 6, 3), None, None, DDBLT_COLORFILL | DDBLT_WAIT, _fx(dwFillColor=0xF800)) == DD_OK
    col = s.color()
    assert (col[1:3, 2:6] == 0xF800).all()
    assert col.sum() == 0xF800 * 8


def test_depth_fill():
    s = Setup(8, 4)
    s.clear(z=1.0, stencil=3)
    assert s.z.Blt(None, None, None, DDBLT_DEPTHFILL, _fx(dwFillDepth=0x123456)) == DD_OK
    assert (s.depth() == 0x123456).all()
    # A depth fill is for Z buffers, a colour fill for colour surfaces.
    assert s.target.Blt(None, None, None, DDBLT_DEPTHFILL, _fx(dwFillDepth=0)) == DDERR_INVALIDPARAMS
    assert s.z.Blt(None, None, None, DDBLT_COLORFILL, _fx(dwFillColor=0)) == DDERR_INVALIDPARAMS


def test_fill_needs_a_ddbltfx():
    t = render_target(ddraw4())
    assert t.Blt(None, None, None, DDBLT_COLORFILL, None) == DDERR_INVALIDPARAMS
    fx = DDBLTFX()
    assert t.Blt(None, None, None, DDBLT_COLORFILL, fx) == DDERR_INVALIDPARAMS
    assert t.Blt(RECT(0, 0, 9, 1), None, None, DDBLT_COLORFILL, _fx()) == DDERR_INVALIDRECT


def test_copy_and_stretch_between_formats():
    dd4 = ddraw4()
    src = render_target(dd4, 4, 2)
    assert src.Blt(RECT(0, 0, 2, 2), None, None, DDBLT_COLORFILL, _fx(dwFillColor=0x00FF0000)) == DD_OK
    dst = render_target(dd4, 8, 4, pf=rgb_pf(*RGB565))
    assert dst.Blt(None, src, None, DDBLT_WAIT, None) == DD_OK
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    dst.Lock(None, ddsd, DDLOCK_READONLY, None)
    words = ddsd.lpSurface.view(np.uint16).reshape(4, 8)
    assert (words[:, :4] == 0xF800).all() and (words[:, 4:] == 0).all()
    dst.Unlock(None)


def test_blt_to_the_primary_presents_a_frame():
    s = Setup(8, 4)
    s.clear(flags=D3DCLEAR_TARGET, color=0x00336699)
    hr, primary = s.dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)
    assert hr == DD_OK
    assert primary.Blt(RECT(100, 50, 108, 54), s.target, None, DDBLT_WAIT, None) == DD_OK
    frames = present.captured()
    assert len(frames) == 1 and frames[0].shape == (4, 8, 4)
    assert (frames[0][..., :3] == (0x33, 0x66, 0x99)).all()


def test_blt_to_the_primary_writes_the_png(tmp_path):
    s = Setup(8, 4)
    s.clear(flags=D3DCLEAR_TARGET, color=0x00FF0000)
    present.configure_headless(output=str(tmp_path / "f%d.png"), frames=2)
    _, primary = s.dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)
    for _ in range(3):
        primary.Blt(RECT(0, 0, 8, 4), s.target, None, DDBLT_WAIT, None)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f0.png", "f1.png"]
    assert present.done()
    from PIL import Image
    img = np.asarray(Image.open(tmp_path / "f1.png"))
    assert img.shape == (4, 8, 3) and (img == (255, 0, 0)).all()


def test_with_a_clipper_a_window_off_the_screen_is_cut_to_it():
    s = Setup(8, 4)
    s.clear(flags=D3DCLEAR_TARGET, color=0x00336699)
    fx = DDBLTFX()
    fx.dwSize = sizeof(fx)
    fx.dwFillColor = 0x00FF0000
    assert s.target.Blt(RECT(0, 0, 4, 4), None, None, DDBLT_COLORFILL, fx) == DD_OK
    _, primary = s.dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)
    # Without a clipper DirectDraw refuses a rect off the surface; with one it clips.
    assert primary.Blt(RECT(636, 0, 644, 4), s.target, None, DDBLT_WAIT, None) == DDERR_INVALIDRECT
    hr, clipper = s.dd4.CreateClipper(0, None)
    assert primary.SetClipper(clipper) == DD_OK
    assert primary.Blt(RECT(636, 0, 644, 4), s.target, None, DDBLT_WAIT, None) == DD_OK
    frame = present.captured()[-1]
    assert frame.shape == (4, 4, 4) and (frame[..., :3] == (255, 0, 0)).all()
    assert primary.Blt(RECT(700, 0, 708, 4), s.target, None, DDBLT_WAIT, None) == DD_OK
