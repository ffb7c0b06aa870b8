"""gluScaleImage and gluBuild1DMipmaps, as libGLU (9.0, mipmap.c) computes them.

libGLU works on 16-bit components (ubyte v enters as v * 257 and leaves as v >> 8).
gluScaleImage: 2:1 in both directions is a 2x2 mean ((a + b + c + d + 2) / 4); otherwise
each output pixel is the area-weighted box filter of the input it covers along shrinking
axes and a one-pixel box around its centre (a blend of two neighbours, wrapping at the
edges) along enlarging axes, stored as (sum + 0.5) / area truncated. Returns 0 or a GLU
error code (sizes of 0: nothing to do, 0). gluBuild1DMipmaps: the row scaled to the
nearest power of two, then each level from the one before.
tests/mesa/test_diff_glu_project.py compares both with Mesa's libGLU.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403
from glemu import context
from glemu import texture as _tex

from glhelpers import new_ctx

GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901


@pytest.fixture
def ctx1():
    new_ctx(8, 8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)


def scale(img, w, h, type_in=GL_UNSIGNED_BYTE, type_out=GL_UNSIGNED_BYTE, out_dtype=np.uint8):
    out = np.zeros((h, w, img.shape[2]), out_dtype)
    fmt = {1: GL_LUMINANCE, 3: GL_RGB, 4: GL_RGBA}[img.shape[2]]
    assert gluScaleImage(fmt, img.shape[1], img.shape[0], type_in, img.tobytes(), w, h, type_out, out) == 0
    return out


def test_halving_is_rounded_2x2_mean(ctx1):
    img = np.array([[[0], [1]], [[0], [1]]], np.uint8)
    u = img.astype(int) * 257
    assert scale(img, 1, 1)[0, 0, 0] == ((u.sum() + 2) // 4) >> 8 == 0
    img = np.arange(16, dtype=np.uint8).reshape(4, 4, 1) * 16
    a = img.astype(int) * 257
    want = ((a[0::2, 0::2] + a[0::2, 1::2] + a[1::2, 0::2] + a[1::2, 1::2] + 2) // 4) >> 8
    assert np.array_equal(scale(img, 2, 2), want)


def test_box_filter_on_shrink(ctx1):
    img = np.array([[[30], [60], [90]]], np.uint8)           # 3 -> 2 wide: areas 1 and 0.5
    u = img[0, :, 0].astype(float) * 257
    want = [int((u[0] + 0.5 * u[1] + 0.5) / 1.5) >> 8, int((0.5 * u[1] + u[2] + 0.5) / 1.5) >> 8]
    assert list(scale(img, 2, 1)[0, :, 0]) == want


def test_enlarge_blends_neighbours_and_wraps(ctx1):
    img = np.array([[[0], [200]]], np.uint8)                 # 2 -> 4 wide
    got = list(scale(img, 4, 1)[0, :, 0])
    # Centres at 0.25, 0.75, 1.25, 1.75 input pixels: boxes [-0.25, 0.75] (wrapping to
    # the last pixel), [0.25, 1.25], ...
    u = [0, 200 * 257]
    want = [int(0.25 * u[1] + 0.75 * u[0] + 0.5) >> 8, int(0.75 * u[0] + 0.25 * u[1] + 0.5) >> 8,
            int(0.25 * u[0] + 0.75 * u[1] + 0.5) >> 8, int(0.75 * u[1] + 0.25 * u[0] + 0.5) >> 8]
    assert got == want


def test_same_size_is_identity_and_types_convert(ctx1):
    img = np.random.default_rng(0).integers(0, 256, (3, 5, 3), dtype=np.uint8)
    assert np.array_equal(scale(img, 5, 3), img)
    f = scale(img, 5, 3, type_out=GL_FLOAT, out_dtype=np.float32)
    assert np.allclose(f, img.astype(float) * 257 / 65535.0, atol=1e-7)
    s = scale(img, 5, 3, type_out=GL_UNSIGNED_SHORT, out_dtype=np.uint16)
    assert np.array_equal(s, img.astype(np.uint16) * 257)


def test_pack_alignment_pads_rows(ctx1):
    glPixelStorei(GL_PACK_ALIGNMENT, 4)
    img = np.full((2, 2, 3), 77, np.uint8)
    out = np.full(16, 1, np.uint8)                           # 2 rows of 6 bytes, stride 8
    assert gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, img.tobytes(), 2, 2, GL_UNSIGNED_BYTE, out) == 0
    assert list(out) == [77] * 6 + [1, 1] + [77] * 6 + [1, 1]


def test_errors(ctx1):
    out = np.zeros(16, np.uint8)
    data = bytes(16)
    assert gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, data, 0, 2, GL_UNSIGNED_BYTE, out) == 0
    assert gluScaleImage(GL_RGBA, -1, 2, GL_UNSIGNED_BYTE, data, 2, 2, GL_UNSIGNED_BYTE, out) == GLU_INVALID_VALUE
    assert gluScaleImage(0x1234, 2, 2, GL_UNSIGNED_BYTE, data, 2, 2, GL_UNSIGNED_BYTE, out) == GLU_INVALID_ENUM
    assert gluScaleImage(GL_RGBA, 2, 2, 0x1234, data, 2, 2, GL_UNSIGNED_BYTE, out) == GLU_INVALID_ENUM
    assert gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGBA, GL_UNSIGNED_BYTE, data) == GLU_INVALID_VALUE
    assert gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 2, GL_RGBA, 0x1234, data) == GLU_INVALID_ENUM


def test_build1d_levels(ctx1):
    row = np.array([[[10], [20], [200], [255], [0], [7]]], np.uint8)   # 6 wide -> 8
    assert gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, 6, GL_LUMINANCE, GL_UNSIGNED_BYTE, row.tobytes()) == 0
    obj = _tex.texture_state(context.current().state).current(GL_TEXTURE_1D)
    widths = [glGetTexLevelParameteriv(GL_TEXTURE_1D, lev, GL_TEXTURE_WIDTH) for lev in range(5)]
    assert widths[:4] == [8, 4, 2, 1] and widths[4] == 0
    level0 = scale(row, 8, 1, type_out=GL_UNSIGNED_SHORT, out_dtype=np.uint16)[0, :, 0].astype(int)
    levels = [level0]
    while len(levels[-1]) > 1:
        p = levels[-1]
        levels.append(np.floor((p[0::2] + p[1::2] + 0.5) / 2).astype(int))
    for lev, want in enumerate(levels):
        got = np.asarray(obj.levels[lev])[..., 0].reshape(-1)
        assert np.allclose(got * 255, want / 257, atol=0.51), lev
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 1     # the caller's unpack state is restored
