"""IDirectDrawSurface4::DeleteAttachedSurface."""
from surfhelp import ddraw4, render_target, zbuffer
from d3demu import *  # noqa: F401,F403


def test_detach_then_attach_again():
    dd4 = ddraw4()
    t, z = render_target(dd4), zbuffer(dd4)
    assert t.AddAttachedSurface(z) == DD_OK
    assert t.DeleteAttachedSurface(0, z) == DD_OK
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    assert t.GetAttachedSurface(caps) == (DDERR_NOTFOUND, None)
    assert t.DeleteAttachedSurface(0, z) == DDERR_CANNOTDETACHSURFACE
    assert render_target(dd4).AddAttachedSurface(z) == DD_OK


def test_flags_must_be_zero():
    dd4 = ddraw4()
    t, z = render_target(dd4), zbuffer(dd4)
    t.AddAttachedSurface(z)
    assert t.DeleteAttachedSurface(1, z) == DDERR_INVALIDPARAMS
    assert t.DeleteAttachedSurface(0, z) == DD_OK
