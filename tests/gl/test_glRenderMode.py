"""glRenderMode(GL_RENDER | GL_FEEDBACK) and glPassThrough (spec 5.3).

Return value, PyOpenGL's convention (OpenGL/GL/pointers.py): leaving GL_FEEDBACK gives
the buffer parsed into records (OpenGL.GL.feedback.parseFeedback's shapes) and raises
GLError(GL_STACK_OVERFLOW) when the values did not fit; the buffer returned by
glFeedbackBuffer holds the raw values. With C semantics (set_raise_errors(False)) the
call returns what C's does: the number of values, or -1 on overflow. Entering a mode
from GL_RENDER returns 0.

In feedback mode nothing is rasterized; primitives come back clipped to the view volume,
culled, in window coordinates, in the order they were drawn.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, error_of, new_ctx, pixel_space, read_rgba

W = H = 16


def feedback(draw, type=GL_3D, size=256):
    """The raw value stream of draw() in C semantics (count-returning glRenderMode)."""
    fb = glFeedbackBuffer(size, type)
    assert glRenderMode(GL_FEEDBACK) == 0
    assert glGetIntegerv(GL_RENDER_MODE) == GL_FEEDBACK
    draw()
    with c_errors():
        n = glRenderMode(GL_RENDER)
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER
    return n, fb


def tri(mode, *vs):
    def draw():
        glBegin(mode)
        for v in vs:
            glVertex3f(*v)
        glEnd()
    return draw


@pytest.fixture
def px():
    new_ctx(W, H)
    pixel_space()


def test_initial_mode_is_render(px):
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER
    assert glRenderMode(GL_RENDER) == 0


def test_feedback_without_buffer_is_invalid_operation(px):
    assert error_of(glRenderMode, GL_FEEDBACK) == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER


def test_bad_mode_is_invalid_enum(px):
    assert error_of(glRenderMode, GL_POINTS) == GL_INVALID_ENUM


def test_between_begin_and_end_is_invalid_operation(px):
    glFeedbackBuffer(16, GL_3D)
    with c_errors():
        glBegin(GL_TRIANGLES)
        glRenderMode(GL_FEEDBACK)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER


def test_nothing_is_rasterized(px):
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    n, fb = feedback(tri(GL_TRIANGLES, (0, 0, 0), (16, 0, 0), (0, 16, 0)))
    assert n == 11
    assert not read_rgba().any()
    # Back in GL_RENDER the same triangle draws.
    tri(GL_TRIANGLES, (0, 0, 0), (16, 0, 0), (0, 16, 0))()
    assert read_rgba().any()


def test_triangle_tokens_and_window_coordinates(px):
    n, fb = feedback(tri(GL_TRIANGLES, (1, 2, 0.5), (9, 2, 0.5), (1, 12, -1)))
    assert n == 11
    assert list(fb[:11]) == [GL_POLYGON_TOKEN, 3, 1, 2, 0.75, 9, 2, 0.75, 1, 12, 0.0]


def test_clipped_triangle_is_the_fan_of_its_clipped_polygon(px):
    # x = 24 lies outside the 16-pixel view volume: the triangle is cut at x = 16 into the
    # quadrilateral v0..v3 = (0 0) (16 0) (16 8/3) (0 8), which comes out as Mesa's draw
    # module emits it: the triangles (v1 v2 v0) (v2 v3 v0), one POLYGON_TOKEN each.
    n, fb = feedback(tri(GL_TRIANGLES, (0, 0, 0), (24, 0, 0), (0, 8, 0)))
    assert n == 2 * (2 + 3 * 3)
    assert list(fb[[0, 1, 11, 12]]) == [GL_POLYGON_TOKEN, 3, GL_POLYGON_TOKEN, 3]
    xy = np.concatenate([fb[2:11], fb[13:22]]).reshape(6, 3)[:, :2]
    np.testing.assert_allclose(xy, [[16, 0], [16, 8 / 3], [0, 0], [16, 8 / 3], [0, 8], [0, 0]], atol=1e-5)


def test_culled_triangles_are_left_out(px):
    glEnable(GL_CULL_FACE)
    ccw = [(0, 0, 0), (8, 0, 0), (0, 8, 0)]
    cw = [ccw[0], ccw[2], ccw[1]]
    n, fb = feedback(tri(GL_TRIANGLES, *cw, *ccw))
    assert n == 11 and list(fb[2:11]) == [0, 0, 0.5, 8, 0, 0.5, 0, 8, 0.5]
    glCullFace(GL_FRONT)
    n, fb = feedback(tri(GL_TRIANGLES, *cw, *ccw))
    assert n == 11 and list(fb[2:11]) == [0, 0, 0.5, 0, 8, 0.5, 8, 0, 0.5]


def test_points_outside_are_discarded(px):
    n, fb = feedback(tri(GL_POINTS, (3, 4, 0), (20, 4, 0), (5, 6, 0)), GL_2D)
    assert n == 6 and list(fb[:6]) == [GL_POINT_TOKEN, 3, 4, GL_POINT_TOKEN, 5, 6]


def test_lines_are_line_tokens(px):
    # The spec ties GL_LINE_RESET_TOKEN to stipple resets (each GL_LINES segment, the start
    # of a strip or loop, 3.4.2 and 5.3); Mesa writes GL_LINE_TOKEN for all of them (its
    # feedback only sees the resets of polygons drawn as lines), and glemu follows Mesa.
    def draw():
        tri(GL_LINE_STRIP, (1, 1, 0), (5, 1, 0), (5, 5, 0))()
        tri(GL_LINES, (1, 1, 0), (5, 1, 0), (5, 5, 0), (1, 5, 0))()
        tri(GL_LINE_LOOP, (1, 1, 0), (5, 1, 0), (5, 5, 0))()
    n, fb = feedback(draw, GL_2D)
    assert n == 7 * 5
    assert list(fb[0:n:5]) == [GL_LINE_TOKEN] * 7
    assert list(fb[30:35]) == [GL_LINE_TOKEN, 5, 5, 1, 1]   # the loop's closing segment


def test_reset_of_a_polygon_drawn_as_lines_carries_to_the_next_line(px):
    # A polygon in line mode resets the stipple: its first line is GL_LINE_RESET_TOKEN.
    # One whose lines are all clipped away leaves the reset to the next line reported.
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)

    def draw():
        glBegin(GL_TRIANGLES)
        glEdgeFlag(GL_FALSE)
        for v in ((1, 1, 0), (5, 1, 0), (5, 5, 0)):
            glVertex3f(*v)
        glEnd()
        glEdgeFlag(GL_TRUE)
        tri(GL_LINES, (1, 1, 0), (5, 1, 0), (5, 5, 0), (1, 5, 0))()
    n, fb = feedback(draw, GL_2D)
    assert list(fb[0:n:5]) == [GL_LINE_RESET_TOKEN, GL_LINE_TOKEN]


def test_clipped_line_keeps_its_inside_part(px):
    n, fb = feedback(tri(GL_LINES, (4, 4, 0), (24, 4, 0)), GL_2D)
    assert n == 5 and list(fb[:5]) == [GL_LINE_TOKEN, 4, 4, 16, 4]


def test_flat_shading_reports_provoking_colour(px):
    # Flat shading happens before clipping (spec 2.14.7), so every vertex reports the
    # provoking (last) vertex's colour. Mesa 22 reports each vertex's own colour.
    glShadeModel(GL_FLAT)

    def draw():
        glBegin(GL_TRIANGLES)
        for c, v in (((1, 0, 0), (0, 0)), ((0, 1, 0), (8, 0)), ((0, 0, 1), (0, 8))):
            glColor3f(*c)
            glVertex2f(*v)
        glEnd()
    n, fb = feedback(draw, GL_3D_COLOR)
    assert n == 2 + 3 * 7
    cols = fb[2:23].reshape(3, 7)[:, 3:]
    assert np.all(cols == [0, 0, 1, 1])


def test_lit_colours(px):
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.5, 0.25, 0.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.0, 0.0, 0.0, 1.0))
    n, fb = feedback(tri(GL_POINTS, (3, 3, 0)), GL_3D_COLOR)
    np.testing.assert_allclose(fb[4:8], [0.5, 0.25, 0.0, 1.0], atol=1e-6)


def test_pass_through_keeps_drawing_order(px):
    def draw():
        glPassThrough(1.0)
        tri(GL_POINTS, (3, 4, 0))()
        glPassThrough(2.5)
    n, fb = feedback(draw, GL_2D)
    assert list(fb[:n]) == [GL_PASS_THROUGH_TOKEN, 1.0, GL_POINT_TOKEN, 3, 4, GL_PASS_THROUGH_TOKEN, 2.5]


def test_pass_through_ignored_in_render_mode(px):
    glPassThrough(1.0)
    n, fb = feedback(lambda: None)
    assert n == 0


def test_display_list_in_feedback_mode(px):
    glNewList(1, GL_COMPILE)
    tri(GL_POINTS, (3, 4, 0))()
    glPassThrough(9.0)
    glEndList()
    n, fb = feedback(lambda: glCallList(1), GL_2D)
    assert list(fb[:n]) == [GL_POINT_TOKEN, 3, 4, GL_PASS_THROUGH_TOKEN, 9.0]


def test_overflow_returns_minus_one_and_fills_the_buffer(px):
    draw = tri(GL_POINTS, (1, 1, 0), (2, 2, 0), (3, 3, 0))
    n, fb = feedback(draw, GL_2D, size=7)
    assert n == -1
    assert list(fb) == [GL_POINT_TOKEN, 1, 1, GL_POINT_TOKEN, 2, 2, GL_POINT_TOKEN]
    n, fb = feedback(draw, GL_2D, size=9)   # exactly full is not an overflow
    assert n == 9


def test_overflow_raises_stack_overflow_in_pyopengl_mode(px):
    glFeedbackBuffer(4, GL_2D)
    glRenderMode(GL_FEEDBACK)
    tri(GL_POINTS, (1, 1, 0), (2, 2, 0))()
    with pytest.raises(glemu.GLError) as info:
        glRenderMode(GL_RENDER)
    assert info.value.err == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER


def test_records_as_pyopengl_parses_them(px):
    fb = glFeedbackBuffer(256, GL_3D_COLOR_TEXTURE)
    glRenderMode(GL_FEEDBACK)
    glColor4f(0.5, 0.25, 1.0, 1.0)
    glTexCoord2f(0.5, 0.75)
    tri(GL_POINTS, (1, 2, 0))()
    tri(GL_LINES, (1, 2, 0), (3, 4, 0))()
    tri(GL_TRIANGLES, (0, 0, 0), (4, 0, 0), (0, 4, 0))()
    glPassThrough(5.0)
    records = glRenderMode(GL_RENDER)
    assert [r[0] for r in records] == [GL_POINT_TOKEN, GL_LINE_TOKEN, GL_POLYGON_TOKEN,
                                       GL_PASS_THROUGH_TOKEN]
    assert [len(r) for r in records] == [2, 3, 4, 2]
    p = records[0][1]
    assert list(p.vertex) == [1, 2, 0.5]
    assert list(p.color) == [0.5, 0.25, 1.0, 1.0]
    assert list(p.texture) == [0.5, 0.75, 0.0, 1.0]
    assert [list(v.vertex[:2]) for v in records[2][1:]] == [[0, 0], [4, 0], [0, 4]]
    assert records[3][1] == 5.0
    assert fb[0] == GL_POINT_TOKEN   # the raw values are in the buffer too


def test_texture_matrix_applies(px):
    glMatrixMode(GL_TEXTURE)
    glTranslatef(0.25, 0.0, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glTexCoord2f(0.5, 0.5)
    n, fb = feedback(tri(GL_POINTS, (1, 2, 0)), GL_3D_COLOR_TEXTURE)
    assert list(fb[8:12]) == [0.75, 0.5, 0.0, 1.0]


def test_entering_feedback_resets_the_stream(px):
    n, fb = feedback(tri(GL_POINTS, (1, 2, 0)), GL_2D)
    assert n == 3
    n, fb = feedback(tri(GL_POINTS, (5, 6, 0)), GL_2D)
    assert n == 3 and list(fb[:3]) == [GL_POINT_TOKEN, 5, 6]


def test_pixel_operations_give_tokens_and_draw_nothing(px):
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glRasterPos2f(2, 3)

    def draw():
        glBitmap(8, 1, 0, 0, 4, 1, np.full(1, 0xFF, np.uint8))
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, np.full(16, 255, np.uint8))
        glCopyPixels(0, 0, 4, 4, GL_COLOR)
    n, fb = feedback(draw, GL_2D)
    # glBitmap reports the raster position before it moves it by (4, 1).
    assert list(fb[:n]) == [GL_BITMAP_TOKEN, 2, 3, GL_DRAW_PIXEL_TOKEN, 6, 4, GL_COPY_PIXEL_TOKEN, 6, 4]
    assert not read_rgba().any()


def test_invalid_raster_position_gives_no_pixel_token(px):
    glRasterPos2f(40, 3)   # outside the 16x16 view volume
    n, fb = feedback(lambda: glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, np.zeros(4, np.uint8)), GL_2D)
    assert n == 0


# ---- glPolygonMode in feedback (spec 3.5.4 then 5.3) -----------------------------------
SQUARE = ((2, 2, 0), (10, 2, 0), (10, 10, 0), (2, 10, 0))
R, L, P = GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_POINT_TOKEN


def _records(n, fb, vsize=2):
    out, i = [], 0
    while i < n:
        t = int(fb[i])
        k = 2 if t in (R, L) else 1
        out.append((t, [tuple(fb[i + 1 + vsize * j:i + 1 + vsize * (j + 1)]) for j in range(k)]))
        i += 1 + vsize * k
    return out


def _polygon(mode, flags=None, vs=SQUARE):
    def draw():
        glBegin(mode)
        for k, v in enumerate(vs):
            if flags is not None:
                glEdgeFlag(flags[k])
            glVertex3f(*v)
        glEnd()
        glEdgeFlag(GL_TRUE)
    return draw


def test_line_mode_reports_the_polygon_edges(px):
    # Mesa's order for a quad: the closing edge first, then around (the first a RESET).
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    n, fb = feedback(_polygon(GL_QUADS), GL_2D)
    a, b, c, d = ((x, y) for x, y, _ in SQUARE)
    assert _records(n, fb) == [(R, [d, a]), (L, [a, b]), (L, [b, c]), (L, [c, d])]
    # A polygon: its edges in order from the first vertex; no fan diagonal.
    n, fb = feedback(_polygon(GL_POLYGON), GL_2D)
    assert _records(n, fb) == [(R, [a, b]), (L, [b, c]), (L, [c, d]), (L, [d, a])]


def test_point_mode_reports_the_vertices(px):
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    n, fb = feedback(_polygon(GL_QUADS), GL_2D)
    a, b, c, d = ((x, y) for x, y, _ in SQUARE)
    assert _records(n, fb) == [(P, [a]), (P, [d]), (P, [b]), (P, [c])]


def test_edge_flags_remove_edges_and_points(px):
    # The FALSE flag of vertex 1 removes the edge 1 -> 2 (and vertex 1 in point mode). The
    # RESET goes to the first reported line of the polygon. (Mesa 22 reports nothing at all
    # for a glBegin using glEdgeFlag: a Mesa bug; this is the spec's result.)
    a, b, c, d = ((x, y) for x, y, _ in SQUARE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    n, fb = feedback(_polygon(GL_POLYGON, (True, False, True, True)), GL_2D)
    assert _records(n, fb) == [(R, [a, b]), (L, [c, d]), (L, [d, a])]
    n, fb = feedback(_polygon(GL_QUADS, (False, True, True, True)), GL_2D)
    assert _records(n, fb) == [(R, [d, a]), (L, [b, c]), (L, [c, d])]
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    n, fb = feedback(_polygon(GL_QUADS, (True, False, True, True)), GL_2D)
    assert _records(n, fb) == [(P, [a]), (P, [d]), (P, [c])]


def test_edge_flags_in_a_display_list(px):
    glNewList(1, GL_COMPILE)
    _polygon(GL_TRIANGLES, (True, True, False), SQUARE[:3])()
    glEndList()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    n, fb = feedback(lambda: glCallList(1), GL_2D)
    a, b, c = ((x, y) for x, y, _ in SQUARE[:3])
    assert _records(n, fb) == [(R, [a, b]), (L, [b, c])]


def test_clipped_polygon_in_line_mode_keeps_the_inside_of_its_edges(px):
    # The cut along the view volume's face is no edge (as Mesa). The clipped polygon
    # a (16 2) (16 y) c comes out as Mesa's fan (16 2) (16 y) a, (16 y) c a, whose edges
    # a-(16 2), (16 y)-c, c-a it reports in that order.
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    n, fb = feedback(_polygon(GL_TRIANGLES, vs=((2, 2, 0), (24, 2, 0), (2, 10, 0))), GL_2D)
    recs = _records(n, fb)
    y = 10 - 8 * 14 / 22
    assert [r[0] for r in recs] == [R, L, L]
    assert recs[0][1] == [(2, 2), (16, 2)]
    np.testing.assert_allclose(recs[1][1], [(16, y), (2, 10)], atol=1e-5)
    assert recs[2][1] == [(2, 10), (2, 2)]
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    n, fb = feedback(_polygon(GL_TRIANGLES, vs=((2, 2, 0), (24, 2, 0), (2, 10, 0))), GL_2D)
    recs = _records(n, fb)
    assert recs[0][1] == [(2, 2)] and recs[2][1] == [(2, 10)]
    np.testing.assert_allclose(recs[1][1], [(16, y)], atol=1e-5)


def test_per_face_modes_and_culling(px):
    # Front faces as lines, back faces filled: each polygon keeps its own record kind.
    glPolygonMode(GL_FRONT, GL_LINE)
    ccw = [(2, 2, 0), (10, 2, 0), (2, 10, 0)]
    cw = [ccw[0], ccw[2], ccw[1]]
    n, fb = feedback(_polygon(GL_TRIANGLES, vs=ccw + cw + ccw), GL_2D)
    tokens, i = [], 0
    while i < n:
        tokens.append(int(fb[i]))
        i += 2 + 2 * int(fb[i + 1]) if fb[i] == GL_POLYGON_TOKEN else 5
    assert tokens == [R, L, L, GL_POLYGON_TOKEN, R, L, L]
    glEnable(GL_CULL_FACE)
    n, fb = feedback(_polygon(GL_TRIANGLES, vs=ccw + cw + ccw), GL_2D)
    assert n == 6 * 5 and list(fb[0:n:5]) == [R, L, L, R, L, L]
