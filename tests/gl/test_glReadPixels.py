"""glReadPixels(x, y, w, h, format, type) -> numpy array shaped as PyOpenGL shapes it.

Shapes: (w, h) for one component, (w, h, c) for RGB / RGBA; the data are rows bottom-up, so
`.reshape(h, w, -1)` gives rows. Conversions (GL 1.5, 4.3.2): colour and depth are
normalized -- UNSIGNED_BYTE c * 255, UNSIGNED_INT c * (2^32 - 1), FLOAT c; stencil indices are
not normalized. The read ignores the scissor box and the write masks. Pixels of the
rectangle outside the window are undefined (not checked). Errors: negative w or h
INVALID_VALUE; unknown format or type INVALID_ENUM; depth or stencil from a buffer without
one INVALID_OPERATION.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from core import formats

from glhelpers import (assert_raises_gl, c_errors, error_of, load_depth, load_rgba, load_stencil,
                       new_ctx, pixel_space)

W, H = 8, 6
ys, xs = np.mgrid[0:H, 0:W]
RGBA = np.stack([xs * 30, ys * 40, 255 - xs * 7 - ys * 3, (xs * ys * 5) % 256], axis=-1)
# depth values exact in 8 bits after * 255 (0.2 -> 51, 0.6 -> 153), so every conversion is unambiguous
DEPTH = np.choose((xs + ys) % 4, [0.0, 0.2, 0.6, 1.0])
STENCIL = (xs * 37 + ys * 11) % 256


@pytest.fixture
def loaded():
    c = new_ctx(W, H)
    load_rgba(RGBA)
    load_depth(DEPTH)
    load_stencil(STENCIL)
    return c


def _rows(a, w, h):
    return np.asarray(a).reshape(h, w, -1)


@pytest.mark.parametrize("fmt, comps", [("GL_RGBA", 4), ("GL_RGB", 3)])
def test_colour_unsigned_byte(loaded, fmt, comps):
    a = glReadPixels(0, 0, W, H, getattr(glemu, fmt), GL_UNSIGNED_BYTE)
    assert isinstance(a, np.ndarray) and a.dtype == np.uint8
    assert a.shape == (W, H, comps)
    assert (_rows(a, W, H) == RGBA[..., :comps]).all()


@pytest.mark.parametrize("fmt, comps", [("GL_RGBA", 4), ("GL_RGB", 3)])
def test_colour_unsigned_int(loaded, fmt, comps):
    a = glReadPixels(0, 0, W, H, getattr(glemu, fmt), GL_UNSIGNED_INT)
    assert a.shape == (W, H, comps) and a.dtype == np.uint32
    # c / 255 * (2^32 - 1) = c * 0x01010101 exactly
    assert (_rows(a, W, H).astype(np.int64) == RGBA[..., :comps] * 0x01010101).all()


@pytest.mark.parametrize("fmt, comps", [("GL_RGBA", 4), ("GL_RGB", 3)])
def test_colour_float(loaded, fmt, comps):
    a = glReadPixels(0, 0, W, H, getattr(glemu, fmt), GL_FLOAT)
    assert a.shape == (W, H, comps) and a.dtype == np.float32
    assert np.allclose(_rows(a, W, H), RGBA[..., :comps] / 255.0, atol=1e-6)


def test_depth_float(loaded):
    a = glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert a.shape == (W, H) and a.dtype == np.float32
    assert np.allclose(_rows(a, W, H)[..., 0], DEPTH, atol=1.0 / (2 ** 24 - 1))


def test_depth_unsigned_int(loaded):
    a = glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)
    assert a.shape == (W, H) and a.dtype == np.uint32
    k = np.round(DEPTH * (2 ** 24 - 1))                       # the stored 24-bit values
    want = k * (2 ** 32 - 1) / (2 ** 24 - 1)                  # Mesa: (k << 8) | (k >> 16)
    assert (np.abs(_rows(a, W, H)[..., 0].astype(np.float64) - want) <= 1.0).all()


def test_depth_unsigned_byte(loaded):
    a = glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE)
    assert a.shape == (W, H) and a.dtype == np.uint8
    assert (_rows(a, W, H)[..., 0] == np.round(DEPTH * 255)).all()


@pytest.mark.parametrize("typ, dtype", [("GL_UNSIGNED_BYTE", np.uint8), ("GL_UNSIGNED_INT", np.uint32),
                                        ("GL_FLOAT", np.float32)])
def test_stencil_indices_not_normalized(loaded, typ, dtype):
    a = glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, getattr(glemu, typ))
    assert a.shape == (W, H) and a.dtype == dtype
    assert (_rows(a, W, H)[..., 0] == STENCIL).all()


@pytest.mark.parametrize("rect", [(0, 0, 1, 1), (3, 2, 4, 3), (7, 5, 1, 1), (1, 0, 6, 6), (0, 4, 8, 2)])
def test_sub_rectangles(loaded, rect):
    x, y, w, h = rect
    c = glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE)
    assert c.shape == (w, h, 4)
    assert (_rows(c, w, h) == RGBA[y:y + h, x:x + w]).all()
    s = glReadPixels(x, y, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_INT)
    assert s.shape == (w, h)
    assert (_rows(s, w, h)[..., 0] == STENCIL[y:y + h, x:x + w]).all()
    d = glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert np.allclose(_rows(d, w, h)[..., 0], DEPTH[y:y + h, x:x + w], atol=1e-6)


@pytest.mark.parametrize("rect", [(-2, -1, 4, 3), (W - 2, H - 1, 4, 3), (-3, 2, W + 6, 2), (5, -4, 2, H + 8)])
def test_rectangles_partly_outside(loaded, rect):
    x, y, w, h = rect
    c = _rows(glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE), w, h)
    s = _rows(glReadPixels(x, y, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), w, h)[..., 0]
    assert c.shape == (h, w, 4)
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, W), min(y + h, H)
    assert (c[y0 - y:y1 - y, x0 - x:x1 - x] == RGBA[y0:y1, x0:x1]).all()
    assert (s[y0 - y:y1 - y, x0 - x:x1 - x] == STENCIL[y0:y1, x0:x1]).all()


def test_rectangle_wholly_outside_is_not_an_error(loaded):
    with c_errors():
        a = glReadPixels(W + 5, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE)
        assert glGetError() == GL_NO_ERROR
    assert np.asarray(a).shape == (2, 2, 4)


def test_ignores_scissor_and_masks(loaded):
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 1, 1)
    glColorMask(0, 0, 0, 0)
    glStencilMask(0)
    glDepthMask(0)
    assert (_rows(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), W, H) == RGBA).all()
    assert (_rows(glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), W, H)[..., 0] == STENCIL).all()


def test_sees_the_latest_draw(loaded):
    """No glFinish needed: a read returns everything drawn before it."""
    pixel_space()
    glColor4ub(1, 2, 3, 4)
    glRecti(2, 2, 4, 4)
    c = _rows(glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE), W, H)
    assert (c[2:4, 2:4] == (1, 2, 3, 4)).all()
    assert (c[0, 0] == RGBA[0, 0]).all()


def test_no_alpha_planes_read_alpha_one():
    new_ctx(4, 4, alpha_bits=0)
    glClearColor(0.2, 0.4, 0.6, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    a = _rows(glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE), 4, 4)
    assert (a == (51, 102, 153, 255)).all()


@pytest.mark.parametrize("args", [(0, 0, -1, 2), (0, 0, 2, -1)])
def test_negative_size_invalid_value(loaded, args):
    assert_raises_gl(GL_INVALID_VALUE, glReadPixels, *args, GL_RGBA, GL_UNSIGNED_BYTE)
    assert error_of(glReadPixels, *args, GL_RGBA, GL_UNSIGNED_BYTE) == GL_INVALID_VALUE


@pytest.mark.parametrize("fmt, typ", [(0x1234, 0x1401), (0x1401, 0x1401), (0x1908, 0x1234), (0x1908, 0x1908),
                                      (0x1901, 0x0405)])
def test_bad_format_or_type_invalid_enum(loaded, fmt, typ):
    assert_raises_gl(GL_INVALID_ENUM, glReadPixels, 0, 0, 1, 1, fmt, typ)
    assert error_of(glReadPixels, 0, 0, 1, 1, fmt, typ) == GL_INVALID_ENUM


@pytest.mark.parametrize("fmt, name", [("NONE", "GL_STENCIL_INDEX"), ("D24X8", "GL_STENCIL_INDEX"),
                                       ("NONE", "GL_DEPTH_COMPONENT"), ("S8", "GL_DEPTH_COMPONENT")])
def test_missing_buffer_invalid_operation(fmt, name):
    new_ctx(4, 4, ds_format=formats.FORMATS[fmt])
    assert_raises_gl(GL_INVALID_OPERATION, glReadPixels, 0, 0, 1, 1, getattr(glemu, name), GL_UNSIGNED_BYTE)
    assert error_of(glReadPixels, 0, 0, 1, 1, getattr(glemu, name), GL_FLOAT) == GL_INVALID_OPERATION


@pytest.mark.parametrize("fmt, bits", [("D15S1", 1), ("D24X4S4", 4)])
def test_small_stencil_reads_as_indices(fmt, bits):
    new_ctx(4, 4, ds_format=formats.FORMATS[fmt])
    glClearStencil(0xFF)
    glClear(GL_STENCIL_BUFFER_BIT)
    a = glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_INT)
    assert (np.asarray(a) == (1 << bits) - 1).all()


def test_request_too_large_is_out_of_memory(ctx):
    """A rectangle no memory can hold: GL_OUT_OF_MEMORY, not a crash (spec 2.5: the state
    of the GL is then undefined, but the context must keep working)."""
    assert_raises_gl(GL_OUT_OF_MEMORY, glReadPixels, 0, 0, 10 ** 7, 10 ** 7, GL_RGBA, GL_FLOAT)
    assert np.asarray(glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE)).shape == (2, 2, 4)
