"""IDirectDrawSurface4::Lock: the real packed memory of a surface."""
import numpy as np
import pytest

from d3dhelpers import Setup, locked_words
from surfhelp import RGB565, ddraw4, render_target, rgb_pf, zbuffer
from d3demu import *  # noqa: F401,F403


def _lock(s, rect=None, flags=DDLOCK_WAIT):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert s.Lock(rect, ddsd, flags, None) == DD_OK
    return ddsd


def test_d24s8_is_one_little_endian_word_with_stencil_on_top():
    s = Setup(8, 4)
    s.clear(z=0.25, stencil=0x5A)
    ddsd = _lock(s.z)
    assert ddsd.lPitch == 32 and ddsd.dwWidth == 8
    mem = ddsd.lpSurface
    assert mem.dtype == np.uint8 and mem.size == 32 * 4
    # Depth 0.25 of 0xFFFFFF, rounded to nearest: 0x400000.
    assert bytes(mem[:4]) == (0x5A << 24 | 0x400000).to_bytes(4, "little")
    assert s.z.Unlock(None) == DD_OK


def test_writes_through_the_lock_are_the_buffer():
    """A stencil pattern written into the locked words is what the stencil test reads."""
    s = Setup(16, 8)
    s.clear(z=1.0, stencil=0)
    ddsd = _lock(s.z)
    words = ddsd.lpSurface.view(np.uint32).reshape(8, ddsd.lPitch // 4)
    words[:, 8:] |= np.uint32(1 << 24)          # stencil 1 on the right half
    assert s.z.Unlock(None) == DD_OK
    s.state(STENCILENABLE=1, STENCILFUNC=D3DCMP_EQUAL, STENCILREF=1, CULLMODE=D3DCULL_NONE)
    s.draw_tl(D3DPT_TRIANGLESTRIP, [(0, 0), (16, 0), (0, 8), (16, 8)])
    col = s.color()
    assert (col[:, 8:] == 0xFFFFFF).all() and (col[:, :8] == 0).all()


def test_a_rect_lock_points_at_its_first_pixel():
    s = Setup(8, 4)
    s.clear(z=0.0, stencil=0)
    ddsd = _lock(s.z, RECT(2, 1, 5, 3))
    mem = ddsd.lpSurface
    mem[:4] = np.frombuffer((7 << 24).to_bytes(4, "little"), np.uint8)
    s.z.Unlock(None)
    assert s.stencil()[1, 2] == 7 and s.stencil().sum() == 7


@pytest.mark.parametrize("bits", [32, 16])
def test_colour_surfaces_lock_in_their_pixel_format(bits):
    s = Setup(8, 4, bits=bits)
    s.clear(flags=D3DCLEAR_TARGET, color=0x00FF8000)
    ddsd = _lock(s.target)
    assert ddsd.lPitch == 8 * bits // 8
    words = locked_words(ddsd, np.uint32 if bits == 32 else np.uint16)
    assert (words == (0x00FF8000 if bits == 32 else 0xFC00)).all()
    # Written back on Unlock: a 565 word 0x001F is pure blue.
    words16 = ddsd.lpSurface.view(np.uint32 if bits == 32 else np.uint16)
    words16[0] = 0x0000FF if bits == 32 else 0x001F
    assert s.target.Unlock(None) == DD_OK
    col = s.color()
    assert col[0, 0] == (0x0000FF if bits == 32 else 0x001F)
    assert col[0, 1] == (0xFF8000 if bits == 32 else 0xFC00)


def test_read_only_lock_writes_nothing_back():
    dd4 = ddraw4()
    t = render_target(dd4, pf=rgb_pf(*RGB565))
    ddsd = _lock(t, flags=DDLOCK_WAIT | DDLOCK_READONLY)
    ddsd.lpSurface[:] = 0xFF
    assert t.Unlock(None) == DD_OK
    ddsd = _lock(t)
    assert not ddsd.lpSurface.any()
    t.Unlock(None)


def test_bad_arguments():
    dd4 = ddraw4()
    z = zbuffer(dd4)
    assert z.Lock(None, None, 0, None) == DDERR_INVALIDPARAMS
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = 4
    assert z.Lock(None, ddsd, 0, None) == DDERR_INVALIDPARAMS
    ddsd.dwSize = sizeof(ddsd)
    assert z.Lock(RECT(3, 0, 2, 1), ddsd, 0, None) == DDERR_INVALIDPARAMS
    assert z.Lock(RECT(-1, 0, 2, 1), ddsd, 0, None) == DDERR_INVALIDPARAMS
    # An empty rect is accepted (Wine).
    assert z.Lock(RECT(2, 1, 2, 1), ddsd, 0, None) == DD_OK
    assert z.Unlock(None) == DD_OK
