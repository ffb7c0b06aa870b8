"""glCopyPixels(x, y, width, height, type): the rectangle read (colour from the read
buffer, depth, or stencil) and drawn at the raster position as glDrawPixels would draw it
(GL 1.5 4.3.3): through the pixel transfer operations and the zoom; colour and depth
copies are fragments through the tests, stencil copies honour only the write mask and the
scissor. The source is read in full before anything is written, so overlapping copies see
the old pixels. Source pixels outside the window are undefined (no fragments here).
Errors: type not COLOR/DEPTH/STENCIL INVALID_ENUM; negative size INVALID_VALUE; depth or
stencil without that buffer INVALID_OPERATION."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import (assert_raises_gl, load_depth, load_rgba, load_stencil, new_ctx, read_depth,
                       read_rgba, read_stencil)

ys, xs = np.mgrid[0:16, 0:16]
RGBA = np.stack([xs * 16, ys * 16, 255 - xs * 8, 200 + (xs % 4) * 10], -1)
STENCIL = (xs * 5 + ys * 3) % 256


def _ctx():
    c = new_ctx(16, 16)
    load_rgba(RGBA)
    load_stencil(STENCIL)
    load_depth(np.tile(np.linspace(0.0, 1.0, 16), (16, 1)))
    return c


def test_color_copy_and_overlap():
    _ctx()
    glWindowPos2i(2, 1)
    glCopyPixels(0, 0, 10, 8, GL_COLOR)
    got = read_rgba()
    assert (got[1:9, 2:12] == RGBA[0:8, 0:10]).all()
    assert (got[9:] == RGBA[9:]).all() and (got[:, :2] == RGBA[:, :2]).all()


def test_color_copy_goes_through_depth_test_at_raster_depth():
    _ctx()
    glEnable(GL_DEPTH_TEST)
    glWindowPos3f(0, 8, 0.5)
    glCopyPixels(0, 0, 16, 4, GL_COLOR)
    got = read_rgba(0, 8, 16, 4)
    passed = np.linspace(0.0, 1.0, 16) > 0.5        # stored depth greater: LESS passes
    assert (got[:, passed] == RGBA[0:4, passed]).all()
    assert (got[:, ~passed] == RGBA[8:12, ~passed]).all()


def test_stencil_copy_flipped_with_write_mask():
    _ctx()
    glStencilMask(0xF0)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0)                    # not applied to stencil copies
    glWindowPos2i(4, 10)
    glPixelZoom(1.0, -1.0)
    glCopyPixels(0, 0, 6, 5, GL_STENCIL)
    s = read_stencil()
    want = STENCIL.copy()
    # Row m of the source lands on window row 10 - 1 - m.
    want[9:4:-1, 4:10] = (STENCIL[9:4:-1, 4:10] & 0x0F) | (STENCIL[0:5, 0:6] & 0xF0)
    assert (s == want).all()


def test_depth_copy():
    _ctx()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glColor3f(1.0, 0.0, 1.0)
    glWindowPos2i(8, 0)
    glCopyPixels(0, 0, 4, 16, GL_DEPTH)
    d = read_depth()
    assert np.allclose(d[:, 8:12], np.linspace(0.0, 1.0, 16)[:4], atol=1e-6)
    assert (read_rgba(8, 0, 4, 16) == [255, 0, 255, 255]).all()


def test_source_partly_outside_the_window():
    _ctx()
    glWindowPos2i(5, 5)
    glCopyPixels(-3, -2, 6, 6, GL_COLOR)
    got = read_rgba()
    assert (got[7:11, 8:11] == RGBA[0:4, 0:3]).all()


def test_errors():
    _ctx()
    assert_raises_gl(GL_INVALID_ENUM, glCopyPixels, 0, 0, 1, 1, GL_RGBA)
    assert_raises_gl(GL_INVALID_VALUE, glCopyPixels, 0, 0, -1, 1, GL_COLOR)
    new_ctx(8, 8, depth_bits=0, stencil_bits=0)
    assert_raises_gl(GL_INVALID_OPERATION, glCopyPixels, 0, 0, 1, 1, GL_STENCIL)
    assert_raises_gl(GL_INVALID_OPERATION, glCopyPixels, 0, 0, 1, 1, GL_DEPTH)
