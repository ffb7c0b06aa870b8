"""glVertexPointer, glNormalPointer, glColorPointer, glTexCoordPointer, glEdgeFlagPointer,
glIndexPointer, glEnableClientState / glDisableClientState and their queries (GL 1.1 2.8,
table 6.6): sizes, types and strides, the spec's errors, PyOpenGL's conventions (the
pointer converted to an array of the GL type, returned by the call and by glGetPointerv;
the typed variants glVertexPointerf etc. taking the size from the array's last dimension).
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, pixel_space, read_rgba

CLIENT_CAPS = ["GL_VERTEX_ARRAY", "GL_NORMAL_ARRAY", "GL_COLOR_ARRAY", "GL_INDEX_ARRAY",
               "GL_TEXTURE_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY"]


@pytest.fixture
def c():
    return new_ctx(16, 16)


def test_initial_state(c):
    # Table 6.6: all disabled; sizes 4 (vertex, colour, texcoord); types GL_FLOAT; strides 0.
    for cap in CLIENT_CAPS:
        assert not glIsEnabled(getattr(glemu, cap))
        assert not glGetBooleanv(getattr(glemu, cap))
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 4
    assert glGetIntegerv(GL_COLOR_ARRAY_SIZE) == 4
    assert glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE) == 4
    for name in ("VERTEX", "NORMAL", "COLOR", "INDEX", "TEXTURE_COORD"):
        assert glGetIntegerv(getattr(glemu, f"GL_{name}_ARRAY_TYPE")) == GL_FLOAT
        assert glGetIntegerv(getattr(glemu, f"GL_{name}_ARRAY_STRIDE")) == 0
    assert glGetIntegerv(GL_EDGE_FLAG_ARRAY_STRIDE) == 0
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) is None


@pytest.mark.parametrize("cap", CLIENT_CAPS)
def test_enable_disable_client_state(c, cap):
    e = getattr(glemu, cap)
    glEnableClientState(e)
    assert glIsEnabled(e) and glGetBooleanv(e)
    glDisableClientState(e)
    assert not glIsEnabled(e)


def test_client_caps_are_not_glEnable_caps(c):
    # glEnableClientState takes only the array names; glEnable's capabilities are not arrays.
    assert_raises_gl(GL_INVALID_ENUM, glEnableClientState, GL_LIGHTING)
    assert_raises_gl(GL_INVALID_ENUM, glDisableClientState, GL_DEPTH_TEST)


def test_pointer_state_is_queryable(c):
    v = np.zeros((4, 3), np.float64)
    glVertexPointer(3, GL_DOUBLE, 32, v)
    glColorPointer(3, GL_UNSIGNED_BYTE, 4, np.zeros((4, 4), np.uint8))
    glTexCoordPointer(2, GL_SHORT, 0, np.zeros((4, 2), np.int16))
    glNormalPointer(GL_BYTE, 3, np.zeros((4, 3), np.int8))
    glEdgeFlagPointer(1, np.ones(4, np.uint8))
    glIndexPointer(GL_INT, 0, np.zeros(4, np.int32))
    assert (glGetIntegerv(GL_VERTEX_ARRAY_SIZE), glGetIntegerv(GL_VERTEX_ARRAY_TYPE),
            glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)) == (3, GL_DOUBLE, 32)
    assert (glGetIntegerv(GL_COLOR_ARRAY_SIZE), glGetIntegerv(GL_COLOR_ARRAY_TYPE),
            glGetIntegerv(GL_COLOR_ARRAY_STRIDE)) == (3, GL_UNSIGNED_BYTE, 4)
    assert (glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE), glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE)) == (2, GL_SHORT)
    assert (glGetIntegerv(GL_NORMAL_ARRAY_TYPE), glGetIntegerv(GL_NORMAL_ARRAY_STRIDE)) == (GL_BYTE, 3)
    assert glGetIntegerv(GL_EDGE_FLAG_ARRAY_STRIDE) == 1
    assert glGetIntegerv(GL_INDEX_ARRAY_TYPE) == GL_INT
    # An array already of the GL type is used in place, as a C pointer would be.
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) is v


def test_pointer_converts_sequences_to_the_gl_type(c):
    got = glVertexPointer(2, GL_FLOAT, 0, [[1, 2], [3, 4]])
    assert got.dtype == np.float32 and got.tolist() == [[1.0, 2.0], [3.0, 4.0]]
    assert glGetPointerv(GL_VERTEX_ARRAY_POINTER) is got
    got = glColorPointer(4, GL_UNSIGNED_BYTE, 0, np.array([[255, 0, 0, 255]], np.float64))
    assert got.dtype == np.uint8


@pytest.mark.parametrize("setter, args", [
    (glVertexPointer, (1, GL_FLOAT, 0)), (glVertexPointer, (5, GL_FLOAT, 0)),
    (glColorPointer, (2, GL_FLOAT, 0)), (glColorPointer, (5, GL_UNSIGNED_BYTE, 0)),
    (glTexCoordPointer, (0, GL_FLOAT, 0)), (glTexCoordPointer, (5, GL_FLOAT, 0)),
    (glVertexPointer, (3, GL_FLOAT, -4)), (glColorPointer, (4, GL_FLOAT, -1)),
    (glTexCoordPointer, (2, GL_FLOAT, -8)),
])
def test_bad_size_or_negative_stride_is_invalid_value(c, setter, args):
    glVertexPointer(2, GL_SHORT, 4, np.zeros(8, np.int16))
    assert error_of(setter, *args, np.zeros(16, np.float32)) == GL_INVALID_VALUE
    # State untouched.
    assert (glGetIntegerv(GL_VERTEX_ARRAY_SIZE), glGetIntegerv(GL_VERTEX_ARRAY_TYPE),
            glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)) == (2, GL_SHORT, 4)


def test_negative_stride_normal_edge_flag(c):
    assert error_of(glNormalPointer, GL_FLOAT, -12, np.zeros(3, np.float32)) == GL_INVALID_VALUE
    assert error_of(glEdgeFlagPointer, -1, np.zeros(3, np.uint8)) == GL_INVALID_VALUE


@pytest.mark.parametrize("setter, args", [
    # Table 2.4: vertex and texture coordinates take short, int, float, double only.
    (glVertexPointer, (3, GL_BYTE, 0)), (glVertexPointer, (3, GL_UNSIGNED_BYTE, 0)),
    (glVertexPointer, (3, GL_UNSIGNED_INT, 0)), (glTexCoordPointer, (2, GL_UNSIGNED_SHORT, 0)),
    (glTexCoordPointer, (2, GL_BYTE, 0)), (glColorPointer, (4, GL_RGBA, 0)),
    (glColorPointer, (4, GL_2_BYTES, 0)),
])
def test_bad_type_is_invalid_enum(c, setter, args):
    assert error_of(setter, *args, np.zeros(16, np.float32)) == GL_INVALID_ENUM
    assert glGetIntegerv(GL_VERTEX_ARRAY_TYPE) == GL_FLOAT


def test_bad_normal_type_is_invalid_enum(c):
    # Normals are signed: byte, short, int, float, double.
    for t in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        assert error_of(glNormalPointer, t, 0, np.zeros(3)) == GL_INVALID_ENUM


@pytest.mark.parametrize("call, args", [
    (glVertexPointer, (2, GL_FLOAT, 0, np.zeros(4, np.float32))),
    (glEnableClientState, (GL_VERTEX_ARRAY,)),
    (glDisableClientState, (GL_VERTEX_ARRAY,)),
])
def test_client_state_calls_inside_begin_are_invalid_operation(c, call, args):
    # Mesa 22: GL_INVALID_OPERATION, state untouched (glGetError is itself an error
    # inside glBegin/glEnd, so the flag is read after glEnd).
    with c_errors():
        glBegin(GL_POINTS)
        call(*args)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert not glIsEnabled(GL_VERTEX_ARRAY)
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 4


def test_errors_in_mesas_order(c):
    # Measured on Mesa 22: a negative stride is reported before a bad type, a bad type
    # before a bad size.
    assert error_of(glVertexPointer, 3, GL_BYTE, -1, np.zeros(4, np.int8)) == GL_INVALID_VALUE
    assert error_of(glVertexPointer, 1, GL_BYTE, 0, np.zeros(4, np.int8)) == GL_INVALID_ENUM


def test_client_state_is_not_compiled_into_lists(c):
    # GL 1.1 5.4: vertex array state calls execute at once even in GL_COMPILE.
    glNewList(1, GL_COMPILE)
    glVertexPointer(2, GL_INT, 0, np.zeros(4, np.int32))
    glEnableClientState(GL_VERTEX_ARRAY)
    glEndList()
    assert glIsEnabled(GL_VERTEX_ARRAY)
    assert glGetIntegerv(GL_VERTEX_ARRAY_TYPE) == GL_INT
    glDisableClientState(GL_VERTEX_ARRAY)
    glCallList(1)
    assert not glIsEnabled(GL_VERTEX_ARRAY)


def test_typed_variants_take_size_from_the_array(c):
    glVertexPointerf(np.zeros((5, 2)))
    assert (glGetIntegerv(GL_VERTEX_ARRAY_SIZE), glGetIntegerv(GL_VERTEX_ARRAY_TYPE)) == (2, GL_FLOAT)
    glVertexPointerd([[0, 0, 0, 1]])
    assert (glGetIntegerv(GL_VERTEX_ARRAY_SIZE), glGetIntegerv(GL_VERTEX_ARRAY_TYPE)) == (4, GL_DOUBLE)
    glColorPointerub(np.zeros((3, 4)))
    assert (glGetIntegerv(GL_COLOR_ARRAY_SIZE), glGetIntegerv(GL_COLOR_ARRAY_TYPE)) == (4, GL_UNSIGNED_BYTE)
    glTexCoordPointers(np.zeros((3, 3)))
    assert (glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE), glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE)) == (3, GL_SHORT)
    glNormalPointerf(np.zeros((3, 3)))
    assert glGetIntegerv(GL_NORMAL_ARRAY_TYPE) == GL_FLOAT
    glEdgeFlagPointerb([1, 0, 1])
    assert glGetIntegerv(GL_EDGE_FLAG_ARRAY_STRIDE) == 0


def test_get_pointerv_bad_name(c):
    assert_raises_gl(GL_INVALID_ENUM, glGetPointerv, GL_VERTEX_ARRAY_SIZE)


def test_stride_in_bytes_selects_elements(c):
    # Two shorts per vertex inside 8-byte records (4 shorts): the others are skipped.
    new_ctx(8, 8)
    pixel_space()
    rec = np.array([[1, 1, 99, 99], [7, 1, 99, 99], [7, 7, 99, 99], [1, 7, 99, 99]], np.int16)
    glVertexPointer(2, GL_SHORT, 8, rec)
    glEnableClientState(GL_VERTEX_ARRAY)
    glColor3f(1, 1, 1)
    glDrawArrays(GL_QUADS, 0, 4)
    lit = read_rgba()[..., 0] == 255
    assert lit[1:7, 1:7].all() and lit.sum() == 36


def test_writes_to_the_array_after_the_call_are_seen(c):
    # The pointer is an address: the data is read when drawn, not when set.
    new_ctx(8, 8)
    pixel_space()
    v = np.zeros((4, 2), np.float32)
    glVertexPointer(2, GL_FLOAT, 0, v)
    glEnableClientState(GL_VERTEX_ARRAY)
    v[:] = [[0, 0], [4, 0], [4, 8], [0, 8]]
    glDrawArrays(GL_QUADS, 0, 4)
    lit = read_rgba()[..., 0] == 255
    assert lit[:, :4].all() and not lit[:, 4:].any()
