"""Vertex arrays (GL 1.1, section 2.8), glInterleavedArrays and the client attribute stack.

Client state: each array is a record of (enabled, size, type, stride, memory, byte offset).
The memory is what PyOpenGL would pass to C: the pointer argument converted to a
contiguous numpy array of the GL type (no copy when it already is one, so later writes
to the caller's array are seen at draw time, as through a real pointer). glInterleavedArrays
takes its pointer as raw memory instead, as PyOpenGL passes it as void*.

Drawing: glDrawArrays and glDrawElements gather the enabled arrays for all their vertices
at once (one numpy view with the array's byte stride, indexed), fill the disabled
attributes from the current values, decompose the primitive (glemu/immediate.py) and
hand one batch to GLState.submit, the path compiled display lists use, so render mode
feedback, lighting and texturing see exactly what glBegin/glEnd would give them.
Reading past the end of an array is undefined in GL (a crash, at best); glemu reports
GL_INVALID_OPERATION and draws nothing instead.

Current values: after glDrawArrays/glDrawElements the current values of enabled arrays
are indeterminate (GL 1.1 2.8); glemu leaves them unchanged, as Mesa does. glArrayElement
is the glEdgeFlag/glTexCoord/glColor/glNormal/glVertex calls it stands for, issued
through the public functions, so it records into a display list and sets the current
values like them.

Display lists (GL 1.1 5.4): the client-state calls run at once and are never compiled;
glDrawArrays and glDrawElements are compiled with the arrays dereferenced at compile time
(one ready batch per call), the disabled attributes taken from the current values at
replay. Replaying one leaves the current values unchanged, as executing it does (Mesa 22
does the same; the glArrayElement sequence the spec compiles it as would leave the last
vertex's values: indeterminate either way).
"""
import ctypes

import numpy as np

from . import enums as E
from ._call import Fail, check_enum, gl_call
from .immediate import decompose, glColor4f, glNormal3f, glTexCoord4f, glVertex4f
from .polygon import edge_masks, glEdgeFlag

_DTYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
           E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
           E.GL_FLOAT: np.float32, E.GL_DOUBLE: np.float64}

# Per array: allowed sizes, allowed types, whether integer types are normalised (2.8 table 2.4).
_VERTEX_TYPES = (E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)
_SPECS = {
    E.GL_VERTEX_ARRAY: ((2, 3, 4), _VERTEX_TYPES, False),
    E.GL_NORMAL_ARRAY: ((3,), (E.GL_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE), True),
    E.GL_COLOR_ARRAY: ((3, 4), tuple(_DTYPES), True),
    E.GL_INDEX_ARRAY: ((1,), (E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE), False),
    E.GL_TEXTURE_COORD_ARRAY: ((1, 2, 3, 4), _VERTEX_TYPES, False),
    E.GL_EDGE_FLAG_ARRAY: ((1,), (E.GL_UNSIGNED_BYTE,), False),     # GLboolean
}
CLIENT_CAPS = tuple(_SPECS)
_POINTERS = {E.GL_VERTEX_ARRAY_POINTER: E.GL_VERTEX_ARRAY, E.GL_NORMAL_ARRAY_POINTER: E.GL_NORMAL_ARRAY,
             E.GL_COLOR_ARRAY_POINTER: E.GL_COLOR_ARRAY, E.GL_INDEX_ARRAY_POINTER: E.GL_INDEX_ARRAY,
             E.GL_TEXTURE_COORD_ARRAY_POINTER: E.GL_TEXTURE_COORD_ARRAY,
             E.GL_EDGE_FLAG_ARRAY_POINTER: E.GL_EDGE_FLAG_ARRAY}
_PRIMITIVES = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES,
               E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)
_INDEX_TYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_UNSIGNED_SHORT: np.uint16, E.GL_UNSIGNED_INT: np.uint32}
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16


class ClientArray:
    """One array's client state, with the spec's initial values (GL 1.1 table 6.6)."""
    __slots__ = ("enabled", "size", "type", "stride", "memory", "offset", "pointer")

    def __init__(self, size):
        self.enabled = False
        self.size = size
        self.type = E.GL_FLOAT
        self.stride = 0
        self.memory = None      # contiguous numpy array the elements are read from
        self.offset = 0         # byte offset of element 0 in memory
        self.pointer = None     # what glGetPointerv returns

    def copy(self):
        c = ClientArray(self.size)
        for f in self.__slots__:
            setattr(c, f, getattr(self, f))
        return c


class ClientState:
    def __init__(self):
        self.arrays = {E.GL_VERTEX_ARRAY: ClientArray(4), E.GL_NORMAL_ARRAY: ClientArray(3),
                       E.GL_COLOR_ARRAY: ClientArray(4), E.GL_INDEX_ARRAY: ClientArray(1),
                       E.GL_TEXTURE_COORD_ARRAY: ClientArray(4), E.GL_EDGE_FLAG_ARRAY: ClientArray(1)}
        self.arrays[E.GL_EDGE_FLAG_ARRAY].type = E.GL_UNSIGNED_BYTE
        self.stack = []


def client_state(st):
    cs = getattr(st, "_client", None)
    if cs is None:
        cs = st._client = ClientState()
    return cs


def client_enabled(st, cap):
    return client_state(st).arrays[cap].enabled


# --- pointers ------------------------------------------------------------------------------
def _as_memory(pointer, dtype):
    """The pointer argument as PyOpenGL converts it: a contiguous array of the GL type
    (None: a null pointer, which draws nothing until set)."""
    if pointer is None:
        return None
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, dtype)
    try:
        return np.ascontiguousarray(pointer, dtype=dtype)
    except (TypeError, ValueError):
        raise Fail(E.GL_INVALID_VALUE) from None


def _set_pointer(st, cap, size, type_, stride, pointer):
    sizes, types, _ = _SPECS[cap]
    # Mesa's order: the stride, then the type, then the size.
    if stride < 0:
        raise Fail(E.GL_INVALID_VALUE)
    check_enum(type_, types)
    if size not in sizes:
        raise Fail(E.GL_INVALID_VALUE)
    a = client_state(st).arrays[cap]
    memory = _as_memory(pointer, _DTYPES[type_])
    a.size, a.type, a.stride = int(size), int(type_), int(stride)
    a.memory, a.offset, a.pointer = memory, 0, memory
    return memory


@gl_call(kind="transform", immediate=True)
def glVertexPointer(st, size, type, stride, pointer):
    return _set_pointer(st, E.GL_VERTEX_ARRAY, size, type, stride, pointer)


@gl_call(kind="transform", immediate=True)
def glNormalPointer(st, type, stride, pointer):
    return _set_pointer(st, E.GL_NORMAL_ARRAY, 3, type, stride, pointer)


@gl_call(kind="transform", immediate=True)
def glColorPointer(st, size, type, stride, pointer):
    return _set_pointer(st, E.GL_COLOR_ARRAY, size, type, stride, pointer)


@gl_call(kind="transform", immediate=True)
def glIndexPointer(st, type, stride, pointer):
    return _set_pointer(st, E.GL_INDEX_ARRAY, 1, type, stride, pointer)


@gl_call(kind="transform", immediate=True)
def glTexCoordPointer(st, size, type, stride, pointer):
    return _set_pointer(st, E.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer)


@gl_call(kind="transform", immediate=True)
def glEdgeFlagPointer(st, stride, pointer):
    # GLboolean bytes. (PyOpenGL 3.1 converts this pointer to GLushort, a bug it marks itself.)
    return _set_pointer(st, E.GL_EDGE_FLAG_ARRAY, 1, E.GL_UNSIGNED_BYTE, stride, pointer)


def _unit_size(array, default):
    """PyOpenGL's typed pointer calls take the size from the array's last dimension."""
    shape = np.shape(array)
    return shape[-1] if len(shape) >= 2 else default


def _typed(setter, type_, default_size, name):
    if default_size is None:
        def typed(array):
            return setter(type_, 0, array)
    else:
        def typed(array):
            return setter(_unit_size(array, default_size), type_, 0, array)
    typed.__name__ = typed.__qualname__ = name
    return typed


# PyOpenGL's typed variants (OpenGL/GL/pointers.py), with its choice of types (b: GL_INT
# for vertices, as PyOpenGL maps it).
for _suffix, _t in (("b", E.GL_BYTE), ("d", E.GL_DOUBLE), ("f", E.GL_FLOAT), ("i", E.GL_INT),
                    ("s", E.GL_SHORT), ("ub", E.GL_UNSIGNED_BYTE), ("ui", E.GL_UNSIGNED_INT),
                    ("us", E.GL_UNSIGNED_SHORT)):
    _variants = [("glColorPointer", glColorPointer, _t, 3)]
    if _suffix in ("b", "d", "f", "i", "s"):
        _variants += [("glNormalPointer", glNormalPointer, _t, None),
                      ("glTexCoordPointer", glTexCoordPointer, _t, 2),
                      ("glVertexPointer", glVertexPointer, E.GL_INT if _suffix == "b" else _t, 3)]
    if _suffix in ("b", "d", "f", "i", "s", "ub"):
        _variants.append(("glIndexPointer", glIndexPointer, _t, None))
    for _base, _setter, _type, _default in _variants:
        globals()[_base + _suffix] = _typed(_setter, _type, _default, _base + _suffix)
del _suffix, _t, _variants, _base, _setter, _type, _default


def glEdgeFlagPointerb(array):
    return glEdgeFlagPointer(0, array)


# --- enables -------------------------------------------------------------------------------
@gl_call(kind="transform", immediate=True)
def glEnableClientState(st, cap):
    client_state(st).arrays[check_enum(cap, _SPECS)].enabled = True


@gl_call(kind="transform", immediate=True)
def glDisableClientState(st, cap):
    client_state(st).arrays[check_enum(cap, _SPECS)].enabled = False


# --- interleaved arrays (GL 1.1 2.8, table 2.5) ------------------------------------------------
_F = 4      # sizeof(GLfloat)
_C = 4      # 4 unsigned bytes of colour, rounded up to a multiple of sizeof(GLfloat)
# format: (texcoord size, colour (size, type) or None, normal?, vertex size,
#          colour offset, normal offset, vertex offset, stride), offsets and stride in bytes
_INTERLEAVED = {
    E.GL_V2F: (0, None, False, 2, 0, 0, 0, 2 * _F),
    E.GL_V3F: (0, None, False, 3, 0, 0, 0, 3 * _F),
    E.GL_C4UB_V2F: (0, (4, E.GL_UNSIGNED_BYTE), False, 2, 0, 0, _C, _C + 2 * _F),
    E.GL_C4UB_V3F: (0, (4, E.GL_UNSIGNED_BYTE), False, 3, 0, 0, _C, _C + 3 * _F),
    E.GL_C3F_V3F: (0, (3, E.GL_FLOAT), False, 3, 0, 0, 3 * _F, 6 * _F),
    E.GL_N3F_V3F: (0, None, True, 3, 0, 0, 3 * _F, 6 * _F),
    E.GL_C4F_N3F_V3F: (0, (4, E.GL_FLOAT), True, 3, 0, 4 * _F, 7 * _F, 10 * _F),
    E.GL_T2F_V3F: (2, None, False, 3, 0, 0, 2 * _F, 5 * _F),
    E.GL_T4F_V4F: (4, None, False, 4, 0, 0, 4 * _F, 8 * _F),
    E.GL_T2F_C4UB_V3F: (2, (4, E.GL_UNSIGNED_BYTE), False, 3, 2 * _F, 0, _C + 2 * _F, _C + 5 * _F),
    E.GL_T2F_C3F_V3F: (2, (3, E.GL_FLOAT), False, 3, 2 * _F, 0, 5 * _F, 8 * _F),
    E.GL_T2F_N3F_V3F: (2, None, True, 3, 0, 2 * _F, 5 * _F, 8 * _F),
    E.GL_T2F_C4F_N3F_V3F: (2, (4, E.GL_FLOAT), True, 3, 2 * _F, 6 * _F, 9 * _F, 12 * _F),
    E.GL_T4F_C4F_N3F_V4F: (4, (4, E.GL_FLOAT), True, 4, 4 * _F, 8 * _F, 11 * _F, 15 * _F),
}


def _raw_memory(pointer):
    """glInterleavedArrays' void* pointer: the bytes of an array, or floats from a sequence."""
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, np.uint8)
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer)
    if pointer is None:
        return None
    return _as_memory(pointer, np.float32)


@gl_call(kind="transform", immediate=True)
def glInterleavedArrays(st, format, stride, pointer):
    check_enum(format, _INTERLEAVED)
    if stride < 0:
        raise Fail(E.GL_INVALID_VALUE)
    tsize, color, normal, vsize, pc, pn, pv, s = _INTERLEAVED[format]
    stride = int(stride) or s
    memory = _raw_memory(pointer)
    arrays = client_state(st).arrays

    def point(cap, size, type_, offset):
        a = arrays[cap]
        a.enabled, a.size, a.type, a.stride = True, size, type_, stride
        a.memory, a.offset = memory, offset
        a.pointer = memory if offset == 0 or memory is None else ctypes.c_void_p(memory.ctypes.data + offset)

    for cap in (E.GL_EDGE_FLAG_ARRAY, E.GL_INDEX_ARRAY, E.GL_TEXTURE_COORD_ARRAY, E.GL_COLOR_ARRAY,
                E.GL_NORMAL_ARRAY):
        arrays[cap].enabled = False
    if tsize:
        point(E.GL_TEXTURE_COORD_ARRAY, tsize, E.GL_FLOAT, 0)
    if color:
        point(E.GL_COLOR_ARRAY, color[0], color[1], pc)
    if normal:
        point(E.GL_NORMAL_ARRAY, 3, E.GL_FLOAT, pn)
    point(E.GL_VERTEX_ARRAY, vsize, E.GL_FLOAT, pv)
    return pointer


# --- reading elements ----------------------------------------------------------------------
def _rows(a):
    """All complete elements of array a as an (n, size) view with its byte stride."""
    dt = np.dtype(_DTYPES[a.type])
    elem = a.size * dt.itemsize
    stride = a.stride or elem
    if a.memory is None:
        return np.zeros((0, a.size), dt)
    avail = a.memory.nbytes - a.offset
    n = 0 if avail < elem else (avail - elem) // stride + 1
    if n == 0:
        return np.zeros((0, a.size), dt)
    # A view with the element stride in bytes: unaligned strides are allowed too.
    return np.ndarray((n, a.size), dt, buffer=a.memory, offset=a.offset, strides=(stride, dt.itemsize))


def _normalised(values, type_):
    """Integer components to [0, 1] (unsigned) or [-1, 1] (signed), GL 1.x table 2.6."""
    v = values.astype(np.float64)
    if type_ in (E.GL_FLOAT, E.GL_DOUBLE):
        return v
    info = np.iinfo(_DTYPES[type_])
    top = 2.0 ** info.bits - 1
    return v / top if info.min == 0 else (2.0 * v + 1.0) / top


def _fetch(a, cap, sel):
    """Elements sel (a slice or an index array) of array a as float64 of the full width."""
    view = _rows(a)
    if isinstance(sel, slice):
        if sel.stop > len(view):
            raise Fail(E.GL_INVALID_OPERATION)
    elif len(sel) and (int(sel.max()) >= len(view) or int(sel.min()) < 0):
        raise Fail(E.GL_INVALID_OPERATION)
    raw = view[sel]
    if cap == E.GL_EDGE_FLAG_ARRAY:
        return raw[:, 0] != 0
    if _SPECS[cap][2]:
        vals = _normalised(raw, a.type)
    else:
        vals = raw.astype(np.float64)
    n, size = vals.shape
    if cap == E.GL_NORMAL_ARRAY:
        return vals
    # Missing components: z = 0 and w = 1; t = r = 0 and q = 1; alpha = 1.
    out = np.zeros((n, 4))
    out[:, 3] = 1.0
    out[:, :size] = vals
    return out


def _gather(st, sel):
    """(verts, colors, normals, texcoords, edge flags) of elements sel; None for a disabled
    array (the vertex array must be enabled)."""
    arrays = client_state(st).arrays
    out = []
    for cap in (E.GL_VERTEX_ARRAY, E.GL_COLOR_ARRAY, E.GL_NORMAL_ARRAY, E.GL_TEXTURE_COORD_ARRAY,
                E.GL_EDGE_FLAG_ARRAY):
        a = arrays[cap]
        out.append(_fetch(a, cap, sel) if a.enabled else None)
    return out


class _Snapshot:
    """One vertex-array draw with its arrays dereferenced: what a display list keeps."""
    __slots__ = ("mode", "data", "elements")

    def __init__(self, mode, data, elements=None):
        self.mode = mode
        self.data = data            # _gather's five arrays over the rows drawn
        self.elements = elements    # row of each vertex in element order (None: rows in order)


def _submit(st, snap):
    verts, colors, normals, texcoords, flags = snap.data
    n_rows = len(verts)
    elements = snap.elements
    n = n_rows if elements is None else len(elements)
    kind, idx, prov = decompose(snap.mode, n)
    if len(idx) == 0:
        return
    edges = None
    if kind == "triangles":
        if flags is None:
            vflags = None if st.edge_flag else np.zeros(n, bool)
        else:
            vflags = flags if elements is None else flags[elements]
            if vflags.all():
                vflags = None
        edges = edge_masks(snap.mode, n, idx, vflags)
    if elements is not None:
        # Shared vertices are transformed and lit once: primitives index the rows directly.
        idx = elements[idx]
        prov = elements[prov]
    st.submit(kind, verts, _filled(colors, st.color, n_rows), _filled(normals, st.normal, n_rows),
              _filled(texcoords, st.texcoord, n_rows), idx, prov, edges=edges,
              quads=[(0, len(idx), 0, n_rows, False)] if snap.mode == E.GL_QUADS else None)


def _filled(values, current, n):
    if values is not None:
        return values
    out = np.empty((n, len(current)))
    out[:] = current
    return out


def _draw(st, build):
    """Draw what build() returns (a _Snapshot, None: nothing to draw; it raises Fail on bad
    arguments), or, while a list is being compiled, record it dereferenced. A bad call
    compiles its error, raised when the list runs (Mesa does so too)."""
    if not _compiling(st):
        if st.begin_mode is not None:
            raise Fail(E.GL_INVALID_OPERATION)
        snap = build()
        if snap is not None:
            _submit(st, snap)
        return
    executing = st.list_compiling[1] == E.GL_COMPILE_AND_EXECUTE
    try:
        snap = build()
    except Fail as f:
        st.list_ops.append(("call", _replay_error, (f.code,)))
        if executing:
            raise
        return
    if snap is not None:
        st.list_ops.append(("call", _replay_draw, (snap,)))
    if executing:
        if st.begin_mode is not None:
            raise Fail(E.GL_INVALID_OPERATION)
        if snap is not None:
            _submit(st, snap)


@gl_call(kind="transform")
def _replay_draw(st, snap):
    _submit(st, snap)


@gl_call(kind="transform", in_begin=True)
def _replay_error(st, code):
    raise Fail(code)


def _compiling(st):
    return st.list_ops is not None and not st.replaying


def _vertex_array_on(st):
    # Without the vertex array nothing is drawn (GL 1.1 2.8).
    return client_state(st).arrays[E.GL_VERTEX_ARRAY].enabled


# in_begin: between glBegin and glEnd these are errors when executed, but still compiled.
@gl_call(kind="transform", in_begin=True, immediate=True)
def glDrawArrays(st, mode, first, count):
    def build():
        # Mesa's order: the count before the mode. A negative first reads before the
        # array: no error in the spec or Mesa, undefined data; glemu's rule for reading
        # outside an array applies (GL_INVALID_OPERATION, nothing drawn).
        if count < 0:
            raise Fail(E.GL_INVALID_VALUE)
        check_enum(mode, _PRIMITIVES)
        if count == 0 or not _vertex_array_on(st):
            return None
        if first < 0:
            raise Fail(E.GL_INVALID_OPERATION)
        return _Snapshot(mode, _gather(st, slice(int(first), int(first) + int(count))))
    _draw(st, build)


def _indices(count, type_, indices):
    if indices is None:
        raise Fail(E.GL_INVALID_OPERATION)    # no element array buffer in GL 1.1: a null pointer
    if isinstance(indices, (bytes, bytearray, memoryview)):
        data = np.frombuffer(indices, _INDEX_TYPES[type_])
    else:
        try:
            data = np.asarray(indices).astype(_INDEX_TYPES[type_], copy=False).reshape(-1)
        except (TypeError, ValueError):
            raise Fail(E.GL_INVALID_VALUE) from None
    if count > len(data):
        raise Fail(E.GL_INVALID_OPERATION)    # C would read past the end of the indices
    return data[:count].astype(np.int64)


@gl_call(kind="transform", in_begin=True, immediate=True)
def glDrawElements(st, mode, count, type, indices):
    def build():
        if count < 0:
            raise Fail(E.GL_INVALID_VALUE)
        check_enum(mode, _PRIMITIVES)
        check_enum(type, _INDEX_TYPES)
        elements = _indices(int(count), type, indices)
        if len(elements) == 0 or not _vertex_array_on(st):
            return None
        lo, hi = int(elements.min()), int(elements.max())
        if hi - lo + 1 <= 2 * len(elements):
            # The rows between the smallest and largest index, each once: a mesh's shared
            # vertices are transformed and lit once.
            return _Snapshot(mode, _gather(st, slice(lo, hi + 1)), elements - lo)
        return _Snapshot(mode, _gather(st, elements))
    _draw(st, build)


def _typed_elements(type_):
    """PyOpenGL's glDrawElementsub/us/ui(mode, indices): the count is the indices' length."""
    def draw(mode, indices):
        if isinstance(indices, (bytes, bytearray, memoryview)):
            indices = np.frombuffer(indices, _INDEX_TYPES[type_])
        data = np.asarray(indices, _INDEX_TYPES[type_]).reshape(-1)
        return glDrawElements(mode, len(data), type_, data)
    return draw


glDrawElementsub = _typed_elements(E.GL_UNSIGNED_BYTE)
glDrawElementsus = _typed_elements(E.GL_UNSIGNED_SHORT)
glDrawElementsui = _typed_elements(E.GL_UNSIGNED_INT)


@gl_call(kind="transform", in_begin=True, immediate=True)
def glArrayElement(st, i):
    """The calls element i stands for, in the spec's order; a vertex last. A negative i
    reads outside the arrays (no error in the spec or Mesa, undefined data): glemu's rule
    for reading outside an array applies."""
    arrays = client_state(st).arrays
    sel = np.array([int(i)])
    values = {cap: _fetch(arrays[cap], cap, sel)[0] for cap in
              (E.GL_EDGE_FLAG_ARRAY, E.GL_TEXTURE_COORD_ARRAY, E.GL_COLOR_ARRAY, E.GL_NORMAL_ARRAY,
               E.GL_VERTEX_ARRAY) if arrays[cap].enabled}
    if E.GL_EDGE_FLAG_ARRAY in values:
        glEdgeFlag(bool(values[E.GL_EDGE_FLAG_ARRAY]))
    if E.GL_TEXTURE_COORD_ARRAY in values:
        glTexCoord4f(*values[E.GL_TEXTURE_COORD_ARRAY])
    if E.GL_COLOR_ARRAY in values:
        glColor4f(*values[E.GL_COLOR_ARRAY])
    if E.GL_NORMAL_ARRAY in values:
        glNormal3f(*values[E.GL_NORMAL_ARRAY])
    if E.GL_VERTEX_ARRAY in values:
        glVertex4f(*values[E.GL_VERTEX_ARRAY])


# --- pointers back, client attribute stack ---------------------------------------------------
@gl_call(kind="read", immediate=True)
def glGetPointerv(st, pname):
    if pname in _POINTERS:
        return client_state(st).arrays[_POINTERS[pname]].pointer
    if pname == E.GL_FEEDBACK_BUFFER_POINTER:
        return st.feedback.owner if st.feedback is not None else None
    raise Fail(E.GL_INVALID_ENUM)


@gl_call(kind="transform", immediate=True)
def glPushClientAttrib(st, mask):
    cs = client_state(st)
    if len(cs.stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        raise Fail(E.GL_STACK_OVERFLOW)
    arrays = {cap: a.copy() for cap, a in cs.arrays.items()} if mask & E.GL_CLIENT_VERTEX_ARRAY_BIT else None
    pixels = dict(st.pixel_store) if mask & E.GL_CLIENT_PIXEL_STORE_BIT else None
    cs.stack.append((arrays, pixels))


@gl_call(kind="transform", immediate=True)
def glPopClientAttrib(st):
    cs = client_state(st)
    if not cs.stack:
        raise Fail(E.GL_STACK_UNDERFLOW)
    arrays, pixels = cs.stack.pop()
    if arrays is not None:
        cs.arrays = arrays
    if pixels is not None:
        st.pixel_store.clear()
        st.pixel_store.update(pixels)


def _array_getter(cap, field):
    return lambda st: (getattr(client_state(st).arrays[cap], field),)


# glGet names of the client state, in glemu/queries.py's (kind, getter) form.
GETTERS = {cap: ("b", _array_getter(cap, "enabled")) for cap in CLIENT_CAPS}
for _cap, _prefix in ((E.GL_VERTEX_ARRAY, "VERTEX_ARRAY"), (E.GL_NORMAL_ARRAY, "NORMAL_ARRAY"),
                      (E.GL_COLOR_ARRAY, "COLOR_ARRAY"), (E.GL_INDEX_ARRAY, "INDEX_ARRAY"),
                      (E.GL_TEXTURE_COORD_ARRAY, "TEXTURE_COORD_ARRAY"),
                      (E.GL_EDGE_FLAG_ARRAY, "EDGE_FLAG_ARRAY")):
    for _field in ("size", "type", "stride"):
        _name = "GL_%s_%s" % (_prefix, _field.upper())
        if hasattr(E, _name):
            GETTERS[getattr(E, _name)] = ("i", _array_getter(_cap, _field))
del _cap, _prefix, _field, _name
GETTERS[E.GL_CLIENT_ATTRIB_STACK_DEPTH] = ("i", lambda st: (len(client_state(st).stack),))
GETTERS[E.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH] = ("i", lambda st: (MAX_CLIENT_ATTRIB_STACK_DEPTH,))

__all__ = [n for n in dir() if n.startswith("gl")]
