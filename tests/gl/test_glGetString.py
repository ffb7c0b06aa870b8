"""glGetString: GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS as bytes (PyOpenGL's convention);
any other name is INVALID_ENUM (GL 1.5, 6.1.11).

GL_VERSION must begin "major.minor" (optionally ".release") followed by a space or the end,
and this project emulates the 1.x line. What the implementation accepts must agree with what
it advertises: GL 1.4 behaviour (INCR_WRAP, blend-square factors) needs version >= 1.4 or the
extension that brings it.
"""
import re

import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of


@pytest.mark.parametrize("name", ["GL_VENDOR", "GL_RENDERER", "GL_VERSION", "GL_EXTENSIONS"])
def test_returns_bytes(ctx, name):
    s = glGetString(getattr(glemu, name))
    assert isinstance(s, bytes)
    if name != "GL_EXTENSIONS":
        assert len(s) > 0


def test_version_format_and_major(ctx):
    v = glGetString(GL_VERSION)
    m = re.match(rb"^(\d+)\.(\d+)(\.\d+)?( .*)?$", v)
    assert m, v
    assert int(m.group(1)) == 1


def test_extensions_are_space_separated_gl_names(ctx):
    ext = glGetString(GL_EXTENSIONS).split()
    assert all(re.match(rb"^GL_[A-Za-z0-9]+_\w+$", e) for e in ext), ext
    assert len(set(ext)) == len(ext)


def _version(ctx):
    m = re.match(rb"^(\d+)\.(\d+)", glGetString(GL_VERSION))
    return int(m.group(1)), int(m.group(2))


def test_stencil_wrap_is_advertised(ctx):
    """glStencilOp accepts GL_INCR_WRAP, so GL >= 1.4 or GL_EXT_stencil_wrap must be reported."""
    assert error_of(glStencilOp, GL_KEEP, GL_KEEP, GL_INCR_WRAP) == GL_NO_ERROR
    assert _version(ctx) >= (1, 4) or b"GL_EXT_stencil_wrap" in glGetString(GL_EXTENSIONS).split()


def test_blend_square_is_advertised(ctx):
    """glBlendFunc accepts GL_SRC_COLOR as sfactor (GL 1.4 / NV_blend_square), so that must be reported."""
    if error_of(glBlendFunc, GL_SRC_COLOR, GL_ZERO) != GL_NO_ERROR:
        pytest.skip("blend-square factors not accepted")
    assert _version(ctx) >= (1, 4) or b"GL_NV_blend_square" in glGetString(GL_EXTENSIONS).split()


@pytest.mark.parametrize("bad", [0x1F04, 0x1EFF, 0x0000, 0x8B8C])     # 0x8B8C: GL 2.0's SHADING_LANGUAGE_VERSION
def test_bad_name_invalid_enum(ctx, bad):
    assert_raises_gl(GL_INVALID_ENUM, glGetString, bad)
    with c_errors():
        assert glGetString(bad) is None
        assert glGetError() == GL_INVALID_ENUM


def test_enum_values():
    assert (GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS) == (0x1F00, 0x1F01, 0x1F02, 0x1F03)
