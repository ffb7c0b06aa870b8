"""glPixelZoom(xfactor, yfactor) (GL 1.5 3.6.4): image column n covers window x in
[xr + zx n, xr + zx (n + 1)) (reversed for negative zoom), rows likewise; a fragment is
produced for each pixel whose centre lies inside (left and bottom edges included). So
negative factors flip the image about the raster position, and fractional ones drop or
repeat pixels. The raster position is not rounded first (Mesa rounds it: results differ
there only with fractional zoom from a fractional raster position; the spec wins)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, read_rgba

IMG = np.zeros((3, 4, 4), np.uint8)
IMG[..., 0] = np.arange(4) * 60 + 10          # red: column
IMG[..., 1] = (np.arange(3) * 100 + 20)[:, None]   # green: row
IMG[..., 3] = 255


def _draw(x, y, zx, zy):
    new_ctx(24, 20)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2f(x, y)
    glPixelZoom(zx, zy)
    glDrawPixels(4, 3, GL_RGBA, GL_UNSIGNED_BYTE, IMG)
    return read_rgba()


def _expected(x, y, zx, zy):
    out = np.zeros((20, 24, 4), np.int64)
    for j in range(20):
        m = int(np.floor((j + 0.5 - y) / zy))
        for i in range(24):
            n = int(np.floor((i + 0.5 - x) / zx))
            if 0 <= m < 3 and 0 <= n < 4:
                out[j, i] = IMG[m, n]
    return out


def test_default_and_query():
    new_ctx(8, 8)
    assert float(glGetFloatv(GL_ZOOM_X)) == 1.0 and float(glGetFloatv(GL_ZOOM_Y)) == 1.0
    glPixelZoom(2.5, -0.5)
    assert float(glGetFloatv(GL_ZOOM_X)) == 2.5 and float(glGetFloatv(GL_ZOOM_Y)) == -0.5


def test_integer_zoom_replicates():
    got = _draw(2, 3, 3, 2)
    assert (got[3:9, 2:14] == np.repeat(np.repeat(IMG, 2, 0), 3, 1)).all()
    assert (got == _expected(2, 3, 3, 2)).all()


def test_negative_zoom_flips_about_raster_position():
    got = _draw(10, 10, -1, -1)
    assert (got[7:10, 6:10] == IMG[::-1, ::-1]).all()
    assert got[:7].sum() == 0 and got[10:].sum() == 0


@pytest.mark.parametrize("x,y,zx,zy", [(1, 2, 1.5, 0.75), (3.3, 4.6, 2.2, 1.7), (20, 15, -2.5, -3.25),
                                       (0.7, 0.2, 0.6, 0.4), (5.5, 5.5, 1.0, 1.0)])
def test_fractional_zoom_follows_the_covering_rule(x, y, zx, zy):
    assert (_draw(x, y, zx, zy) == _expected(x, y, zx, zy)).all()


def test_zoom_does_not_apply_to_bitmaps():
    new_ctx(16, 16)
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelZoom(3.0, 3.0)
    glWindowPos2i(2, 2)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glBitmap(8, 1, 0, 0, 0, 0, np.array([0b10100000], np.uint8))
    got = read_rgba()
    assert (got[2, [2, 4], :3] == 255).all() and got.sum() == 2 * 255 * 4
