"""glDrawElements(mode, count, type, indices) (GL 1.1 2.8): the elements named by count
indices drawn as one primitive; GL_UNSIGNED_BYTE/SHORT/INT indices given as numpy arrays,
sequences or bytes (PyOpenGL's conventions), and PyOpenGL's glDrawElementsub/us/ui(mode,
indices); errors; display-list compilation.

Results are compared with the glBegin/glEnd sequence the spec defines the call as.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, error_of, new_ctx, pixel_space, read_rgba

W = H = 16
# A 3x3 grid of vertices, each with its own colour.
GRID = np.array([[x, y] for y in (1, 8, 15) for x in (1, 8, 15)], np.float32)
GRID_COLORS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1],
                        [0.5, 0.5, 0.5], [1, 1, 1], [0.2, 0.6, 0.9]], np.float32)
# Four quads over the grid, sharing vertices.
QUADS = np.array([0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7], np.uint32)


@pytest.fixture
def c():
    ctx = new_ctx(W, H)
    pixel_space()
    glVertexPointer(2, GL_FLOAT, 0, GRID)
    glColorPointer(3, GL_FLOAT, 0, GRID_COLORS)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    return ctx


def immediate(mode, indices):
    glBegin(mode)
    for i in indices:
        glColor3fv(GRID_COLORS[i])
        glVertex2fv(GRID[i])
    glEnd()
    out = read_rgba()
    glClear(GL_COLOR_BUFFER_BIT)
    return out


@pytest.mark.parametrize("type, dtype", [("GL_UNSIGNED_BYTE", np.uint8), ("GL_UNSIGNED_SHORT", np.uint16),
                                         ("GL_UNSIGNED_INT", np.uint32)])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_shared_vertices_as_glBegin_sequence(c, type, dtype, shade):
    import glemu
    glShadeModel(getattr(glemu, shade))
    want = immediate(GL_QUADS, QUADS)
    glDrawElements(GL_QUADS, len(QUADS), getattr(glemu, type), QUADS.astype(dtype))
    got = read_rgba()
    assert (got == want).all()
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 4


@pytest.mark.parametrize("mode", ["GL_TRIANGLE_STRIP", "GL_LINE_LOOP", "GL_POINTS", "GL_POLYGON", "GL_TRIANGLE_FAN"])
def test_modes_with_repeated_and_sparse_indices(c, mode):
    import glemu
    m = getattr(glemu, mode)
    idx = [0, 8, 2, 2, 6, 4] if m != GL_POLYGON else [0, 2, 8, 6]
    glShadeModel(GL_FLAT)
    want = immediate(m, idx)
    glDrawElements(m, len(idx), GL_UNSIGNED_SHORT, idx)
    assert (read_rgba() == want).all()


def test_count_takes_a_prefix(c):
    want = immediate(GL_QUADS, QUADS[:4])
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, QUADS)
    assert (read_rgba() == want).all()


def test_typed_variants(c):
    want = immediate(GL_QUADS, QUADS)
    for draw in (glDrawElementsub, glDrawElementsus, glDrawElementsui):
        draw(GL_QUADS, QUADS)
        assert (read_rgba() == want).all()
        glClear(GL_COLOR_BUFFER_BIT)


def test_bytes_indices(c):
    want = immediate(GL_QUADS, QUADS)
    glDrawElements(GL_QUADS, len(QUADS), GL_UNSIGNED_BYTE, bytes(QUADS.astype(np.uint8)))
    assert (read_rgba() == want).all()


def test_errors(c):
    assert error_of(glDrawElements, GL_QUADS, -1, GL_UNSIGNED_INT, QUADS) == GL_INVALID_VALUE
    assert error_of(glDrawElements, GL_RGBA, 4, GL_UNSIGNED_INT, QUADS) == GL_INVALID_ENUM
    # Index types are unsigned only; Mesa reports a negative count before a bad type.
    assert error_of(glDrawElements, GL_QUADS, 4, GL_INT, QUADS) == GL_INVALID_ENUM
    assert error_of(glDrawElements, GL_QUADS, 4, GL_UNSIGNED_BYTE - 1, QUADS) == GL_INVALID_ENUM
    assert error_of(glDrawElements, GL_QUADS, -1, GL_INT, QUADS) == GL_INVALID_VALUE
    # Reading outside the arrays or the indices is undefined in GL; glemu reports
    # GL_INVALID_OPERATION and draws nothing.
    assert error_of(glDrawElements, GL_TRIANGLES, 3, GL_UNSIGNED_INT, [0, 1, 9]) == GL_INVALID_OPERATION
    assert error_of(glDrawElements, GL_TRIANGLES, 6, GL_UNSIGNED_INT, [0, 1, 2]) == GL_INVALID_OPERATION
    assert (read_rgba() == 0).all()
    glDrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_INT, [])
    assert glGetError() == GL_NO_ERROR


def test_inside_begin_is_invalid_operation(c):
    with c_errors():
        glBegin(GL_TRIANGLES)
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, [0, 1, 4])
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert (read_rgba() == 0).all()


def test_nothing_drawn_without_the_vertex_array(c):
    glDisableClientState(GL_VERTEX_ARRAY)
    glDrawElements(GL_QUADS, len(QUADS), GL_UNSIGNED_INT, QUADS)
    assert (read_rgba() == 0).all()


def test_edge_flags_follow_the_indices(c):
    # Line mode: each quad edge is drawn when the flag of the element starting it is TRUE.
    flags = np.array([1, 0, 1, 0, 1, 0, 1, 0, 1], np.uint8)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glBegin(GL_QUADS)
    for i in QUADS:
        glEdgeFlag(bool(flags[i]))
        glColor3fv(GRID_COLORS[i])
        glVertex2fv(GRID[i])
    glEnd()
    want = read_rgba()
    glClear(GL_COLOR_BUFFER_BIT)
    glEdgeFlag(GL_TRUE)
    glEdgeFlagPointer(0, flags)
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glDrawElements(GL_QUADS, len(QUADS), GL_UNSIGNED_INT, QUADS)
    assert (read_rgba() == want).all()


def test_compiled_with_the_data_of_compile_time(c):
    want = immediate(GL_QUADS, QUADS)
    idx = QUADS.copy()
    glNewList(1, GL_COMPILE)
    glDrawElements(GL_QUADS, len(idx), GL_UNSIGNED_INT, idx)
    glEndList()
    assert (read_rgba() == 0).all()
    idx[:] = 0
    GRID_COLORS_SAVED = GRID_COLORS.copy()
    try:
        GRID_COLORS[:] = 0         # the array the colour pointer points at
        glCallList(1)
    finally:
        GRID_COLORS[:] = GRID_COLORS_SAVED
    assert (read_rgba() == want).all()
