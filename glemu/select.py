"""Selection (GL 1.1 spec 5.2): glSelectBuffer and the name stack, with PyOpenGL's conventions.

In GL_SELECT mode nothing is rasterized: GLState.flush hands each batch to `select_batch`,
which runs the feedback geometry (core/feedback.py: clipped to the view volume and the
user planes, projected, culled) and only keeps the smallest and largest window z of what
survives. A primitive that survives sets the hit flag; the next change of the name stack
(glInitNames, glPushName, glPopName, glLoadName) or leaving the mode writes one hit
record: the name count, min z, max z, then the names from the bottom of the stack.

Depth is stored as the spec says: z in [0, 1] times 2^32 - 1, rounded, as an unsigned
int. Mesa computes z in float32 and scales it by the float 2^32 with truncation, so its
values differ in the last float32 steps of z (multiples of 256 near z = 1), and z = 1
wraps to 0 there.

Details that follow Mesa (src/mesa/main/select.c, measured on Mesa 22.3):
- Records go to the buffer as they are made; a record that does not fit is cut at the
  buffer's end and the count of values goes on, so leaving the mode reports overflow.
- glPushName and glPopName write a pending hit record before they report a stack error.
- The name-stack calls are ignored outside GL_SELECT (glInitNames too: the stack is
  emptied whenever the mode is left). glLoadName on an empty stack: GL_INVALID_OPERATION.
- A valid glRasterPos or glWindowPos is a hit at the raster position's z (`raster_hit`);
  glBitmap, glDrawPixels and glCopyPixels are not.

Where Mesa departs from the spec, glemu keeps the spec: glRenderMode(GL_SELECT) without a
buffer (Mesa: a buffer of size 0) is GL_INVALID_OPERATION and leaves the mode unchanged
(Mesa records the error and switches anyway).

PyOpenGL's calling convention (OpenGL/GL/pointers.py, OpenGL/GL/selection.py):
glSelectBuffer(size, buffer=None) returns the buffer it fills (a new uint32 array when
none is given); leaving GL_SELECT, glRenderMode returns a list of records (near, far as
floats divided by 2^32 - 1, names as a list), and raises GLError(GL_STACK_OVERFLOW) on
overflow. With set_raise_errors(False) it returns C's result: the number of hit records,
or -1 on overflow.
"""
import numpy as np

from core import feedback as F

from . import enums as E
from ._call import Fail, gl_call
from .feedback import buffer_view

MAX_NAME_STACK_DEPTH = 64        # as Mesa
_Z_SCALE = float(2 ** 32 - 1)


class SelectState:
    """The selection buffer, the name stack and the pending hit."""

    def __init__(self):
        self.buffer = None       # uint32 view of the user's memory
        self.owner = None        # what glSelectBuffer returned
        self.size = 0
        self.count = 0           # values produced, including those past the buffer's end
        self.hits = 0
        self.names = []
        self.hit = False
        self.zmin, self.zmax = 1.0, 0.0


def select_state(st):
    s = getattr(st, "select", None)
    if s is None:
        s = st.select = SelectState()
    return s


@gl_call(kind="read", immediate=True)
def glSelectBuffer(st, size, buffer=None):
    if size < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if st.render_mode == E.GL_SELECT:
        raise Fail(E.GL_INVALID_OPERATION)
    s = select_state(st)
    if buffer is None:
        buffer = np.zeros(int(size), np.uint32)
    view = buffer_view(buffer, np.uint32, "ui", "glSelectBuffer")
    s.buffer, s.owner, s.size = view, buffer, min(int(size), len(view))
    s.count = 0
    s.hit, s.zmin, s.zmax = False, 1.0, 0.0
    return buffer


# --- hit records ------------------------------------------------------------------------
def _write(s, values):
    """Append values to the buffer, as far as it reaches; the count goes on regardless."""
    room = s.size - s.count
    if room > 0:
        n = min(room, len(values))
        s.buffer[s.count:s.count + n] = values[:n]
    s.count += len(values)


def _flush_hit(s):
    if not s.hit:
        return
    z = np.rint(np.array([s.zmin, s.zmax]) * _Z_SCALE).astype(np.uint64)
    _write(s, np.array([len(s.names), z[0], z[1], *s.names], np.uint64).astype(np.uint32))
    s.hits += 1
    s.hit, s.zmin, s.zmax = False, 1.0, 0.0


def _hit(s, zmin, zmax):
    s.hit = True
    s.zmin = min(s.zmin, zmin)
    s.zmax = max(s.zmax, zmax)


def enter(st):
    """glRenderMode(GL_SELECT) (the caller has checked for a buffer): hits and the name
    stack start afresh."""
    s = select_state(st)
    s.count, s.hits, s.names = 0, 0, []
    s.hit, s.zmin, s.zmax = False, 1.0, 0.0


def leave(st):
    """Leaving GL_SELECT: the pending hit is written; the hit count, or -1 on overflow."""
    s = select_state(st)
    _flush_hit(s)
    result = s.hits if s.count <= s.size else -1
    s.count, s.hits, s.names = 0, 0, []
    return result


class SelectRecord:
    """One hit record, as PyOpenGL's OpenGL.GL.selection.GLSelectRecord: near and far as
    floats in [0, 1], names as a list; indexing 0, 1, 2 (and unpacking) gives the three."""
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near = int(near) / _Z_SCALE
        self.far = int(far) / _Z_SCALE
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        return getattr(self, key)

    def __repr__(self):
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


def parse_select(buffer, hits):
    """The first `hits` records of a selection buffer, as PyOpenGL's GLSelectRecord.fromArray."""
    out, i = [], 0
    for _ in range(hits):
        if i + 2 >= len(buffer):
            break
        n = int(buffer[i])
        out.append(SelectRecord(buffer[i + 1], buffer[i + 2], [int(v) for v in buffer[i + 3:i + 3 + n]]))
        i += 3 + n
    return out


# --- the name stack ---------------------------------------------------------------------
@gl_call(kind="read")
def glInitNames(st):
    s = select_state(st)
    if st.render_mode == E.GL_SELECT:
        _flush_hit(s)
    s.names = []
    s.hit, s.zmin, s.zmax = False, 1.0, 0.0


@gl_call(kind="read")
def glPushName(st, name):
    if st.render_mode != E.GL_SELECT:
        return
    s = select_state(st)
    _flush_hit(s)
    if len(s.names) >= MAX_NAME_STACK_DEPTH:
        raise Fail(E.GL_STACK_OVERFLOW)
    s.names.append(int(name) & 0xFFFFFFFF)


@gl_call(kind="read")
def glPopName(st):
    if st.render_mode != E.GL_SELECT:
        return
    s = select_state(st)
    _flush_hit(s)
    if not s.names:
        raise Fail(E.GL_STACK_UNDERFLOW)
    s.names.pop()


@gl_call(kind="read")
def glLoadName(st, name):
    if st.render_mode != E.GL_SELECT:
        return
    s = select_state(st)
    if not s.names:
        raise Fail(E.GL_INVALID_OPERATION)
    _flush_hit(s)
    s.names[-1] = int(name) & 0xFFFFFFFF


# --- hits from batches (called by GLState.flush) and the raster position ----------------------
def select_batch(st, ps, kind, clip, attrs, idx, prov):
    """Mark a hit with the window z range of what survives clipping and culling in one
    flushed batch. Polygons count whole whatever glPolygonMode says (their clipped
    outline has the same z range; edge flags are not consulted)."""
    a = np.ascontiguousarray(attrs, np.float64)
    ncol = a.shape[1]
    clip = np.ascontiguousarray(clip, np.float64)
    idx = np.ascontiguousarray(idx, np.int64)
    prov = np.ascontiguousarray(prov, np.int64)
    if kind == "triangles":
        counts, verts = F.feedback_triangles(clip, a, ncol, idx.reshape(-1, 3), prov, ps.i, ps.f)
        used = (np.arange(F.MAX_CLIP_VERTS)[None, :] < counts[:, None]).reshape(-1)
        z = verts[used, 2]
    elif kind == "lines":
        keep, verts = F.feedback_lines(clip, a, ncol, idx.reshape(-1, 2), prov, ps.i, ps.f)
        z = verts[np.repeat(keep.astype(bool), 2), 2]
    else:
        keep, verts = F.feedback_points(clip, a, ncol, idx.reshape(-1), ps.i, ps.f)
        z = verts[keep.astype(bool), 2]
    if len(z):
        _hit(select_state(st), float(np.clip(z.min(), 0.0, 1.0)), float(np.clip(z.max(), 0.0, 1.0)))


def raster_hit(st):
    """A valid raster position set in GL_SELECT mode is a hit at its z (spec 5.2)."""
    if st.render_mode == E.GL_SELECT and st.raster_valid:
        z = min(max(float(st.raster_pos[2]), 0.0), 1.0)
        _hit(select_state(st), z, z)


GETTERS = {
    E.GL_NAME_STACK_DEPTH: ("i", lambda st: (len(select_state(st).names),)),
    E.GL_MAX_NAME_STACK_DEPTH: ("i", lambda st: (MAX_NAME_STACK_DEPTH,)),
    E.GL_SELECTION_BUFFER_SIZE: ("i", lambda st: (select_state(st).size,)),
}


__all__ = ["glSelectBuffer", "glInitNames", "glPushName", "glPopName", "glLoadName"]
