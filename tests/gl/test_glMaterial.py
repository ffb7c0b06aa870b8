"""glMaterialf/i/fv/iv and glGetMaterialfv/iv: defaults, faces, AMBIENT_AND_DIFFUSE,
shininess range, use between glBegin and glEnd, and the material's effect on lit colour
(GL 1.5 2.14.2; values checked on Mesa 22)."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, read_rgba


def test_defaults():
    new_ctx()
    for face in (GL_FRONT, GL_BACK):
        assert np.allclose(glGetMaterialfv(face, GL_AMBIENT), (0.2, 0.2, 0.2, 1.0))
        assert np.allclose(glGetMaterialfv(face, GL_DIFFUSE), (0.8, 0.8, 0.8, 1.0))
        assert np.allclose(glGetMaterialfv(face, GL_SPECULAR), (0, 0, 0, 1))
        assert np.allclose(glGetMaterialfv(face, GL_EMISSION), (0, 0, 0, 1))
        assert glGetMaterialfv(face, GL_SHININESS) == 0.0
        assert np.allclose(glGetMaterialfv(face, GL_COLOR_INDEXES), (0, 1, 1))
    # as Mesa: 0.2 maps onto 0.2 * (2^32 - 1) / 2 rounded
    assert list(glGetMaterialiv(GL_FRONT, GL_AMBIENT)) == [429496735] * 3 + [2147483647]


def test_faces():
    new_ctx()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0, 1, 0, 1))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (1, 0, 0, 1))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0, 1, 0, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 64.0)
    for face in (GL_FRONT, GL_BACK):
        assert np.allclose(glGetMaterialfv(face, GL_SPECULAR), (0.5, 0.5, 0.5, 1.0))
        assert glGetMaterialfv(face, GL_SHININESS) == 64.0


def test_ambient_and_diffuse_sets_both():
    new_ctx()
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.1, 0.2, 0.3, 0.4))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), (0.1, 0.2, 0.3, 0.4))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.1, 0.2, 0.3, 0.4))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.8, 0.8, 0.8, 1.0))


def test_scalar_and_integer_forms():
    new_ctx()
    glMateriali(GL_FRONT, GL_SHININESS, 20)
    assert glGetMaterialiv(GL_FRONT, GL_SHININESS) == 20
    glMaterial(GL_BACK, GL_SHININESS, 7.5)
    assert glGetMaterialfv(GL_BACK, GL_SHININESS) == 7.5
    glMaterial(GL_BACK, GL_EMISSION, (0.25, 0.5, 0.75, 1.0))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_EMISSION), (0.25, 0.5, 0.75, 1.0))
    glMaterialiv(GL_FRONT, GL_EMISSION, (2 ** 30, 0, 2 ** 31 - 1, 2 ** 31 - 1))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_EMISSION), (0.5, 0.0, 1.0, 1.0), atol=1e-6)


def test_errors():
    new_ctx()
    assert error_of(glMaterialf, GL_FRONT, GL_SHININESS, 128.5) == GL_INVALID_VALUE
    assert error_of(glMaterialf, GL_FRONT, GL_SHININESS, -1.0) == GL_INVALID_VALUE
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 0.0
    assert error_of(glMaterialf, GL_FRONT, GL_SHININESS, 128.0) == GL_NO_ERROR
    assert error_of(glMaterialfv, GL_LEFT, GL_DIFFUSE, (1, 1, 1, 1)) == GL_INVALID_ENUM
    assert error_of(glMaterialfv, GL_FRONT, GL_POSITION, (1, 1, 1, 1)) == GL_INVALID_ENUM
    assert error_of(glMaterialf, GL_FRONT, GL_DIFFUSE, 1.0) == GL_INVALID_ENUM
    # a query names one face, and AMBIENT_AND_DIFFUSE is not a query
    assert error_of(glGetMaterialfv, GL_FRONT_AND_BACK, GL_DIFFUSE) == GL_INVALID_ENUM
    assert error_of(glGetMaterialfv, GL_FRONT, GL_AMBIENT_AND_DIFFUSE) == GL_INVALID_ENUM
    assert_raises_gl(GL_INVALID_VALUE, glMaterialf, GL_BACK, GL_SHININESS, 200.0)


def lit_quad():
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    return read_rgba()[8, 8]


def test_terms_of_the_lighting_equation():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.25, 0.0, 0.6))
    c = lit_quad()
    # diffuse times n.L = 1; alpha is the diffuse alpha
    assert tuple(c) == (128, 64, 0, 153)
    glMaterialfv(GL_FRONT, GL_EMISSION, (0.0, 0.0, 0.5, 1.0))
    assert tuple(lit_quad()[:3]) == (128, 64, 128)
    # specular: n.h = 1 for the light and the viewer on the normal: adds the specular colour
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.25, 0.25, 0.25, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    assert tuple(lit_quad()[:3]) == (191, 128, 191)
    # the sum clamps to 1
    glMaterialfv(GL_FRONT, GL_EMISSION, (1.0, 1.0, 1.0, 1.0))
    assert tuple(lit_quad()[:3]) == (255, 255, 255)


def test_allowed_between_begin_and_end():
    # Recorded for the whole primitive (see glemu/lighting.py).
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    with c_errors():
        glBegin(GL_QUADS)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.0, 1.0, 0.0, 1.0))
        glNormal3f(0.0, 0.0, 1.0)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            glVertex2f(x, y)
        glEnd()
        assert glGetError() == GL_NO_ERROR
    assert tuple(read_rgba()[8, 8][:3]) == (0, 255, 0)
