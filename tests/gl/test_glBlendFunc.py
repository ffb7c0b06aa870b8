"""glBlendFunc: C = S * sfactor + D * dfactor, clamped, per channel (GL 1.5, 4.1.8).

Factors accepted follow GL 1.4 (the top of the 1.x line this project emulates):
  sfactor: ZERO ONE SRC_COLOR* ONE_MINUS_SRC_COLOR* DST_COLOR ONE_MINUS_DST_COLOR SRC_ALPHA
           ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_DST_ALPHA SRC_ALPHA_SATURATE
  dfactor: ZERO ONE SRC_COLOR ONE_MINUS_SRC_COLOR DST_COLOR* ONE_MINUS_DST_COLOR* SRC_ALPHA
           ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_DST_ALPHA
(* new in GL 1.4 via NV_blend_square; GL 1.1 gave INVALID_ENUM). Mesa 22 (GL 4.5 compat)
accepts the same, and also SRC_ALPHA_SATURATE as dfactor, which GL 1.x does not list:
there the spec wins and we expect INVALID_ENUM (see test_saturate_as_dfactor_invalid).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, enum, error_of, full_quad, load_rgba, new_ctx, pixel_space, read_rgba

SRC_FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
               "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
               "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE"]
DST_FACTORS = SRC_FACTORS[:-1]

# (source, destination) colours in 8-bit steps; the second pair has dst alpha > 1 - src alpha
COLOURS = [((200, 100, 50, 150), (60, 120, 240, 90)),
           ((255, 17, 128, 40), (34, 255, 0, 230))]


def _factor(name, S, D):
    one = np.ones(4)
    return {
        "GL_ZERO": np.zeros(4), "GL_ONE": one,
        "GL_SRC_COLOR": S, "GL_ONE_MINUS_SRC_COLOR": one - S,
        "GL_DST_COLOR": D, "GL_ONE_MINUS_DST_COLOR": one - D,
        "GL_SRC_ALPHA": one * S[3], "GL_ONE_MINUS_SRC_ALPHA": one * (1 - S[3]),
        "GL_DST_ALPHA": one * D[3], "GL_ONE_MINUS_DST_ALPHA": one * (1 - D[3]),
        "GL_SRC_ALPHA_SATURATE": np.array([min(S[3], 1 - D[3])] * 3 + [1.0]),
    }[name]


def blend_model(sf, df, src, dst):
    S, D = np.array(src) / 255.0, np.array(dst) / 255.0
    return np.clip(S * _factor(sf, S, D) + D * _factor(df, S, D), 0.0, 1.0) * 255.0


@pytest.mark.parametrize("sf", SRC_FACTORS)
def test_every_factor_pair(sf):
    new_ctx(4, 2)
    pixel_space()
    failures = []
    for df in DST_FACTORS:
        for src, dst in COLOURS:
            glDisable(GL_BLEND)
            load_rgba(np.full((2, 4, 4), dst))
            glEnable(GL_BLEND)
            glBlendFunc(enum(sf), enum(df))
            glColor4ub(*src)
            full_quad()
            got = read_rgba()
            want = blend_model(sf, df, src, dst)
            # one 8-bit step for the implementation's rounding (Mesa's llvmpipe uses fixed point)
            if not (np.abs(got - want) <= 1.0).all():
                failures.append(f"({sf}, {df}) src {src} dst {dst}: got {got[0, 0]}, want {np.round(want, 2)}")
    assert not failures, "\n".join(failures)


def test_defaults_and_queries(ctx):
    assert not glIsEnabled(GL_BLEND)
    assert int(glGetIntegerv(GL_BLEND_SRC)) == GL_ONE
    assert int(glGetIntegerv(GL_BLEND_DST)) == GL_ZERO
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    assert int(glGetIntegerv(GL_BLEND_SRC)) == GL_SRC_ALPHA
    assert int(glGetIntegerv(GL_BLEND_DST)) == GL_ONE_MINUS_SRC_ALPHA


def test_disabled_blend_writes_source():
    new_ctx(4, 2)
    pixel_space()
    load_rgba(np.full((2, 4, 4), (60, 120, 240, 90)))
    glBlendFunc(GL_ZERO, GL_ONE)
    glColor4ub(200, 100, 50, 150)
    full_quad()
    assert (read_rgba() == (200, 100, 50, 150)).all()


def test_additive_blend_clamps():
    new_ctx(4, 2)
    pixel_space()
    load_rgba(np.full((2, 4, 4), (200, 200, 10, 255)))
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor4ub(100, 55, 10, 255)
    full_quad()
    assert (read_rgba() == (255, 255, 20, 255)).all()


@pytest.mark.parametrize("sf, df", [(0x0201, 0), (1, 0x0201), (0x1234, 1), (1, 0x0309), (0x0309, 0), (0x0200, 1)])
def test_bad_factor_invalid_enum_no_effect(ctx, sf, df):
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_SRC_COLOR)
    assert_raises_gl(GL_INVALID_ENUM, glBlendFunc, sf, df)
    assert error_of(glBlendFunc, sf, df) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_BLEND_SRC)) == GL_DST_ALPHA
    assert int(glGetIntegerv(GL_BLEND_DST)) == GL_ONE_MINUS_SRC_COLOR


def test_saturate_as_dfactor_invalid(ctx):
    """GL 1.0-2.1 list SRC_ALPHA_SATURATE for sfactor only (GL 1.5 Table 4.2). Mesa 22 in its GL 4.5
    compatibility profile accepts it as dfactor; the GL 1.x spec wins here."""
    glBlendFunc(GL_ONE, GL_ZERO)
    assert error_of(glBlendFunc, GL_ONE, GL_SRC_ALPHA_SATURATE) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_BLEND_DST)) == GL_ZERO


def test_gl14_square_factors_accepted(ctx):
    """GL 1.4 (NV_blend_square) allows SRC_COLOR as sfactor and DST_COLOR as dfactor; so does Mesa."""
    assert error_of(glBlendFunc, GL_SRC_COLOR, GL_DST_COLOR) == GL_NO_ERROR
    assert int(glGetIntegerv(GL_BLEND_SRC)) == GL_SRC_COLOR
    assert int(glGetIntegerv(GL_BLEND_DST)) == GL_DST_COLOR


def test_factor_enum_values():
    assert (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
            GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE) == \
        tuple(range(0x0300, 0x0309))
