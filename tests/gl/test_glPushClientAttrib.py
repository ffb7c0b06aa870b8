"""glPushClientAttrib(mask) / glPopClientAttrib() (GL 1.1 6.1.14): GL_CLIENT_VERTEX_ARRAY_BIT
saves the arrays' enables, sizes, types, strides and pointers; GL_CLIENT_PIXEL_STORE_BIT the
glPixelStore state. The stack holds 16 entries (Mesa 22 measured: 16); beyond, the
GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW errors. Like the other client-state calls they
execute at once while a list is compiled.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx


@pytest.fixture
def c():
    return new_ctx(8, 8)


def array_state():
    return (bool(glIsEnabled(GL_VERTEX_ARRAY)), bool(glIsEnabled(GL_COLOR_ARRAY)),
            int(glGetIntegerv(GL_VERTEX_ARRAY_SIZE)), int(glGetIntegerv(GL_VERTEX_ARRAY_TYPE)),
            int(glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)), int(glGetIntegerv(GL_COLOR_ARRAY_SIZE)),
            id(glGetPointerv(GL_VERTEX_ARRAY_POINTER)))


def test_vertex_array_bit_round_trip(c):
    a = np.zeros((4, 2), np.float32)
    glVertexPointer(2, GL_FLOAT, 0, a)
    glEnableClientState(GL_VERTEX_ARRAY)
    before = array_state()
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glVertexPointer(3, GL_SHORT, 8, np.zeros(12, np.int16))
    glColorPointer(3, GL_FLOAT, 0, np.zeros(9, np.float32))
    glDisableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glInterleavedArrays(GL_T2F_V3F, 0, np.zeros(20, np.float32))
    glPopClientAttrib()
    assert array_state() == before
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) is a
    assert not glIsEnabled(GL_TEXTURE_COORD_ARRAY)


def test_pixel_store_bit_round_trip(c):
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
    glPixelStorei(GL_PACK_ALIGNMENT, 2)
    glEnableClientState(GL_VERTEX_ARRAY)       # not in this group
    glPopClientAttrib()
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 1
    assert glGetIntegerv(GL_PACK_ALIGNMENT) == 4
    assert glIsEnabled(GL_VERTEX_ARRAY)


def test_only_the_named_groups_are_restored(c):
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    glEnableClientState(GL_NORMAL_ARRAY)
    glPopClientAttrib()
    assert glGetIntegerv(GL_PACK_ALIGNMENT) == 1
    assert not glIsEnabled(GL_NORMAL_ARRAY)


def test_all_bits(c):
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    glEnableClientState(GL_NORMAL_ARRAY)
    glPopClientAttrib()
    assert glGetIntegerv(GL_PACK_ALIGNMENT) == 4
    assert not glIsEnabled(GL_NORMAL_ARRAY)


def test_server_attrib_stack_is_separate(c):
    # glPushAttrib(GL_ALL_ATTRIB_BITS) saves no client state.
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glEnableClientState(GL_VERTEX_ARRAY)
    glPopAttrib()
    assert glIsEnabled(GL_VERTEX_ARRAY)
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 0


def test_depth_overflow_underflow(c):
    assert glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH) == 16
    assert_raises_gl(GL_STACK_UNDERFLOW, glPopClientAttrib)
    for k in range(16):
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
        assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == k + 1
    assert error_of(glPushClientAttrib, GL_CLIENT_ALL_ATTRIB_BITS) == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 16
    for _ in range(16):
        glPopClientAttrib()
    assert error_of(glPopClientAttrib) == GL_STACK_UNDERFLOW


def test_executed_at_once_in_lists(c):
    # Mesa 22 (measured): glPopClientAttrib in GL_COMPILE pops immediately.
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
    glNewList(1, GL_COMPILE)
    glPopClientAttrib()
    glEndList()
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 0
    assert error_of(glCallList, 1) == GL_NO_ERROR


def test_inside_begin_is_invalid_operation(c):
    with c_errors():
        glBegin(GL_POINTS)
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 0
