"""glTexEnv*: GL_TEXTURE_ENV_MODE (MODULATE, DECAL, REPLACE, BLEND) and GL_TEXTURE_ENV_COLOR,
GL 1.1 tables 3.18/3.19, on an RGBA texel over a known fragment colour."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba

CF = np.array([0.8, 0.4, 0.2, 0.6])     # fragment colour
CT = np.array([0.2, 0.6, 1.0, 0.4])     # texel (RGBA)
CC = np.array([0.0, 1.0, 0.5, 0.25])    # environment colour


def _draw(mode, internal=GL_RGBA):
    new_ctx(1, 1)
    texel = np.rint(CT * 255).astype(np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, CC)
    glEnable(GL_TEXTURE_2D)
    pixel_space()
    glColor4f(*CF)
    glRectf(0, 0, 1, 1)
    return read_rgba()[0, 0].astype(int)


@pytest.mark.parametrize("mode,rgb,alpha", [
    (GL_MODULATE, CF[:3] * CT[:3], CF[3] * CT[3]),
    (GL_DECAL, CF[:3] * (1 - CT[3]) + CT[:3] * CT[3], CF[3]),
    (GL_REPLACE, CT[:3], CT[3]),
    (GL_BLEND, CF[:3] * (1 - CT[:3]) + CC[:3] * CT[:3], CF[3] * CT[3]),
])
def test_rgba_texture(mode, rgb, alpha):
    got = _draw(mode)
    want = np.rint(np.append(rgb, alpha) * 255)
    assert np.abs(got - want).max() <= 1, (got, want)


def test_rgb_texture_decal_and_modulate_keep_fragment_alpha():
    assert _draw(GL_DECAL, GL_RGB)[3] == round(CF[3] * 255)
    assert _draw(GL_MODULATE, GL_RGB)[3] == round(CF[3] * 255)


def test_queries_and_errors():
    new_ctx(1, 1)
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_MODULATE
    assert np.allclose(glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR), 0)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    assert glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) == GL_DECAL
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (2.0, -1.0, 0.5, 1.0))
    assert np.allclose(glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR), (1.0, 0.0, 0.5, 1.0))
    assert_raises_gl(GL_INVALID_ENUM, glTexEnvi, GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR)
    assert_raises_gl(GL_INVALID_ENUM, glTexEnvi, GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_DECAL)
