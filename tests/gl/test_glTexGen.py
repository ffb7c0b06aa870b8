"""glTexGen / glGetTexGen (GL 1.1 2.10.4): modes, planes (the eye plane through the inverse
modelview of its call), enables, errors, and the generated coordinates, read back exactly
through feedback (GL_4D_COLOR_TEXTURE holds s t r q after the texture matrix)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx


def feedback_texcoords(draw):
    """s t r q of every vertex of the points draw() emits."""
    buf = glFeedbackBuffer(1000, GL_4D_COLOR_TEXTURE)
    glRenderMode(GL_FEEDBACK)
    draw()
    records = glRenderMode(GL_RENDER)       # PyOpenGL's parsed form: one record per point
    rows = np.asarray(buf[:13 * len(records)]).reshape(-1, 13)      # token, x y z w, rgba, strq
    return rows[:, 9:13]


def points(vs, normal=(0, 0, 1)):
    def draw():
        glBegin(GL_POINTS)
        glNormal3f(*normal)
        for v in vs:
            glTexCoord4f(0.25, 0.5, 0.75, 1.0)
            glVertex4f(*v)
        glEnd()
    return draw


VS = [(0.1, 0.2, -0.3, 1.0), (-0.4, 0.5, 0.25, 1.0), (0.3, -0.6, 0.1, 1.0)]


def test_initial_state():
    new_ctx()
    for c in (GL_S, GL_T, GL_R, GL_Q):
        assert glGetTexGeniv(c, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    assert tuple(glGetTexGenfv(GL_S, GL_OBJECT_PLANE)) == (1, 0, 0, 0)
    assert tuple(glGetTexGendv(GL_T, GL_EYE_PLANE)) == (0, 1, 0, 0)
    assert tuple(glGetTexGeniv(GL_Q, GL_OBJECT_PLANE)) == (0, 0, 0, 0)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q):
        assert not glIsEnabled(cap)
        glEnable(cap)
        assert glIsEnabled(cap) and glGetBooleanv(cap)


def test_eye_plane_is_transformed_by_inverse_modelview():
    new_ctx()
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(1.0, 2.0, 3.0)
    glScalef(2.0, 2.0, 2.0)
    m = np.array(glGetDoublev(GL_MODELVIEW_MATRIX)).T     # column vectors
    p = np.array([1.0, 0.5, -0.25, 0.125])
    glTexGendv(GL_S, GL_EYE_PLANE, p)
    assert np.allclose(glGetTexGendv(GL_S, GL_EYE_PLANE), p @ np.linalg.inv(m))
    glTexGenfv(GL_S, GL_OBJECT_PLANE, p)                   # the object plane is kept as given
    assert np.allclose(glGetTexGendv(GL_S, GL_OBJECT_PLANE), p)


def test_errors():
    new_ctx()
    assert_raises_gl(GL_INVALID_ENUM, glTexGeni, GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    assert_raises_gl(GL_INVALID_ENUM, glTexGeni, GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    assert_raises_gl(GL_INVALID_ENUM, glTexGeni, GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR)
    assert_raises_gl(GL_INVALID_ENUM, glTexGeni, GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    assert_raises_gl(GL_INVALID_ENUM, glTexGeni, GL_S, GL_OBJECT_PLANE, 1)
    assert_raises_gl(GL_INVALID_ENUM, glTexGenfv, GL_S, GL_TEXTURE_WRAP_S, (1, 0, 0, 0))
    assert_raises_gl(GL_INVALID_ENUM, glGetTexGeniv, GL_S, GL_TEXTURE_WRAP_S)
    assert glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR      # untouched
    glBegin(GL_POINTS)
    assert_raises_gl(GL_INVALID_OPERATION, glTexGeni, GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glEnd()


def test_object_linear_replaces_enabled_components_only():
    new_ctx()
    ps, pr = np.array([1.0, 2.0, 3.0, 0.5]), np.array([0.0, -1.0, 0.5, 0.25])
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps)
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_R, GL_OBJECT_PLANE, pr)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_R)
    glMatrixMode(GL_MODELVIEW)
    glRotatef(30, 0, 0, 1)          # object linear does not see the modelview
    tc = feedback_texcoords(points(VS))
    v = np.array(VS)
    assert np.allclose(tc[:, 0], v @ ps, atol=1e-6)
    assert np.allclose(tc[:, 2], v @ pr, atol=1e-6)
    assert np.allclose(tc[:, 1], 0.5) and np.allclose(tc[:, 3], 1.0)


def test_eye_linear_uses_plane_of_its_call_and_texture_matrix_follows():
    new_ctx()
    p = np.array([0.5, -1.0, 2.0, 0.25])
    glMatrixMode(GL_MODELVIEW)
    glRotatef(40, 1, 1, 0)
    m0 = np.array(glGetDoublev(GL_MODELVIEW_MATRIX)).T
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_T, GL_EYE_PLANE, p)
    glEnable(GL_TEXTURE_GEN_T)
    glTranslatef(0.2, 0.0, -0.5)
    m1 = np.array(glGetDoublev(GL_MODELVIEW_MATRIX)).T
    glMatrixMode(GL_TEXTURE)
    glScalef(2.0, 3.0, 1.0)
    tc = feedback_texcoords(points(VS))
    v = np.array(VS)
    t = (v @ m1.T) @ (p @ np.linalg.inv(m0))
    assert np.allclose(tc[:, 1], 3.0 * t, atol=1e-6)
    assert np.allclose(tc[:, 0], 2.0 * 0.25)


@pytest.mark.parametrize("normalize", [False, True])
def test_sphere_map(normalize):
    new_ctx()
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0.0, 0.0, -0.5)      # identity projection: stay inside the view volume
    glRotatef(25, 0, 1, 0)
    m = np.array(glGetDoublev(GL_MODELVIEW_MATRIX)).T
    if normalize:
        glEnable(GL_NORMALIZE)
    for c in (GL_S, GL_T):
        glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    normal = (0.3, 0.4, 1.2)
    tc = feedback_texcoords(points(VS, normal))
    n = np.array(normal) @ np.linalg.inv(m[:3, :3])
    if normalize:
        n /= np.linalg.norm(n)
    for k, v in enumerate(VS):
        e = (m @ np.array(v))[:3]
        u = e / np.linalg.norm(e)
        r = u - 2 * n * (n @ u)
        mm = 2 * np.sqrt(r[0] ** 2 + r[1] ** 2 + (r[2] + 1) ** 2)
        assert np.allclose(tc[k, :2], (r[0] / mm + 0.5, r[1] / mm + 0.5), atol=1e-6)
        assert np.allclose(tc[k, 2:], (0.75, 1.0))


def test_display_list_records_texgen():
    new_ctx()
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (0, 2, 0, 0))
    glEnable(GL_TEXTURE_GEN_S)
    glEndList()
    assert glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE) == GL_EYE_LINEAR
    glCallList(lst)
    tc = feedback_texcoords(points(VS))
    assert np.allclose(tc[:, 0], 2 * np.array(VS)[:, 1], atol=1e-6)
