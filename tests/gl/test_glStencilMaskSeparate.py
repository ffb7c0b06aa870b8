"""glStencilMaskSeparate (GL 2.0, 4.2.2): the stencil write mask per face. glStencilMask
sets both; glClear uses the front mask (as Mesa)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, load_stencil, new_ctx, pixel_space, read_stencil
from stencilfaces import front_and_back_quads, halves


def _masks():
    return int(glGetIntegerv(GL_STENCIL_WRITEMASK)), int(glGetIntegerv(GL_STENCIL_BACK_WRITEMASK))


@pytest.mark.parametrize("face, want", [("GL_FRONT", (0x0F, 0xFF)), ("GL_BACK", (0xFF, 0x0F)),
                                        ("GL_FRONT_AND_BACK", (0x0F, 0x0F))])
def test_each_face_argument_sets_its_faces(face, want):
    new_ctx()
    glStencilMaskSeparate(globals()[face], 0x10F)     # reported within the buffer's 8 bits
    assert _masks() == want


def test_glStencilMask_sets_both_faces():
    new_ctx()
    glStencilMaskSeparate(GL_BACK, 0x01)
    glStencilMask(0x3C)
    assert _masks() == (0x3C, 0x3C)


def test_bad_face_is_invalid_enum_and_changes_nothing():
    new_ctx()
    assert error_of(glStencilMaskSeparate, GL_BACK_LEFT, 0) == GL_INVALID_ENUM
    assert error_of(glStencilMaskSeparate, GL_ZERO, 0) == GL_INVALID_ENUM
    assert _masks() == (0xFF, 0xFF)


def test_inside_begin_end_is_invalid_operation():
    new_ctx()
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glStencilMaskSeparate, GL_FRONT, 0)
    glEnd()


def test_writes_go_through_the_face_mask():
    new_ctx()
    pixel_space()
    load_stencil(np.full((16, 16), 0xA5))
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT)
    glStencilMaskSeparate(GL_FRONT, 0xF0)
    glStencilMaskSeparate(GL_BACK, 0x0F)
    front_and_back_quads()
    assert halves(read_stencil()) == ({0x55}, {0xAA})


def test_clear_uses_the_front_mask():
    new_ctx()
    glClearStencil(0xFF)
    glStencilMaskSeparate(GL_FRONT, 0x03)
    glStencilMaskSeparate(GL_BACK, 0xFF)
    glClear(GL_STENCIL_BUFFER_BIT)
    assert (read_stencil() == 0x03).all()
