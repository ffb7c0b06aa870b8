"""IDirectDrawSurface4::AddAttachedSurface: a Z buffer onto a render target, with Wine's rules."""
from surfhelp import ddraw4, render_target, surface, zbuffer
from d3demu import *  # noqa: F401,F403


def test_z_buffer_attaches_to_a_3d_target():
    dd4 = ddraw4()
    t, z = render_target(dd4), zbuffer(dd4)
    assert t.AddAttachedSurface(z) == DD_OK
    caps = DDSCAPS2()
    caps.dwCaps = DDSCAPS_ZBUFFER
    assert t.GetAttachedSurface(caps) == (DD_OK, z)


def test_twice_is_already_attached_and_to_itself_cannot():
    dd4 = ddraw4()
    t, z = render_target(dd4), zbuffer(dd4)
    assert t.AddAttachedSurface(z) == DD_OK
    assert t.AddAttachedSurface(z) == DDERR_SURFACEALREADYATTACHED
    assert z.AddAttachedSurface(z) == DDERR_CANNOTATTACHSURFACE
    assert t.AddAttachedSurface(t) == DDERR_CANNOTATTACHSURFACE


def test_one_z_buffer_goes_to_one_target():
    dd4 = ddraw4()
    t1, t2, z = render_target(dd4), render_target(dd4), zbuffer(dd4)
    assert t1.AddAttachedSurface(z) == DD_OK
    assert t2.AddAttachedSurface(z) == DDERR_SURFACEALREADYATTACHED


def test_rules_of_what_attaches_where():
    dd4 = ddraw4()
    plain = surface(dd4, DDSCAPS_OFFSCREENPLAIN)
    tex = surface(dd4, DDSCAPS_TEXTURE)
    # A Z buffer needs a target that can render; a texture attaches to nothing here.
    assert plain.AddAttachedSurface(zbuffer(dd4)) == DDERR_CANNOTATTACHSURFACE
    assert render_target(dd4).AddAttachedSurface(tex) == DDERR_CANNOTATTACHSURFACE
    # A Z buffer of another size, or a second one, cannot be attached.
    t = render_target(dd4)
    assert t.AddAttachedSurface(zbuffer(dd4, 16, 4)) == DDERR_CANNOTATTACHSURFACE
    assert t.AddAttachedSurface(zbuffer(dd4)) == DD_OK
    assert t.AddAttachedSurface(zbuffer(dd4)) == DDERR_CANNOTATTACHSURFACE
    assert t.AddAttachedSurface(None) == DDERR_INVALIDPARAMS
