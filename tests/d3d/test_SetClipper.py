"""IDirectDrawSurface4::SetClipper / GetClipper: a windowed program's clipper on the
primary surface (there is no window to clip to; the surface keeps a reference)."""
from surfhelp import desc, ddraw4
from d3demu import *  # noqa: F401,F403


def test_clipper_set_on_the_primary_and_read_back():
    dd4 = ddraw4()
    hr, primary = dd4.CreateSurface(desc(DDSCAPS_PRIMARYSURFACE), None)
    assert hr == DD_OK
    assert primary.GetClipper() == (DDERR_NOCLIPPERATTACHED, None)
    hr, clipper = dd4.CreateClipper(0, None)
    assert hr == DD_OK
    assert clipper.SetHWnd(0, None) == DD_OK
    assert primary.SetClipper(clipper) == DD_OK
    assert clipper.Release() == 1          # the surface holds the other reference
    assert primary.GetClipper() == (DD_OK, clipper)
    assert primary.SetClipper(None) == DD_OK
    assert primary.GetClipper() == (DDERR_NOCLIPPERATTACHED, None)
