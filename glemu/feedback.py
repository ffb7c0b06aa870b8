"""glFeedbackBuffer, glRenderMode, glPassThrough (spec 5.3), with PyOpenGL's conventions.

glRenderMode also enters and leaves selection (spec 5.2), whose state and records live
in glemu/select.py.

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
from core import state as S

from . import enums as E
from ._call import Fail, check_enum, gl_call
from .errors import GLError, raise_errors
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


@gl_call(kind="read", immediate=True)
def glRenderMode(st, mode):
    check_enum(mode, (E.GL_RENDER, E.GL_FEEDBACK, E.GL_SELECT))
    from . import select   # here: select imports this module
    f = _fb(st)
    if mode == E.GL_FEEDBACK and f.buffer is None:
        raise Fail(E.GL_INVALID_OPERATION)
    if mode == E.GL_SELECT and select.select_state(st).buffer is None:
        raise Fail(E.GL_INVALID_OPERATION)
    old = st.render_mode
    result = 0
    if old == E.GL_FEEDBACK:
        result = _finish(f)
    elif old == E.GL_SELECT:
        result = select.leave(st)
    if mode == E.GL_SELECT:
        select.enter(st)
    st.render_mode = mode
    f.chunks, f.count = [], 0
    if old == E.GL_RENDER or not raise_errors():
        return result
    if result < 0:
        raise GLError(E.GL_STACK_OVERFLOW, "glRenderMode", (mode,))
    if old == E.GL_SELECT:
        return select.parse_select(select.select_state(st).buffer, result)
    return parse_feedback(f.buffer, result, f.type)


def _finish(f):
    """Copy the values into the user's buffer; the value count, or -1 if they overflowed it."""
    values = np.concatenate(f.chunks) if f.chunks else np.zeros(0, np.float32)
    n = min(len(values), f.size)
    f.buffer[:n] = values[:n]
    return len(values) if len(values) <= f.size else -1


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
    if kind == "triangles" and st.polygon_mode != (E.GL_FILL, E.GL_FILL):
        values = _polygon_mode_records(st, ps, f.type, clip, a, ncol, idx.reshape(-1, 3), prov, edges)
    elif kind == "triangles":
        tris = mesa_vertex_order(idx.reshape(-1, 3), edges)
        values = _polygon_records(ps, f.type, clip, a, ncol, tris, prov, _cull_stage(st))
    elif kind == "lines":
        segs = idx.reshape(-1, 2)
        # Every line is a GL_LINE_TOKEN, as in Mesa: the spec puts GL_LINE_RESET_TOKEN where
        # the stipple counter resets (each GL_LINES segment, each strip's first), but Mesa's
        # feedback stage only writes it after a reset_stipple_counter call, which only its
        # polygon-mode stage makes (gallium draw_pipe_unfilled.c; the decomposer's reset
        # flags go to the stipple stage, absent in feedback). See _polygon_mode_records.
        reset = np.zeros(len(segs), bool)
        values = _line_records(ps, f.type, clip, a, ncol, segs, prov, reset)
    else:
        values = _point_records(ps, f.type, clip, a, ncol, idx.reshape(-1))
    _append(f, values)


def mesa_vertex_order(tris, edges):
    """The batch's triangles (glemu/immediate.py decompose's order) with their vertices
    in the order Mesa's draw module emits them to feedback (gallium draw_decompose_tmp.h,
    last vertex provoking): a quad a b c d as (a b d) (b c d), where glemu rasterizes
    (a b c) (a c d); a quad-strip quad (2 0 3) (0 1 3); a polygon's triangle j as
    (j+1 j+2 0). Triangles, strips and fans are already in that order. The primitive
    class comes from the edge masks (glemu/polygon.py); the split of what is drawn stays
    glemu's (glemu/quads.py)."""
    from .polygon import CLASS_POLYGON, CLASS_QUAD, CLASS_QUAD_STRIP, CLASS_SHIFT, POLYGON_START
    if edges is None or not len(tris):
        return tris
    e = np.asarray(edges, np.int64)
    cls = (e >> CLASS_SHIFT) & 3
    if not (cls != 0).any():
        return tris
    out = np.array(tris, copy=True)
    # Quads and quad-strip quads are pairs (first, second) of triangles, the first with
    # the polygon-start bit.
    for c in (CLASS_QUAD, CLASS_QUAD_STRIP):
        first = np.flatnonzero((cls == c) & ((e & POLYGON_START) != 0))
        if not len(first):
            continue
        A, B = tris[first], tris[first + 1]
        if c == CLASS_QUAD:         # A = (a b c), B = (a c d)
            out[first] = np.stack([A[:, 0], A[:, 1], B[:, 2]], axis=1)
            out[first + 1] = np.stack([A[:, 1], A[:, 2], B[:, 2]], axis=1)
        else:                       # A = (q q+1 q+3), B = (q q+3 q+2)
            out[first] = np.stack([B[:, 2], A[:, 0], A[:, 2]], axis=1)
            out[first + 1] = A
    poly = cls == CLASS_POLYGON
    out[poly] = tris[poly][:, [1, 2, 0]]
    return out


def _cull_stage(st):
    """Whether Mesa's cull stage runs (gallium draw_pipe_validate.c): culling on, or what
    needs a triangle's facing or slope (two-sided colour, a polygon offset, a polygon mode
    other than fill). It drops zero-area triangles and judges facing per emitted triangle."""
    en = st.enabled
    return bool(en[E.GL_CULL_FACE] or st.two_sided_color or en[E.GL_POLYGON_OFFSET_FILL]
                or en[E.GL_POLYGON_OFFSET_LINE] or en[E.GL_POLYGON_OFFSET_POINT]
                or st.polygon_mode != (E.GL_FILL, E.GL_FILL))


def _polygon_records(ps, type, clip, a, ncol, tris, prov, need_det):
    """Polygon records of triangles in Mesa's vertex order: each a triangle (3 vertices),
    a clipped one as the fan Mesa cuts its clipped polygon into (core/feedback.py)."""
    n, verts, _ = F.feedback_triangles_mesa(clip, a, ncol, np.ascontiguousarray(tris, np.int64),
                                           prov, need_det, ps.i, ps.f)
    return _records(type, E.GL_POLYGON_TOKEN, verts[:3 * n], np.full(n, 3, np.int64), with_count=True)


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


def _polygon_mode_records(st, ps, type, clip, a, ncol, tris, prov, edges):
    """Triangles under glPolygonMode: each polygon, in submission order, as a polygon
    record (GL_FILL), as line records of its boundary edges (GL_LINE: the first reported
    one of each polygon a GL_LINE_RESET_TOKEN) or as point records of the (clipped)
    polygon's vertices that start them (GL_POINT), in Mesa's order (glemu/polygon.py mesa_order). Facing,
    culling, flat and two-sided colour and the line/point polygon offset are decided as
    for drawing (glemu/polygon.py draw_polygons). Edges are clipped against the view
    volume as lines (a cut along its faces is no edge, as Mesa); polygons that a user clip
    plane cuts are clipped as polygons first, so the cut along the plane is an edge (as
    Mesa, and as drawing does)."""
    from .polygon import (ALL_EDGES, classify, face_colours, mesa_order, offset_clip_z, ordered_edges,
                          piece_edges, user_plane_pieces, window_depth_slope, without_user_planes)
    if edges is None:
        edges = np.full(len(tris), ALL_EDGES, np.uint8)
    keep, front, mode = classify(st, clip, tris)
    mode = np.where(keep, mode, 0)
    bounds = [0, *(np.flatnonzero(np.diff(mode)) + 1), len(mode)]
    corners = slope = mesa_tris = None
    order = {}
    out = []
    for s0, s1 in zip(bounds[:-1], bounds[1:]):
        m = mode[s0]
        if m == 0:
            continue
        if m == E.GL_FILL:
            if mesa_tris is None:
                mesa_tris = mesa_vertex_order(tris, edges)
            out.append(_polygon_records(ps, type, clip, a, ncol, mesa_tris[s0:s1], prov[s0:s1], True))
            continue
        as_lines = m == E.GL_LINE
        if corners is None:
            corners = face_colours(st, ps, a, tris, prov, front, ncol)
            slope = window_depth_slope(st, clip, tris)
        if as_lines not in order:
            order[as_lines] = mesa_order(edges, as_lines)
        pid, rank = (r[s0:s1] for r in order[as_lines])
        t = tris[s0:s1]
        enabled = st.enabled[E.GL_POLYGON_OFFSET_LINE if as_lines else E.GL_POLYGON_OFFSET_POINT]
        c = np.ascontiguousarray(offset_clip_z(st, ps, clip, t, slope[s0:s1], enabled))
        ca = np.ascontiguousarray(corners[s0:s1].reshape(3 * len(t), -1))
        ti, k, _ = ordered_edges(edges[s0:s1], pid, rank)
        segs = np.stack([3 * ti + k, 3 * ti + (k + 1) % 3], axis=1).astype(np.int64)
        seg_pid, seg_rank = pid[ti], rank[ti, k]
        run_ps = ps
        if ps.i[S.I_CLIP_PLANES]:
            # Polygons cut by a user plane are clipped first: the cut is an edge (as Mesa).
            cut, pieces = user_plane_pieces(ps, c, ca, edges[s0:s1])
            whole = ~cut[ti]
            segs, seg_pid, seg_rank = segs[whole], seg_pid[whole], seg_rank[whole]
            if pieces:
                pc, pa, psegs, ptri, _ = piece_edges(pieces, as_lines)
                segs = np.concatenate([segs, psegs + len(c)])
                seg_pid = np.concatenate([seg_pid, pid[ptri]])
                seg_rank = np.concatenate([seg_rank, 1000 + np.arange(len(psegs))])
                c = np.ascontiguousarray(np.concatenate([c, pc]))
                ca = np.ascontiguousarray(np.concatenate([ca, pa]))
                order_ = np.lexsort((seg_rank, seg_pid))
                segs, seg_pid = segs[order_], seg_pid[order_]
            run_ps = without_user_planes(ps)
        first = np.ones(len(segs), bool)
        first[1:] = seg_pid[1:] != seg_pid[:-1]
        segs = np.ascontiguousarray(segs, np.int64)
        if as_lines:
            out.append(_line_records(run_ps, type, c, ca, ncol, segs, segs[:, 0].copy(), first))
        else:
            # The vertices of the clipped polygon that start a boundary edge: the start of
            # each boundary edge's part inside the volume (a vertex where the edge enters
            # it is one, as in Mesa; where it leaves, the cut along the face is no edge).
            keep, verts = F.feedback_lines(c, ca, ncol, segs, segs[:, 0].copy(), run_ps.i, run_ps.f)
            kept = np.flatnonzero(keep)
            out.append(_records(type, E.GL_POINT_TOKEN, verts[2 * kept], np.ones(len(kept), np.int64)))
    return np.concatenate(out) if out else np.zeros(0, np.float32)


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
    """Token (one or per record), optional vertex count, then each record's vertices."""
    if len(counts) == 0:
        return np.zeros(0, np.float32)
    vals = _vertex_values(type, verts).astype(np.float32)
    vsize = vals.shape[1]
    head = 2 if with_count else 1
    lengths = head + counts * vsize
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    out = np.empty(int(lengths.sum()), np.float32)
    out[starts] = tokens
    if with_count:
        out[starts + 1] = counts
    # Each vertex's first value: its record's start + header + its rank in the record.
    rec = np.repeat(np.arange(len(counts)), counts)
    rank = np.arange(len(rec)) - np.repeat(np.cumsum(counts) - counts, counts)
    first = starts[rec] + head + rank * vsize
    out[(first[:, None] + np.arange(vsize)).reshape(-1)] = vals.reshape(-1)
    return out


__all__ = ["glFeedbackBuffer", "glRenderMode", "glPassThrough"]
