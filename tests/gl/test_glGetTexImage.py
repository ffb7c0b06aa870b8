"""glGetTexImage, glPrioritizeTextures, glAreTexturesResident (GL 1.1 6.1.4, 3.8.11)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx

RGBA = (np.arange(4 * 2 * 4).reshape(2, 4, 4) * 7 % 256).astype(np.uint8)   # 4 wide, 2 high


def test_rgba_round_trip_in_pyopengl_shape():
    new_ctx(4, 4)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, RGBA)
    got = glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE)
    assert got.shape == (4, 2, 4)                      # (width, height, components)
    assert (got.reshape(2, 4, 4) == RGBA).all()         # rows in memory order


def test_missing_level_and_errors():
    new_ctx(4, 4)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    assert glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE) is None
    assert_raises_gl(GL_INVALID_ENUM, glGetTexImage, GL_TEXTURE_BINDING_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE)
    assert_raises_gl(GL_INVALID_ENUM, glGetTexImage, GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert_raises_gl(GL_INVALID_VALUE, glGetTexImage, GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE)


def test_priorities_clamp_and_residence():
    new_ctx(4, 4)
    a, b = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, a)
    glBindTexture(GL_TEXTURE_2D, b)
    glPrioritizeTextures([a, b], [2.0, -1.0])
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == pytest.approx(0.0)
    glBindTexture(GL_TEXTURE_2D, a)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == pytest.approx(1.0)
    assert list(glAreTexturesResident([a, b])) == [1, 1]
    assert_raises_gl(GL_INVALID_VALUE, glAreTexturesResident, [a, 0])
