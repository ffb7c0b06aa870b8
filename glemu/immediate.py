"""glBegin/glEnd, current vertex attributes, glRect.

Vertices are collected in Python lists (a few appends per call: the C API is per vertex
too): the positions flat (x, y, z, w, x, y, ...), the current colour, normal and texture
coordinates by reference. The lists run on over consecutive primitives until the pending
batch is flushed (GLState.flush then starts new ones): a primitive is rows vstart.. of
them. glEnd decomposes it into core's primitives with the spec's provoking vertices
(GL 1.5 table 2.6) and queues it (GLState.submit); the flush turns all queued rows into
numpy arrays at once and transforms them.
"""
import functools

import numpy as np

from . import context
from . import enums as E
from ._call import Fail, gl_call, recording
from .polygon import edge_masks

_PRIMITIVES = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES,
               E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)


@functools.lru_cache(maxsize=512)
def decompose(mode, n):
    """(kind, indices, provoking) for n vertices of a GL primitive; indices int32.

    Cached: classic programs repeat the same small primitives (a quad, a strip of 10), and
    building the index arrays costs more than drawing them. The arrays are read-only."""
    kind, idx, prov = _decompose(mode, n)
    idx.flags.writeable = False
    prov.flags.writeable = False
    return kind, idx, prov


@functools.lru_cache(maxsize=512)
def _primitive(mode, n):
    """decompose(mode, n) and what glEnd adds to it, in one cached look-up: (kind, indices,
    provoking, edge masks with every edge flag TRUE (triangles; else None), GL_QUADS
    placement for glemu/quads.py (else None))."""
    kind, idx, prov = decompose(mode, n)
    edges = edge_masks(mode, n, idx, None) if kind == "triangles" else None
    quads = ((0, len(idx), 0, n, False),) if mode == E.GL_QUADS else None
    return kind, idx, prov, edges, quads


def _decompose(mode, n):
    ar = np.arange
    if mode == E.GL_POINTS:
        idx = ar(n, dtype=np.int32)
        return "points", idx, idx
    if mode in (E.GL_LINES, E.GL_LINE_STRIP, E.GL_LINE_LOOP):
        if mode == E.GL_LINES:
            a = ar(0, n - 1, 2)
            segs = np.stack([a, a + 1], axis=1)
        elif n >= 2:
            a = ar(n - 1)
            segs = np.stack([a, a + 1], axis=1)
            if mode == E.GL_LINE_LOOP:
                segs = np.vstack([segs, [[n - 1, 0]]])
        else:
            segs = np.zeros((0, 2), np.int64)
        prov = segs[:, 1].copy()
        if mode == E.GL_LINE_LOOP and len(prov):
            prov[-1] = 0  # the closing segment's provoking vertex is the first one
        return "lines", segs.astype(np.int32), prov.astype(np.int32)
    if mode == E.GL_TRIANGLES:
        a = ar(0, n - 2, 3)
        tris = np.stack([a, a + 1, a + 2], axis=1)
        prov = a + 2
    elif mode == E.GL_TRIANGLE_STRIP:
        a = ar(max(n - 2, 0))
        odd = a & 1
        # Odd triangles swap their first two vertices to keep the strip's orientation.
        tris = np.stack([a + odd, a + 1 - odd, a + 2], axis=1)
        prov = a + 2
    elif mode == E.GL_TRIANGLE_FAN:
        a = ar(max(n - 2, 0))
        tris = np.stack([np.zeros_like(a), a + 1, a + 2], axis=1)
        prov = a + 2
    elif mode == E.GL_QUADS:
        q = ar(0, n - 3, 4)
        # Split along 0-2, as Mesa does for unclipped draws; glemu/quads.py turns the
        # quads of clipped draws and display lists to 1-3 at flush, as Mesa does there.
        tris = np.stack([np.stack([q, q + 1, q + 2], axis=1),
                         np.stack([q, q + 2, q + 3], axis=1)], axis=1).reshape(-1, 3)
        prov = np.repeat(q + 3, 2)
    elif mode == E.GL_QUAD_STRIP:
        q = ar(0, n - 3, 2)
        # Quad i is v(2i) v(2i+1) v(2i+3) v(2i+2) in polygon order.
        tris = np.stack([np.stack([q, q + 1, q + 3], axis=1),
                         np.stack([q, q + 3, q + 2], axis=1)], axis=1).reshape(-1, 3)
        prov = np.repeat(q + 3, 2)
    else:  # GL_POLYGON: a fan from the first vertex, which is also the provoking one
        a = ar(max(n - 2, 0))
        tris = np.stack([np.zeros_like(a), a + 1, a + 2], axis=1)
        prov = np.zeros_like(a)
    return "triangles", tris.reshape(-1, 3).astype(np.int32), np.asarray(prov, np.int32)


@gl_call(kind="transform")
def glBegin(st, mode):
    if mode not in _PRIMITIVES:     # check_enum, inlined
        raise Fail(E.GL_INVALID_ENUM)
    st.begin_mode = mode
    st.vstart = len(st.vcolors)  # this primitive's first row in st.verts (x 4), st.vcolors, ...
    st.vedges = []
    st.material_runs = None      # glMaterial inside this glBegin/glEnd (glemu/lighting.py)


@gl_call(kind="transform", in_begin=True)
def glEnd(st):
    mode = st.begin_mode
    if mode is None:
        raise Fail(E.GL_INVALID_OPERATION)
    st.begin_mode = None
    verts, colors, normals, texcoords = st.verts, st.vcolors, st.vnormals, st.vtexcoords
    start = st.vstart
    n = len(colors) - start
    runs = st.material_runs
    if runs is not None:
        st.material_runs = None
    if n == 0:
        return
    kind, idx, prov, edges, quads = _primitive(mode, n)
    if len(idx) == 0:
        # Too few vertices for one primitive: nothing is drawn, the rows are dropped.
        del verts[4 * start:], colors[start:], normals[start:], texcoords[start:]
        return
    if edges is not None and not all(st.vedges):
        # Which triangle edges are polygon edges, for glPolygonMode (glemu/polygon.py).
        edges = edge_masks(mode, n, idx, st.vedges)
    if runs is None:
        st.submit(kind, verts, colors, normals, texcoords, idx, prov, edges=edges, quads=quads,
                  count=n, start=start)
        return
    # Materials changed inside: this primitive is lit run by run, alone in its batch (the
    # in-begin glMaterial flushed the batches before it).
    st.flush()
    st.pending_material_runs = runs
    try:
        st.submit(kind, verts, colors, normals, texcoords, idx, prov, edges=edges, quads=quads,
                  count=n, start=start)
        st.flush()
    finally:
        st.pending_material_runs = None


def _emit(x, y, z, w):
    ctx = context._current          # context.current(), without the call
    if ctx is None:
        return
    st = ctx.state
    if st.list_ops is not None and recording(st, "vertex", (x, y, z, w)):
        return
    if st.begin_mode is None:
        return  # outside glBegin/glEnd a vertex has no effect
    st.verts.extend((x, y, z, w))
    st.vcolors.append(st.color)
    st.vnormals.append(st.normal)
    st.vtexcoords.append(st.texcoord)
    st.vedges.append(st.edge_flag)


def glVertex2f(x, y):
    # _emit's body, inlined in the two most frequent calls (a Python call per vertex less).
    ctx = context._current
    if ctx is None:
        return
    st = ctx.state
    if st.list_ops is not None and recording(st, "vertex", (x, y, 0.0, 1.0)):
        return
    if st.begin_mode is None:
        return
    st.verts.extend((x, y, 0.0, 1.0))
    st.vcolors.append(st.color)
    st.vnormals.append(st.normal)
    st.vtexcoords.append(st.texcoord)
    st.vedges.append(st.edge_flag)


def glVertex3f(x, y, z):
    ctx = context._current          # as glVertex2f: _emit inlined
    if ctx is None:
        return
    st = ctx.state
    if st.list_ops is not None and recording(st, "vertex", (x, y, z, 1.0)):
        return
    if st.begin_mode is None:
        return
    st.verts.extend((x, y, z, 1.0))
    st.vcolors.append(st.color)
    st.vnormals.append(st.normal)
    st.vtexcoords.append(st.texcoord)
    st.vedges.append(st.edge_flag)


def glVertex4f(x, y, z, w):
    _emit(x, y, z, w)


def glVertex2fv(v):
    _emit(v[0], v[1], 0.0, 1.0)


def glVertex3fv(v):
    _emit(v[0], v[1], v[2], 1.0)


def glVertex4fv(v):
    _emit(v[0], v[1], v[2], v[3])


glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv


def glVertex(*v):
    """PyOpenGL's polymorphic glVertex: 2, 3 or 4 coordinates, or one sequence."""
    if len(v) == 1:
        v = tuple(v[0])
    _emit(v[0], v[1], v[2] if len(v) > 2 else 0.0, v[3] if len(v) > 3 else 1.0)


# --- colour ------------------------------------------------------------------------------
def _set_color(r, g, b, a):
    ctx = context.current()
    if ctx is not None:
        st = ctx.state
        c = (float(r), float(g), float(b), float(a))
        if st.list_ops is None or not recording(st, "color", c):
            st.color = c


def glColor3f(r, g, b):
    _set_color(r, g, b, 1.0)


def glColor4f(r, g, b, a):
    _set_color(r, g, b, a)


def glColor3fv(v):
    _set_color(v[0], v[1], v[2], 1.0)


def glColor4fv(v):
    _set_color(v[0], v[1], v[2], v[3])


glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv

# Integer colour components map to [0, 1] (unsigned) or [-1, 1] (signed) as in GL 1.x table 2.6.
_UB, _US, _UI = 255.0, 65535.0, 4294967295.0


def glColor3ub(r, g, b):
    _set_color(r / _UB, g / _UB, b / _UB, 1.0)


def glColor4ub(r, g, b, a):
    _set_color(r / _UB, g / _UB, b / _UB, a / _UB)


def glColor3ubv(v):
    glColor3ub(v[0], v[1], v[2])


def glColor4ubv(v):
    glColor4ub(v[0], v[1], v[2], v[3])


def glColor3us(r, g, b):
    _set_color(r / _US, g / _US, b / _US, 1.0)


def glColor4us(r, g, b, a):
    _set_color(r / _US, g / _US, b / _US, a / _US)


def glColor3ui(r, g, b):
    _set_color(r / _UI, g / _UI, b / _UI, 1.0)


def glColor4ui(r, g, b, a):
    _set_color(r / _UI, g / _UI, b / _UI, a / _UI)


def _signed(c, bits):
    return (2.0 * c + 1.0) / ((1 << bits) - 1)


def glColor3b(r, g, b):
    _set_color(_signed(r, 8), _signed(g, 8), _signed(b, 8), 1.0)


def glColor4b(r, g, b, a):
    _set_color(_signed(r, 8), _signed(g, 8), _signed(b, 8), _signed(a, 8))


def glColor3s(r, g, b):
    _set_color(_signed(r, 16), _signed(g, 16), _signed(b, 16), 1.0)


def glColor4s(r, g, b, a):
    _set_color(_signed(r, 16), _signed(g, 16), _signed(b, 16), _signed(a, 16))


def glColor3i(r, g, b):
    _set_color(_signed(r, 32), _signed(g, 32), _signed(b, 32), 1.0)


def glColor4i(r, g, b, a):
    _set_color(_signed(r, 32), _signed(g, 32), _signed(b, 32), _signed(a, 32))


def glColor(*c):
    """PyOpenGL's polymorphic glColor (floats): 3 or 4 components, or one sequence."""
    if len(c) == 1:
        c = tuple(c[0])
    _set_color(c[0], c[1], c[2], c[3] if len(c) > 3 else 1.0)


# --- normal and texture coordinates (recorded; lighting and texturing use them later) ------
def glNormal3f(x, y, z):
    ctx = context.current()
    if ctx is not None:
        st = ctx.state
        n = (float(x), float(y), float(z))
        if st.list_ops is None or not recording(st, "normal", n):
            st.normal = n


def glNormal3fv(v):
    glNormal3f(v[0], v[1], v[2])


def glNormal3b(x, y, z):
    # Signed integer normals map to [-1, 1] as signed colours do (GL 1.x table 2.6).
    glNormal3f(_signed(x, 8), _signed(y, 8), _signed(z, 8))


def glNormal3s(x, y, z):
    glNormal3f(_signed(x, 16), _signed(y, 16), _signed(z, 16))


def glNormal3i(x, y, z):
    glNormal3f(_signed(x, 32), _signed(y, 32), _signed(z, 32))


glNormal3d = glNormal3f
glNormal3dv = glNormal3fv


def _set_texcoord(s, t=0.0, r=0.0, q=1.0):
    ctx = context.current()
    if ctx is not None:
        st = ctx.state
        tc = (float(s), float(t), float(r), float(q))
        if st.list_ops is None or not recording(st, "texcoord", tc):
            st.texcoord = tc


def glTexCoord1f(s):
    _set_texcoord(s)


def glTexCoord2f(s, t):
    _set_texcoord(s, t)


def glTexCoord3f(s, t, r):
    _set_texcoord(s, t, r)


def glTexCoord4f(s, t, r, q):
    _set_texcoord(s, t, r, q)


def glTexCoord2fv(v):
    _set_texcoord(v[0], v[1])


glTexCoord1d = glTexCoord1i = glTexCoord1s = glTexCoord1f
glTexCoord2d = glTexCoord2i = glTexCoord2s = glTexCoord2f
glTexCoord3d = glTexCoord3i = glTexCoord3s = glTexCoord3f
glTexCoord4d = glTexCoord4i = glTexCoord4s = glTexCoord4f
glTexCoord2dv = glTexCoord2fv


def _vector_form(scalar_form, n):
    """The ...v entry point of a scalar one: the first n values of a sequence or array."""
    def vector_form(v):
        scalar_form(*(v[k] for k in range(n)))
    vector_form.__name__ = scalar_form.__name__ + "v"
    return vector_form


# Integer colours and normals keep their scaling (table 2.6); texture coordinates take
# integers as they are.
glColor3bv, glColor3sv, glColor3iv = (_vector_form(f, 3) for f in (glColor3b, glColor3s, glColor3i))
glColor3usv, glColor3uiv = (_vector_form(f, 3) for f in (glColor3us, glColor3ui))
glColor4bv, glColor4sv, glColor4iv = (_vector_form(f, 4) for f in (glColor4b, glColor4s, glColor4i))
glColor4usv, glColor4uiv = (_vector_form(f, 4) for f in (glColor4us, glColor4ui))
glNormal3bv, glNormal3sv, glNormal3iv = (_vector_form(f, 3) for f in (glNormal3b, glNormal3s, glNormal3i))
glTexCoord1fv = glTexCoord1dv = glTexCoord1iv = glTexCoord1sv = _vector_form(glTexCoord1f, 1)
glTexCoord2iv = glTexCoord2sv = glTexCoord2fv
glTexCoord3fv = glTexCoord3dv = glTexCoord3iv = glTexCoord3sv = _vector_form(glTexCoord3f, 3)
glTexCoord4fv = glTexCoord4dv = glTexCoord4iv = glTexCoord4sv = _vector_form(glTexCoord4f, 4)


# --- rectangles --------------------------------------------------------------------------
@gl_call(kind="transform")
def glRectf(st, x1, y1, x2, y2):
    # The spec defines glRect as this polygon; Mesa draws it as a GL_QUADS quad (main/
    # api_arrayelt.c _mesa_Rectf), which covers the same pixels and shows as the quad's
    # split in feedback and where a clipped rectangle is drawn (glemu/quads.py).
    glBegin(E.GL_QUADS)
    glVertex2f(x1, y1)
    glVertex2f(x2, y1)
    glVertex2f(x2, y2)
    glVertex2f(x1, y2)
    glEnd()


def glRectfv(v1, v2):
    glRectf(v1[0], v1[1], v2[0], v2[1])


glRectd = glRecti = glRects = glRectf
glRectdv = glRectiv = glRectsv = glRectfv

__all__ = [n for n in dir() if n.startswith("gl")]
