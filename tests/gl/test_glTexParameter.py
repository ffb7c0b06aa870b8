"""glTexParameter*: filters and wraps (GL 1.1 3.8.5-3.8.7), initial values, queries, errors."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba


def test_initial_values_and_queries():
    new_ctx(2, 2)
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST_MIPMAP_LINEAR
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER) == GL_LINEAR
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_REPEAT
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == GL_REPEAT
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, [GL_CLAMP_TO_EDGE])
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0.25, 2.0, -1.0, 0.5))
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_CLAMP
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T) == GL_CLAMP_TO_EDGE
    assert np.allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), (0.25, 1.0, 0.0, 0.5))


def test_errors():
    new_ctx(2, 2)
    assert_raises_gl(GL_INVALID_ENUM, glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                     GL_LINEAR_MIPMAP_LINEAR)
    assert_raises_gl(GL_INVALID_ENUM, glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST)
    assert_raises_gl(GL_INVALID_ENUM, glTexParameteri, GL_TEXTURE_2D, GL_FOG_MODE, GL_LINEAR)
    assert_raises_gl(GL_INVALID_ENUM, glTexParameteri, GL_TEXTURE, GL_TEXTURE_WRAP_S, GL_REPEAT)


def _draw_1d_row(s0, s1, w):
    pixel_space()
    glBegin(GL_QUADS)
    glTexCoord2f(s0, 0.5)
    glVertex2f(0, 0)
    glTexCoord2f(s1, 0.5)
    glVertex2f(w, 0)
    glTexCoord2f(s1, 0.5)
    glVertex2f(w, 1)
    glTexCoord2f(s0, 0.5)
    glVertex2f(0, 1)
    glEnd()
    return read_rgba()[0, :, 0].astype(int)


@pytest.mark.parametrize("wrap", [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE])
@pytest.mark.parametrize("filt", [GL_NEAREST, GL_LINEAR])
def test_wrap_and_filter(wrap, filt):
    """A 2-texel luminance texture (0, 255) over s in [-1, 2): pixel centres at s = -1 + (i + .5)/4.
    NEAREST: floor(s * 2) wrapped or clamped. LINEAR: blend around s * 2 - 1/2; REPEAT wraps
    the neighbour, CLAMP_TO_EDGE clamps it, CLAMP clamps s to [0, 1] and blends with the
    border colour (here 128) outside the image."""
    W = 12
    new_ctx(W, 1)
    img = np.array([0, 255], np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, img.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (128 / 255, 0, 0, 1))
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)
    got = _draw_1d_row(-1.0, 2.0, W)
    s = -1.0 + (np.arange(W) + 0.5) * 3.0 / W
    tex = np.array([0.0, 255.0])
    if wrap != GL_REPEAT:
        s = np.clip(s, 0.0, 1.0)
    if filt == GL_NEAREST:
        i = np.floor(s * 2).astype(int)
        i = i % 2 if wrap == GL_REPEAT else np.clip(i, 0, 1)
        want = tex[i]
    else:
        u = s * 2 - 0.5
        i0 = np.floor(u).astype(int)
        a = u - i0

        def fetch(i):
            if wrap == GL_REPEAT:
                return tex[i % 2]
            if wrap == GL_CLAMP_TO_EDGE:
                return tex[np.clip(i, 0, 1)]
            return np.where((i < 0) | (i > 1), 128.0, tex[np.clip(i, 0, 1)])
        want = (1 - a) * fetch(i0) + a * fetch(i0 + 1)
    assert np.abs(got - want).max() <= 1, (got, np.rint(want))


def test_priority_resident_and_1d_target():
    new_ctx(2, 2)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 1.0
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT) == 1
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25)
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 0.25
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, [3.0])      # clamped to [0, 1]
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 1.0
    # the 1D target has its own (default) object
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, (0.5, 0.5, 0.5, 0.5))
    assert glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER) == GL_LINEAR
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST_MIPMAP_LINEAR
    assert np.allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), 0)
    assert_raises_gl(GL_INVALID_ENUM, glGetTexParameteriv, GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER)
