"""IDirectDrawSurface4::Unlock."""
from surfhelp import ddraw4, zbuffer
from d3demu import *  # noqa: F401,F403


def test_unlock_pairs_with_lock():
    z = zbuffer(ddraw4())
    assert z.Unlock(None) == DDERR_NOTLOCKED
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert z.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    assert z.Unlock(None) == DD_OK
    assert z.Unlock(None) == DDERR_NOTLOCKED
    # Locked again after an unlock.
    assert z.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    assert z.Unlock(None) == DD_OK
