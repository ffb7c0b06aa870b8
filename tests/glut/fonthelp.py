"""Helpers of the GLUT font tests: a pixel-exact 2D window, glyph bitmaps unpacked by numpy
(independently of glBitmap's unpacker), the stroke strips of a glyph."""
import numpy as np

from glemu import (GL_COLOR_BUFFER_BIT, GL_MODELVIEW, GL_PROJECTION, GL_RGBA, GL_UNSIGNED_BYTE,
                   glClear, glClearColor, glColor3f, glLoadIdentity, glMatrixMode, glOrtho,
                   glReadPixels, glViewport)
from contexts import make_ctx


def pixel_window(width=96, height=64):
    """A current context whose object units are pixels (origin bottom left), cleared to black,
    drawing in white."""
    ctx = make_ctx(width, height, alpha_bits=8, depth_bits=0, stencil_bits=0)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, width, 0, height, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 1, 1)
    return ctx


def lit(width=96, height=64):
    """(height, width) bool: the pixels drawn (red channel set), rows bottom-up."""
    rgba = np.asarray(glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    return rgba.reshape(height, width, 4)[..., 0] > 0


def glyph_pixels(font, c):
    """The set bits of glyph c as (x, y) offsets from the raster position."""
    d = font.data
    w, h = int(d["advance"][c]), int(d["height"])
    rows = d["bits"][d["offset"][c]:d["offset"][c + 1]].reshape(h, (w + 7) // 8)
    ys, xs = np.nonzero(np.unpackbits(rows, axis=1)[:, :w])
    return {(int(x - d["xorig"]), int(y - d["yorig"])) for x, y in zip(xs, ys)}


def expected_text(font, codes, x0, y0, width=96, height=64):
    """The pixels a line of glyphs drawn from raster position (x0, y0) sets."""
    out = np.zeros((height, width), bool)
    x = x0
    for c in codes:
        if not font.data["present"][c]:
            continue
        for dx, dy in glyph_pixels(font, c):
            if 0 <= x + dx < width and 0 <= y0 + dy < height:
                out[y0 + dy, x + dx] = True
        x += int(font.data["advance"][c])
    return out


def strips(font, c):
    """Glyph c's strokes: (n, 2) float32 arrays."""
    d = font.data
    first, last = d["char_strips"][c], d["char_strips"][c + 1]
    s = d["strip_vertices"]
    return [d["vertices"][s[i]:s[i + 1]] for i in range(first, last)]
