"""glLogicOp (GL 1.1 4.1.7). With GL_COLOR_LOGIC_OP enabled the op combines the fragment's
and the framebuffer's 8-bit colours bit by bit in place of blending; GL_INDEX_LOGIC_OP
(GL 1.0's GL_LOGIC_OP) applies to colour-index buffers only, which glemu does not have,
so in RGBA its enable is recorded and does nothing (as Mesa)."""
from core import codes as C
from core import state as S

from . import enums as E
from ._call import Fail, gl_call

# GL's op enums are numbered as their truth tables, which is core's code (core/codes.py).
LOGIC_OPS = {e: e - E.GL_CLEAR for e in range(E.GL_CLEAR, E.GL_SET + 1)}
DEFAULT_LOGIC_OP = E.GL_COPY


@gl_call()
def glLogicOp(st, opcode):
    if opcode not in LOGIC_OPS:
        raise Fail(E.GL_INVALID_ENUM)
    st.logic_op = int(opcode)


def apply_pipeline_state(st, ps):
    op = getattr(st, "logic_op", DEFAULT_LOGIC_OP)
    on = st.enabled[E.GL_COLOR_LOGIC_OP]
    ps.i[S.I_LOGIC_OP] = LOGIC_OPS[op] if on else C.LOGIC_OFF


GETTERS = {E.GL_LOGIC_OP_MODE: ("i", lambda st: (getattr(st, "logic_op", DEFAULT_LOGIC_OP),))}
# Registered with glGetIntegerv and friends (glemu/queries.py keeps the table).

__all__ = ["glLogicOp"]
