"""Display lists: glNewList records calls, glEndList compiles them, glCallList replays.

While a list is being compiled, every gl* call that the spec does not execute at once
(GL 1.5 5.4: list management, Get and Is queries, ReadPixels, PixelStore, Finish, Flush,
feedback and client state) is recorded instead of run; vertex-level calls (glVertex,
glColor, glNormal, glTexCoord) are recorded as tokens. glEndList compiles each
glBegin/glEnd block made only of vertex tokens (glEdgeFlag is one) into arrays, so
replaying it hands one ready batch to the pipeline rather than repeating a Python call per
vertex. Attributes a block uses before setting them come from the current state at replay
time (for the edge flag: both masks are compiled and the current flag picks one), and the
block leaves the current colour, normal, texture coordinates and edge flag as the C calls
would. A glBegin/glEnd holding other calls (glMaterial, spec 2.13.2: per vertex) is
replayed call by call, which gives the same result as immediate mode.
"""
import numpy as np

from . import enums as E
from ._call import Fail, check_enum, gl_call, run_recorded
from .immediate import decompose
from .state import MAX_NEW_NAMES

MAX_LIST_NESTING = 64


class _Block:
    """Consecutive compiled glBegin/glEnd blocks of one primitive kind, with nothing but
    vertex-level calls between them, merged into one batch: vertex arrays, which
    attributes are inherited from the state at replay, and the current attributes left
    behind. `segments` keeps the raw (mode, tokens) for replay inside an enclosing
    glBegin, where a compiled block cannot be used."""

    def __init__(self, segments):
        self.segments = segments
        from .polygon import edge_masks
        verts, cols, norms, texs, flags, idx, prov = [], [], [], [], [], [], []
        self.quads = []     # GL_QUADS primitives among the triangles (glemu/quads.py)
        ntris = 0
        # Polygon edges of the triangles (glPolygonMode), with the inherited edge flag TRUE
        # and FALSE.
        edges = {True: [], False: []}
        cur = {"color": None, "normal": None, "texcoord": None, "edge_flag": None}
        self.kind = None
        for mode, tokens in segments:
            start = len(verts)
            for kind, value in tokens:
                if kind == "vertex":
                    verts.append(value)
                    cols.append(cur["color"])
                    norms.append(cur["normal"])
                    texs.append(cur["texcoord"])
                    flags.append(cur["edge_flag"])
                else:
                    cur[kind] = value
            n = len(verts) - start
            if mode is not None and n:
                kind, i, p = decompose(mode, n)
                if len(i):
                    self.kind = kind
                    if mode == E.GL_QUADS:
                        self.quads.append((ntris, ntris + len(i), start, start + n, True))
                    ntris += len(i)
                    idx.append(i + start)
                    prov.append(p + start)
                    if kind == "triangles":
                        f = flags[start:]
                        for inherited in (True, False):
                            fl = [inherited if v is None else v for v in f]
                            edges[inherited].append(edge_masks(mode, n, i, None if all(fl) else fl))
        self.inherit_edge_flag = any(v is None for v in flags)
        self.final = cur
        self.n = len(verts)
        self.verts = np.array(verts, np.float64).reshape(-1, 4)
        self.colors, self.inherit_color = _column(cols, 4)
        self.normals, self.inherit_normal = _column(norms, 3)
        self.texcoords, self.inherit_texcoord = _column(texs, 4)
        self.idx = np.concatenate(idx).astype(np.int32) if idx else None
        self.prov = np.concatenate(prov).astype(np.int32) if prov else None
        self.edges = {f: np.concatenate(e) if e and len(e) == len(idx) else None for f, e in edges.items()}

    def replay(self, st):
        if st.begin_mode is not None:
            # Inside the caller's glBegin: replay the calls, so the caller sees its error.
            from .immediate import _emit, glBegin, glEnd
            for mode, tokens in self.segments:
                if mode is not None:
                    glBegin(mode)
                for kind, value in tokens:
                    if kind == "vertex":
                        _emit(*value)
                    else:
                        setattr(st, kind, value)
                if mode is not None:
                    glEnd()
            return
        if self.idx is not None:
            st.submit(self.kind, self.verts,
                      _fill(self.colors, self.inherit_color, st.color),
                      _fill(self.normals, self.inherit_normal, st.normal),
                      _fill(self.texcoords, self.inherit_texcoord, st.texcoord),
                      self.idx, self.prov, edges=self.edges[bool(st.edge_flag) or not self.inherit_edge_flag],
                      quads=self.quads or None)
        for attr in ("color", "normal", "texcoord", "edge_flag"):
            if self.final[attr] is not None:
                setattr(st, attr, self.final[attr])


def _column(values, width):
    """Values with None where the block inherits; returns (array, inherit mask)."""
    inherit = np.array([v is None for v in values], bool)
    arr = np.array([(0.0,) * width if v is None else v for v in values], np.float64).reshape(-1, width)
    return arr, inherit


def _fill(arr, inherit, current):
    if not inherit.any():
        return arr
    out = arr.copy()
    out[inherit] = current
    return out


_VERTEX_TOKENS = ("vertex", "color", "normal", "texcoord", "edge_flag")


def _kind_of(mode):
    if mode == E.GL_POINTS:
        return "points"
    if mode in (E.GL_LINES, E.GL_LINE_STRIP, E.GL_LINE_LOOP):
        return "lines"
    return "triangles"


def _compile(ops):
    """Raw recorded ops -> replay steps: ('call', fn, args), ('attr', name, value), ('block', _Block).

    A block is a run of glBegin/glEnd pairs holding only vertex-level calls, of one
    primitive kind, with only attribute calls (glColor, glNormal, glTexCoord, glEdgeFlag)
    between them."""
    steps = []
    run = []          # (mode or None, tokens) segments of the block being gathered
    run_kind = None

    def close_run():
        nonlocal run, run_kind
        if run:
            steps.append(("block", _Block(run)))
        run, run_kind = [], None

    k = 0
    while k < len(ops):
        op = ops[k]
        if op[0] == "call" and op[1].__name__ == "glBegin" and len(op[2]) == 1 and op[2][0] in _PRIMITIVES:
            end = k + 1
            while end < len(ops) and ops[end][0] in _VERTEX_TOKENS:
                end += 1
            if end < len(ops) and ops[end][0] == "call" and ops[end][1].__name__ == "glEnd":
                kind = _kind_of(op[2][0])
                if run_kind not in (None, kind):
                    close_run()
                run_kind = kind
                run.append((op[2][0], [(o[0], o[1]) for o in ops[k + 1:end]]))
                k = end + 1
                continue
        if run and op[0] in ("color", "normal", "texcoord", "edge_flag"):
            run.append((None, [(op[0], op[1])]))
            k += 1
            continue
        close_run()
        if op[0] == "call":
            steps.append(op)
        else:
            steps.append(("attr", op[0], op[1]))
        k += 1
    close_run()
    return steps


_PRIMITIVES = (E.GL_POINTS, E.GL_LINES, E.GL_LINE_LOOP, E.GL_LINE_STRIP, E.GL_TRIANGLES,
               E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUAD_STRIP, E.GL_POLYGON)


def _replay(st, steps, depth):
    from .immediate import _emit
    for step in steps:
        if step[0] == "block":
            step[1].replay(st)
        elif step[0] == "call":
            if step[1] is glCallList:
                _execute(st, step[2][0], depth + 1)
            elif step[1] is glCallLists:
                for name in _list_names(step[2]):
                    _execute(st, int(name) + st.list_base, depth + 1)
            else:
                run_recorded(step[1], step[2])
        elif step[1] == "vertex":
            _emit(*step[2])
        else:
            setattr(st, step[1], step[2])


def _execute(st, name, depth):
    if depth > MAX_LIST_NESTING:
        return  # the spec bounds nesting; deeper calls are ignored
    steps = st.lists.get(int(name))
    if steps is None:
        return
    st.replaying += 1
    try:
        _replay(st, steps, depth)
    finally:
        st.replaying -= 1


@gl_call(kind="read", immediate=True)
def glGenLists(st, range_):
    range_ = int(range_)
    if range_ < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if range_ == 0:
        return 0
    if range_ > MAX_NEW_NAMES:
        raise Fail(E.GL_OUT_OF_MEMORY)
    # The names are empty lists from now on (glIsList is TRUE, spec 5.4), above the largest
    # name ever used, as Mesa gives them; 0 when the name space is exhausted.
    first = st.max_list + 1
    if first + range_ - 1 > 0xFFFFFFFF:
        return 0
    st.reserved_lists.update(range(first, first + range_))
    st.max_list = first + range_ - 1
    return first


@gl_call(kind="read", immediate=True)
def glIsList(st, name):
    name = int(name)
    return np.uint8(name in st.lists or name in st.reserved_lists)


@gl_call(kind="read", immediate=True)
def glDeleteLists(st, name, range_):
    if range_ < 0:
        raise Fail(E.GL_INVALID_VALUE)
    lo, hi = int(name), int(name) + int(range_)
    for k in [k for k in st.lists if lo <= k < hi]:
        del st.lists[k]
    st.reserved_lists.difference_update([k for k in st.reserved_lists if lo <= k < hi])


@gl_call(kind="read", immediate=True)
def glNewList(st, name, mode):
    if name == 0:
        raise Fail(E.GL_INVALID_VALUE)
    check_enum(mode, (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE))
    if st.list_compiling is not None:
        raise Fail(E.GL_INVALID_OPERATION)
    st.list_compiling = (int(name), mode)
    st.list_ops = []


@gl_call(kind="read", immediate=True)
def glEndList(st):
    if st.list_compiling is None:
        raise Fail(E.GL_INVALID_OPERATION)
    name, _ = st.list_compiling
    ops = st.list_ops
    st.list_compiling = None
    st.list_ops = None
    st.lists[name] = _compile(ops)
    st.reserved_lists.discard(name)
    st.max_list = max(st.max_list, name)


@gl_call(kind="transform", in_begin=True)
def glCallList(st, name):
    _execute(st, name, 1)


_LIST_TYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: np.int16,
               E.GL_UNSIGNED_SHORT: np.uint16, E.GL_INT: np.int32, E.GL_UNSIGNED_INT: np.uint32,
               E.GL_FLOAT: np.float32}


def _list_names(args):
    """PyOpenGL's glCallLists(lists) or C's glCallLists(n, type, lists)."""
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, (bytes, bytearray)):
            return np.frombuffer(bytes(lists), np.uint8).astype(np.int64)
        return np.asarray(lists).astype(np.int64).reshape(-1)
    n, type_, lists = args
    if n < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if type_ in (E.GL_2_BYTES, E.GL_3_BYTES, E.GL_4_BYTES):
        width = {E.GL_2_BYTES: 2, E.GL_3_BYTES: 3, E.GL_4_BYTES: 4}[type_]
        raw = np.frombuffer(bytes(lists), np.uint8)[: n * width].reshape(n, width).astype(np.int64)
        return (raw * (256 ** np.arange(width - 1, -1, -1))).sum(axis=1)
    check_enum(type_, _LIST_TYPES)
    data = lists if not isinstance(lists, (bytes, bytearray)) else np.frombuffer(bytes(lists), _LIST_TYPES[type_])
    return np.asarray(data, _LIST_TYPES[type_]).reshape(-1)[:n].astype(np.int64)


@gl_call(kind="transform", in_begin=True)
def glCallLists(st, *args):
    for name in _list_names(args):
        _execute(st, int(name) + st.list_base, 1)


@gl_call(kind="transform")
def glListBase(st, base):
    st.list_base = int(base)


__all__ = [n for n in dir() if n.startswith("gl")]
