"""Random call sequences (hypothesis): state changes and draws, with bad enums, out-of-range
values and calls misplaced between glBegin and glEnd, in C semantics (errors wait for
glGetError). Each call must leave the error the spec gives (INVALID_ENUM, INVALID_VALUE,
INVALID_OPERATION, or none, and a failed call changes no state); at the end the queried
state is the model's, and a glClear of the stencil under the final scissor box and write
mask leaves exactly the buffer the spec says. Never a crash, never a numpy warning.
Runs are derandomized: the same examples every run.
"""
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import glemu as gl
from xhelp import H, W, gl_context, stencil

BAD_ENUM = 0x1234
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL",
         "GL_ALWAYS"]
OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
       "GL_DECR_WRAP"]
CAPS = ["GL_STENCIL_TEST", "GL_DEPTH_TEST", "GL_SCISSOR_TEST", "GL_BLEND", "GL_POLYGON_OFFSET_FILL",
        "GL_CULL_FACE"]
SMAX = 0xFF


def enum(names):
    return st.one_of(st.sampled_from(names).map(lambda n: getattr(gl, n)),
                     st.sampled_from([BAD_ENUM, 0, -1, 0x7FFFFFFF]))


gl_int = st.one_of(st.integers(-2 ** 31, 2 ** 31 - 1), st.sampled_from([-1, 0, 1, 255, 256, -256]))
gl_uint = st.one_of(st.integers(0, 2 ** 32 - 1), st.sampled_from([0, 0xFF, 0xFFFFFFFF, 0x100]))
floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                   st.sampled_from([-1.0, 0.0, 0.5, 1.0, 2.0, 1e30]))
coords = st.one_of(st.floats(-100, 100), st.sampled_from([float("nan"), float("inf"), 1e9, -1e9]))

calls = st.one_of(
    st.tuples(st.just("glEnable"), enum(CAPS)),
    st.tuples(st.just("glDisable"), enum(CAPS)),
    st.tuples(st.just("glStencilFunc"), enum(FUNCS), gl_int, gl_uint),
    st.tuples(st.just("glStencilOp"), enum(OPS), enum(OPS), enum(OPS)),
    st.tuples(st.just("glStencilMask"), gl_uint),
    st.tuples(st.just("glDepthFunc"), enum(FUNCS)),
    st.tuples(st.just("glDepthRange"), floats, floats),
    st.tuples(st.just("glClearStencil"), gl_int),
    st.tuples(st.just("glScissor"), st.integers(-80, 80), st.integers(-80, 80), st.integers(-5, 80),
              st.integers(-5, 80)),
    st.tuples(st.just("glPolygonOffset"), floats, floats),
    st.tuples(st.just("glClear"), st.sampled_from([0x400, 0x500, 0x4500, 0x1, 0xFFFFFFFF])),
    st.tuples(st.just("draw"), st.sampled_from(["GL_TRIANGLES", "GL_QUADS", BAD_ENUM]),
              st.lists(st.tuples(coords, coords, coords), min_size=0, max_size=7)),
    st.tuples(st.just("misplaced"), st.sampled_from(["glStencilFunc", "glEnable", "glClear", "glEnd"])),
)


class Model:
    """What the spec says the state is."""

    def __init__(self):
        self.enabled = {getattr(gl, c): False for c in CAPS}
        self.func, self.ref, self.vmask = gl.GL_ALWAYS, 0, 0xFFFFFFFF
        self.ops = [gl.GL_KEEP] * 3
        self.wmask = 0xFFFFFFFF
        self.depth_func = gl.GL_LESS
        self.depth_range = (0.0, 1.0)
        self.clear_stencil = 0
        self.scissor = (0, 0, W, H)
        self.offset = (0.0, 0.0)


def clamp01(v):
    return min(max(v, 0.0), 1.0) if v == v else v


def run(model, call):
    """Issue the call; return the error the spec gives, updating the model if it succeeds."""
    name, *args = call
    E = gl
    if name in ("glEnable", "glDisable"):
        if args[0] not in model.enabled:
            getattr(gl, name)(args[0])
            return E.GL_INVALID_ENUM
        getattr(gl, name)(args[0])
        model.enabled[args[0]] = name == "glEnable"
        return E.GL_NO_ERROR
    if name == "glStencilFunc":
        gl.glStencilFunc(*args)
        if args[0] not in [getattr(gl, f) for f in FUNCS]:
            return E.GL_INVALID_ENUM
        model.func, model.ref, model.vmask = args
        return E.GL_NO_ERROR
    if name == "glStencilOp":
        gl.glStencilOp(*args)
        if any(a not in [getattr(gl, o) for o in OPS] for a in args):
            return E.GL_INVALID_ENUM
        model.ops = list(args)
        return E.GL_NO_ERROR
    if name == "glStencilMask":
        gl.glStencilMask(args[0])
        model.wmask = args[0]
        return E.GL_NO_ERROR
    if name == "glDepthFunc":
        gl.glDepthFunc(args[0])
        if args[0] not in [getattr(gl, f) for f in FUNCS]:
            return E.GL_INVALID_ENUM
        model.depth_func = args[0]
        return E.GL_NO_ERROR
    if name == "glDepthRange":
        gl.glDepthRange(*args)
        if all(a == a for a in args):           # NaN: unspecified, not modelled
            model.depth_range = tuple(clamp01(a) for a in args)
        else:
            model.depth_range = None
        return E.GL_NO_ERROR
    if name == "glClearStencil":
        gl.glClearStencil(args[0])
        model.clear_stencil = args[0]
        return E.GL_NO_ERROR
    if name == "glScissor":
        gl.glScissor(*args)
        if args[2] < 0 or args[3] < 0:
            return E.GL_INVALID_VALUE
        model.scissor = tuple(args)
        return E.GL_NO_ERROR
    if name == "glPolygonOffset":
        gl.glPolygonOffset(*args)
        model.offset = tuple(args)
        return E.GL_NO_ERROR
    if name == "glClear":
        gl.glClear(args[0])
        valid = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT
        return E.GL_INVALID_VALUE if args[0] & ~valid else E.GL_NO_ERROR
    if name == "draw":
        mode, verts = args
        gl.glBegin(getattr(gl, mode) if isinstance(mode, str) else mode)
        if not isinstance(mode, str):
            # the glBegin failed: the vertices are outside any glBegin (allowed, ignored), and
            # glEnd without glBegin is INVALID_OPERATION; the first error (INVALID_ENUM) stays
            for v in verts:
                gl.glVertex3f(*v)
            gl.glEnd()
            return E.GL_INVALID_ENUM
        for v in verts:
            gl.glVertex3f(*v)
        gl.glEnd()
        return E.GL_NO_ERROR
    if name == "misplaced":
        if args[0] == "glEnd":
            gl.glEnd()
            return E.GL_INVALID_OPERATION
        gl.glBegin(gl.GL_TRIANGLES)
        {"glStencilFunc": lambda: gl.glStencilFunc(gl.GL_NEVER, 3, 3),
         "glEnable": lambda: gl.glEnable(gl.GL_STENCIL_TEST),
         "glClear": lambda: gl.glClear(gl.GL_STENCIL_BUFFER_BIT)}[args[0]]()
        gl.glEnd()
        return E.GL_INVALID_OPERATION
    raise AssertionError(name)


def check_state(model):
    for cap, on in model.enabled.items():
        assert bool(gl.glIsEnabled(cap)) == on, hex(cap)
    assert gl.glGetIntegerv(gl.GL_STENCIL_FUNC) == model.func
    assert gl.glGetIntegerv(gl.GL_STENCIL_REF) == min(max(model.ref, 0), SMAX)
    assert gl.glGetIntegerv(gl.GL_STENCIL_VALUE_MASK) & SMAX == model.vmask & SMAX
    assert gl.glGetIntegerv(gl.GL_STENCIL_WRITEMASK) & SMAX == model.wmask & SMAX
    assert [gl.glGetIntegerv(q) for q in (gl.GL_STENCIL_FAIL, gl.GL_STENCIL_PASS_DEPTH_FAIL,
                                          gl.GL_STENCIL_PASS_DEPTH_PASS)] == model.ops
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == model.depth_func
    if model.depth_range is not None:
        assert tuple(gl.glGetFloatv(gl.GL_DEPTH_RANGE)) == model.depth_range
    assert gl.glGetIntegerv(gl.GL_STENCIL_CLEAR_VALUE) & SMAX == model.clear_stencil & SMAX
    assert tuple(gl.glGetIntegerv(gl.GL_SCISSOR_BOX)) == model.scissor
    f, u = model.offset
    qf, qu = gl.glGetFloatv(gl.GL_POLYGON_OFFSET_FACTOR), gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS)
    assert (qf == np.float32(f)) or (f != f and qf != qf)
    assert (qu == np.float32(u)) or (u != u and qu != qu)


@settings(max_examples=60, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(seq=st.lists(calls, min_size=1, max_size=25))
def test_random_call_sequences_leave_the_spec_error_and_state(profile, seq):
    c = gl_context(profile, width=W, height=H)
    gl.set_raise_errors(False)
    try:
        gl.glStencilMask(0xFFFFFFFF)
        gl.glClearStencil(0x5A)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_COLOR_BUFFER_BIT)
        gl.glClearStencil(0)
        model = Model()
        for call in seq:
            want = run(model, call)
            got = gl.glGetError()
            assert got == want, f"{call}: glGetError {got:#x}, the spec gives {want:#x}"
            assert gl.glGetError() == gl.GL_NO_ERROR, "the error flag was not reset by glGetError"
        check_state(model)
        before = stencil(c)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        assert gl.glGetError() == gl.GL_NO_ERROR
        after = stencil(c)
        inside = np.zeros((H, W), bool)
        if model.enabled[gl.GL_SCISSOR_TEST]:
            x, y, w, h = model.scissor
            inside[max(y, 0):max(y + h, 0), max(x, 0):max(x + w, 0)] = True
        else:
            inside[:] = True
        wm = model.wmask & SMAX
        want = np.where(inside, (before & ~wm) | (model.clear_stencil & wm & SMAX), before)
        assert (after == want).all()
    finally:
        gl.set_raise_errors(True)
