"""glDrawPixels(width, height, format, type, pixels), with glPixelMap* and glPixelTransfer*.

GL 1.5 3.6: the image is unpacked (row length, skips, GL_UNPACK_ALIGNMENT padding),
converted (unsigned c / (2^b - 1); indices not normalised), put through the pixel transfer
operations, and rasterized at the raster position (lower left corner). Colour pixels are
fragments at the raster position's depth with the image's colour; depth pixels carry the
raster colour; both go through scissor, alpha, stencil and depth tests, blending and the
masks. Stencil pixels skip the tests except scissor and ownership and honour the stencil
write mask. Pixel rectangles are not clipped to the viewport. Colour indices in RGBA mode
go through the I_TO_R/G/B/A maps (initially one entry, 0). An invalid raster position
draws nothing.
Errors: unknown format or type INVALID_ENUM; negative size INVALID_VALUE; stencil or
depth pixels without that buffer INVALID_OPERATION; glPixelMap with a size below 1 or
above GL_MAX_PIXEL_MAP_TABLE, or not a power of two for the I_TO_* and S_TO_S maps,
INVALID_VALUE."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, load_depth, load_stencil, new_ctx, pixel_space, quad,
                       read_depth, read_rgba, read_stencil)

ys, xs = np.mgrid[0:5, 0:6]
IMG = np.stack([xs * 40, ys * 50, 200 - xs * 10, 255 - ys * 20], -1).astype(np.uint8)


def _setup(w=16, h=16, **kw):
    c = new_ctx(w, h, **kw)
    pixel_space()
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    return c


def test_rgba_lands_at_raster_position():
    _setup()
    glRasterPos2i(3, 4)
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, IMG)
    got = read_rgba()
    assert (got[4:9, 3:9] == IMG).all()
    assert (got[:4] == 0).all() and (got[:, :3] == 0).all() and (got[9:] == 0).all()


@pytest.mark.parametrize("type_,scale,dt", [(GL_UNSIGNED_SHORT, 257, np.uint16),
                                            (GL_UNSIGNED_INT, 0x01010101, np.uint32),
                                            (GL_FLOAT, 1 / 255, np.float32)])
def test_types(type_, scale, dt):
    _setup()
    glRasterPos2i(0, 0)
    glDrawPixels(6, 5, GL_RGBA, type_, (IMG.astype(np.float64) * scale).astype(dt))
    assert (read_rgba(0, 0, 6, 5) == IMG).all()


def test_unpack_alignment_pads_rows():
    _setup()
    rgb = IMG[..., :3]                            # rows of 18 bytes: padded to 20 at alignment 4
    padded = b"".join(rgb[r].tobytes() + b"\xEE\xEE" for r in range(5))
    glRasterPos2i(0, 0)
    glDrawPixels(6, 5, GL_RGB, GL_UNSIGNED_BYTE, padded)
    got = read_rgba(0, 0, 6, 5)
    assert (got[..., :3] == rgb).all() and (got[..., 3] == 255).all()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glRasterPos2i(8, 8)
    glDrawPixels(6, 5, GL_RGB, GL_UNSIGNED_BYTE, rgb.tobytes())
    assert (read_rgba(8, 8, 6, 5)[..., :3] == rgb).all()


def test_unpack_row_length_and_skips():
    _setup()
    big = np.zeros((8, 10, 4), np.uint8)
    big[2:7, 3:9] = IMG
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3)
    glRasterPos2i(1, 1)
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, big)
    assert (read_rgba(1, 1, 6, 5) == IMG).all()


def test_luminance_and_alpha_formats():
    _setup()
    glRasterPos2i(0, 0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)         # rows of 6 bytes: no padding at 2
    glDrawPixels(6, 5, GL_LUMINANCE, GL_UNSIGNED_BYTE, np.ascontiguousarray(IMG[..., 0]))
    got = read_rgba(0, 0, 6, 5)
    assert (got[..., 0] == IMG[..., 0]).all() and (got[..., 2] == IMG[..., 0]).all()
    assert (got[..., 3] == 255).all()


def test_stencil_pixels_skip_tests_honour_write_mask_and_scissor():
    _setup()
    load_stencil(np.full((16, 16), 0xA5))
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_NEVER)
    glStencilMask(0x0F)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 5, 16)
    glViewport(0, 0, 1, 1)              # the viewport does not clip pixel rectangles
    glWindowPos2i(2, 3)
    idx = (xs * 7 + ys * 3).astype(np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glDrawPixels(6, 5, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx)
    s = read_stencil()
    want = np.full((16, 16), 0xA5)
    want[3:8, 2:5] = (0xA5 & 0xF0) | (idx[:, :3] & 0x0F)
    assert (s == want).all()


def test_stencil_index_shift_offset_and_map():
    _setup()
    glWindowPos2i(0, 0)
    glPixelTransferi(GL_INDEX_SHIFT, 1)
    glPixelTransferi(GL_INDEX_OFFSET, 3)
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, np.array([5, 9], np.uint32))
    assert list(read_stencil(0, 0, 2, 1)[0]) == [13, 21]
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE)
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, [7, 6, 5, 4])
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, np.array([0, 1], np.uint32))
    # (0 << 1) + 3 = 3 -> map[3] = 4; (1 << 1) + 3 = 5 -> 5 & 3 = 1 -> 6
    assert list(read_stencil(0, 0, 2, 1)[0]) == [4, 6]
    assert int(glGetIntegerv(GL_INDEX_OFFSET)) == 3 and bool(glGetBooleanv(GL_MAP_STENCIL))


def test_rgba_pixels_use_raster_depth_and_tests():
    _setup()
    load_depth(np.tile(np.where(np.arange(16) < 3, 0.25, 0.75), (16, 1)))
    glEnable(GL_DEPTH_TEST)
    glRasterPos3f(0, 0, 0.0)                          # window depth 0.5
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.9)                      # rows 0..1 have alpha 255, 235
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, IMG)
    got = read_rgba(0, 0, 6, 5)
    alive = (IMG[..., 3] / 255.0 > 0.9) & (xs >= 3)
    assert (got[alive] == IMG[alive]).all()
    assert (got[~alive] == 0).all()
    d = read_depth(0, 0, 6, 5)
    assert np.allclose(d[alive], 0.5, atol=1e-6) and np.allclose(d[~alive & (xs >= 3)], 0.75, atol=1e-6)


def test_depth_pixels_carry_raster_colour_and_need_depth_test():
    _setup()
    glColor4f(0.0, 1.0, 0.0, 1.0)
    glWindowPos2i(1, 1)
    glColor4f(1.0, 0.0, 0.0, 1.0)
    dep = np.full((2, 3), 0.25, np.float32)
    glDrawPixels(3, 2, GL_DEPTH_COMPONENT, GL_FLOAT, dep)     # depth test off: depth unchanged
    assert np.allclose(read_depth(1, 1, 3, 2), 1.0)
    assert (read_rgba(1, 1, 3, 2) == [0, 255, 0, 255]).all()
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    glDrawPixels(3, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, np.full((2, 3), 0x4000, np.uint16))
    assert np.allclose(read_depth(1, 1, 3, 2), 0x4000 / 65535, atol=1e-6)
    glPixelTransferf(GL_DEPTH_SCALE, 0.5)
    glPixelTransferf(GL_DEPTH_BIAS, 0.5)
    glDrawPixels(3, 2, GL_DEPTH_COMPONENT, GL_FLOAT, dep)
    assert np.allclose(read_depth(1, 1, 3, 2), 0.625, atol=1e-6)


def test_color_index_through_pixel_maps():
    _setup()
    glWindowPos2i(0, 0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    idx = np.array([[0, 1, 2, 3, 5]], np.uint8)
    glDrawPixels(5, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx)
    assert (read_rgba(0, 0, 5, 1) == 0).all()          # initial maps: one entry, 0
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, [0.0, 1.0, 0.0, 0.2])
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, [0.0, 0.0, 1.0, 0.4])
    glPixelMapusv(GL_PIXEL_MAP_I_TO_B, 2, [0, 65535])
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_A, 1, [0xFFFFFFFF])
    assert int(glGetIntegerv(GL_PIXEL_MAP_I_TO_R_SIZE)) == 4
    assert int(glGetIntegerv(GL_PIXEL_MAP_I_TO_B_SIZE)) == 2
    glDrawPixels(5, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx)
    got = read_rgba(0, 0, 5, 1)[0]
    # index 5 is masked to each map's size: R/G entry 1, B entry 1.
    assert got.tolist() == [[0, 0, 0, 255], [255, 0, 255, 255], [0, 255, 0, 255],
                            [51, 102, 255, 255], [255, 0, 255, 255]]


def test_color_scale_bias_and_map_color():
    _setup()
    glWindowPos2i(0, 0)
    glPixelTransferf(GL_RED_SCALE, 0.5)
    glPixelTransferf(GL_GREEN_BIAS, 0.25)
    glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, np.array([1.0, 0.5, 0.2, 1.0], np.float32))
    assert read_rgba(0, 0, 1, 1)[0, 0].tolist() == [128, 191, 51, 255]
    glPixelTransferf(GL_RED_SCALE, 1.0)
    glPixelTransferf(GL_GREEN_BIAS, 0.0)
    glPixelTransferi(GL_MAP_COLOR, 1)
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, [1.0, 0.0])
    glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, np.array([1.0, 0.5, 0.2, 1.0], np.float32))
    # R_TO_R etc. are the initial one-entry maps (0); B_TO_B[round(0.2)] = 1.
    assert read_rgba(0, 0, 1, 1)[0, 0].tolist() == [0, 0, 255, 0]


def test_invalid_raster_position_draws_nothing():
    _setup()
    glRasterPos3f(0, 0, 5.0)
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, IMG)
    assert (read_rgba() == 0).all()


def test_errors():
    _setup()
    assert_raises_gl(GL_INVALID_ENUM, glDrawPixels, 1, 1, GL_RGBA, 0x140A, b"\0" * 32)   # GL_DOUBLE
    assert_raises_gl(GL_INVALID_ENUM, glDrawPixels, 1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE, b"\0" * 4)
    assert_raises_gl(GL_INVALID_VALUE, glDrawPixels, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b"")
    assert_raises_gl(GL_INVALID_VALUE, glPixelMapfv, GL_PIXEL_MAP_I_TO_R, 3, [0, 0, 0])
    assert_raises_gl(GL_INVALID_VALUE, glPixelMapfv, GL_PIXEL_MAP_R_TO_R, 0, [])
    assert_raises_gl(GL_INVALID_VALUE, glPixelMapfv, GL_PIXEL_MAP_R_TO_R, 257, [0] * 257)
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, [0, 0.5, 1])          # R_TO_R need not be a power of two
    assert_raises_gl(GL_INVALID_ENUM, glPixelMapfv, GL_RGBA, 1, [0])
    assert_raises_gl(GL_INVALID_ENUM, glPixelTransferf, GL_RGBA, 1.0)
    new_ctx(8, 8, stencil_bits=0, depth_bits=0)
    assert_raises_gl(GL_INVALID_OPERATION, glDrawPixels, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, b"\0" * 4)
    assert_raises_gl(GL_INVALID_OPERATION, glDrawPixels, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, b"\0" * 4)


def test_display_list_keeps_the_image_as_compiled():
    """GL 1.5 5.4: the image is unpacked when the list is compiled; later changes to the
    client memory or the unpack state do not reach it. The raster position is taken at
    execution."""
    _setup()
    data = IMG.copy()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glWindowPos2i(1, 1)
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, data)
    glBitmap(8, 1, 0, 0, 0, 0, np.array([0xFF], np.uint8))
    glEndList()
    assert (read_rgba() == 0).all()                     # compiled only
    data[...] = 7
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1)
    glCallList(lst)
    got = read_rgba()
    assert (got[2:6, 1:7] == IMG[1:5]).all()
    assert (got[1, 1:9, :3] == 255).all()               # the bitmap row in the raster colour


_STATES = [
    ("stencil-incr", lambda: (glEnable(GL_STENCIL_TEST), glStencilFunc(GL_LEQUAL, 2, 0x7F),
                              glStencilOp(GL_INVERT, GL_INCR, GL_DECR_WRAP), glStencilMask(0x3F))),
    ("depth-stencil", lambda: (glEnable(GL_DEPTH_TEST), glDepthFunc(GL_GEQUAL), glEnable(GL_STENCIL_TEST),
                               glStencilFunc(GL_NOTEQUAL, 5, 0xFF), glStencilOp(GL_ZERO, GL_REPLACE, GL_INCR_WRAP))),
    ("depth-nowrite", lambda: (glEnable(GL_DEPTH_TEST), glDepthFunc(GL_LESS), glDepthMask(GL_FALSE))),
    ("alpha-blend", lambda: (glEnable(GL_ALPHA_TEST), glAlphaFunc(GL_LESS, 0.8), glEnable(GL_BLEND),
                             glBlendFunc(GL_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA), glColorMask(1, 0, 1, 1))),
    ("alpha-kills", lambda: (glEnable(GL_ALPHA_TEST), glAlphaFunc(GL_GREATER, 0.8), glEnable(GL_STENCIL_TEST),
                             glStencilOp(GL_INCR, GL_INCR, GL_INCR))),
    ("scissor", lambda: (glEnable(GL_SCISSOR_TEST), glScissor(3, 2, 7, 9), glEnable(GL_DEPTH_TEST))),
]


@pytest.mark.parametrize("name", [n for n, _ in _STATES])
def test_pixels_and_polygons_agree(name):
    """The pixel path's hoisted per-fragment steps against the polygon path's: a
    constant-colour image at the raster depth and a quad of that colour at that depth
    leave the same buffers, whatever state is on."""
    setup_state = dict(_STATES)[name]
    results = []
    for via_pixels in (False, True):
        _setup(12, 12)
        load_stencil((np.add.outer(np.arange(12), np.arange(12)) * 3) % 8)
        load_depth(np.tile(np.linspace(0.1, 0.9, 12), (12, 1)))
        glClearColor(0.2, 0.6, 0.4, 0.5)
        glClear(GL_COLOR_BUFFER_BIT)
        setup_state()
        glColor4f(0.9, 0.3, 0.7, 0.6)
        if via_pixels:
            glRasterPos3f(1, 1, -0.1)                    # window depth 0.45
            glDrawPixels(10, 10, GL_RGBA, GL_FLOAT, np.tile(np.float32([0.9, 0.3, 0.7, 0.6]), (10, 10, 1)))
        else:
            quad(1, 1, 11, 11, z=-0.1)
        glColorMask(1, 1, 1, 1)
        glDepthMask(GL_TRUE)
        glDisable(GL_SCISSOR_TEST)
        results.append((read_rgba(), read_depth(), read_stencil()))
    (c0, d0, s0), (c1, d1, s1) = results
    assert (s0 == s1).all() and (d0 == d1).all() and (c0 == c1).all()
    assert len(np.unique(s0)) > 1 or name in ("depth-nowrite", "alpha-blend", "scissor")


def test_stencil_index_from_bitmap_data():
    """GL_BITMAP data: one bit per index, most significant bit first, rows aligned."""
    new_ctx(8, 2)
    glWindowPos2i(0, 0)
    glDrawPixels(8, 2, GL_STENCIL_INDEX, GL_BITMAP, bytes([0b10110000, 0, 0, 0, 0b00000001, 0, 0, 0]))
    s = np.asarray(glReadPixels(0, 0, 8, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)).reshape(2, 8)
    assert s[0].tolist() == [1, 0, 1, 1, 0, 0, 0, 0]
    assert s[1].tolist() == [0, 0, 0, 0, 0, 0, 0, 1]
    assert_raises_gl(GL_INVALID_ENUM, glDrawPixels, 8, 2, GL_RGBA, GL_BITMAP, bytes(8))
