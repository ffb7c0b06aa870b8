"""glEvalCoord1/2{f,d}{,v} and glEvalPoint1/2 (GL 1.1 5.1) between glBegin and glEnd: the
vertex of the enabled vertex map (VERTEX_4 before VERTEX_3), colour, normal and texture
coordinate from the enabled maps (the highest texture dimension wins) and the current
values otherwise; the current values are not changed (as Mesa); without a vertex map
nothing is generated. Read back exactly through feedback (viewport 2x2, identity
matrices: window x = object x + 1)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from evalhelpers import feedback_points
from glhelpers import new_ctx


def points(*calls):
    def draw():
        glBegin(GL_POINTS)
        for fn, *args in calls:
            fn(*args)
        glEnd()
    return feedback_points(draw)


def x_of(v):
    return float(v.vertex[0]) - 1.0


LINE = [[-0.5, 0.0, 0.0], [0.5, 0.0, 0.0]]          # x = u - 0.5 on [0, 1]


def setup_line():
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, LINE)
    glEnable(GL_MAP1_VERTEX_3)


def test_vertex_and_current_attributes():
    setup_line()
    glColor4f(0.25, 0.5, 0.75, 1.0)
    glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    p = points((glEvalCoord1f, 0.75))
    assert len(p) == 1 and x_of(p[0]) == pytest.approx(0.25)
    np.testing.assert_allclose(p[0].color, [0.25, 0.5, 0.75, 1.0], atol=1e-6)
    np.testing.assert_allclose(p[0].texture, [0.1, 0.2, 0.3, 0.4], atol=1e-6)


def test_colour_and_texture_maps_are_used_but_not_made_current():
    setup_line()
    glColor4f(0.25, 0.5, 0.75, 1.0)
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 0, 1, 0]])
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, [[0, 1], [1, 0]])
    glEnable(GL_MAP1_COLOR_4)
    glEnable(GL_MAP1_TEXTURE_COORD_2)
    p = points((glEvalCoord1f, 0.25), (glVertex2f, 0.0, 0.0))
    np.testing.assert_allclose(p[0].color, [0.75, 0, 0.25, 0.75], atol=1e-6)
    np.testing.assert_allclose(p[0].texture, [0.25, 0.75, 0, 1], atol=1e-6)
    # The plain vertex after it still has the current values.
    np.testing.assert_allclose(p[1].color, [0.25, 0.5, 0.75, 1.0], atol=1e-6)
    np.testing.assert_allclose(p[1].texture, [0, 0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [0.25, 0.5, 0.75, 1.0], atol=1e-6)


def test_highest_texture_dimension_wins():
    setup_line()
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, [[0.5]])
    glMap1f(GL_MAP1_TEXTURE_COORD_3, 0.0, 1.0, [[0.1, 0.2, 0.3]])
    glEnable(GL_MAP1_TEXTURE_COORD_1)
    p = points((glEvalCoord1f, 0.5))
    np.testing.assert_allclose(p[0].texture, [0.5, 0, 0, 1], atol=1e-6)
    glEnable(GL_MAP1_TEXTURE_COORD_3)
    p = points((glEvalCoord1f, 0.5))
    np.testing.assert_allclose(p[0].texture, [0.1, 0.2, 0.3, 1], atol=1e-6)


def test_vertex_4_wins_over_vertex_3():
    setup_line()
    glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, [[0.4, 0.0, 0.0, 2.0]])
    glEnable(GL_MAP1_VERTEX_4)
    p = points((glEvalCoord1f, 0.0))
    assert x_of(p[0]) == pytest.approx(0.2)


def test_no_vertex_map_no_vertex():
    new_ctx()
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1]])
    glEnable(GL_MAP1_COLOR_4)
    assert points((glEvalCoord1f, 0.5)) == []
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [1, 1, 1, 1])


def test_vector_and_double_forms():
    setup_line()
    p = points((glEvalCoord1fv, np.array([0.9], np.float32)), (glEvalCoord1d, 0.1), (glEvalCoord1dv, [0.6]))
    np.testing.assert_allclose([x_of(v) for v in p], [0.4, -0.4, 0.1], atol=1e-6)


def test_two_dimensional_forms():
    new_ctx()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, [[[-0.5, -0.5, 0], [-0.5, 0.5, 0]], [[0.5, -0.5, 0], [0.5, 0.5, 0]]])
    glEnable(GL_MAP2_VERTEX_3)
    p = points((glEvalCoord2f, 0.75, 0.25), (glEvalCoord2fv, (0.25, 1.0)), (glEvalCoord2d, 0.5, 0.5),
               (glEvalCoord2dv, np.array([1.0, 0.0])))
    xy = [(float(v.vertex[0]) - 1, float(v.vertex[1]) - 1) for v in p]
    np.testing.assert_allclose(xy, [(0.25, -0.25), (-0.25, 0.5), (0, 0), (0.5, -0.5)], atol=1e-6)


def test_eval_point_uses_the_grid():
    setup_line()
    glMapGrid1f(4, 0.0, 1.0)
    p = points((glEvalPoint1, 0), (glEvalPoint1, 3), (glEvalPoint1, 6))       # beyond n: extrapolated
    np.testing.assert_allclose([x_of(v) for v in p], [-0.5, 0.25, 1.0], atol=1e-6)
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, [[[-0.5, -0.5, 0], [-0.5, 0.5, 0]], [[0.5, -0.5, 0], [0.5, 0.5, 0]]])
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(2, 0.0, 1.0, 4, 1.0, 0.0)
    p = points((glEvalPoint2, 1, 1))
    assert (float(p[0].vertex[0]) - 1, float(p[0].vertex[1]) - 1) == pytest.approx((0.0, 0.25))


def test_in_a_display_list_uses_the_maps_when_it_runs():
    setup_line()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glBegin(GL_POINTS)
    glEvalCoord1f(1.0)
    glEnd()
    glEndList()
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, [[0.0, 0.0, 0.0], [0.2, 0.0, 0.0]])
    p = feedback_points(lambda: glCallList(lst))
    assert len(p) == 1 and x_of(p[0]) == pytest.approx(0.2)


def test_outside_begin_draws_nothing():
    setup_line()
    assert feedback_points(lambda: glEvalCoord1f(0.5)) == []
