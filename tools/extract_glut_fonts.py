"""Write glemu/glut/fontdata/*.npz: GLUT's bitmap and stroke fonts, read out of libglut.so.

Run: python tools/extract_glut_fonts.py [path/to/libglut.so.3]

The glyph tables are data, not code: freeglut (the libglut.so.3 of current Linux
distributions) exports them as data symbols (`fgFontFixed8x13`, ..., `fgStrokeRoman`), so
this script loads the library with ctypes (nothing of it runs: no glutInit, no display) and
walks the structures through their pointers. The layouts are freeglut's fg_internal.h:

    SFG_Font       { char *Name; int Quantity; int Height; const GLubyte **Characters;
                     float xorig, yorig; }
                   Characters[c] -> [advance, Height rows of ceil(advance / 8) bytes,
                                     bottom row first, most significant bit leftmost]
    SFG_StrokeFont { char *Name; int Quantity; GLfloat Height; const SFG_StrokeChar **Characters; }
    SFG_StrokeChar { GLfloat Right; int Number; const SFG_StrokeStrip *Strips; }
    SFG_StrokeStrip{ int Number; const SFG_StrokeVertex *Vertices; }
    SFG_StrokeVertex { GLfloat X, Y; }

Where freeglut's data differs from GLUT 3.7's (glut_8x13.c ... glut_roman.c):
  - Stroke fonts: the same Hershey tables (ROMAN, MONO_ROMAN: 128 characters, the same
    strips and vertices, `right` = freeglut's Right).
  - Bitmap fonts: both were generated from the same X fonts (the font names are stored
    here), but GLUT 3.7 keeps each glyph's tight box (width, height, xorig, yorig, advance
    per glyph) while freeglut pads every glyph to one box per font (width = advance,
    height = font height, one xorig/yorig for the font). Drawing either puts the same
    set bits at the same pixels, except where a glyph's ink would lie outside that box
    (left of the pen or right of the advance), which freeglut's generator cut off.
    Spot checks against GLUT 3.7's tables (Helvetica 10: 'A', 'E', '@', ','; 8x13: 1,
    0xB8, 0xFF; Times Roman 24: 'A', 'M', '@', '1', ')', '$') give the same pixels at the
    same advance. Two differ: the 8x13 glyph 2 (a checkerboard), which freeglut's X font
    has one row taller and in the other phase, and Times Roman 24's '/', whose ink GLUT
    3.7 starts one pixel left of the pen (xorig 1), which freeglut's box cannot hold: its
    '/' is moved right and one pixel shorter. Expect the same for other glyphs whose ink
    overhangs the pen or the advance (Times more than the others); all advances checked
    are GLUT 3.7's.
  - Which codes have a glyph: freeglut has one for every code 0..255 (X's default glyph,
    a dotted box, or a blank where the X font has none); GLUT 3.7 has NULL entries, which
    draw nothing and have width 0. GLUT 3.7's tables (glut_8x13.c, glut_hel10.c; the
    sibling fonts come from the same generator) are: the fixed fonts 0..127 and 160..255,
    with 0 and 127 blank glyphs one cell wide; the proportional fonts 32..126 and
    160..255. Those sets are applied here (`glut37_codes`).
"""
import ctypes
import ctypes.util
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parents[1]
OUT = HERE / "glemu" / "glut" / "fontdata"

BITMAP_FONTS = {        # GLUT's name -> freeglut's data symbol
    "8_BY_13": "fgFontFixed8x13",
    "9_BY_15": "fgFontFixed9x15",
    "TIMES_ROMAN_10": "fgFontTimesRoman10",
    "TIMES_ROMAN_24": "fgFontTimesRoman24",
    "HELVETICA_10": "fgFontHelvetica10",
    "HELVETICA_12": "fgFontHelvetica12",
    "HELVETICA_18": "fgFontHelvetica18",
}
STROKE_FONTS = {"ROMAN": "fgStrokeRoman", "MONO_ROMAN": "fgStrokeMonoRoman"}


class SFG_Font(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_int),
                ("Characters", ctypes.POINTER(ctypes.POINTER(ctypes.c_ubyte))),
                ("xorig", ctypes.c_float), ("yorig", ctypes.c_float)]


class SFG_StrokeVertex(ctypes.Structure):
    _fields_ = [("X", ctypes.c_float), ("Y", ctypes.c_float)]


class SFG_StrokeStrip(ctypes.Structure):
    _fields_ = [("Number", ctypes.c_int), ("Vertices", ctypes.POINTER(SFG_StrokeVertex))]


class SFG_StrokeChar(ctypes.Structure):
    _fields_ = [("Right", ctypes.c_float), ("Number", ctypes.c_int),
                ("Strips", ctypes.POINTER(SFG_StrokeStrip))]


class SFG_StrokeFont(ctypes.Structure):
    _fields_ = [("Name", ctypes.c_char_p), ("Quantity", ctypes.c_int), ("Height", ctypes.c_float),
                ("Characters", ctypes.POINTER(ctypes.POINTER(SFG_StrokeChar)))]


FIXED_WIDTH = ("8_BY_13", "9_BY_15")


def glut37_codes(name):
    """The codes GLUT 3.7's table of this font has a glyph for, and the blank ones."""
    if name in FIXED_WIDTH:
        return set(range(0, 128)) | set(range(160, 256)), {0, 127}
    return set(range(32, 127)) | set(range(160, 256)), set()


def bitmap_font(lib, name, symbol):
    font = SFG_Font.in_dll(lib, symbol)
    height = font.Height
    codes, blank = glut37_codes(name)
    cell = font.Characters[ord("M")][0]
    advance = np.zeros(font.Quantity, np.int32)
    present = np.zeros(font.Quantity, bool)
    offset = np.zeros(font.Quantity + 1, np.int64)
    chunks = []
    for c in range(font.Quantity):
        rows = b""
        if c in blank:
            present[c], advance[c] = True, cell
            rows = bytes(height * ((cell + 7) // 8))
        elif c in codes and font.Characters[c]:
            face = font.Characters[c]
            present[c], advance[c] = True, face[0]
            rows = bytes(face[1:1 + height * ((face[0] + 7) // 8)])
        chunks.append(np.frombuffer(rows, np.uint8))
        offset[c + 1] = offset[c] + len(rows)
    return dict(name=font.Name.decode(), height=height, xorig=font.xorig, yorig=font.yorig,
                advance=advance, present=present, offset=offset, bits=np.concatenate(chunks))


def stroke_font(lib, symbol):
    font = SFG_StrokeFont.in_dll(lib, symbol)
    right = np.zeros(font.Quantity, np.float32)
    present = np.zeros(font.Quantity, bool)
    char_strips = [0]           # per character: index of its first strip
    strip_vertices = [0]        # per strip: index of its first vertex
    vertices = []
    for c in range(font.Quantity):
        ch = font.Characters[c]
        if ch:
            ch = ch[0]
            present[c], right[c] = True, ch.Right
            for s in range(ch.Number):
                strip = ch.Strips[s]
                vertices.extend((strip.Vertices[v].X, strip.Vertices[v].Y) for v in range(strip.Number))
                strip_vertices.append(len(vertices))
        char_strips.append(len(strip_vertices) - 1)
    return dict(name=font.Name.decode(), height=np.float32(font.Height), right=right,
                present=present, char_strips=np.array(char_strips, np.int32),
                strip_vertices=np.array(strip_vertices, np.int32),
                vertices=np.array(vertices, np.float32).reshape(-1, 2))


def main(path=ctypes.util.find_library("glut") or "libglut.so"):
    lib = ctypes.CDLL(path)
    OUT.mkdir(parents=True, exist_ok=True)
    for name, symbol in BITMAP_FONTS.items():
        np.savez_compressed(OUT / f"bitmap_{name.lower()}.npz", **bitmap_font(lib, name, symbol))
    for name, symbol in STROKE_FONTS.items():
        np.savez_compressed(OUT / f"stroke_{name.lower()}.npz", **stroke_font(lib, symbol))
    print(f"wrote {len(BITMAP_FONTS) + len(STROKE_FONTS)} fonts to {OUT}")


if __name__ == "__main__":
    main(*sys.argv[1:])
