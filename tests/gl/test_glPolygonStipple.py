"""glPolygonStipple / glGetPolygonStipple with GL_POLYGON_STIPPLE (GL 1.1 3.5.2): a
fragment of a filled polygon at window (x, y) is produced only where bit (x mod 32) of
row (y mod 32) of the pattern is 1. The 32x32 pattern is unpacked like glBitmap data
(rows bottom-up, GL_UNPACK_LSB_FIRST picks the bit order) and read back with the pack
state. Points, lines and pixel rectangles are not stippled."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, full_quad, new_ctx, pixel_space, read_rgba, read_stencil

W, H = 40, 36
RNG = np.random.default_rng(7)
BITS = RNG.integers(0, 2, (32, 32)).astype(np.uint8)     # [row y, column x]


def packed(bits, lsb=False):
    return np.packbits(bits, axis=1, bitorder="little" if lsb else "big").tobytes()


def expected_mask(bits, w=W, h=H):
    ys, xs = np.mgrid[0:h, 0:w]
    return bits[ys % 32, xs % 32].astype(bool)


@pytest.fixture
def ctx():
    c = new_ctx(W, H)
    pixel_space()
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    yield c


def drawn():
    return read_rgba()[..., 0] > 0


@pytest.mark.parametrize("lsb", [False, True])
def test_pattern_in_window_coordinates(ctx, lsb):
    glPixelStorei(GL_UNPACK_LSB_FIRST, lsb)
    glPolygonStipple(packed(BITS, lsb))
    glEnable(GL_POLYGON_STIPPLE)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glColor3f(1, 1, 1)
    full_quad()
    m = expected_mask(BITS)
    assert (drawn() == m).all()
    # Removed fragments never reach the stencil test.
    assert (read_stencil() == m).all()


def test_viewport_moves_polygon_not_pattern(ctx):
    glPolygonStipple(packed(BITS))
    glEnable(GL_POLYGON_STIPPLE)
    glViewport(5, 3, W, H)
    glColor3f(1, 1, 1)
    full_quad()
    m = expected_mask(BITS)
    m[:3, :] = False
    m[:, :5] = False
    assert (drawn() == m).all()


def test_default_pattern_is_solid_and_disable(ctx):
    glEnable(GL_POLYGON_STIPPLE)
    glColor3f(1, 1, 1)
    full_quad()
    assert drawn().all()
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonStipple(bytes(128))
    glDisable(GL_POLYGON_STIPPLE)
    full_quad()
    assert drawn().all()


def test_lines_points_pixels_not_stippled(ctx):
    glPolygonStipple(bytes(128))           # nothing at all where polygons are concerned
    glEnable(GL_POLYGON_STIPPLE)
    glColor3f(1, 1, 1)
    full_quad()
    assert not drawn().any()
    glBegin(GL_LINES)
    glVertex2f(0, 10.5)
    glVertex2f(W, 10.5)
    glEnd()
    glBegin(GL_POINTS)
    glVertex2f(3.5, 20.5)
    glEnd()
    glRasterPos2f(10, 30)
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes([255] * 16))
    d = drawn()
    assert d[10].all() and d[20, 3] and d[30:32, 10:12].all()
    assert d.sum() == W + 1 + 4


def test_polygon_mode_line_not_stippled(ctx):
    glPolygonStipple(bytes(128))
    glEnable(GL_POLYGON_STIPPLE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(1, 1, 1)
    glBegin(GL_TRIANGLES)
    glVertex2f(2.3, 2.2)
    glVertex2f(30.6, 4.1)
    glVertex2f(10.2, 30.7)
    glEnd()
    assert drawn().sum() > 50


def test_get_round_trip_and_pack_lsb(ctx):
    glPolygonStipple(packed(BITS))
    got = glGetPolygonStipple()
    assert bytes(got) == packed(BITS)
    glPixelStorei(GL_PACK_LSB_FIRST, 1)
    buf = np.zeros(128, np.uint8)
    glGetPolygonStipple(buf)
    assert buf.tobytes() == packed(BITS, lsb=True)


def test_unpack_row_length_and_skips(ctx):
    big = RNG.integers(0, 2, (40, 64)).astype(np.uint8)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5)
    glPolygonStipple(np.packbits(big, axis=1).tobytes())
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    assert bytes(glGetPolygonStipple()) == packed(big[3:35, 5:37])


def test_display_list_keeps_pattern_as_compiled(ctx):
    glNewList(1, GL_COMPILE)
    glPolygonStipple(packed(BITS))
    glEndList()
    assert bytes(glGetPolygonStipple()) == b"\xff" * 128
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1)       # after compiling: no effect on the list
    glCallList(1)
    assert bytes(glGetPolygonStipple()) == packed(BITS)


def test_push_pop(ctx):
    glPolygonStipple(packed(BITS))
    glEnable(GL_POLYGON_STIPPLE)
    glPushAttrib(GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT)
    glPolygonStipple(bytes(128))
    glDisable(GL_POLYGON_STIPPLE)
    glPopAttrib()
    assert bytes(glGetPolygonStipple()) == packed(BITS)
    assert glIsEnabled(GL_POLYGON_STIPPLE)


def test_errors(ctx):
    glBegin(GL_TRIANGLES)
    assert_raises_gl(GL_INVALID_OPERATION, glPolygonStipple, bytes(128))
    glEnd()
    with pytest.raises(ValueError):
        glPolygonStipple(bytes(100))      # shorter than the unpack state reads
    assert bytes(glGetPolygonStipple()) == b"\xff" * 128
