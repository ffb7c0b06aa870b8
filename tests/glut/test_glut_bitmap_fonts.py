"""glutBitmapCharacter / glutBitmapWidth / glutBitmapLength (and freeglut's glutBitmapHeight,
glutBitmapString) as GLUT 3.7 does them: one glBitmap per glyph under GLUT's unpack state,
the raster position advanced by the glyph's advance.

The expected pixels are the glyph bits unpacked here with numpy (not by glBitmap), placed
at raster position - (xorig, yorig); one test draws the same glyphs through Mesa's glBitmap."""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import context as _context
from glemu.glut import fonts

from fonthelp import expected_text, glyph_pixels, lit, pixel_window
from oracle import requires_mesa, run_mesa

BITMAP_FONTS = [GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                GLUT_BITMAP_HELVETICA_18]
UNPACK = (GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
          GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT)
ODD_UNPACK = dict(zip(UNPACK, (1, 1, 7, 2, 3, 8)))


@pytest.fixture(autouse=True)
def no_context():
    yield
    _context.make_current(None)


def at(x, y):
    """Raster position at pixel (x, y), a quarter pixel in: an exact integer window position
    can come out of the transform as x - 1e-6 and floor one pixel lower (Mesa too)."""
    glRasterPos2f(x + 0.25, y + 0.25)


def raster_x():
    return float(glGetFloatv(GL_CURRENT_RASTER_POSITION)[0]) - 0.25


# ----------------------------------------------------------------------- widths and lengths
def test_fixed_fonts_are_fixed_width():
    for font, cell in ((GLUT_BITMAP_8_BY_13, 8), (GLUT_BITMAP_9_BY_15, 9)):
        widths = {glutBitmapWidth(font, c) for c in list(range(0, 128)) + list(range(160, 256))}
        assert widths == {cell}
        # GLUT 3.7's fixed fonts have no glyphs for 128..159 (NULL entries).
        assert {glutBitmapWidth(font, c) for c in range(128, 160)} == {0}


def test_widths_are_glut_37_advances():
    # From GLUT 3.7's glut_hel10.c table (advance column).
    hel10 = {"A": 7, "E": 7, "@": 11, ",": 3, " ": 3, "1": 6, ":": 3}
    for ch, adv in hel10.items():
        assert glutBitmapWidth(GLUT_BITMAP_HELVETICA_10, ch) == adv, ch
    # glut_tr24.c.
    tr24 = {"A": 17, "M": 22, "@": 22, "1": 12, "/": 7, "$": 12, " ": 6, "H": 19, "?": 11}
    for ch, adv in tr24.items():
        assert glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_24, ch) == adv, ch
    # The proportional fonts start at the space and have no glyphs for 127..159.
    for font in BITMAP_FONTS[2:]:
        assert all(glutBitmapWidth(font, c) == 0 for c in list(range(32)) + list(range(127, 160)))
        assert all(glutBitmapWidth(font, c) > 0 for c in list(range(33, 127)) + list(range(161, 256)))


def test_character_as_int_str_or_bytes():
    for font in BITMAP_FONTS:
        assert glutBitmapWidth(font, "W") == glutBitmapWidth(font, ord("W")) == glutBitmapWidth(font, b"W")


def test_out_of_range_characters_have_width_zero():
    for font in BITMAP_FONTS:
        for c in (-1, -200, 256, 1000, "\u20ac"):
            assert glutBitmapWidth(font, c) == 0


def test_length_is_the_sum_of_the_widths():
    text = "Stencil: 8 bits!"
    for font in BITMAP_FONTS:
        total = sum(glutBitmapWidth(font, ch) for ch in text)
        assert glutBitmapLength(font, text) == glutBitmapLength(font, text.encode()) == total
        # A C string ends at its NUL; codes without a glyph count 0.
        assert glutBitmapLength(font, text + "\0tail") == total
        assert glutBitmapLength(font, "\x85" + text) == total
        assert glutBitmapLength(font, "") == 0
    # GLUT 3.7 has no newline rule: code 10 is a glyph of the fixed fonts, nothing in the others.
    assert glutBitmapLength(GLUT_BITMAP_8_BY_13, "ab\ncd") == 40
    assert glutBitmapLength(GLUT_BITMAP_HELVETICA_12, "ab\ncd") == glutBitmapLength(GLUT_BITMAP_HELVETICA_12, "abcd")


# ------------------------------------------------------------------------------ drawing
@pytest.mark.parametrize("font", BITMAP_FONTS, ids=lambda f: f.name)
def test_drawn_pixels_are_the_glyph_bits(font):
    pixel_window()
    codes = [c for c in range(33, 256) if font.data["present"][c]][::7]
    for c in codes:
        glClear(GL_COLOR_BUFFER_BIT)
        at(20, 20)
        glutBitmapCharacter(font, c)
        assert raster_x() == 20 + glutBitmapWidth(font, c)
        got = {(int(x) - 20, int(y) - 20) for y, x in zip(*np.nonzero(lit()))}
        assert got == glyph_pixels(font, c), chr(c)
        assert got, chr(c)


def test_a_line_of_text_advances_glyph_by_glyph():
    pixel_window()
    text = "GLUT 3.7"
    at(3, 30)
    for ch in text:
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, ch)
    assert raster_x() == 3 + glutBitmapLength(GLUT_BITMAP_HELVETICA_12, text)
    assert (lit() == expected_text(GLUT_BITMAP_HELVETICA_12, text.encode(), 3, 30)).all()


def test_glyph_is_drawn_with_the_raster_colour_and_depth_test():
    pixel_window()
    glColor3f(0, 1, 0)
    at(10, 10)
    glColor3f(1, 0, 0)     # after glRasterPos: the raster colour stays green
    glutBitmapCharacter(GLUT_BITMAP_9_BY_15, "#")
    rgba = np.asarray(glReadPixels(0, 0, 96, 64, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(64, 96, 4)
    on = rgba[..., 1] > 0
    assert on.sum() == len(glyph_pixels(GLUT_BITMAP_9_BY_15, ord("#")))
    assert (rgba[on][:, :3] == (0, 255, 0)).all()


def test_unpack_state_is_glut_s_during_the_glyph_and_restored_after():
    pixel_window()
    for pname, value in ODD_UNPACK.items():
        glPixelStorei(pname, value)
    at(10, 10)
    glutBitmapCharacter(GLUT_BITMAP_TIMES_ROMAN_24, "g")
    assert {p: int(glGetIntegerv(p)) for p in UNPACK} == ODD_UNPACK
    got = {(int(x) - 10, int(y) - 10) for y, x in zip(*np.nonzero(lit()))}
    assert got == glyph_pixels(GLUT_BITMAP_TIMES_ROMAN_24, ord("g"))


def test_characters_without_a_glyph_draw_nothing_and_do_not_move():
    pixel_window()
    at(10, 10)
    for font in BITMAP_FONTS:
        for c in (-1, 256, 130, "\u20ac"):
            glutBitmapCharacter(font, c)
    glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, 5)
    assert raster_x() == 10 and not lit().any()
    # The fixed fonts' code 0 and 127 are blank glyphs one cell wide (GLUT 3.7).
    glutBitmapCharacter(GLUT_BITMAP_8_BY_13, 0)
    glutBitmapCharacter(GLUT_BITMAP_8_BY_13, 127)
    assert raster_x() == 26 and not lit().any()


def test_invalid_raster_position_draws_nothing():
    pixel_window()
    glRasterPos2i(10, 200)          # outside the view volume
    glutBitmapCharacter(GLUT_BITMAP_8_BY_13, "A")
    assert not lit().any()


def test_display_list_replays_the_glyph():
    pixel_window()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, "Q")
    glEndList()
    assert not lit().any()
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1)     # the bits were unpacked when compiled
    at(30, 20)
    glCallList(lst)
    assert raster_x() == 30 + glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, "Q")
    got = {(int(x) - 30, int(y) - 20) for y, x in zip(*np.nonzero(lit()))}
    assert got == glyph_pixels(GLUT_BITMAP_HELVETICA_18, ord("Q"))


# ------------------------------------------------------------------------ bad arguments
def test_a_stroke_or_unknown_font_warns_and_draws_nothing(capsys):
    pixel_window()
    at(10, 10)
    for bad in (GLUT_STROKE_ROMAN, None, 3, "GLUT_BITMAP_8_BY_13"):
        glutBitmapCharacter(bad, "A")
        assert glutBitmapWidth(bad, "A") == 0
        assert glutBitmapLength(bad, "AB") == 0
        assert glutBitmapHeight(bad) == 0
    err = capsys.readouterr().err
    assert err.count("glutBitmapCharacter: bitmap font") == 4
    assert "Make sure you're not passing a stroke font." in err
    assert raster_x() == 10 and not lit().any()
    assert glGetError() == GL_NO_ERROR


def test_a_character_of_the_wrong_type_raises_type_error():
    pixel_window()
    at(10, 10)
    for bad in ("AB", "", b"xy"):
        with pytest.raises(TypeError):
            glutBitmapCharacter(GLUT_BITMAP_8_BY_13, bad)
    with pytest.raises(TypeError):
        glutBitmapLength(GLUT_BITMAP_8_BY_13, 12)
    assert raster_x() == 10 and not lit().any()


def test_no_current_context_is_harmless():
    _context.make_current(None)
    glutBitmapCharacter(GLUT_BITMAP_8_BY_13, "A")
    glutBitmapString(GLUT_BITMAP_8_BY_13, "AB")
    assert glutBitmapWidth(GLUT_BITMAP_8_BY_13, "A") == 8


# --------------------------------------------------------------------- freeglut additions
def test_bitmap_height_and_string():
    assert [glutBitmapHeight(f) for f in BITMAP_FONTS] == [14, 16, 14, 29, 14, 16, 23]
    pixel_window()
    for pname, value in ODD_UNPACK.items():
        glPixelStorei(pname, value)
    at(4, 40)
    glutBitmapString(GLUT_BITMAP_8_BY_13, "ab\ncd")
    # The newline goes back to the line's start and one font height (14) down.
    assert tuple(glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2]) == (4.25 + 16, 40.25 - 14)
    want = expected_text(GLUT_BITMAP_8_BY_13, b"ab", 4, 40) | expected_text(GLUT_BITMAP_8_BY_13, b"cd", 4, 26)
    assert (lit() == want).all()
    assert {p: int(glGetIntegerv(p)) for p in UNPACK} == ODD_UNPACK


# -------------------------------------------------------------------------------- Mesa
@requires_mesa
def test_text_matches_mesa_drawing_the_same_glyphs():
    """Mesa draws each glyph with glBitmap from the font table and GLUT's unpack state; glemu
    through glutBitmapCharacter with the caller's odd unpack state set."""
    lines = [(GLUT_BITMAP_TIMES_ROMAN_24, "Qgj@", 2, 34), (GLUT_BITMAP_9_BY_15, "x=y;", 3, 18),
             (GLUT_BITMAP_HELVETICA_10, "stencil", 50, 4)]

    def scene_mesa(gl):
        setup(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for font, text, x, y in lines:
            gl.glRasterPos2f(x + 0.25, y + 0.25)
            for ch in text:
                d, c = font.data, ord(ch)
                w = int(d["advance"][c])
                rows = d["bits"][d["offset"][c]:d["offset"][c + 1]]
                gl.glBitmap(w, int(d["height"]), float(d["xorig"]), float(d["yorig"]), float(w), 0.0,
                            np.ascontiguousarray(rows))

    def scene_glemu(gl):
        setup(gl)
        for pname, value in ODD_UNPACK.items():
            gl.glPixelStorei(pname, value)
        for font, text, x, y in lines:
            gl.glRasterPos2f(x + 0.25, y + 0.25)
            for ch in text:
                gl.glutBitmapCharacter(font, ch)

    def setup(gl):
        gl.glViewport(0, 0, 96, 64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 96, 0, 64, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClearColor(0, 0, 0.2, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(1, 0.5, 0)

    mesa = run_mesa(scene_mesa, width=96, height=64, depth_bits=0, stencil_bits=0)
    c = _context.create_context(96, 64, alpha_bits=8, depth_bits=0, stencil_bits=0)
    _context.make_current(c)
    scene_glemu(glemu)
    ours = np.asarray(glReadPixels(0, 0, 96, 64, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(64, 96, 4)
    assert (ours[..., :3] == mesa.color[..., :3]).all()
    assert (ours[..., 0] > 0).sum() > 100
