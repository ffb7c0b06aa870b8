"""glStencilFuncSeparate (GL 2.0, 4.1.4): the test function, reference and value mask of
the front face, the back face or both; polygons pick theirs by facing, points, lines and
pixel rectangles use the front state. glStencilFunc sets both faces (GL 2.0)."""
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, load_stencil, new_ctx, pixel_space, read_stencil
from stencilfaces import front_and_back_quads, halves

import numpy as np


def _state(back):
    p = "GL_STENCIL_BACK_" if back else "GL_STENCIL_"
    return tuple(int(glGetIntegerv(globals()[p + n])) for n in ("FUNC", "REF", "VALUE_MASK"))


def test_defaults_of_the_back_face():
    new_ctx()
    assert _state(True) == (GL_ALWAYS, 0, 0x7FFFFFFF) == _state(False)


@pytest.mark.parametrize("face, front, back", [("GL_FRONT", True, False), ("GL_BACK", False, True),
                                               ("GL_FRONT_AND_BACK", True, True)])
def test_each_face_argument_sets_its_faces(face, front, back):
    new_ctx()
    glStencilFuncSeparate(globals()[face], GL_GEQUAL, 5, 0x0F)
    default = (GL_ALWAYS, 0, 0x7FFFFFFF)
    assert _state(False) == ((GL_GEQUAL, 5, 0x0F) if front else default)
    assert _state(True) == ((GL_GEQUAL, 5, 0x0F) if back else default)


def test_glStencilFunc_sets_both_faces():
    new_ctx()
    glStencilFuncSeparate(GL_BACK, GL_NEVER, 1, 1)
    glStencilFunc(GL_LESS, 7, 0xF0)
    assert _state(False) == _state(True) == (GL_LESS, 7, 0xF0)


def test_back_reference_reported_clamped():
    new_ctx()
    glStencilFuncSeparate(GL_BACK, GL_ALWAYS, 1000, 0xFF)
    assert int(glGetIntegerv(GL_STENCIL_BACK_REF)) == 255
    glStencilFuncSeparate(GL_BACK, GL_ALWAYS, -4, 0xFF)
    assert int(glGetIntegerv(GL_STENCIL_BACK_REF)) == 0


@pytest.mark.parametrize("args", [(GL_LEFT, GL_LESS, 0, 1), (GL_FRONT_LEFT, GL_LESS, 0, 1),
                                  (GL_BACK, GL_KEEP, 0, 1), (GL_FRONT_AND_BACK, 0x1234, 0, 1)])
def test_bad_enums_are_invalid_enum_and_change_nothing(args):
    new_ctx()
    assert error_of(glStencilFuncSeparate, *args) == GL_INVALID_ENUM
    assert _state(False) == _state(True) == (GL_ALWAYS, 0, 0x7FFFFFFF)


def test_inside_begin_end_is_invalid_operation():
    new_ctx()
    glBegin(GL_TRIANGLES)
    assert_raises_gl(GL_INVALID_OPERATION, glStencilFuncSeparate, GL_BACK, GL_LESS, 0, 1)
    glEnd()


def test_polygons_test_with_their_face_state():
    new_ctx()
    pixel_space()
    load_stencil(np.full((16, 16), 4))
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glStencilFuncSeparate(GL_FRONT, GL_LESS, 3, 0xFF)     # 3 < 4 passes
    glStencilFuncSeparate(GL_BACK, GL_GREATER, 3, 0xFF)   # 3 > 4 fails
    front_and_back_quads()
    assert halves(read_stencil()) == ({5}, {4})
    # glFrontFace swaps which quad is front-facing, and so which state each one uses.
    glFrontFace(GL_CW)
    front_and_back_quads()
    assert halves(read_stencil()) == ({5}, {5})


def test_points_and_lines_use_the_front_state():
    new_ctx()
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilFuncSeparate(GL_FRONT, GL_ALWAYS, 0, 0xFF)
    glStencilFuncSeparate(GL_BACK, GL_NEVER, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glBegin(GL_POINTS)
    glVertex2f(2.5, 2.5)
    glEnd()
    glBegin(GL_LINES)
    glVertex2f(0.0, 8.5)
    glVertex2f(16.0, 8.5)
    glEnd()
    s = read_stencil()
    assert s[2, 2] == 1 and (s[8] == 1).all()
