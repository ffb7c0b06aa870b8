"""Fixtures of the numerical-extremes suite (tests/extremes).

Every test here runs once per precision profile (core/profiles.py) through the `profile`
fixture, and with numpy's RuntimeWarnings turned into errors: a warning about an invalid
value that reaches a user's program is a failure, not noise.
"""
import os
import sys
import warnings

import pytest

_HERE = os.path.dirname(os.path.abspath(__file__))
# The Mesa oracle lives in tests/ (on the path through tests/conftest.py); the D3D set-up
# helpers in tests/d3d, the Mesa tests' scene helpers in tests/mesa.
for _sub in ("..", os.path.join("..", "d3d"), os.path.join("..", "mesa")):
    _p = os.path.normpath(os.path.join(_HERE, _sub))
    if _p not in sys.path:
        sys.path.append(_p)

import d3demu  # noqa: E402
import glemu  # noqa: E402
from core import profiles  # noqa: E402
from d3demu import profile as _d3d_profile  # noqa: E402
from glemu import context as _context  # noqa: E402


@pytest.fixture(params=sorted(profiles.CODES))
def profile(request):
    """The precision profile of the test: every context and device the test creates gets it
    (glemu.set_profile with no current context names the profile of contexts created next;
    d3demu.set_profile without a device, the default of devices). xhelp.gl_context also sets
    it on the context and checks glemu.get_profile."""
    name = request.param
    _context.make_current(None)
    glemu.set_profile(name)
    d3demu.set_profile(name)
    assert glemu.get_profile() == name and d3demu.get_profile() == name
    yield name
    _context.make_current(None)
    _context._next_profile = None      # back to the process default for the rest of the suite
    _d3d_profile._default = None
    glemu.set_raise_errors(True)


@pytest.fixture(autouse=True)
def _runtime_warnings_are_errors():
    """numpy's floating-point warnings (RuntimeWarning) fail the test that causes them."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        yield
