"""glTexImage2D, glTexSubImage2D and glCopyTexImage2D: formats, types, unpack alignment,
base internal formats (GL 1.1 table 3.15), errors and completeness (3.8.9)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba, size


def textured_quad():
    """The whole window, texture coordinates 0..1 across it (texel centres at pixel centres
    when the window is the texture's size)."""
    pixel_space()
    w, h = size()
    glBegin(GL_QUADS)
    for x, y in ((0, 0), (w, 0), (w, h), (0, h)):
        glTexCoord2f(x / w, y / h)
        glVertex2f(x, y)
    glEnd()


def _show(w, h, min_filter=GL_NEAREST):
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.5, 0.5, 0.5, 0.5)
    glClear(GL_COLOR_BUFFER_BIT)
    textured_quad()
    return read_rgba()      # one pixel per texel when the window is the texture's size


def test_rgb_ubyte_alignment():
    """3-byte texels in rows of 4 texels (12 bytes) padded to 8-byte alignment: 16 bytes a row."""
    new_ctx(4, 2)
    rng = np.random.default_rng(1)
    img = rng.integers(0, 256, (2, 4, 3), dtype=np.uint8)
    padded = np.zeros((2, 16), np.uint8)
    padded[:, :12] = img.reshape(2, 12)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, padded.tobytes())
    out = _show(4, 2)
    assert (out[..., :3] == img).all()
    assert (out[..., 3] == 255).all()


@pytest.mark.parametrize("internal,fmt,expect", [
    # REPLACE (table 3.18): a format without alpha keeps the fragment's alpha (0.5 here),
    # one without colour (ALPHA) the fragment's rgb.
    (GL_LUMINANCE, GL_LUMINANCE, lambda v: (v, v, v, 128)),
    (1, GL_RGBA, lambda v: (v, v, v, 128)),          # luminance takes R
    (GL_ALPHA, GL_ALPHA, lambda v: (128, 128, 128, v)),
    (GL_INTENSITY, GL_RED, lambda v: (v, v, v, v)),
    (GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, lambda v: (v, v, v, 255 - v)),
    (4, GL_RGB, lambda v: (v, 0, 255 - v, 255)),      # RGBA from RGB data: alpha 1
])
def test_base_formats(internal, fmt, expect):
    new_ctx(2, 2)
    vals = np.array([[0, 85], [170, 255]], np.uint8)
    comps = {GL_LUMINANCE: 1, GL_ALPHA: 1, GL_RED: 1, GL_LUMINANCE_ALPHA: 2, GL_RGB: 3, GL_RGBA: 4}[fmt]
    img = np.zeros((2, 2, comps), np.uint8)
    img[..., 0] = vals
    if fmt == GL_LUMINANCE_ALPHA:
        img[..., 1] = 255 - vals
    if fmt == GL_RGB:
        img[..., 2] = 255 - vals
    glColor4f(0.5, 0.5, 0.5, 0.5)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 2, 2, 0, fmt, GL_UNSIGNED_BYTE, img.tobytes())
    out = _show(2, 2)
    for j in range(2):
        for i in range(2):
            assert tuple(out[j, i]) == expect(int(vals[j, i])), (j, i)


def test_float_type_and_sub_image():
    new_ctx(2, 2)
    img = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [0.5, 0.5, 0.5, 1]]], np.float32)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_FLOAT, img)
    sub = np.array([[[255, 255, 0, 255]]], np.uint8)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.tobytes())
    out = _show(2, 2)
    assert tuple(out[0, 0]) == (255, 0, 0, 255)
    assert tuple(out[1, 0]) == (0, 0, 255, 255)
    assert tuple(out[1, 1]) == (255, 255, 0, 255)
    assert tuple(out[0, 1]) == (0, 255, 0, 255)
    assert_raises_gl(GL_INVALID_VALUE, glTexSubImage2D, GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL_RGBA,
                     GL_UNSIGNED_BYTE, sub.tobytes() * 2)


def test_copy_tex_image():
    new_ctx(4, 4)
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 2, 2, 0)
    glColor4f(1, 1, 1, 1)
    glClearColor(0, 0, 0, 0)
    out = _show(4, 4)
    assert tuple(out[1, 1]) == (51, 102, 153, 255)


def test_mipmap_completeness():
    """The default min filter uses mipmaps: level 0 alone is incomplete (no texturing);
    with every level down to 1x1 it is complete."""
    new_ctx(2, 2)
    glColor4f(0, 1, 0, 1)
    red = np.array([255, 0, 0, 255] * 4, np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, red.tobytes())
    out = _show(2, 2, GL_NEAREST_MIPMAP_NEAREST)
    assert tuple(out[0, 0]) == (0, 255, 0, 255)
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red[:4].tobytes())
    out = _show(2, 2, GL_NEAREST_MIPMAP_NEAREST)
    assert tuple(out[0, 0]) == (255, 0, 0, 255)
    # a level of the wrong size makes it incomplete again
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, red.tobytes())
    out = _show(2, 2, GL_NEAREST_MIPMAP_NEAREST)
    assert tuple(out[0, 0]) == (0, 255, 0, 255)


def test_errors():
    new_ctx(2, 2)
    data = bytes(64)
    assert_raises_gl(GL_INVALID_ENUM, glTexImage2D, GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)      # GL 1.1: sizes are powers of two
    assert_raises_gl(GL_INVALID_VALUE, glTexImage2D, GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_VALUE, glTexImage2D, GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_ENUM, glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_BYTE, data)
    assert_raises_gl(GL_INVALID_OPERATION, glTexSubImage2D, GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA,
                     GL_UNSIGNED_BYTE, data)


def test_level_parameters():
    new_ctx(2, 2)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 0
    glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE_ALPHA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(32))
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH) == 4
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT) == 2
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT) == GL_LUMINANCE_ALPHA
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_BORDER) == 0


def _bordered(seed=4):
    """A 2x2 image with a border of 1: 4x4 texels, stored as given."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)


def _bilinear(img, u, v):
    """Bilinear sample of img at continuous texel coordinates (u, v), centres at i + 1/2."""
    u, v = u - 0.5, v - 0.5
    i, j = int(np.floor(u)), int(np.floor(v))
    a, b = u - i, v - j
    return ((1 - a) * (1 - b) * img[j, i] + a * (1 - b) * img[j, i + 1]
            + (1 - a) * b * img[j + 1, i] + a * b * img[j + 1, i + 1])


@pytest.mark.parametrize("wrap", [GL_CLAMP, GL_CLAMP_TO_EDGE, GL_REPEAT])
def test_border_texels(wrap):
    """GL 1.1 3.8: with a border, CLAMP + LINEAR at the edge blends with the border texels
    (not the border colour); CLAMP_TO_EDGE and REPEAT never read them. llvmpipe strips
    borders at upload (so test_diff_texture.py compares only where that cannot show)."""
    new_ctx(8, 8)
    img = _bordered()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.tobytes())
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1, 1, 1, 1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
    _show(8, 8, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)      # _show magnifies NEAREST
    glClear(GL_COLOR_BUFFER_BIT)
    textured_quad()
    out = read_rgba().astype(float)
    inner = img[1:3, 1:3].astype(float)
    for y in range(8):
        for x in range(8):
            u, v = 2 * (x + 0.5) / 8, 2 * (y + 0.5) / 8      # inner texel units
            if wrap == GL_CLAMP:
                want = _bilinear(img.astype(float), u + 1, v + 1)
            elif wrap == GL_CLAMP_TO_EDGE:
                want = _bilinear(np.pad(inner, ((1, 1), (1, 1), (0, 0)), mode="edge"), u + 1, v + 1)
            else:
                want = _bilinear(np.pad(inner, ((1, 1), (1, 1), (0, 0)), mode="wrap"), u + 1, v + 1)
            assert np.abs(out[y, x] - want).max() <= 1, (x, y, out[y, x], want)


def test_border_level_parameters_and_sizes():
    new_ctx(2, 2)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 3, 1, GL_RGB, GL_UNSIGNED_BYTE, bytes(100))
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 6
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT) == 3
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER) == 1
    assert glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER) == 1.0
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE) == 8
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE) == 0
    for w, h, b in ((4, 4, 1), (5, 5, 1), (8, 6, 1), (4, 4, 2)):
        if (w, h, b) == (4, 4, 1):
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, b, GL_RGB, GL_UNSIGNED_BYTE, bytes(48))
            continue
        assert_raises_gl(GL_INVALID_VALUE, glTexImage2D, GL_TEXTURE_2D, 0, GL_RGB, w, h, b, GL_RGB,
                         GL_UNSIGNED_BYTE, bytes(300))


def test_border_mipmaps_need_equal_borders():
    """Levels of a bordered texture keep border 1 as they halve; a level with another border
    makes the texture incomplete (3.8.9)."""
    new_ctx(2, 2)
    glColor4f(0, 1, 0, 1)
    red = bytes([255, 0, 0, 255]) * 36
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, red)
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 3, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, red)
    assert tuple(_show(2, 2, GL_NEAREST_MIPMAP_NEAREST)[0, 0]) == (255, 0, 0, 255)
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red)
    assert tuple(_show(2, 2, GL_NEAREST_MIPMAP_NEAREST)[0, 0]) == (0, 255, 0, 255)


def test_copy_tex_sub_image():
    new_ctx(4, 4)
    img = np.zeros((4, 4, 4), np.uint8)
    img[..., 3] = 255
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.tobytes())
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 0, 0, 2, 1)
    out = _show(4, 4)
    assert tuple(out[2, 1]) == tuple(out[2, 2]) == (51, 102, 153, 255)
    assert tuple(out[2, 3]) == tuple(out[1, 1]) == (0, 0, 0, 255)
    assert_raises_gl(GL_INVALID_VALUE, glCopyTexSubImage2D, GL_TEXTURE_2D, 0, 3, 0, 0, 0, 2, 1)
    assert_raises_gl(GL_INVALID_OPERATION, glCopyTexSubImage2D, GL_TEXTURE_2D, 2, 0, 0, 0, 0, 1, 1)
    assert_raises_gl(GL_INVALID_ENUM, glCopyTexSubImage2D, GL_TEXTURE_1D, 0, 0, 0, 0, 0, 1, 1)


@pytest.mark.parametrize("mode", [GL_TRIANGLES, GL_LINES, GL_POINTS])
def test_q_zero_texture_coordinate_draws_without_error(mode):
    # q = 0 is a direction in texture space with no texel; GL leaves the colour open, but
    # drawing must neither fail nor touch memory outside the texture.
    new_ctx(8, 8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 np.full((2, 2, 4), 200, np.uint8))
    _show(8, 8)
    pixel_space()
    glBegin(mode)
    glTexCoord4f(0.5, 0.5, 0.0, 0.0)
    glVertex2f(0.5, 0.5)
    glVertex2f(7.5, 0.5)
    glVertex2f(0.5, 7.5)
    glEnd()
    glFinish()
    assert (read_rgba()[0, 0, :3] == 200).all()
