"""IDirectDrawSurface4::Flip: the back buffer's picture becomes the front, and is captured."""
import numpy as np

from surfhelp import ddraw4, desc
from d3demu import *  # noqa: F401,F403
from d3demu import present


def _chain():
    present.reset()
    present.configure_headless(output=None, frames=5)
    dd4 = ddraw4(DDSCL_EXCLUSIVE | DDSCL_FULLSCREEN)
    assert dd4.SetDisplayMode(16, 8, 32, 0, 0) == DD_OK
    ddsd = desc(DDSCAPS_PRIMARYSURFACE | DDSCAPS_FLIP | DDSCAPS_COMPLEX | DDSCAPS_3DDEVICE)
    ddsd.dwFlags |= DDSD_BACKBUFFERCOUNT
    ddsd.dwBackBufferCount = 1
    hr, front = dd4.CreateSurface(ddsd, None)
    assert hr == DD_OK
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_BACKBUFFER
    return front, front.GetAttachedSurface(caps)[1]


def _fill(surface, colour):
    fx = DDBLTFX()
    fx.dwSize = sizeof(fx)
    fx.dwFillColor = colour
    assert surface.Blt(None, None, None, DDBLT_COLORFILL, fx) == DD_OK


def test_flip_shows_the_back_buffer():
    front, back = _chain()
    _fill(back, 0x0000FF00)
    assert front.Flip(None, DDFLIP_WAIT) == DD_OK
    _fill(back, 0x000000FF)
    assert front.Flip(None, DDFLIP_WAIT) == DD_OK
    frames = present.captured()
    assert len(frames) == 2
    assert (frames[0][..., :3] == (0, 255, 0)).all()
    assert (frames[1][..., :3] == (0, 0, 255)).all()


def test_only_the_front_of_a_chain_flips():
    front, back = _chain()
    assert back.Flip(None, 0) == DDERR_NOTFLIPPABLE
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert back.Lock(None, ddsd, 0, None) == DD_OK
    assert front.Flip(None, 0) == DDERR_SURFACEBUSY
    back.Unlock(None)
    assert front.Flip(None, 0) == DD_OK
    assert len(present.captured()) == 1
    assert np.asarray(present.last_presented()).shape == (8, 16, 4)
