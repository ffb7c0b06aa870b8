"""EXT_stencil_two_side: glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT) and glActiveStencilFaceEXT.

Rules (the extension, as Mesa implements it, main/stencil.c): glStencilFunc/Op/Mask set the
active face's state; with GL_FRONT active that is the front and the GL 2.0 back state,
with GL_BACK active a separate EXT back state, used by back-facing polygons only while
two-side testing is enabled (otherwise back faces use the GL 2.0 back state). GL_STENCIL_*
queries read the active face, GL_STENCIL_BACK_* the GL 2.0 back state.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, load_stencil, new_ctx, pixel_space, read_stencil
from stencilfaces import front_and_back_quads, halves


def test_defaults_and_extension_string():
    new_ctx()
    assert int(glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT)) == GL_FRONT
    assert not glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT)
    assert b"GL_EXT_stencil_two_side" in glGetString(GL_EXTENSIONS).split()


def test_enable_and_query():
    new_ctx()
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    assert glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT)
    assert int(glGetIntegerv(GL_STENCIL_TEST_TWO_SIDE_EXT)) == 1
    glActiveStencilFaceEXT(GL_BACK)
    assert int(glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT)) == GL_BACK
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    assert not glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT)


@pytest.mark.parametrize("face", [GL_FRONT_AND_BACK, GL_LEFT, 0])
def test_bad_face_is_invalid_enum(face):
    new_ctx()
    assert error_of(glActiveStencilFaceEXT, face) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT)) == GL_FRONT


def test_inside_begin_end_is_invalid_operation():
    new_ctx()
    glBegin(GL_TRIANGLES)
    assert_raises_gl(GL_INVALID_OPERATION, glActiveStencilFaceEXT, GL_BACK)
    glEnd()


def test_unseparated_calls_set_the_active_face():
    new_ctx()
    glActiveStencilFaceEXT(GL_BACK)
    glStencilFunc(GL_LESS, 3, 0x0F)
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT)
    glStencilMask(0x03)
    # The active (EXT back) face reads back; the GL 2.0 back state is untouched.
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_LESS
    assert int(glGetIntegerv(GL_STENCIL_REF)) == 3
    assert int(glGetIntegerv(GL_STENCIL_FAIL)) == GL_INCR
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) == 0x03
    assert int(glGetIntegerv(GL_STENCIL_BACK_FUNC)) == GL_ALWAYS
    assert int(glGetIntegerv(GL_STENCIL_BACK_FAIL)) == GL_KEEP
    assert int(glGetIntegerv(GL_STENCIL_BACK_WRITEMASK)) == 0xFF
    glActiveStencilFaceEXT(GL_FRONT)
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_ALWAYS
    assert int(glGetIntegerv(GL_STENCIL_WRITEMASK)) == 0xFF


def test_separate_calls_do_not_touch_the_ext_back_face():
    new_ctx()
    glStencilFuncSeparate(GL_FRONT_AND_BACK, GL_EQUAL, 2, 0xFF)
    glActiveStencilFaceEXT(GL_BACK)
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_ALWAYS
    assert int(glGetIntegerv(GL_STENCIL_BACK_FUNC)) == GL_EQUAL


def _draw_with_ext_state(two_side):
    new_ctx()
    pixel_space()
    load_stencil(np.full((16, 16), 4))
    glEnable(GL_STENCIL_TEST)
    glActiveStencilFaceEXT(GL_BACK)
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR)
    glActiveStencilFaceEXT(GL_FRONT)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    if two_side:
        glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    front_and_back_quads()
    return halves(read_stencil())


def test_back_faces_use_the_ext_state_only_while_two_side_is_enabled():
    assert _draw_with_ext_state(True) == ({5}, {3})
    assert _draw_with_ext_state(False) == ({5}, {5})


def test_push_and_pop_attrib_save_all_faces():
    new_ctx()
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    glActiveStencilFaceEXT(GL_BACK)
    glStencilFunc(GL_GREATER, 6, 0x3F)
    glStencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 1, 0x01)
    glPushAttrib(GL_STENCIL_BUFFER_BIT)
    glStencilFunc(GL_NEVER, 0, 0)
    glActiveStencilFaceEXT(GL_FRONT)
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    glStencilFunc(GL_NEVER, 0, 0)
    glPopAttrib()
    assert glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT)
    assert int(glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT)) == GL_BACK
    assert (int(glGetIntegerv(GL_STENCIL_FUNC)), int(glGetIntegerv(GL_STENCIL_REF))) == (GL_GREATER, 6)
    assert int(glGetIntegerv(GL_STENCIL_BACK_FUNC)) == GL_NOTEQUAL
    glActiveStencilFaceEXT(GL_FRONT)
    assert int(glGetIntegerv(GL_STENCIL_FUNC)) == GL_ALWAYS


def test_display_list_records_the_calls():
    new_ctx()
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT)
    glActiveStencilFaceEXT(GL_BACK)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT)
    glEndList()
    assert int(glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT)) == GL_FRONT
    glCallList(lst)
    front_and_back_quads()
    assert halves(read_stencil()) == ({0}, {255})
