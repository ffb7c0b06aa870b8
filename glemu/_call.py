"""How a gl* function reaches its context and reports errors.

Every entry point is wrapped by `gl_call`: it finds the current context, refuses calls
that the spec forbids between glBegin and glEnd, flushes the pending batch before state
is touched, and turns a raised `Fail` into the spec's behaviour (the call has no other
effect; the error is recorded and, by default, raised as GLError).
"""
import functools

from . import context
from . import enums as E
from .errors import GLError, raise_errors


# The calls after which GLEMU_STEPS records the stencil plane: those that can change it
# (a glBegin/glEnd batch ends at glEnd; a display list counts as one step).
STEP_CALLS = frozenset(("glEnd", "glDrawArrays", "glDrawElements", "glClear", "glDrawPixels",
                        "glCopyPixels", "glCallList", "glCallLists", "glBitmap"))


class Fail(Exception):
    """Raised inside a gl* function to report a GL error."""

    def __init__(self, code):
        super().__init__(code)
        self.code = code


def record_error(st, code, name, args):
    # One sticky flag: the first error is kept until glGetError reads it.
    if raise_errors():
        raise GLError(code, name, args)
    if st.error == E.GL_NO_ERROR:
        st.error = code


def current_state(name, args):
    ctx = context.current()
    if ctx is None:
        raise GLError(E.GL_INVALID_OPERATION, name + " (no current GL context)", args)
    return ctx.state


def gl_call(kind="state", in_begin=False, immediate=False):
    """kind: 'state' (changes rasterization/fragment state), 'read' (needs drawing done),
    'transform' (matrix or current-vertex state: no flush needed). in_begin: allowed
    between glBegin and glEnd. immediate: executed at once even while a display list is
    being compiled (spec 5.4); every other call is then recorded into the list."""
    def wrap(fn):
        name = fn.__name__
        step_call = name in STEP_CALLS
        state_kind, read_kind = kind == "state", kind == "read"

        @functools.wraps(fn)
        def call(*args):
            ctx = context._current          # context.current(), without the call
            if ctx is None:
                raise GLError(E.GL_INVALID_OPERATION, name + " (no current GL context)", args)
            st = ctx.state
            if st.list_ops is not None and not immediate and not st.replaying:
                st.list_ops.append(("call", call, args))
                if st.list_compiling[1] != E.GL_COMPILE_AND_EXECUTE:
                    return None
                # Executed as well: what it calls in turn is not recorded a second time.
                st.replaying += 1
                try:
                    return call(*args)      # replaying: runs it without recording again
                finally:
                    st.replaying -= 1
            if st.begin_mode is not None and not in_begin:
                record_error(st, E.GL_INVALID_OPERATION, name, args)
                return None
            if state_kind:
                st.changed()
            elif read_kind:
                st.flush()
            try:
                result = fn(st, *args)
                if step_call and st.steps is not None and not st.replaying:
                    st.record_step(name)
                return result
            except Fail as f:
                record_error(st, f.code, name, args)
            except MemoryError:
                # The spec's answer to a request too large to serve (a huge glReadPixels).
                record_error(st, E.GL_OUT_OF_MEMORY, name, args)
            return None
        return call
    return wrap


def check_enum(value, allowed):
    if value not in allowed:
        raise Fail(E.GL_INVALID_ENUM)
    return value


def run_recorded(call, args):
    """Run a recorded gl* call during display-list replay."""
    return call(*args)


def recording(st, token, value):
    """Record a vertex-level token while compiling; True if the call must not run now."""
    if st.list_ops is None or st.replaying:
        return False
    st.list_ops.append((token, value))
    return st.list_compiling[1] != E.GL_COMPILE_AND_EXECUTE


def pad_vector(values, initial):
    """A vector parameter given shorter than its size, completed as PyOpenGL programs expect.

    PyOpenGL passes a short sequence (glLightfv(GL_LIGHT0, GL_AMBIENT, (0.7, 0.7, 0.7))) to
    the C call as a pointer to its values, and Mesa reads the full size: the missing ones are
    whatever memory follows. glemu takes them from `initial`, the parameter's initial value,
    with one exception made by the callers: a colour's missing alpha is 1, as glColor3 gives
    (so an RGB fog, texture environment or border colour is opaque, not the initial alpha 0).
    An empty vector is still GL_INVALID_VALUE."""
    values = [float(v) for v in values]
    if not values:
        raise Fail(E.GL_INVALID_VALUE)
    return values + [float(v) for v in initial[len(values):]]
