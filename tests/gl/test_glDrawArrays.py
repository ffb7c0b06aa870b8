"""glDrawArrays(mode, first, count) (GL 1.1 2.8): the enabled arrays' elements first ..
first + count - 1 drawn as one primitive of `mode`, attributes of disabled arrays from the
current values; errors; display-list compilation with the arrays dereferenced at compile
time (5.4); feedback mode.

Where a result is compared with glBegin/glEnd, the spec defines glDrawArrays as the
glArrayElement sequence between glBegin and glEnd, so the two must give the same buffers.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, pixel_space, read_rgba

W = H = 16
MODES = ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
# Eight vertices that make a sensible figure in every mode (a convex octagon's order for
# fans and polygons; strips zig-zag through it).
VERTS = np.array([[3, 2], [12, 2.5], [2.5, 7], [13.5, 7.5], [2, 12], [12.5, 12.5], [5, 14.5], [10, 14]], np.float32)
COLORS = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1],
                   [0, 1, 1, 1], [1, 0, 1, 1], [0.5, 0.5, 0.5, 1], [1, 1, 1, 0.5]], np.float32)


@pytest.fixture
def c():
    ctx = new_ctx(W, H)
    pixel_space()
    return ctx


def arrays_on(verts=VERTS, colors=COLORS):
    glVertexPointer(verts.shape[1], GL_FLOAT, 0, verts)
    glEnableClientState(GL_VERTEX_ARRAY)
    if colors is not None:
        glColorPointer(colors.shape[1], GL_FLOAT, 0, colors)
        glEnableClientState(GL_COLOR_ARRAY)


def immediate(mode, verts=VERTS, colors=COLORS):
    glBegin(mode)
    for k, v in enumerate(verts):
        if colors is not None:
            glColor4fv(colors[k])
        glVertex2fv(v)
    glEnd()


def clear():
    glClear(GL_COLOR_BUFFER_BIT)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_same_as_glBegin_sequence(c, mode, shade):
    import glemu
    m = getattr(glemu, mode)
    glShadeModel(getattr(glemu, shade))
    immediate(m)
    want = read_rgba()
    clear()
    arrays_on()
    glDrawArrays(m, 0, len(VERTS))
    got = read_rgba()
    assert (got == want).all()
    assert len(np.unique(want.reshape(-1, 4), axis=0)) > 1


def test_flat_quad_takes_the_provoking_vertex_colour(c):
    # GL_QUADS: the fourth vertex of each quad provokes (table 2.6 of GL 1.5).
    v = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
    col = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [10, 20, 30, 255]], np.uint8)
    glShadeModel(GL_FLAT)
    glVertexPointer(2, GL_FLOAT, 0, v)
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glDrawArrays(GL_QUADS, 0, 4)
    assert (read_rgba() == [10, 20, 30, 255]).all()


def test_first_selects_the_elements(c):
    v = np.array([[99, 99], [99, 99], [0, 0], [8, 0], [8, 16], [0, 16]], np.float32)
    arrays_on(v, None)
    glColor3f(1, 1, 1)
    glDrawArrays(GL_QUADS, 2, 4)
    lit = read_rgba()[..., 0] == 255
    assert lit[:, :8].all() and not lit[:, 8:].any()


def test_disabled_arrays_use_the_current_values(c):
    arrays_on(np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32), None)
    glColor4f(0.0, 1.0, 0.0, 1.0)
    glDrawArrays(GL_QUADS, 0, 4)
    assert (read_rgba() == [0, 255, 0, 255]).all()


def test_current_values_are_left_unchanged(c):
    # The spec leaves them indeterminate; Mesa 22 (measured) and glemu leave them as they were.
    arrays_on()
    glColor4f(0.25, 0.5, 0.75, 1.0)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 1.0])


@pytest.mark.parametrize("type, data, want", [
    ("GL_UNSIGNED_BYTE", [[128, 0, 255]], [128, 0, 255]),
    ("GL_UNSIGNED_SHORT", [[65535, 0, 32896]], [255, 0, 128]),
    ("GL_UNSIGNED_INT", [[0xFFFFFFFF, 0, 0]], [255, 0, 0]),
    ("GL_SHORT", [[32767, -32768, 16384]], [255, 0, 128]),     # signed: (2c + 1) / (2^16 - 1), clamped
    ("GL_DOUBLE", [[0.5, 1.0, 0.0]], [128, 255, 0]),
])
def test_colour_types_are_normalised(c, type, data, want):
    import glemu
    t = getattr(glemu, type)
    v = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
    glShadeModel(GL_FLAT)
    glVertexPointer(2, GL_FLOAT, 0, v)
    glColorPointer(3, t, 0, np.repeat(np.array(data), 4, axis=0))
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glDrawArrays(GL_QUADS, 0, 4)
    got = read_rgba()
    assert np.abs(got[..., :3] - want).max() <= 1
    assert (got[..., 3] == 255).all()    # three components: alpha 1


@pytest.mark.parametrize("type, dtype", [("GL_SHORT", np.int16), ("GL_INT", np.int32), ("GL_DOUBLE", np.float64)])
def test_vertex_types(c, type, dtype):
    import glemu
    v = np.array([[0, 0, 0, 1], [8, 0, 0, 1], [8, 8, 0, 1], [0, 8, 0, 1]], dtype)
    glVertexPointer(4, getattr(glemu, type), 0, v)
    glEnableClientState(GL_VERTEX_ARRAY)
    glDrawArrays(GL_QUADS, 0, 4)
    lit = read_rgba()[..., 0] == 255
    assert lit[:8, :8].all() and lit.sum() == 64


def test_nothing_drawn_without_the_vertex_array(c):
    glColorPointer(4, GL_FLOAT, 0, COLORS)
    glEnableClientState(GL_COLOR_ARRAY)
    glDrawArrays(GL_POLYGON, 0, 8)
    glDrawArrays(GL_POLYGON, 0, 0)
    assert (read_rgba() == 0).all()
    assert glGetError() == GL_NO_ERROR


def test_errors(c):
    arrays_on()
    assert error_of(glDrawArrays, GL_TRIANGLES, 0, -1) == GL_INVALID_VALUE
    assert error_of(glDrawArrays, GL_RGBA, 0, 3) == GL_INVALID_ENUM
    # Mesa's order: a negative count is reported before a bad mode.
    assert error_of(glDrawArrays, GL_RGBA, 0, -1) == GL_INVALID_VALUE
    # Reading outside the arrays is undefined in GL; glemu reports GL_INVALID_OPERATION.
    assert error_of(glDrawArrays, GL_TRIANGLES, 6, 3) == GL_INVALID_OPERATION
    assert error_of(glDrawArrays, GL_TRIANGLES, -1, 3) == GL_INVALID_OPERATION
    assert (read_rgba() == 0).all()


def test_inside_begin_is_invalid_operation(c):
    arrays_on()
    with c_errors():
        glBegin(GL_TRIANGLES)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert (read_rgba() == 0).all()


def test_edge_flags_in_line_mode(c):
    # GL_POLYGON in line mode: an edge is drawn when the flag of its first vertex is TRUE.
    v = np.array([[2, 2], [13, 2], [13, 13], [2, 13]], np.float32)
    flags = np.array([1, 0, 1, 0], np.uint8)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glBegin(GL_POLYGON)
    for k in range(4):
        glEdgeFlag(bool(flags[k]))
        glVertex2fv(v[k])
    glEnd()
    want = read_rgba()
    clear()
    glEdgeFlag(GL_TRUE)
    arrays_on(v, None)
    glEdgeFlagPointer(0, flags)
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glDrawArrays(GL_POLYGON, 0, 4)
    got = read_rgba()
    assert (got == want).all()
    assert 0 < (got[..., 0] > 0).sum() < 2 * 12 + 4     # two edges of four


def test_current_edge_flag_applies_without_the_edge_flag_array(c):
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    arrays_on(np.array([[2, 2], [13, 2], [13, 13], [2, 13]], np.float32), None)
    glEdgeFlag(GL_FALSE)
    glDrawArrays(GL_QUADS, 0, 4)
    assert (read_rgba() == 0).all()


def test_feedback(c):
    buf = glFeedbackBuffer(64, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    v = np.array([[3, 5, 0], [6, 7, 0.5]], np.float32)
    glVertexPointer(3, GL_FLOAT, 0, v)
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, np.array([[255, 0, 0], [0, 255, 0]], np.uint8))
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glDrawArrays(GL_POINTS, 0, 2)
    n = glRenderMode(GL_RENDER)
    want = [GL_POINT_TOKEN, 3, 5, 0.5, 1, 0, 0, 1, GL_POINT_TOKEN, 6, 7, 0.75, 0, 1, 0, 1]
    np.testing.assert_allclose(np.asarray(buf)[:16], want, atol=1e-6)
    assert len(n) == 2


def test_lighting_with_a_normal_array(c):
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.2, 1.0, 0.0))
    v = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
    n = np.array([[0, 0, 1], [0.6, 0, 0.8], [0, 0.6, 0.8], [-0.6, 0, 0.8]], np.float32)
    glBegin(GL_QUADS)
    for k in range(4):
        glNormal3fv(n[k])
        glVertex2fv(v[k])
    glEnd()
    want = read_rgba()
    clear()
    glNormal3f(0, 0, 1)
    arrays_on(v, None)
    glNormalPointer(GL_FLOAT, 0, n)
    glEnableClientState(GL_NORMAL_ARRAY)
    glDrawArrays(GL_QUADS, 0, 4)
    got = read_rgba()
    assert (got == want).all()
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 4


def test_texture_coordinate_array(c):
    tex = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]], [[0, 0, 255, 255], [255, 255, 0, 255]]], np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    v = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
    t = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    arrays_on(v, None)
    glTexCoordPointer(2, GL_FLOAT, 0, t)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glDrawArrays(GL_QUADS, 0, 4)
    got = read_rgba()
    assert (got[2, 2] == [255, 0, 0, 255]).all() and (got[2, 13] == [0, 255, 0, 255]).all()
    assert (got[13, 2] == [0, 0, 255, 255]).all() and (got[13, 13] == [255, 255, 0, 255]).all()


# --- display lists ---------------------------------------------------------------------------
def test_compiled_with_the_data_of_compile_time(c):
    v = np.array([[0, 0], [8, 0], [8, 16], [0, 16]], np.float32)
    arrays_on(v, None)
    glNewList(1, GL_COMPILE)
    glDrawArrays(GL_QUADS, 0, 4)
    glEndList()
    assert (read_rgba() == 0).all()          # GL_COMPILE: not drawn yet
    v[:, 0] += 8                              # later changes to the array...
    glDisableClientState(GL_VERTEX_ARRAY)     # ...and to the client state do not matter
    glCallList(1)
    lit = read_rgba()[..., 0] == 255
    assert lit[:, :8].all() and not lit[:, 8:].any()


def test_compiled_disabled_attributes_come_from_replay_time(c):
    arrays_on(np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32), None)
    glNewList(1, GL_COMPILE)
    glColor3f(1, 0, 0)
    glDrawArrays(GL_QUADS, 0, 4)
    glEndList()
    glCallList(1)
    assert (read_rgba() == [255, 0, 0, 255]).all()
    glNewList(2, GL_COMPILE)
    glDrawArrays(GL_QUADS, 0, 4)
    glEndList()
    glColor3f(0, 0, 1)
    glCallList(2)
    assert (read_rgba() == [0, 0, 255, 255]).all()


def test_compile_and_execute_draws_now(c):
    arrays_on(np.array([[0, 0], [8, 0], [8, 16], [0, 16]], np.float32), None)
    glNewList(1, GL_COMPILE_AND_EXECUTE)
    glDrawArrays(GL_QUADS, 0, 4)
    glEndList()
    assert (read_rgba()[:, :8] == 255).all()
    clear()
    glCallList(1)
    assert (read_rgba()[:, :8] == 255).all()


def test_compiled_errors_are_raised_at_replay(c):
    # Mesa 22 (measured): a bad mode is not reported by glNewList's compilation but when
    # the list runs.
    arrays_on()
    glNewList(1, GL_COMPILE)
    glDrawArrays(GL_RGBA, 0, 3)
    glEndList()
    assert glGetError() == GL_NO_ERROR
    assert error_of(glCallList, 1) == GL_INVALID_ENUM


def test_compiled_draw_inside_callers_begin_is_invalid_operation(c):
    arrays_on()
    glNewList(1, GL_COMPILE)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glEndList()
    with c_errors():
        glBegin(GL_TRIANGLES)
        glCallList(1)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert (read_rgba() == 0).all()


def test_many_draws_merge_into_one_batch(c):
    # Speed: consecutive draws of one kind under unchanged state wait in one pending batch.
    arrays_on()
    st = __import__("glemu").context.current().state
    for _ in range(5):
        glDrawArrays(GL_TRIANGLES, 0, 6)
    assert len(st._pending) == 5 and st._pending_kind == "triangles"
    assert isinstance(st._pending[0][0], np.ndarray)
    assert_raises_gl(GL_INVALID_VALUE, glDrawArrays, GL_TRIANGLES, 0, -3)
