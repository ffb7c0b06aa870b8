"""GLUT 3.7's bitmap and stroke fonts (glut_bitmap.c, glut_bwidth.c, glut_stroke.c,
glut_swidth.c), drawn through glemu's public GL calls as GLUT draws them.

- A bitmap character is one glBitmap(width, height, xorig, yorig, advance, 0, rows) with
  the unpack state GLUT sets for it (swap bytes, lsb first off; row length, skip rows,
  skip pixels 0; alignment 1): each of the six is read with glGetIntegerv before and set
  back after, as GLUT 3.7 does (not through the client attribute stack).
- A stroke character is one GL_LINE_STRIP per stroke, glVertex2f per point, then
  glTranslatef(right, 0, 0).
- Widths are GLUT 3.7's: the bitmap advance; the stroke `right` truncated to an int
  (freeglut rounds it), and lengths are sums of those widths (no newline handling,
  unlike freeglut). A code outside the font, or one the font has no glyph for (GLUT
  3.7's NULL entries), draws nothing and has width 0.

Glyph data: glemu/glut/fontdata/*.npz, written by tools/extract_glut_fonts.py from the
freeglut library's tables (the same X fonts and Hershey strokes as GLUT 3.7; where they
differ is written down in that script). Each font keeps freeglut's shape: one glyph box
per font (height, xorig, yorig), width = advance.

Font handles are opaque objects under PyOpenGL's names (GLUT_BITMAP_8_BY_13, ...). Any
other value is handled as freeglut handles it: a warning on stderr ("bitmap font ... not
found"), nothing drawn, width 0. (GLUT 3.7 would dereference it and crash.)

The freeglut additions PyOpenGL's GLUT exposes are here too, with freeglut's meaning:
glutBitmapHeight, glutBitmapString (a newline moves back to the line's start and down one
font height), glutStrokeHeight, glutStrokeString.

Characters: an int, a one-character str or a one-byte bytes (what PyOpenGL's keyboard
callback passes); strings: str (code points) or bytes, read up to a NUL as C reads them.
"""
import pathlib

import numpy as np

from .. import context as _context
from .. import enums as E
from .. import gl as _gl
from .state import _warning

_DATA = pathlib.Path(__file__).resolve().parent / "fontdata"
# The unpack state GLUT sets around glBitmap, in GLUT's order, with the values it sets.
_UNPACK = ((E.GL_UNPACK_SWAP_BYTES, 0), (E.GL_UNPACK_LSB_FIRST, 0), (E.GL_UNPACK_ROW_LENGTH, 0),
           (E.GL_UNPACK_SKIP_ROWS, 0), (E.GL_UNPACK_SKIP_PIXELS, 0), (E.GL_UNPACK_ALIGNMENT, 1))


class _Font:
    """A GLUT font handle; its glyph table is read from fontdata/ on first use."""
    kind = ""

    def __init__(self, name):
        self.name = name
        self._data = None

    def __repr__(self):
        return f"<GLUT_{self.kind.upper()}_{self.name}>"

    @property
    def data(self):
        if self._data is None:
            with np.load(_DATA / f"{self.kind}_{self.name.lower()}.npz") as npz:
                self._data = {k: npz[k] for k in npz.files}
        return self._data


class BitmapFont(_Font):
    kind = "bitmap"


class StrokeFont(_Font):
    kind = "stroke"


GLUT_BITMAP_8_BY_13 = BitmapFont("8_BY_13")
GLUT_BITMAP_9_BY_15 = BitmapFont("9_BY_15")
GLUT_BITMAP_TIMES_ROMAN_10 = BitmapFont("TIMES_ROMAN_10")
GLUT_BITMAP_TIMES_ROMAN_24 = BitmapFont("TIMES_ROMAN_24")
GLUT_BITMAP_HELVETICA_10 = BitmapFont("HELVETICA_10")
GLUT_BITMAP_HELVETICA_12 = BitmapFont("HELVETICA_12")
GLUT_BITMAP_HELVETICA_18 = BitmapFont("HELVETICA_18")
GLUT_STROKE_ROMAN = StrokeFont("ROMAN")
GLUT_STROKE_MONO_ROMAN = StrokeFont("MONO_ROMAN")


def _code(character):
    if isinstance(character, (str, bytes, bytearray)):
        if len(character) != 1:
            raise TypeError(f"a GLUT character is an int or one character, not {character!r}")
        return ord(character)
    return int(character)


def _codes(string):
    """The character codes of a C string: up to its first NUL."""
    if isinstance(string, (bytes, bytearray)):
        codes = list(string)
    elif isinstance(string, str):
        codes = [ord(ch) for ch in string]
    else:
        raise TypeError(f"a GLUT string is a str or bytes, not {type(string).__name__}")
    return codes[:codes.index(0)] if 0 in codes else codes


def _font(font, kind, call):
    if isinstance(font, kind):
        return font.data
    other = "stroke" if kind is BitmapFont else "bitmap"
    _warning(f"{call}: {kind.kind} font {font!r} not found. "
             f"Make sure you're not passing a {other} font.")
    return None


def _has_glyph(data, c):
    return 0 <= c < len(data["present"]) and bool(data["present"][c])


# --- bitmap fonts -------------------------------------------------------------------------
def _bitmap(data, c):
    """glBitmap of glyph c (which exists), under GLUT's unpack state."""
    width = int(data["advance"][c])
    rows = data["bits"][data["offset"][c]:data["offset"][c + 1]]
    _gl.glBitmap(width, int(data["height"]), float(data["xorig"]), float(data["yorig"]),
                 float(width), 0.0, rows.tobytes())


def _with_glyph_unpack_state(draw):
    if _context.current() is None:
        return
    saved = [int(_gl.glGetIntegerv(pname)) for pname, _ in _UNPACK]
    for pname, value in _UNPACK:
        _gl.glPixelStorei(pname, value)
    try:
        draw()
    finally:
        for (pname, _), value in zip(_UNPACK, saved):
            _gl.glPixelStorei(pname, value)


def glutBitmapCharacter(font, character):
    data = _font(font, BitmapFont, "glutBitmapCharacter")
    c = _code(character)
    if data is None or not _has_glyph(data, c):
        return
    _with_glyph_unpack_state(lambda: _bitmap(data, c))


def glutBitmapWidth(font, character):
    data = _font(font, BitmapFont, "glutBitmapWidth")
    c = _code(character)
    if data is None or not _has_glyph(data, c):
        return 0
    return int(data["advance"][c])


def glutBitmapLength(font, string):
    data = _font(font, BitmapFont, "glutBitmapLength")
    if data is None:
        return 0
    return sum(int(data["advance"][c]) for c in _codes(string) if _has_glyph(data, c))


def glutBitmapHeight(font):
    data = _font(font, BitmapFont, "glutBitmapHeight")
    return 0 if data is None else int(data["height"])


def glutBitmapString(font, string):
    data = _font(font, BitmapFont, "glutBitmapString")
    if data is None:
        return
    codes = _codes(string)

    def draw():
        x = 0.0
        for c in codes:
            if c == 10:      # freeglut: back to the line's start, one font height down
                _gl.glBitmap(0, 0, 0.0, 0.0, -x, -float(data["height"]), None)
                x = 0.0
            elif _has_glyph(data, c):
                _bitmap(data, c)
                x += float(data["advance"][c])
    if codes:
        _with_glyph_unpack_state(draw)


# --- stroke fonts -------------------------------------------------------------------------
def _strokes(data, c):
    """Glyph c's strokes: a list of (n, 2) float32 point arrays."""
    vertices, starts = data["vertices"], data["strip_vertices"]
    first, last = data["char_strips"][c], data["char_strips"][c + 1]
    return [vertices[starts[s]:starts[s + 1]] for s in range(first, last)]


def _stroke(data, c):
    for points in _strokes(data, c):
        _gl.glBegin(E.GL_LINE_STRIP)
        for x, y in points.tolist():
            _gl.glVertex2f(x, y)
        _gl.glEnd()
    _gl.glTranslatef(float(data["right"][c]), 0.0, 0.0)


def glutStrokeCharacter(font, character):
    data = _font(font, StrokeFont, "glutStrokeCharacter")
    c = _code(character)
    if data is not None and _has_glyph(data, c):
        _stroke(data, c)


def glutStrokeWidth(font, character):
    data = _font(font, StrokeFont, "glutStrokeWidth")
    c = _code(character)
    if data is None or not _has_glyph(data, c):
        return 0
    return int(data["right"][c])     # GLUT 3.7 truncates (freeglut rounds)


def glutStrokeLength(font, string):
    data = _font(font, StrokeFont, "glutStrokeLength")
    if data is None:
        return 0
    return sum(int(data["right"][c]) for c in _codes(string) if _has_glyph(data, c))


def glutStrokeHeight(font):
    data = _font(font, StrokeFont, "glutStrokeHeight")
    return 0.0 if data is None else float(data["height"])


def glutStrokeString(font, string):
    data = _font(font, StrokeFont, "glutStrokeString")
    if data is None:
        return
    length = 0.0
    for c in _codes(string):
        if c == 10:          # freeglut: back to the line's start, one font height down
            _gl.glTranslatef(-length, -float(data["height"]), 0.0)
            length = 0.0
        elif _has_glyph(data, c):
            _stroke(data, c)
            length += float(data["right"][c])


__all__ = [n for n in globals() if n.startswith(("glut", "GLUT_"))]
