"""d3demu.set_profile / get_profile: the precision profile (core/profiles.py) of every
device that has not chosen one, or of one device; DX6 itself has no such call."""
import numpy as np
import pytest

import d3demu
from core import profiles
from d3demu import profile as profile_module
from d3demu import D3DPT_TRIANGLESTRIP, D3DCMP_ALWAYS, D3DSTENCILOP_INCR, D3D_OK

from d3dhelpers import Setup


@pytest.fixture(autouse=True)
def _default_profile(monkeypatch):
    monkeypatch.delenv(profiles.ENV, raising=False)
    profile_module._default = None
    yield
    profile_module._default = None


def test_default_and_per_device():
    a, b = Setup(), Setup()
    assert d3demu.get_profile() == "exact" and d3demu.get_profile(a.dev) == "exact"
    d3demu.set_profile("fast", a.dev)
    assert d3demu.get_profile(a.dev) == "fast" and d3demu.get_profile(b.dev) == "exact"
    d3demu.set_profile("fast")
    d3demu.set_profile("exact", a.dev)
    assert d3demu.get_profile(b.dev) == "fast" and d3demu.get_profile(a.dev) == "exact"


def test_environment_default(monkeypatch):
    monkeypatch.setenv(profiles.ENV, "fast")
    assert d3demu.get_profile(Setup().dev) == "fast"


@pytest.mark.parametrize("bad", ["slow", "", None])
def test_an_unknown_name_raises_and_changes_nothing(bad):
    s = Setup()
    d3demu.set_profile("fast", s.dev)
    with pytest.raises(ValueError):
        d3demu.set_profile(bad, s.dev)
    with pytest.raises(ValueError):
        d3demu.set_profile(bad)
    assert d3demu.get_profile(s.dev) == "fast" and d3demu.get_profile() == "exact"


def _sloped(s):
    s.clear()
    s.state(ZENABLE=1, ZFUNC=D3DCMP_ALWAYS, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    w, h = s.width, s.height
    assert s.draw_tl(D3DPT_TRIANGLESTRIP, [(0, 0, 0.05), (w, 0, 0.85), (0, h, 0.05), (w, h, 0.85)]) == D3D_OK
    return s.depth().astype(np.int64), s.stencil()


def test_the_profile_reaches_the_raster():
    s = Setup()
    exact, s_exact = _sloped(s)
    d3demu.set_profile("fast", s.dev)
    fast, s_fast = _sloped(s)
    assert (s_exact == 1).all() and (s_fast == 1).all()
    assert np.abs(fast - exact).max() == 1
    # D3D: pixel centres on integers; sz arrives as a C float.
    z0, z1 = float(np.float32(0.05)), float(np.float32(0.85))
    z = z0 + (z1 - z0) * np.arange(s.width) / s.width
    assert np.abs(fast[0] - z * 0xFFFFFF).max() <= 0.5 + 1e-6
