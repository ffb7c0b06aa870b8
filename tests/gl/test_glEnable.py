"""glEnable / glDisable / glIsEnabled: every GL 1.x capability, defaults, and bad caps.

Spec (GL 1.5, the state tables of chapter 6): all capabilities start disabled except GL_DITHER
(and GL 1.3's GL_MULTISAMPLE). An unknown cap is INVALID_ENUM for all three calls;
glIsEnabled then returns GL_FALSE. A capability is also readable through glGet*.
"""
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of

# GL 1.0/1.1 capabilities (gl.h values), then GL 1.2 / 1.3 ones; initial value.
CAPS = [
    ("GL_ALPHA_TEST", 0x0BC0, False), ("GL_AUTO_NORMAL", 0x0D80, False), ("GL_BLEND", 0x0BE2, False),
    ("GL_CLIP_PLANE0", 0x3000, False), ("GL_CLIP_PLANE5", 0x3005, False),
    ("GL_COLOR_LOGIC_OP", 0x0BF2, False), ("GL_COLOR_MATERIAL", 0x0B57, False),
    ("GL_CULL_FACE", 0x0B44, False), ("GL_DEPTH_TEST", 0x0B71, False), ("GL_DITHER", 0x0BD0, True),
    ("GL_FOG", 0x0B60, False), ("GL_INDEX_LOGIC_OP", 0x0BF1, False),
    ("GL_LIGHT0", 0x4000, False), ("GL_LIGHT7", 0x4007, False), ("GL_LIGHTING", 0x0B50, False),
    ("GL_LINE_SMOOTH", 0x0B20, False), ("GL_LINE_STIPPLE", 0x0B24, False),
    ("GL_MAP1_VERTEX_3", 0x0D97, False), ("GL_MAP2_VERTEX_3", 0x0DB7, False),
    ("GL_NORMALIZE", 0x0BA1, False), ("GL_POINT_SMOOTH", 0x0B10, False),
    ("GL_POLYGON_OFFSET_FILL", 0x8037, False), ("GL_POLYGON_OFFSET_LINE", 0x2A02, False),
    ("GL_POLYGON_OFFSET_POINT", 0x2A01, False), ("GL_POLYGON_SMOOTH", 0x0B41, False),
    ("GL_POLYGON_STIPPLE", 0x0B42, False), ("GL_SCISSOR_TEST", 0x0C11, False),
    ("GL_STENCIL_TEST", 0x0B90, False), ("GL_TEXTURE_1D", 0x0DE0, False), ("GL_TEXTURE_2D", 0x0DE1, False),
    ("GL_TEXTURE_GEN_S", 0x0C60, False), ("GL_TEXTURE_GEN_T", 0x0C61, False),
    ("GL_TEXTURE_GEN_R", 0x0C62, False), ("GL_TEXTURE_GEN_Q", 0x0C63, False),
    ("GL_RESCALE_NORMAL", 0x803A, False), ("GL_MULTISAMPLE", 0x809D, True),
]


@pytest.mark.parametrize("name, value, initial", CAPS, ids=[c[0] for c in CAPS])
def test_capability(ctx, name, value, initial):
    assert getattr(glemu, name) == value, f"{name} has the wrong enum value"
    assert bool(glIsEnabled(value)) is initial
    assert bool(glGetBooleanv(value)) is initial
    glEnable(value)
    assert bool(glIsEnabled(value)) is True
    assert bool(glGetBooleanv(value)) is True
    assert int(glGetIntegerv(value)) == 1
    glEnable(value)                       # enabling twice is harmless
    glDisable(value)
    assert bool(glIsEnabled(value)) is False
    assert float(glGetFloatv(value)) == 0.0


def test_caps_are_independent(ctx):
    glEnable(GL_STENCIL_TEST)
    assert not glIsEnabled(GL_DEPTH_TEST)
    glEnable(GL_DEPTH_TEST)
    glDisable(GL_STENCIL_TEST)
    assert glIsEnabled(GL_DEPTH_TEST) and not glIsEnabled(GL_STENCIL_TEST)


BAD_CAPS = [0x1234, 0x0404, 0x0201, 0x0B91, 0x0000, 0x3006 + 0x100]   # junk, GL_FRONT, GL_LESS, STENCIL_CLEAR_VALUE


@pytest.mark.parametrize("bad", BAD_CAPS, ids=hex)
def test_bad_cap_invalid_enum(ctx, bad):
    assert_raises_gl(GL_INVALID_ENUM, glEnable, bad)
    assert_raises_gl(GL_INVALID_ENUM, glDisable, bad)
    assert_raises_gl(GL_INVALID_ENUM, glIsEnabled, bad)
    assert error_of(glEnable, bad) == GL_INVALID_ENUM
    assert error_of(glDisable, bad) == GL_INVALID_ENUM
    with c_errors():
        assert not glIsEnabled(bad)
        assert glGetError() == GL_INVALID_ENUM


def test_bad_cap_leaves_state_alone(ctx):
    glEnable(GL_BLEND)
    assert error_of(glDisable, 0x1234) == GL_INVALID_ENUM
    assert glIsEnabled(GL_BLEND)
