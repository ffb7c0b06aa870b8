"""glMap2f/glMap2d and glGetMap of 2D maps (GL 1.1 5.1): PyOpenGL's form glMap2f(target,
u1, u2, v1, v2, points) with points[i][j] the control point i along u, j along v
(vstride k, ustride vorder * k); GL_COEFF in that order; the errors; surface values and
GL_AUTO_NORMAL normals. Normals are read back through lighting in feedback: one white
directional light along +z on a white diffuse material gives the colour n_z."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from evalhelpers import de_casteljau, feedback_points, object_xyz
from glhelpers import assert_raises_gl, new_ctx


def surface(points, s, t):
    rows = [de_casteljau(row, t) for row in np.asarray(points, np.float64)]   # along v
    return de_casteljau(rows, s)                                              # then u


def eval_point(u, v):
    return feedback_points(lambda: (glBegin(GL_POINTS), glEvalCoord2f(u, v), glEnd()))


# 3 along u, 2 along v.
PATCH = np.array([[[-0.8, -0.8, 0.0], [-0.7, 0.8, 0.2]],
                  [[0.0, -0.6, 0.5], [0.1, 0.5, -0.4]],
                  [[0.8, -0.8, 0.1], [0.7, 0.9, 0.3]]])


def lit_by_z():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))


def test_initial_maps():
    new_ctx()
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER), [1, 1])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_VERTEX_4, GL_DOMAIN), [0, 1, 0, 1])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF), [0, 0, 0, 1])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_NORMAL, GL_COEFF), [0, 0, 1])
    assert not glIsEnabled(GL_MAP2_VERTEX_3) and not glIsEnabled(GL_AUTO_NORMAL)


def test_stores_orders_domain_and_points():
    new_ctx()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 2.0, -1.0, 1.0, PATCH)
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER), [3, 2])
    np.testing.assert_array_equal(glGetMapfv(GL_MAP2_VERTEX_3, GL_DOMAIN), [0, 2, -1, 1])
    np.testing.assert_allclose(glGetMapdv(GL_MAP2_VERTEX_3, GL_COEFF), PATCH.astype(np.float32).ravel())


@pytest.mark.parametrize("u,v", [(0.0, -1.0), (2.0, 1.0), (0.5, 0.25), (1.7, -0.6)])
def test_surface_values(u, v):
    new_ctx()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 2.0, -1.0, 1.0, PATCH)
    glEnable(GL_MAP2_VERTEX_3)
    pts = eval_point(u, v)
    assert len(pts) == 1
    np.testing.assert_allclose(object_xyz(pts[0]), surface(PATCH, u / 2.0, (v + 1.0) / 2.0), atol=1e-6)


def test_vertex_4_divides_by_w():
    new_ctx()
    p4 = np.concatenate([PATCH * 2.0, np.full((3, 2, 1), 2.0)], axis=2)
    glMap2f(GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, p4)
    glEnable(GL_MAP2_VERTEX_4)
    pts = eval_point(0.3, 0.6)
    np.testing.assert_allclose(object_xyz(pts[0]), surface(PATCH, 0.3, 0.6), atol=1e-6)
    assert pts[0].vertex[3] == pytest.approx(2.0)


# A flat square z = 0 with x along u, y along v: dp/du x dp/dv = +z.
FLAT = np.array([[[-0.5, -0.5, 0.0], [-0.5, 0.5, 0.0]], [[0.5, -0.5, 0.0], [0.5, 0.5, 0.0]]])


@pytest.mark.parametrize("patch,nz", [
    (FLAT, 1.0),
    (FLAT.transpose(1, 0, 2), 0.0),          # u and v swapped: the normal points to -z
    # z = x: dp/du = (1, 0, 1), dp/dv = (0, 1, 0); the normal is (-1, 0, 1) / sqrt 2.
    (np.array([[[-0.5, -0.5, -0.5], [-0.5, 0.5, -0.5]], [[0.5, -0.5, 0.5], [0.5, 0.5, 0.5]]]), 2 ** -0.5),
])
def test_auto_normal(patch, nz):
    new_ctx()
    lit_by_z()
    glNormal3f(0.0, 0.0, -1.0)
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    pts = eval_point(0.4, 0.7)
    assert pts[0].color[0] == pytest.approx(nz, abs=1e-6)
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_NORMAL), [0, 0, -1])    # not made current


def test_auto_normal_of_a_rational_patch_is_normalized():
    new_ctx()
    lit_by_z()
    w = np.array([[1.0, 2.0], [3.0, 0.5]])[:, :, None]
    p4 = np.concatenate([FLAT * w, w], axis=2)                # still the z = 0 plane
    glMap2f(GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, p4)
    glEnable(GL_MAP2_VERTEX_4)
    glEnable(GL_AUTO_NORMAL)
    assert eval_point(0.3, 0.8)[0].color[0] == pytest.approx(1.0, abs=1e-6)


def test_auto_normal_wins_over_the_normal_map_which_serves_without_it():
    new_ctx()
    lit_by_z()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, FLAT)
    glMap2f(GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, [[[0.0, 0.6, 0.8]]])
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_MAP2_NORMAL)
    assert eval_point(0.5, 0.5)[0].color[0] == pytest.approx(0.8, abs=1e-6)
    glEnable(GL_AUTO_NORMAL)
    assert eval_point(0.5, 0.5)[0].color[0] == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("args,err", [
    ((GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH), GL_INVALID_ENUM),
    ((GL_MAP2_VERTEX_3, 1.0, 1.0, 0.0, 1.0, PATCH), GL_INVALID_VALUE),       # u1 == u2
    ((GL_MAP2_VERTEX_3, 0.0, 1.0, 0.5, 0.5, PATCH), GL_INVALID_VALUE),       # v1 == v2
    ((GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, PATCH), GL_INVALID_VALUE),       # vstride 3 < 4
    ((GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.zeros((31, 2, 3))), GL_INVALID_VALUE),
    ((GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 31, 3))), GL_INVALID_VALUE),
])
def test_errors_leave_the_map(args, err):
    new_ctx()
    assert_raises_gl(err, glMap2f, *args)
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER), [1, 1])
    np.testing.assert_array_equal(glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER), [1, 1])


def test_inside_begin_is_invalid_operation():
    new_ctx()
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glMap2f, GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    glEnd()


def test_display_list_copies_the_points_at_compile_time():
    new_ctx()
    pts = PATCH.copy()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE_AND_EXECUTE)
    glMap2d(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, pts)
    glEndList()
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, FLAT)
    pts[:] = 0
    glCallList(lst)
    np.testing.assert_allclose(glGetMapdv(GL_MAP2_VERTEX_3, GL_COEFF), PATCH.ravel())
