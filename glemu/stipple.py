"""glLineStipple (GL 1.1 3.4.2), glPolygonStipple and glGetPolygonStipple (3.5.2).

The line pattern and repeat factor go to core as they are (core/points_lines.py keeps the
counter). The polygon pattern is a 32x32 bitmap unpacked at the call like glBitmap's data
(the unpack state of the moment, so a display list keeps it as compiled) and stored as 32
row masks, bit x of row y set where a filled polygon produces a fragment at window
(x mod 32, y mod 32); rows start at the bottom (window y mod 32 = 0)."""
import numpy as np

from core import state as S

from . import context
from . import enums as E
from ._call import Fail, gl_call

DEFAULT_LINE_STIPPLE = (1, 0xFFFF)
DEFAULT_POLYGON_STIPPLE = (0xFFFFFFFF,) * 32
_BIT_WEIGHTS = np.int64(1) << np.arange(32, dtype=np.int64)


def line_stipple(st):
    return getattr(st, "line_stipple", DEFAULT_LINE_STIPPLE)


def polygon_stipple(st):
    return getattr(st, "polygon_stipple", DEFAULT_POLYGON_STIPPLE)


@gl_call()
def glLineStipple(st, factor, pattern):
    # The factor is clamped to [1, 256] (spec 3.4.2); the pattern keeps its low 16 bits.
    st.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)


def glPolygonStipple(mask):
    ctx = context.current()
    rows = None
    if ctx is not None and mask is not None:
        from .pixels import _unpack_bitmap
        bits = _unpack_bitmap(ctx.state, 32, 32, mask).astype(np.int64)
        rows = tuple(int(v) for v in bits @ _BIT_WEIGHTS)
    return _glPolygonStipple(rows)


def _glPolygonStipple(st, rows):
    if rows is None:
        raise Fail(E.GL_INVALID_VALUE)
    st.polygon_stipple = rows


_glPolygonStipple.__name__ = "glPolygonStipple"
_glPolygonStipple = gl_call()(_glPolygonStipple)


@gl_call(kind="read", immediate=True)
def glGetPolygonStipple(st, mask=None):
    """The pattern as 128 bytes, rows bottom-up, 4 bytes a row, most significant bit first
    unless GL_PACK_LSB_FIRST. The other pack parameters leave a 32-bit-wide mask as it is
    for alignments up to 4, as PyOpenGL's 128-byte result assumes."""
    rows = np.array(polygon_stipple(st), np.int64)
    bits = ((rows[:, None] >> np.arange(32)) & 1).astype(np.uint8)
    lsb = st.pixel_store.get(E.GL_PACK_LSB_FIRST, 0)
    out = np.packbits(bits, axis=1, bitorder="little" if lsb else "big").reshape(-1)
    if mask is not None:
        np.asarray(mask).reshape(-1)[:128] = out
    return out


def apply_pipeline_state(st, ps):
    i = ps.i
    en = st.enabled
    factor, pattern = line_stipple(st)
    i[S.I_LINE_STIPPLE] = en[E.GL_LINE_STIPPLE]
    i[S.I_LINE_STIPPLE_FACTOR] = factor
    i[S.I_LINE_STIPPLE_PATTERN] = pattern
    i[S.I_POLY_STIPPLE] = en[E.GL_POLYGON_STIPPLE]
    i[S.I_POLY_STIPPLE_ROWS:S.I_POLY_STIPPLE_ROWS + 32] = polygon_stipple(st)


GETTERS = {
    E.GL_LINE_STIPPLE_PATTERN: ("i", lambda st: (line_stipple(st)[1],)),
    E.GL_LINE_STIPPLE_REPEAT: ("i", lambda st: (line_stipple(st)[0],)),
}
# Registered with glGetIntegerv and friends (glemu/queries.py keeps the table).

__all__ = ["glGetPolygonStipple", "glLineStipple", "glPolygonStipple"]
