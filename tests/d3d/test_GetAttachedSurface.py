"""IDirectDrawSurface4::GetAttachedSurface: caps matched as a subset."""
from surfhelp import ddraw4, render_target, zbuffer
from d3demu import *  # noqa: F401,F403


def test_found_by_caps_subset_and_not_found():
    dd4 = ddraw4()
    t, z = render_target(dd4), zbuffer(dd4)
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    assert t.GetAttachedSurface(caps) == (DDERR_NOTFOUND, None)
    t.AddAttachedSurface(z)
    caps.dwCaps = DDSCAPS_ZBUFFER | DDSCAPS_VIDEOMEMORY
    assert t.GetAttachedSurface(caps) == (DD_OK, z)
    caps.dwCaps = DDSCAPS_ZBUFFER | DDSCAPS_SYSTEMMEMORY
    assert t.GetAttachedSurface(caps) == (DDERR_NOTFOUND, None)
    assert t.GetAttachedSurface(None) == (DDERR_INVALIDPARAMS, None)
