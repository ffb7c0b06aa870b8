"""1D textures: glTexImage1D, glTexSubImage1D, glCopyTexImage1D, glCopyTexSubImage1D, the
GL_TEXTURE_1D target of glBindTexture / glTexParameter / glGetTexLevelParameter, and
GL_TEXTURE_2D's precedence over GL_TEXTURE_1D (GL 1.1 3.8.15). t never matters."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba, size

ROW = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255]], np.uint8)


def quad(t0=0.0, t1=1.0):
    """The whole window, s 0..1 across x, t from t0 (bottom) to t1 (top)."""
    pixel_space()
    w, h = size()
    glBegin(GL_QUADS)
    for x, y in ((0, 0), (w, 0), (w, h), (0, h)):
        glTexCoord2f(x / w, t0 + (t1 - t0) * y / h)
        glVertex2f(x, y)
    glEnd()
    return read_rgba()


def setup_1d(filt=GL_NEAREST, data=ROW):
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, len(data), 0, GL_RGBA, GL_UNSIGNED_BYTE, data.tobytes())
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filt)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filt)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_1D)


def test_texels_across_s_for_any_t():
    new_ctx(4, 4)
    setup_1d()
    out = quad(-3.7, 5.2)
    for j in range(4):
        assert (out[j] == ROW).all()


@pytest.mark.parametrize("wrap_t", [GL_CLAMP, GL_REPEAT, GL_CLAMP_TO_EDGE])
def test_linear_ignores_t_and_wrap_t(wrap_t):
    """LINEAR over 4 texels on an 8-pixel row; a 2D texture of height 1 under GL_CLAMP would
    blend with the border colour in t, a 1D texture never does."""
    new_ctx(8, 4)
    setup_1d(GL_LINEAR)
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, (1, 1, 1, 1))
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, wrap_t)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    out = quad(-2.0, 3.0).astype(int)
    assert (out == out[:1]).all()            # every row alike
    # pixel 1 (s = 3/16, u - 1/2 = 0.25): 3/4 of texel 0 and 1/4 of texel 1
    assert np.abs(out[0, 1, :3] - (191, 64, 0)).max() <= 1


def test_2d_takes_precedence_and_incomplete_2d_falls_back():
    new_ctx(4, 4)
    setup_1d()
    glBindTexture(GL_TEXTURE_2D, 5)
    grey = np.full((1, 1, 4), 128, np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, grey.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    assert (quad() == 128).all()
    glDisable(GL_TEXTURE_2D)
    assert (quad()[0] == ROW).all()
    glEnable(GL_TEXTURE_2D)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))   # no level 1
    assert (quad()[0] == ROW).all()


def test_sub_image_and_copies():
    new_ctx(4, 4)
    setup_1d()
    glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes([10, 20, 30]))
    out = quad()
    assert tuple(out[0, 2]) == (10, 20, 30, 255) and tuple(out[0, 1]) == (0, 255, 0, 255)
    # the window's bottom row now holds the texture: copy it back shifted
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 0, 4, 0)
    assert (quad()[0] == out[0]).all()
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 2, 0, 2)     # texels 0, 1 <- pixels 2, 3
    assert (quad()[0, :2] == out[0, 2:]).all()
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT) == GL_RGB


def test_mipmapped_1d():
    new_ctx(4, 4)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, ROW.tobytes())
    glTexImage1D(GL_TEXTURE_1D, 1, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, ROW[:2].tobytes())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_1D)
    glColor4f(0.5, 0.5, 0.5, 1)
    assert (quad() == (128, 128, 128, 255)).all()       # incomplete: no level 2
    glTexImage1D(GL_TEXTURE_1D, 2, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, ROW[3:].tobytes())
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    # s spans 0..16 over 4 pixels: 16 texels a pixel, lambda 2 -> the 1x1 level, for any t
    pixel_space()
    glBegin(GL_QUADS)
    for x, y, s in ((0, 0, 0), (4, 0, 16), (4, 4, 16), (0, 4, 0)):
        glTexCoord2f(s, 0.0)
        glVertex2f(x, y)
    glEnd()
    assert (read_rgba() == ROW[3]).all()


def test_binding_targets():
    new_ctx(2, 2)
    glBindTexture(GL_TEXTURE_1D, 3)
    assert glIsTexture(3)
    assert_raises_gl(GL_INVALID_OPERATION, glBindTexture, GL_TEXTURE_2D, 3)
    glBindTexture(GL_TEXTURE_2D, 4)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    assert glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S) == GL_CLAMP
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S) == GL_REPEAT
    glDeleteTextures([3])
    assert not glIsTexture(3)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(8))   # the default 1D object
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 2
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0


def test_level_parameters_and_errors():
    new_ctx(2, 2)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 6, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, bytes(6))
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH) == 6
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT) == 1
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER) == 1
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_LUMINANCE_SIZE) == 8
    assert glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_RED_SIZE) == 0
    data = bytes(64)
    assert_raises_gl(GL_INVALID_ENUM, glTexImage1D, GL_TEXTURE_2D, 0, GL_RGBA, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexImage1D, GL_TEXTURE_1D, 0, GL_RGBA, 3, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, data)   # 4 = 2 + 2 * border
    assert_raises_gl(GL_INVALID_VALUE, glTexImage1D, GL_TEXTURE_1D, 0, GL_RGBA, 5, 1, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexImage1D, GL_TEXTURE_1D, 0, GL_RGBA, 4, 2, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    # sub-images may reach the border texels: offsets from -border to width - border
    glTexSubImage1D(GL_TEXTURE_1D, 0, -1, 4, GL_RGBA, GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexSubImage1D, GL_TEXTURE_1D, 0, -2, 1, GL_RGBA, GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexSubImage1D, GL_TEXTURE_1D, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_OPERATION, glTexSubImage1D, GL_TEXTURE_1D, 3, 0, 1, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_ENUM, glGetTexLevelParameteriv, GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH)
