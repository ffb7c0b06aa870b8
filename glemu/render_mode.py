"""glRenderMode (spec 5.2, 5.3): entering and leaving feedback (glemu/feedback.py) and
selection (glemu/select.py), with PyOpenGL's conventions (glemu/feedback.py's docstring)."""
import numpy as np

from . import enums as E
from . import feedback, select
from ._call import Fail, check_enum, gl_call
from .errors import GLError, raise_errors


@gl_call(kind="read", immediate=True)
def glRenderMode(st, mode):
    check_enum(mode, (E.GL_RENDER, E.GL_FEEDBACK, E.GL_SELECT))
    f = feedback._fb(st)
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
    return feedback.parse_feedback(f.buffer, result, f.type)


def _finish(f):
    """Copy the values into the user's buffer; the value count, or -1 if they overflowed it."""
    values = np.concatenate(f.chunks) if f.chunks else np.zeros(0, np.float32)
    n = min(len(values), f.size)
    f.buffer[:n] = values[:n]
    return len(values) if len(values) <= f.size else -1


__all__ = ["glRenderMode"]
