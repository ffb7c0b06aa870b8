"""Helpers shared by the per-call GL unit tests (imported by them; not a test module).

Everything here goes through the public GL API, so a test never depends on how glemu
stores its planes: buffers are loaded with scissored clears and read with glReadPixels.
Arrays returned here are indexed [row, column] with row 0 at the bottom (GL window order).
"""
import contextlib

import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import context as _context

from contexts import make_ctx


def new_ctx(width=16, height=16, **kwargs):
    """A current context (RGBA8, D24S8 unless told otherwise) with errors raising."""
    if "ds_format" not in kwargs:
        kwargs.setdefault("depth_bits", 24)
        kwargs.setdefault("stencil_bits", 8)
    kwargs.setdefault("alpha_bits", 8)
    c = make_ctx(width, height, **kwargs)
    glemu.set_raise_errors(True)
    return c


def size():
    c = _context.current()
    return c.width, c.height


# ---------------------------------------------------------------- errors

@contextlib.contextmanager
def c_errors():
    """C semantics for the block: errors only set the flag glGetError reads. The flag is cleared first."""
    glemu.set_raise_errors(False)
    glGetError()
    try:
        yield
    finally:
        glemu.set_raise_errors(True)


def error_of(fn, *args):
    """Call fn(*args) with C error semantics; return the GL error code it left (GL_NO_ERROR = 0)."""
    with c_errors():
        fn(*args)
        return glGetError()


def assert_raises_gl(err, fn, *args):
    """In the default (raising) mode the call raises glemu.GLError carrying `err`."""
    with pytest.raises(glemu.GLError) as info:
        fn(*args)
    assert info.value.err == err, f"{fn.__name__}{args}: err 0x{info.value.err:04X}, expected 0x{err:04X}"


# ---------------------------------------------------------------- geometry

def pixel_space():
    """Object coordinates = window coordinates in x and y; z is passed through as NDC z.

    Projection identity; modelview maps [0, w] x [0, h] onto [-1, 1]^2. So a vertex at
    (x, y, z) lands at window (x, y) and window depth (z + 1) / 2 (default depth range).
    """
    w, h = size()
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-1.0, -1.0, 0.0)
    glScalef(2.0 / w, 2.0 / h, 1.0)


def ndc_space():
    """Identity projection and modelview: vertices are given in normalized device coordinates."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def quad(x0, y0, x1, y1, z=0.0):
    """A counter-clockwise GL_QUADS quad in pixel_space coordinates."""
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x1, y0, z)
    glVertex3f(x1, y1, z)
    glVertex3f(x0, y1, z)
    glEnd()


def full_quad(z=0.0):
    w, h = size()
    quad(0, 0, w, h, z)


# ---------------------------------------------------------------- reading

def _rect(x, y, w, h):
    W, H = size()
    return x, y, (W - x if w is None else w), (H - y if h is None else h)


def read_stencil(x=0, y=0, w=None, h=None):
    x, y, w, h = _rect(x, y, w, h)
    a = glReadPixels(x, y, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_INT)
    return np.asarray(a).reshape(h, w).astype(np.int64)


def read_depth(x=0, y=0, w=None, h=None):
    """Depth as floats in [0, 1]."""
    x, y, w, h = _rect(x, y, w, h)
    a = glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT)
    return np.asarray(a, dtype=np.float64).reshape(h, w)


def read_rgba(x=0, y=0, w=None, h=None):
    """Colour as integers 0..255, shape (h, w, 4)."""
    x, y, w, h = _rect(x, y, w, h)
    a = glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE)
    return np.frombuffer(np.asarray(a, dtype=np.uint8).tobytes(), np.uint8).reshape(h, w, 4).astype(np.int64)


# ---------------------------------------------------------------- loading (scissored clears)

def _runs(row):
    """(start, end, value) for runs of equal values in a 1-D sequence."""
    start = 0
    for i in range(1, len(row) + 1):
        if i == len(row) or row[i] != row[start]:
            yield start, i, row[start]
            start = i


def _reset_clear_state():
    w, h = size()
    glDisable(GL_SCISSOR_TEST)
    glScissor(0, 0, w, h)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    glStencilMask(0xFFFFFFFF)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glClearStencil(0)


def _load(values, clear_value, bit):
    values = np.asarray(values)
    h, w = values.shape[:2]
    _reset_clear_state()
    glEnable(GL_SCISSOR_TEST)
    for y in range(h):
        row = [tuple(v) if np.ndim(v) else v for v in values[y]]
        for x0, x1, v in _runs(row):
            clear_value(v)
            glScissor(x0, y, x1 - x0, 1)
            glClear(bit)
    _reset_clear_state()


def load_stencil(values):
    """Stencil (h, w) integers, rows bottom-up, written by scissored glClear; verified by reading back.

    Leaves the clear state at its defaults (scissor off, masks all on, clear values 0 / 1.0 / 0).
    """
    values = np.asarray(values, dtype=np.int64)
    _load(values, lambda v: glClearStencil(int(v)), GL_STENCIL_BUFFER_BIT)
    got = read_stencil(0, 0, values.shape[1], values.shape[0])
    assert (got == values).all(), "test setup: stencil pattern did not load (glClear/glScissor/glReadPixels)"


def load_depth(values):
    """Depth (h, w) floats in [0, 1], by scissored glClear; verified to one depth unit by reading back."""
    values = np.asarray(values, dtype=np.float64)
    _load(values, lambda v: glClearDepth(float(v)), GL_DEPTH_BUFFER_BIT)
    got = read_depth(0, 0, values.shape[1], values.shape[0])
    unit = 1.0 / ((1 << int(glGetIntegerv(GL_DEPTH_BITS))) - 1)
    assert np.abs(got - values).max() <= unit, "test setup: depth pattern did not load"


def load_rgba(values):
    """Colour (h, w, 4) integers 0..255, by scissored glClear of v / 255; verified by reading back."""
    values = np.asarray(values, dtype=np.int64)
    _load(values, lambda v: glClearColor(*[c / 255.0 for c in v]), GL_COLOR_BUFFER_BIT)
    got = read_rgba(0, 0, values.shape[1], values.shape[0])
    assert (got == values).all(), "test setup: colour pattern did not load"


# ---------------------------------------------------------------- models of the spec's rules

STENCIL_FUNCS = {
    "GL_NEVER": lambda r, s: np.zeros_like(s, dtype=bool),
    "GL_LESS": lambda r, s: r < s,
    "GL_EQUAL": lambda r, s: r == s,
    "GL_LEQUAL": lambda r, s: r <= s,
    "GL_GREATER": lambda r, s: r > s,
    "GL_NOTEQUAL": lambda r, s: r != s,
    "GL_GEQUAL": lambda r, s: r >= s,
    "GL_ALWAYS": lambda r, s: np.ones_like(s, dtype=bool),
}
"""compare(a, b) for `a FUNC b`: the stencil test passes when (ref & mask) FUNC (stored & mask),
the depth test when incoming FUNC stored, the alpha test when alpha FUNC ref."""

FUNC_NAMES = list(STENCIL_FUNCS)


def clamp_ref(ref, bits):
    """glStencilFunc's ref is a GLint clamped to [0, 2^bits - 1] (GL 1.5 spec 4.1.5)."""
    ref = int(np.int32(np.uint32(ref & 0xFFFFFFFF)))  # the GLint the C call would see
    return min(max(ref, 0), (1 << bits) - 1)


def stencil_op_model(op, s, ref, bits):
    """The value an op produces from stored s (before the write mask), at `bits` stencil bits."""
    top = (1 << bits) - 1
    s = np.asarray(s, dtype=np.int64)
    return {
        "GL_KEEP": s,
        "GL_ZERO": np.zeros_like(s),
        "GL_REPLACE": np.full_like(s, clamp_ref(ref, bits)),
        "GL_INCR": np.minimum(s + 1, top),
        "GL_DECR": np.maximum(s - 1, 0),
        "GL_INVERT": (~s) & top,
        "GL_INCR_WRAP": (s + 1) & top,
        "GL_DECR_WRAP": (s - 1) & top,
    }[op]


OP_NAMES = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
            "GL_INCR_WRAP", "GL_DECR_WRAP"]


def masked_write(old, new, wmask, bits):
    top = (1 << bits) - 1
    wmask &= top
    return (np.asarray(old) & ~wmask & top) | (np.asarray(new) & wmask)


def enum(name):
    return getattr(glemu, name)


# ---------------------------------------------------------------- replaying calls on Mesa

def _mesa_works():
    # oracle.mesa_available() tests bool(osmesa.OSMesaCreateContextExt), which is False under
    # PyOpenGL 3.1.10 even where the call works; so try a 1x1 context instead.
    try:
        from oracle import run_mesa
        run_mesa(lambda gl: None, width=1, height=1)
        return True
    except Exception:
        return False


requires_mesa = pytest.mark.skipif(not _mesa_works(),
                                   reason="Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")


def replay(ns, calls):
    """Run [(name, args), ...] against a namespace of gl*/glu* names (glemu or PyOpenGL's)."""
    for name, args in calls:
        getattr(ns, name)(*args)


def glemu_matrix(calls, pname="GL_MODELVIEW_MATRIX"):
    replay(glemu, calls)
    return np.asarray(glGetDoublev(getattr(glemu, pname)), np.float64).ravel()


def mesa_matrix(calls, pname="GL_MODELVIEW_MATRIX"):
    """The same calls on Mesa through PyOpenGL (tests/oracle.py); the 16 values column-major."""
    from oracle import run_mesa
    out = {}

    def scene(gl):
        replay(gl, calls)
        out["m"] = np.asarray(gl.glGetDoublev(getattr(gl, pname)), np.float64).ravel()

    run_mesa(scene, width=8, height=8)
    return out["m"]
