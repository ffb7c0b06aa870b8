"""glStencilOpSeparate (GL 2.0, 4.1.4): sfail / dpfail / dppass per face. glStencilOp sets
both faces; the ops of the fragment's face are the ones applied."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, load_depth, load_stencil, new_ctx, pixel_space, read_stencil
from stencilfaces import front_and_back_quads, halves


def _ops(back):
    p = "GL_STENCIL_BACK_" if back else "GL_STENCIL_"
    return tuple(int(glGetIntegerv(globals()[p + n])) for n in ("FAIL", "PASS_DEPTH_FAIL", "PASS_DEPTH_PASS"))


KEEP3 = (GL_KEEP, GL_KEEP, GL_KEEP)


@pytest.mark.parametrize("face, front, back", [("GL_FRONT", True, False), ("GL_BACK", False, True),
                                               ("GL_FRONT_AND_BACK", True, True)])
def test_each_face_argument_sets_its_faces(face, front, back):
    new_ctx()
    ops = (GL_INVERT, GL_INCR_WRAP, GL_DECR)
    glStencilOpSeparate(globals()[face], *ops)
    assert _ops(False) == (ops if front else KEEP3)
    assert _ops(True) == (ops if back else KEEP3)


def test_glStencilOp_sets_both_faces():
    new_ctx()
    glStencilOpSeparate(GL_BACK, GL_ZERO, GL_ZERO, GL_ZERO)
    glStencilOp(GL_REPLACE, GL_INCR, GL_DECR_WRAP)
    assert _ops(False) == _ops(True) == (GL_REPLACE, GL_INCR, GL_DECR_WRAP)


@pytest.mark.parametrize("args", [(GL_NONE, GL_KEEP, GL_KEEP, GL_KEEP), (GL_BACK, GL_LESS, GL_KEEP, GL_KEEP),
                                  (GL_FRONT, GL_KEEP, 0x1234, GL_KEEP), (GL_BACK, GL_KEEP, GL_KEEP, GL_ALWAYS)])
def test_bad_enums_are_invalid_enum_and_change_nothing(args):
    new_ctx()
    assert error_of(glStencilOpSeparate, *args) == GL_INVALID_ENUM
    assert _ops(False) == _ops(True) == KEEP3


def test_inside_begin_end_is_invalid_operation():
    new_ctx()
    glBegin(GL_QUADS)
    assert_raises_gl(GL_INVALID_OPERATION, glStencilOpSeparate, GL_BACK, GL_KEEP, GL_KEEP, GL_KEEP)
    glEnd()


def test_zfail_counting_in_one_pass():
    """The shadow-volume setup: back faces increment on depth fail, front faces decrement."""
    new_ctx()
    pixel_space()
    load_stencil(np.full((16, 16), 5))
    load_depth(np.where(np.arange(16)[None, :] % 8 < 4, 0.25, 1.0).repeat(16, 0))   # fail | pass columns
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP)
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP)
    front_and_back_quads()                    # at depth 0.5
    s = read_stencil()
    assert (s[:, 0:4] == 4).all() and (s[:, 4:8] == 5).all()       # front: decremented where depth fails
    assert (s[:, 8:12] == 6).all() and (s[:, 12:16] == 5).all()    # back: incremented where depth fails


def test_sfail_per_face():
    new_ctx()
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 9, 0xFF)
    glStencilOpSeparate(GL_FRONT, GL_REPLACE, GL_KEEP, GL_KEEP)
    glStencilOpSeparate(GL_BACK, GL_INVERT, GL_KEEP, GL_KEEP)
    front_and_back_quads()
    assert halves(read_stencil()) == ({9}, {255})
