"""glFeedbackBuffer(size, type[, buffer]) (spec 5.3): where feedback goes and what each vertex holds.

PyOpenGL's convention: the call returns the buffer it fills (a new float32 array of
`size` when none is passed). Vertex layouts are spec table 5.2: GL_2D x y; GL_3D x y z;
GL_3D_COLOR x y z rgba; GL_3D_COLOR_TEXTURE x y z rgba strq; GL_4D_COLOR_TEXTURE
x y z w rgba strq, where w is the clip-space w (Mesa 22 measured: a vertex with clip
w = 2 reports w = 2).
"""
import ctypes

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, pixel_space


def _point_feedback(type, size=64, buffer=None):
    new_ctx(16, 16)
    pixel_space()
    fb = glFeedbackBuffer(size, type) if buffer is None else glFeedbackBuffer(size, type, buffer)
    glRenderMode(GL_FEEDBACK)
    glColor4f(0.25, 0.5, 0.75, 1.0)
    glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    glBegin(GL_POINTS)
    glVertex4f(6.0, 10.0, 0.5, 2.0)   # clip (6 / 8 - 2, 10 / 8 - 2, 0.5, 2): window (6, 10)
    glEnd()
    return fb, glRenderMode(GL_RENDER)


EXPECTED = {
    "GL_2D": [GL_POINT_TOKEN, 3.0, 5.0],
    "GL_3D": [GL_POINT_TOKEN, 3.0, 5.0, 0.625],
    "GL_3D_COLOR": [GL_POINT_TOKEN, 3.0, 5.0, 0.625, 0.25, 0.5, 0.75, 1.0],
    "GL_3D_COLOR_TEXTURE": [GL_POINT_TOKEN, 3.0, 5.0, 0.625, 0.25, 0.5, 0.75, 1.0, 0.1, 0.2, 0.3, 0.4],
    "GL_4D_COLOR_TEXTURE": [GL_POINT_TOKEN, 3.0, 5.0, 0.625, 2.0, 0.25, 0.5, 0.75, 1.0, 0.1, 0.2, 0.3, 0.4],
}


@pytest.mark.parametrize("type", list(EXPECTED))
def test_vertex_layout_per_type(type):
    # The vertex (6, 10, 0.5, 2) in pixel space divides by w = 2: window (3, 5), NDC z
    # 0.25 -> depth 0.625; the fourth coordinate of GL_4D_COLOR_TEXTURE is clip w = 2.
    import glemu
    fb, records = _point_feedback(getattr(glemu, type))
    want = np.array(EXPECTED[type], np.float32)
    np.testing.assert_allclose(fb[:len(want)], want, rtol=0, atol=1e-6)
    assert np.all(fb[len(want):] == 0)
    assert len(records) == 1 and records[0][0] == GL_POINT_TOKEN


def test_returns_a_new_float32_array_of_size():
    new_ctx()
    fb = glFeedbackBuffer(37, GL_3D)
    assert isinstance(fb, np.ndarray) and fb.dtype == np.float32 and fb.shape == (37,)
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE) == 37
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE) == GL_3D


def test_fills_a_passed_numpy_array():
    own = np.full(32, -7.0, np.float32)
    fb, _ = _point_feedback(GL_2D, 32, own)
    assert fb is own
    assert list(own[:3]) == [GL_POINT_TOKEN, 3.0, 5.0]
    assert np.all(own[3:] == -7.0)   # beyond the values written the buffer is untouched


def test_fills_a_passed_ctypes_array():
    own = (ctypes.c_float * 16)()
    _point_feedback(GL_3D, 16, own)
    assert list(own)[:4] == [GL_POINT_TOKEN, 3.0, 5.0, 0.625]


def test_negative_size_is_invalid_value():
    new_ctx()
    assert_raises_gl(GL_INVALID_VALUE, glFeedbackBuffer, -1, GL_3D)
    assert error_of(glFeedbackBuffer, -1, GL_3D) == GL_INVALID_VALUE


def test_bad_type_is_invalid_enum():
    new_ctx()
    assert error_of(glFeedbackBuffer, 16, GL_RGBA) == GL_INVALID_ENUM


def test_in_feedback_mode_is_invalid_operation():
    new_ctx()
    fb = glFeedbackBuffer(16, GL_3D)
    glRenderMode(GL_FEEDBACK)
    assert error_of(glFeedbackBuffer, 8, GL_2D) == GL_INVALID_OPERATION
    # The failed call changed nothing: the first buffer and type are still in use.
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE) == 16
    glPassThrough(4.0)
    glRenderMode(GL_RENDER)
    assert list(fb[:2]) == [GL_PASS_THROUGH_TOKEN, 4.0]


def test_between_begin_and_end_is_invalid_operation():
    new_ctx()
    with c_errors():
        glBegin(GL_POINTS)
        glFeedbackBuffer(16, GL_3D)
        glEnd()   # glGetError itself is refused inside glBegin/glEnd
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE) == 0


def test_not_compiled_into_display_lists():
    # Spec 5.4: glFeedbackBuffer is executed immediately, even while a list is compiled.
    new_ctx()
    glNewList(1, GL_COMPILE)
    glFeedbackBuffer(9, GL_2D)
    glEndList()
    assert glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE) == 9
