"""glFeedbackBuffer, glPassThrough (spec 5.3), with PyOpenGL's conventions; glRenderMode,
which enters and leaves both feedback and selection (spec 5.2, glemu/select.py), is in
glemu/render_mode.py.

In GL_FEEDBACK mode nothing is rasterized: GLState.flush hands each batch to
`feedback_batch`, which runs core/feedback.py's clipping, projection and culling and
appends the tokens and vertex values (float32, as the C buffer holds them).

PyOpenGL's calling convention, mirrored here (OpenGL/GL/pointers.py):
- glFeedbackBuffer(size, type, buffer=None) returns the buffer it fills: the one passed
  (a numpy float32 array or a ctypes float array), or a new float32 array of `size`.
- glRenderMode(new) returns the previous mode's result. Leaving GL_FEEDBACK, PyOpenGL
  parses the buffer (OpenGL.GL.feedback.parseFeedback) into records: (token, Vertex) for
  points, bitmaps and pixel rectangles, (token, Vertex, Vertex) for lines,
  (GL_POLYGON_TOKEN, Vertex, ...) for polygons, (GL_PASS_THROUGH_TOKEN, value); a Vertex
  has .vertex, .color and .texture. On overflow it raises GLError(GL_STACK_OVERFLOW). The
  buffer itself holds the raw values either way (written up to its size on overflow).
  With set_raise_errors(False) (C semantics) glRenderMode returns the C result instead:
  the number of values written, or -1 on overflow.
"""
import ctypes

import numpy as np

from core import feedback as F

from . import enums as E
from ._call import Fail, check_enum, gl_call
from .state import transform

# Values per vertex (position, colour, texture) for each type (spec table 5.2).
_VERTEX_LAYOUT = {E.GL_2D: (2, False, False), E.GL_3D: (3, False, False),
                  E.GL_3D_COLOR: (3, True, False), E.GL_3D_COLOR_TEXTURE: (3, True, True),
                  E.GL_4D_COLOR_TEXTURE: (4, True, True)}


class FeedbackState:
    """The feedback buffer, its type and the values produced since glRenderMode(GL_FEEDBACK)."""

    def __init__(self):
        self.buffer = None      # float32 view of the user's memory
        self.owner = None       # what glFeedbackBuffer returned
        self.size = 0
        self.type = E.GL_2D
        self.chunks = []        # float32 arrays of tokens and values, in order
        self.count = 0
        # A stipple reset not yet reported with a GL_LINE_RESET_TOKEN (Mesa's feedback
        # stage keeps it for the context's life, across glRenderMode calls).
        self.pending_reset = False


def _fb(st):
    f = getattr(st, "feedback", None)
    if f is None:
        f = st.feedback = FeedbackState()
    return f


def buffer_view(buffer, dtype, kinds, call):
    """The caller's buffer as a flat array of dtype sharing its memory, for the results
    glFeedbackBuffer (float32) and glSelectBuffer (uint32) write: a contiguous numpy array
    of that item size and of a dtype kind in `kinds` (viewed as dtype), a ctypes array,
    or any buffer object."""
    if isinstance(buffer, np.ndarray):
        if buffer.dtype.itemsize != np.dtype(dtype).itemsize or buffer.dtype.kind not in kinds \
                or not buffer.flags.c_contiguous:
            raise TypeError(f"{call} needs a contiguous {np.dtype(dtype).name} array")
        return buffer.reshape(-1).view(dtype)
    if isinstance(buffer, ctypes.Array):
        return np.frombuffer(buffer, dtype)
    return np.frombuffer(memoryview(buffer).cast("B"), dtype)


@gl_call(kind="read", immediate=True)
def glFeedbackBuffer(st, size, type, buffer=None):
    check_enum(type, _VERTEX_LAYOUT)
    if size < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if st.render_mode == E.GL_FEEDBACK:
        raise Fail(E.GL_INVALID_OPERATION)
    f = _fb(st)
    if buffer is None:
        buffer = np.zeros(size, np.float32)
    view = buffer_view(buffer, np.float32, "f", "glFeedbackBuffer")
    f.buffer, f.owner, f.size, f.type = view, buffer, int(size), type
    return buffer


@gl_call(kind="read")
def glPassThrough(st, token):
    if st.render_mode == E.GL_FEEDBACK:
        _append(_fb(st), np.array([E.GL_PASS_THROUGH_TOKEN, token], np.float32))


def _append(f, values):
    f.chunks.append(values)
    f.count += len(values)


class Vertex:
    """One feedback vertex, as PyOpenGL's OpenGL.GL.feedback.Vertex."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture


def parse_feedback(buffer, count, type):
    """Records of the first `count` values, as PyOpenGL's parseFeedback builds them."""
    npos, has_color, has_tex = _VERTEX_LAYOUT[type]
    vsize = npos + 4 * has_color + 4 * has_tex

    def vertex(i):
        col = buffer[i + npos:i + npos + 4] if has_color else None
        tex = buffer[i + npos + 4:i + vsize] if has_tex else None
        return Vertex(buffer[i:i + npos], col, tex), i + vsize

    out, i = [], 0
    single = (E.GL_POINT_TOKEN, E.GL_BITMAP_TOKEN, E.GL_DRAW_PIXEL_TOKEN, E.GL_COPY_PIXEL_TOKEN)
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in single:
            v, i = vertex(i)
            out.append((token, v))
        elif token in (E.GL_LINE_TOKEN, E.GL_LINE_RESET_TOKEN):
            a, i = vertex(i)
            b, i = vertex(i)
            out.append((token, a, b))
        elif token == E.GL_PASS_THROUGH_TOKEN:
            out.append((token, buffer[i]))
            i += 1
        elif token == E.GL_POLYGON_TOKEN:
            n = int(buffer[i])
            i += 1
            rec = [token]
            for _ in range(n):
                v, i = vertex(i)
                rec.append(v)
            out.append(tuple(rec))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return out


# --- batches (called by GLState.flush) ------------------------------------------------------
def feedback_batch(st, ps, kind, clip, attrs, idx, prov, texcoords, edges=None):
    """Append the feedback of one flushed batch: core state ps (user clip planes filled in),
    clip-space positions, lit colours (4 or 8 columns), texture coordinates (n, 4) already
    through the texture matrix; for triangles, their edge masks (glemu/polygon.py, None:
    all edges), which glPolygonMode's line and point modes report."""
    f = _fb(st)
    if f.count > f.size:
        return   # overflowed already: nothing more can be stored
    ncol = attrs.shape[1]
    a = np.ascontiguousarray(np.concatenate([attrs, texcoords], axis=1), np.float64)
    clip = np.ascontiguousarray(clip, np.float64)
    idx = np.ascontiguousarray(idx, np.int64)
    prov = np.ascontiguousarray(prov, np.int64)
    if kind == "triangles":
        values = _polygon_records(st, ps, f, clip, a, ncol, idx.reshape(-1, 3), prov, edges)
    elif kind == "lines":
        segs = idx.reshape(-1, 2)
        # The spec puts GL_LINE_RESET_TOKEN where the stipple counter resets (each GL_LINES
        # segment, each strip's first); Mesa's feedback stage writes it only for the first
        # line after a reset_stipple_counter call, which only its polygon-mode stage makes
        # (gallium draw_pipe_unfilled.c; the primitive decomposer's reset flags go to the
        # stipple stage, which feedback leaves out). glemu follows Mesa: a reset pending
        # from a polygon drawn as lines (f.pending_reset) goes to the first line here.
        reset = np.zeros(len(segs), bool)
        if f.pending_reset and len(segs):
            reset[0] = True
        values = _line_records(ps, f.type, clip, a, ncol, segs, prov, reset)
        if len(values):
            f.pending_reset = False
    else:
        values = _point_records(ps, f.type, clip, a, ncol, idx.reshape(-1))
    _append(f, values)


def mesa_vertex_order(tris, edges):
    """The batch's triangles (glemu/immediate.py decompose's order, edge masks of
    glemu/polygon.py) in the vertex order and with the flags Mesa's draw module gives them
    (gallium draw_decompose_tmp.h, last vertex provoking): a quad a b c d as (a b d)
    (b c d), where glemu rasterizes (a b c) (a c d); a quad-strip quad (2 0 3) (0 1 3); a
    polygon's triangle j as (j+1 j+2 0); triangles, strips and fans as they are. Flags
    (core/feedback.py): bit k, the edge from vertex k to k + 1 is a boundary edge;
    FLAG_RESET on each polygon's first triangle. What is drawn keeps glemu's split
    (glemu/quads.py)."""
    from .polygon import ALL_EDGES, CLASS_POLYGON, CLASS_QUAD, CLASS_QUAD_STRIP, CLASS_SHIFT, POLYGON_START
    m = len(tris)
    if edges is None:
        return tris, np.full(m, ALL_EDGES | F.FLAG_RESET, np.int64)
    e = np.asarray(edges, np.int64)
    cls = (e >> CLASS_SHIFT) & 3
    bits = e & ALL_EDGES
    start = ((e & POLYGON_START) != 0) | (cls == 0)
    flags = bits | np.where(start, F.FLAG_RESET, 0)
    if not (cls != 0).any():
        return tris, flags
    out = np.array(tris, copy=True)

    def bit(rows, k):
        return (bits[rows] >> k) & 1
    # Quads and quad-strip quads are pairs (A, B) of triangles, A with the start bit.
    for c in (CLASS_QUAD, CLASS_QUAD_STRIP):
        A = np.flatnonzero((cls == c) & ((e & POLYGON_START) != 0))
        if not len(A):
            continue
        B = A + 1
        ta, tb = tris[A], tris[B]
        if c == CLASS_QUAD:         # A = (a b c), B = (a c d) -> (a b d), (b c d)
            out[A] = np.stack([ta[:, 0], ta[:, 1], tb[:, 2]], axis=1)
            out[B] = np.stack([ta[:, 1], ta[:, 2], tb[:, 2]], axis=1)
            fa = bit(A, 0) | bit(B, 2) << 2
            fb = bit(A, 1) | bit(B, 1) << 1
        else:                       # A = (q q+1 q+3), B = (q q+3 q+2) -> (q+2 q q+3), (q q+1 q+3)
            out[A] = np.stack([tb[:, 2], ta[:, 0], ta[:, 2]], axis=1)
            out[B] = ta
            fa = bit(B, 2) | bit(B, 1) << 2
            fb = bit(A, 0) | bit(A, 1) << 1
        flags[A] = fa | F.FLAG_RESET
        flags[B] = fb
    poly = np.flatnonzero(cls == CLASS_POLYGON)
    out[poly] = tris[poly][:, [1, 2, 0]]
    flags[poly] = bit(poly, 1) | bit(poly, 2) << 1 | bit(poly, 0) << 2 | np.where(start[poly], F.FLAG_RESET, 0)
    return out, flags


def _cull_stage(st):
    """Whether Mesa's cull stage runs (gallium draw_pipe_validate.c): culling on, or what
    needs a triangle's facing or slope (two-sided colour, a polygon offset, a polygon mode
    other than fill). It drops zero-area triangles and judges facing per triangle."""
    en = st.enabled
    return bool(en[E.GL_CULL_FACE] or st.two_sided_color or en[E.GL_POLYGON_OFFSET_FILL]
                or en[E.GL_POLYGON_OFFSET_LINE] or en[E.GL_POLYGON_OFFSET_POINT]
                or st.polygon_mode != (E.GL_FILL, E.GL_FILL))


_MODE_CODES = {E.GL_FILL: F.MODE_FILL, E.GL_LINE: F.MODE_LINE, E.GL_POINT: F.MODE_POINT}
_RECORD_TOKENS = np.array([E.GL_POINT_TOKEN, E.GL_LINE_TOKEN, E.GL_LINE_RESET_TOKEN, E.GL_POLYGON_TOKEN],
                          np.float32)
_RECORD_VERTICES = np.array([1, 2, 2, 3], np.int64)


def _polygon_records(st, ps, f, clip, a, ncol, tris, prov, edges):
    """Records of a batch of triangles as Mesa writes them (core/feedback.py
    feedback_polygons_mesa): polygons of three vertices, or under glPolygonMode lines and
    points; facing, culling, two-sided colour and polygon offset as Mesa's pipeline
    decides them. glPolygonOffset's units do not show (Mesa's feedback has no depth
    buffer resolution to scale them by), its factor does."""
    mtris, flags = mesa_vertex_order(tris, edges)
    en = st.enabled
    offset = np.array([en[E.GL_POLYGON_OFFSET_FILL], en[E.GL_POLYGON_OFFSET_LINE],
                       en[E.GL_POLYGON_OFFSET_POINT], st.polygon_offset[0]], np.float64)
    modes = np.array([_MODE_CODES[st.polygon_mode[0]], _MODE_CODES[st.polygon_mode[1]]], np.int64)
    n_rec, kinds, n_rows, rows, pending = F.feedback_polygons_mesa(
        clip, a, ncol, np.ascontiguousarray(mtris, np.int64), prov, np.ascontiguousarray(flags, np.int64),
        modes, _cull_stage(st), offset, int(f.pending_reset), ps.i, ps.f)
    f.pending_reset = bool(pending)
    kinds = kinds[:n_rec]
    return _records(f.type, _RECORD_TOKENS[kinds], rows[:n_rows], _RECORD_VERTICES[kinds],
                    with_count=kinds == F.REC_POLYGON)


def _line_records(ps, type, clip, a, ncol, segs, prov, reset):
    """Records of the segments that survive clipping; reset (per segment): a stipple reset
    happens before it, so the next surviving segment is a GL_LINE_RESET_TOKEN."""
    keep, verts = F.feedback_lines(clip, a, ncol, segs, prov, ps.i, ps.f)
    k = np.flatnonzero(keep)
    # A reset before a clipped-away segment carries on to the next one that is reported.
    since = np.cumsum(reset)
    before = np.concatenate([[0], since[k[:-1]]]) if len(k) else since[:0]
    tokens = np.where(since[k] > before, E.GL_LINE_RESET_TOKEN, E.GL_LINE_TOKEN)
    rows = (2 * k[:, None] + np.arange(2)).reshape(-1)
    return _records(type, tokens, verts[rows], np.full(len(k), 2, np.int64))


def _point_records(ps, type, clip, a, ncol, idx):
    keep, verts = F.feedback_points(clip, a, ncol, idx, ps.i, ps.f)
    k = np.flatnonzero(keep)
    return _records(type, E.GL_POINT_TOKEN, verts[k], np.ones(len(k), np.int64))


def feedback_pixels(st, token):
    """glBitmap, glDrawPixels, glCopyPixels in feedback mode: the token and the raster
    position's vertex (window x, y, z, clip w, raster colour), when the position is valid.

    glemu keeps no texture coordinates with the raster position: the current ones (through
    the texture matrix) stand in for them."""
    if not st.raster_valid:
        return
    f = _fb(st)
    tex = transform(np.array([st.texcoord], np.float64), st.stacks[E.GL_TEXTURE][-1])
    row = np.concatenate([np.asarray(st.raster_pos, np.float64), np.asarray(st.raster_color, np.float64),
                          tex[0]])[None, :]
    _append(f, _records(f.type, token, row, np.ones(1, np.int64)))


def _vertex_values(type, verts):
    """(n, vsize) values of vertex rows (x y z w r g b a s t r q) for a feedback type."""
    npos, has_color, has_tex = _VERTEX_LAYOUT[type]
    cols = list(range(npos)) + ([4, 5, 6, 7] if has_color else []) + ([8, 9, 10, 11] if has_tex else [])
    return verts[:, cols]


def _records(type, tokens, verts, counts, with_count=False):
    """Token (one or per record), the vertex count where with_count (one or per record),
    then each record's vertices."""
    if len(counts) == 0:
        return np.zeros(0, np.float32)
    vals = _vertex_values(type, verts).astype(np.float32)
    vsize = vals.shape[1]
    with_count = np.broadcast_to(np.asarray(with_count, bool), counts.shape)
    head = 1 + with_count.astype(np.int64)
    lengths = head + counts * vsize
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    out = np.empty(int(lengths.sum()), np.float32)
    out[starts] = tokens
    out[starts[with_count] + 1] = counts[with_count]
    # Each vertex's first value: its record's start + header + its rank in the record.
    rec = np.repeat(np.arange(len(counts)), counts)
    rank = np.arange(len(rec)) - np.repeat(np.cumsum(counts) - counts, counts)
    first = starts[rec] + head[rec] + rank * vsize
    out[(first[:, None] + np.arange(vsize)).reshape(-1)] = vals.reshape(-1)
    return out


__all__ = ["glFeedbackBuffer", "glPassThrough"]
