"""glemu.set_profile / get_profile and STENCILEMU_PROFILE: choosing a precision profile
(core/profiles.py) per context, and what the choice changes in the buffers."""
import numpy as np
import pytest

import glemu
from core import profiles
from glemu import context
from glemu import *  # noqa: F401,F403

from glhelpers import pixel_space

W, H = 64, 16


@pytest.fixture(autouse=True)
def _no_context_profile(monkeypatch):
    monkeypatch.delenv(profiles.ENV, raising=False)
    context.make_current(None)
    context._next_profile = None
    yield
    context.make_current(None)
    context._next_profile = None


def _ctx():
    c = context.create_context(W, H, depth_bits=24, stencil_bits=8)
    context.make_current(c)
    return c


def test_exact_is_the_default():
    assert glemu.get_profile() == "exact"
    _ctx()
    assert glemu.get_profile() == "exact"


def test_environment_names_the_process_default(monkeypatch):
    monkeypatch.setenv(profiles.ENV, "Fast")
    assert glemu.get_profile() == "fast"
    _ctx()
    assert glemu.get_profile() == "fast"


def test_an_unknown_environment_value_says_so_once_and_means_exact(monkeypatch, capsys):
    monkeypatch.setenv(profiles.ENV, "turbo-unknown")
    profiles._warned.discard("turbo-unknown")
    _ctx()
    _ctx()
    assert glemu.get_profile() == "exact"
    err = capsys.readouterr().err
    assert err.count("turbo-unknown") == 1 and "exact" in err


def test_set_profile_is_per_context():
    a = _ctx()
    glemu.set_profile("fast")
    b = _ctx()
    assert glemu.get_profile() == "exact"
    context.make_current(a)
    assert glemu.get_profile() == "fast"
    context.make_current(b)
    glemu.set_profile("exact")
    context.make_current(a)
    assert glemu.get_profile() == "fast"


def test_set_profile_before_any_context_names_the_next_contexts():
    glemu.set_profile("fast")
    assert glemu.get_profile() == "fast"
    _ctx()
    assert glemu.get_profile() == "fast"


@pytest.mark.parametrize("bad", ["", "FASTER", None, 1])
def test_an_unknown_name_raises_and_changes_nothing(bad):
    _ctx()
    glemu.set_profile("fast")
    with pytest.raises(ValueError):
        glemu.set_profile(bad)
    assert glemu.get_profile() == "fast"


def _sloped_depths():
    """A window-wide quad whose depth climbs steeply across x, drawn with stencil INCR;
    (depth units, stencil) per pixel."""
    c = context.current()
    pixel_space()
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glBegin(GL_QUADS)
    glVertex3f(0, 0, 0.9)
    glVertex3f(W, 0, -0.7)
    glVertex3f(W, H, -0.7)
    glVertex3f(0, H, 0.9)
    glEnd()
    glFinish()
    words = c.fb.depth_stencil.astype(np.int64)
    return words & 0xFFFFFF, words >> 24


def test_the_profile_reaches_the_raster_and_switches_back():
    """Fast steps depth in fixed point: within one unit of exact, not identical to it on a
    steep plane; stencil identical; and switching back gives exact's depths again."""
    _ctx()
    exact, s_exact = _sloped_depths()
    glemu.set_profile("fast")
    fast, s_fast = _sloped_depths()
    glemu.set_profile("exact")
    again, _ = _sloped_depths()
    assert (s_exact == 1).all() and (s_fast == 1).all()
    assert np.abs(fast - exact).max() == 1
    assert (again == exact).all()
    # Depth along x is linear: fast gives each pixel the unit nearest the plane.
    z = 0.5 + 0.5 * (0.9 + (-0.7 - 0.9) * (np.arange(W) + 0.5) / W)
    assert np.abs(fast[0] - z * 0xFFFFFF).max() <= 0.5 + 1e-6
