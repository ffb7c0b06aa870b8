"""glMapGrid1/2 and glEvalMesh1/2 (GL 1.1 5.1): the grid state and its glGet names and
GL_EVAL_BIT, and the primitives of the spec's equivalent code: GL_POINT all grid points
(u fastest), GL_LINE line strips along u then along v, GL_FILL one quad strip per row of
v. Read back through feedback (viewport 2x2, identity matrices: window x = object x + 1)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, read_rgba

SQUARE = [[[-0.5, -0.5, 0], [-0.5, 0.5, 0]], [[0.5, -0.5, 0], [0.5, 0.5, 0]]]   # x = u - .5, y = v - .5


def feedback(draw):
    glViewport(0, 0, 2, 2)
    glFeedbackBuffer(20000, GL_4D_COLOR_TEXTURE)
    glRenderMode(GL_FEEDBACK)
    draw()
    return glRenderMode(GL_RENDER)


def xy(v):
    return (round(float(v.vertex[0]) - 1, 6), round(float(v.vertex[1]) - 1, 6))


def setup_square(un=2, vn=2):
    new_ctx()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, SQUARE)
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(un, 0.0, 1.0, vn, 0.0, 1.0)


def test_grid_state_and_queries():
    new_ctx()
    assert glGetIntegerv(GL_MAP1_GRID_SEGMENTS) == 1
    np.testing.assert_array_equal(glGetFloatv(GL_MAP1_GRID_DOMAIN), [0, 1])
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [1, 1])
    np.testing.assert_array_equal(glGetFloatv(GL_MAP2_GRID_DOMAIN), [0, 1, 0, 1])
    glMapGrid1d(5, 2.0, -1.0)
    glMapGrid2f(3, 0.5, 1.5, 7, -2.0, 2.0)
    assert glGetIntegerv(GL_MAP1_GRID_SEGMENTS) == 5
    np.testing.assert_array_equal(glGetDoublev(GL_MAP1_GRID_DOMAIN), [2, -1])
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [3, 7])
    np.testing.assert_array_equal(glGetFloatv(GL_MAP2_GRID_DOMAIN), [0.5, 1.5, -2, 2])


@pytest.mark.parametrize("fn,args", [(glMapGrid1f, (0, 0.0, 1.0)), (glMapGrid2f, (1, 0.0, 1.0, 0, 0.0, 1.0)),
                                     (glMapGrid2f, (-1, 0.0, 1.0, 1, 0.0, 1.0))])
def test_grid_errors(fn, args):
    new_ctx()
    assert_raises_gl(GL_INVALID_VALUE, fn, *args)
    assert glGetIntegerv(GL_MAP1_GRID_SEGMENTS) == 1
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [1, 1])


def test_eval_bit_saves_grids_and_enables():
    new_ctx()
    glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
    glPushAttrib(GL_EVAL_BIT)
    glMapGrid2f(9, 0.0, 2.0, 9, 0.0, 2.0)
    glMapGrid1f(9, 0.0, 2.0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_MAP2_VERTEX_3)
    glPopAttrib()
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [4, 4])
    assert glGetIntegerv(GL_MAP1_GRID_SEGMENTS) == 1
    assert not glIsEnabled(GL_AUTO_NORMAL) and not glIsEnabled(GL_MAP2_VERTEX_3)


def test_mesh1_points_and_lines():
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, [[-0.5, 0, 0], [0.5, 0, 0]])
    glEnable(GL_MAP1_VERTEX_3)
    glMapGrid1f(4, 0.0, 1.0)
    recs = feedback(lambda: glEvalMesh1(GL_POINT, 1, 3))
    assert [r[0] for r in recs] == [GL_POINT_TOKEN] * 3
    assert [xy(r[1])[0] for r in recs] == [-0.25, 0.0, 0.25]
    recs = feedback(lambda: glEvalMesh1(GL_LINE, 0, 4))
    assert len(recs) == 4 and recs[0][0] == GL_LINE_TOKEN     # as Mesa writes lines (glemu/feedback.py)
    assert [(xy(r[1])[0], xy(r[2])[0]) for r in recs] == [(-0.5, -0.25), (-0.25, 0), (0, 0.25), (0.25, 0.5)]


def test_mesh2_points_u_fastest():
    setup_square(2, 2)
    recs = feedback(lambda: glEvalMesh2(GL_POINT, 0, 2, 1, 2))
    assert [xy(r[1]) for r in recs] == [(-0.5, 0), (0, 0), (0.5, 0), (-0.5, 0.5), (0, 0.5), (0.5, 0.5)]


def test_mesh2_lines_rows_then_columns():
    setup_square(1, 1)
    recs = feedback(lambda: glEvalMesh2(GL_LINE, 0, 1, 0, 1))
    segs = [(xy(r[1]), xy(r[2])) for r in recs]
    assert segs == [((-0.5, -0.5), (0.5, -0.5)), ((-0.5, 0.5), (0.5, 0.5)),
                    ((-0.5, -0.5), (-0.5, 0.5)), ((0.5, -0.5), (0.5, 0.5))]
    assert all(r[0] == GL_LINE_TOKEN for r in recs)     # Mesa writes no reset for strips


def test_mesh2_fill_covers_the_grid():
    setup_square(3, 2)
    recs = feedback(lambda: glEvalMesh2(GL_FILL, 0, 3, 0, 2))
    assert all(r[0] == GL_POLYGON_TOKEN for r in recs)
    assert len(recs) == 3 * 2 * 2            # two triangles per quad of the strips
    corners = {xy(v) for r in recs for v in r[1:]}
    assert len(corners) == 4 * 3
    def tri_area(a, b, c):
        return abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2
    area = sum(tri_area(xy(r[1]), xy(r[2]), xy(r[3])) for r in recs)
    assert area == pytest.approx(1.0)


def test_mesh2_fill_draws_pixels_and_keeps_current_values():
    setup_square(4, 4)
    glViewport(0, 0, 16, 16)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMap2f(GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, [[[1, 0, 0, 1]], [[1, 0, 0, 1]]])
    glEnable(GL_MAP2_COLOR_4)
    glColor4f(0, 1, 0, 1)
    glEvalMesh2(GL_FILL, 0, 4, 0, 4)
    img = read_rgba()
    assert (img[4:12, 4:12] == [255, 0, 0, 255]).all()        # the square [-.5, .5]^2
    assert (img[:4] == 0).all() and (img[12:] == 0).all()
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_COLOR), [0, 1, 0, 1])


def test_mesh_without_vertex_map_or_with_empty_range_draws_nothing():
    new_ctx()
    assert feedback(lambda: glEvalMesh2(GL_FILL, 0, 1, 0, 1)) == []
    setup_square()
    assert feedback(lambda: glEvalMesh2(GL_FILL, 2, 1, 0, 1)) == []
    assert feedback(lambda: glEvalMesh2(GL_FILL, 0, 1, 1, 1)) == []     # a single row has no quads


@pytest.mark.parametrize("fn,args,err", [
    (glEvalMesh1, (GL_FILL, 0, 1), GL_INVALID_ENUM),
    (glEvalMesh1, (GL_TRIANGLES, 0, 1), GL_INVALID_ENUM),
    (glEvalMesh2, (GL_LINE_STRIP, 0, 1, 0, 1), GL_INVALID_ENUM),
])
def test_mode_errors(fn, args, err):
    setup_square()
    assert_raises_gl(err, fn, *args)


def test_inside_begin_is_invalid_operation():
    setup_square()
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glEvalMesh2, GL_FILL, 0, 1, 0, 1)
    assert_raises_gl(GL_INVALID_OPERATION, glMapGrid1f, 2, 0.0, 1.0)
    glEnd()


def test_display_list_records_grid_and_mesh():
    setup_square(1, 1)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0)
    glEvalMesh2(GL_POINT, 0, 2, 0, 2)
    glEndList()
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [1, 1])
    recs = feedback(lambda: glCallList(lst))
    assert len(recs) == 9
    np.testing.assert_array_equal(glGetIntegerv(GL_MAP2_GRID_SEGMENTS), [2, 2])


def test_mesh2_fill_flat_shading_takes_each_quads_last_vertex():
    # The spec's quad strip: quad k's colour is that of its last vertex, (u_k+1, v_1).
    setup_square(2, 1)
    glShadeModel(GL_FLAT)
    glMap2f(GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, [[[0, 0, 0, 1], [0, 0, 1, 1]], [[1, 0, 0, 1], [1, 0, 1, 1]]])
    glEnable(GL_MAP2_COLOR_4)
    recs = feedback(lambda: glEvalMesh2(GL_FILL, 0, 2, 0, 1))
    assert len(recs) == 4
    colours = [tuple(np.round(np.asarray(v.color, np.float64), 6)) for r in recs for v in r[1:]]
    assert colours == [(0.5, 0, 1, 1)] * 6 + [(1, 0, 1, 1)] * 6
