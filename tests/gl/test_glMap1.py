"""glMap1f/glMap1d and glGetMap of 1D maps (GL 1.1 5.1): PyOpenGL's form glMap1f(target,
u1, u2, points) with order = len(points) and stride = the row length; the initial maps
(order 1, domain [0, 1], table 6.22's control point), GL_COEFF/GL_ORDER/GL_DOMAIN, the
spec's errors (state untouched), and curve values read back exactly through feedback
(viewport 2x2, identity matrices: window x = object x + 1)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from evalhelpers import de_casteljau, feedback_points, object_xyz
from glhelpers import assert_raises_gl, new_ctx


CURVE = [[-0.8, -0.5, 0.0], [-0.3, 0.9, 0.2], [0.4, -0.7, -0.1], [0.8, 0.6, 0.3]]


@pytest.mark.parametrize("target,point", [
    (GL_MAP1_VERTEX_3, (0, 0, 0)), (GL_MAP1_VERTEX_4, (0, 0, 0, 1)), (GL_MAP1_INDEX, (1,)),
    (GL_MAP1_COLOR_4, (1, 1, 1, 1)), (GL_MAP1_NORMAL, (0, 0, 1)), (GL_MAP1_TEXTURE_COORD_1, (0,)),
    (GL_MAP1_TEXTURE_COORD_2, (0, 0)), (GL_MAP1_TEXTURE_COORD_3, (0, 0, 0)),
    (GL_MAP1_TEXTURE_COORD_4, (0, 0, 0, 1))])
def test_initial_maps(target, point):
    new_ctx()
    assert glGetMapiv(target, GL_ORDER) == 1
    np.testing.assert_array_equal(glGetMapfv(target, GL_DOMAIN), [0, 1])
    np.testing.assert_array_equal(glGetMapfv(target, GL_COEFF), point)
    assert not glIsEnabled(target)


def test_stores_order_domain_and_points():
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 4.0, CURVE)
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 4
    np.testing.assert_array_equal(glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN), [2.0, 4.0])
    np.testing.assert_allclose(glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF), np.ravel(CURVE), rtol=1e-7)
    # Integer queries round.
    np.testing.assert_array_equal(glGetMapiv(GL_MAP1_VERTEX_3, GL_COEFF), np.rint(np.ravel(CURVE)))


def test_get_map_fills_a_passed_array():
    new_ctx()
    glMap1d(GL_MAP1_COLOR_4, 0.0, 1.0, [[0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 0.8]])
    out = np.zeros(8, np.float32)
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, out)
    np.testing.assert_allclose(out, np.arange(1, 9) / 10, rtol=1e-6)


def test_longer_rows_are_the_stride():
    # A row of 4 values for a 3-component map: stride 4, the fourth value skipped.
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, [[1, 2, 3, 9], [4, 5, 6, 9]])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF), [1, 2, 3, 4, 5, 6])


@pytest.mark.parametrize("u", [2.0, 2.5, 3.1, 4.0])
def test_curve_values_through_the_domain(u):
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 4.0, CURVE)
    glEnable(GL_MAP1_VERTEX_3)
    pts = feedback_points(lambda: (glBegin(GL_POINTS), glEvalCoord1f(u), glEnd()))
    assert len(pts) == 1
    np.testing.assert_allclose(object_xyz(pts[0]), de_casteljau(CURVE, (u - 2.0) / 2.0), atol=1e-6)


def test_reversed_domain():
    new_ctx()
    glMap1f(GL_MAP1_VERTEX_3, 1.0, -1.0, CURVE)
    glEnable(GL_MAP1_VERTEX_3)
    pts = feedback_points(lambda: (glBegin(GL_POINTS), glEvalCoord1f(0.5), glEnd()))
    np.testing.assert_allclose(object_xyz(pts[0]), de_casteljau(CURVE, 0.25), atol=1e-6)


def test_order_30_is_accepted():
    new_ctx()
    assert glGetIntegerv(GL_MAX_EVAL_ORDER) == 30
    pts = np.linspace(-0.5, 0.5, 30)[:, None] * np.ones(3)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, pts)
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 30


@pytest.mark.parametrize("args,err", [
    ((GL_MAP2_VERTEX_3, 0.0, 1.0, CURVE), GL_INVALID_ENUM),
    ((GL_TEXTURE_2D, 0.0, 1.0, CURVE), GL_INVALID_ENUM),
    ((GL_MAP1_VERTEX_3, 1.0, 1.0, CURVE), GL_INVALID_VALUE),                 # u1 == u2
    ((GL_MAP1_VERTEX_4, 0.0, 1.0, CURVE), GL_INVALID_VALUE),                 # stride 3 < 4
    ((GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3))), GL_INVALID_VALUE),     # order > 30
    ((GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((0, 3))), GL_INVALID_VALUE),      # order < 1
])
def test_errors_leave_the_map(args, err):
    new_ctx()
    assert_raises_gl(err, glMap1f, *args)
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 1
    assert glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER) == 1


def test_inside_begin_is_invalid_operation():
    new_ctx()
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glMap1f, GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    glEnd()
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 1


@pytest.mark.parametrize("target,query", [(GL_MAP1_VERTEX_3, GL_TEXTURE_2D), (GL_VERTEX_ARRAY, GL_ORDER)])
def test_get_map_errors(target, query):
    new_ctx()
    assert_raises_gl(GL_INVALID_ENUM, glGetMapfv, target, query)


def test_display_list_copies_the_points_at_compile_time():
    new_ctx()
    pts = np.array(CURVE, np.float32)
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, pts)
    glEndList()
    assert glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER) == 1      # compiled, not executed
    pts[:] = 0
    glCallList(lst)
    np.testing.assert_allclose(glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF), np.ravel(CURVE), rtol=1e-6)
