"""glArrayElement(i) (GL 1.1 2.8): the glEdgeFlag, glTexCoord, glColor, glNormal and glVertex
calls element i of the enabled arrays stands for, so it draws inside glBegin/glEnd, sets the
current values like those calls, and is compiled into display lists as those calls.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, error_of, new_ctx, pixel_space, read_rgba

V = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
COL = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 128]], np.uint8)


@pytest.fixture
def c():
    ctx = new_ctx(16, 16)
    pixel_space()
    glVertexPointer(2, GL_FLOAT, 0, V)
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, COL)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    return ctx


def test_draws_like_the_calls_it_stands_for(c):
    glBegin(GL_QUADS)
    for k in range(4):
        glColor4ub(*COL[k])
        glVertex2f(*V[k])
    glEnd()
    want = read_rgba()
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)
    glEnd()
    assert (read_rgba() == want).all()
    assert len(np.unique(want.reshape(-1, 4), axis=0)) > 4


def test_sets_the_current_values(c):
    glNormalPointer(GL_SHORT, 0, np.array([[0, 32767, 0]] * 4, np.int16))
    glTexCoordPointer(3, GL_FLOAT, 0, np.array([[0.5, 0.25, 2.0]] * 4, np.float32))
    glEdgeFlagPointer(0, np.array([1, 0, 1, 1], np.uint8))
    for cap in (GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY):
        glEnableClientState(cap)
    glArrayElement(1)       # outside glBegin/glEnd: the vertex has no effect, the rest do
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0, 1, 0, 1])
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), [0, 1, 0], atol=1e-4)   # (2c + 1) / (2^16 - 1)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), [0.5, 0.25, 2.0, 1.0])
    assert not glGetBooleanv(GL_EDGE_FLAG)
    assert (read_rgba() == 0).all()


def test_disabled_arrays_leave_the_current_values(c):
    glDisableClientState(GL_COLOR_ARRAY)
    glColor3f(0, 0, 1)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)
    glEnd()
    assert (read_rgba() == [0, 0, 255, 255]).all()


def test_out_of_range_is_invalid_operation(c):
    # Undefined data in GL (no error in the spec or Mesa); glemu reports GL_INVALID_OPERATION.
    assert error_of(glArrayElement, 4) == GL_INVALID_OPERATION
    assert error_of(glArrayElement, -1) == GL_INVALID_OPERATION
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
    assert error_of(glArrayElement, 99) == GL_NO_ERROR     # nothing is read


def test_compiled_as_the_calls_with_compile_time_data(c):
    glNewList(1, GL_COMPILE)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)
    glEnd()
    glEndList()
    assert (read_rgba() == 0).all()
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [1, 1, 1, 1])   # GL_COMPILE: not executed
    want_last = COL[3] / 255.0
    saved = COL.copy()
    try:
        COL[:] = 0
        glDisableClientState(GL_VERTEX_ARRAY)
        glCallList(1)
    finally:
        COL[:] = saved
    got = read_rgba()
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 4
    # The list's glColor calls leave the last colour current, as glBegin/glEnd lists do.
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), want_last, atol=1e-6)


def test_inside_begin_interleaved_with_plain_calls(c):
    glDisableClientState(GL_COLOR_ARRAY)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glArrayElement(0)
    glVertex2f(16, 0)
    glArrayElement(2)
    glEnd()
    got = read_rgba()
    assert (got[1, 10] == [255, 0, 0, 255]).all()
    with c_errors():
        glBegin(GL_POINTS)
        glArrayElement(0)
        glEnd()
        assert glGetError() == GL_NO_ERROR


def test_compiled_edge_flags(c):
    # The glEdgeFlag calls are compiled too: line mode draws only the flagged edges.
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glDisableClientState(GL_COLOR_ARRAY)
    glEdgeFlagPointer(0, np.array([1, 0, 1, 0], np.uint8))
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)
    glEnd()
    want = read_rgba()
    glClear(GL_COLOR_BUFFER_BIT)
    glNewList(1, GL_COMPILE)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)
    glEnd()
    glEndList()
    glEdgeFlag(GL_TRUE)
    glCallList(1)
    got = read_rgba()
    assert (got == want).all()
    assert 0 < (got[..., 0] > 0).sum() < 4 * 16
