import os

# PyOpenGL binds its platform library once per process, at first import.
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
# GLUT programs run headless in tests even on a desktop with a display (the real-window
# tests in tests/glut start their own Xvfb and ask for a window explicitly).
os.environ["GLEMU_HEADLESS"] = "1"

import pytest

import glemu
from glemu import context as _context
from contexts import make_ctx  # noqa: F401  (re-exported for tests that import it from here)


@pytest.fixture
def ctx():
    """A current 64x48 glemu context with RGBA8, 24-bit depth and 8-bit stencil (D24S8)."""
    c = _context.create_context(64, 48, alpha_bits=8, depth_bits=24, stencil_bits=8)
    _context.make_current(c)
    glemu.set_raise_errors(True)
    yield c
    _context.make_current(None)
    glemu.set_raise_errors(True)
