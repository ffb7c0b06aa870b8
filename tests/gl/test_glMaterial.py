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
    # Before the first vertex: it applies to all of the primitive's vertices.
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


def _lit_points(calls_between):
    """Points at pixels (2, 8), (6, 8), (10, 8), (14, 8) lit by LIGHT0 (along +z), normal
    tilted so that n.L = n.h = 0.8; calls_between[k]() runs before point k, inside glBegin."""
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 1))
    glNormal3f(0.0, 0.6, 0.8)
    glBegin(GL_POINTS)
    for k, call in enumerate(calls_between):
        call()
        glVertex2f(-1 + (2 + 4 * k + 0.5) / 8, (8.5 / 8) - 1)
    glEnd()
    return [tuple(read_rgba()[8, 2 + 4 * k][:3]) for k in range(len(calls_between))]


def test_material_inside_begin_applies_to_the_following_vertices():
    # Spec 2.13.2: the current material changes for the vertices after the call.
    nothing = lambda: None   # noqa: E731
    red = lambda: glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))   # noqa: E731
    green = lambda: glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 1, 0, 1))   # noqa: E731
    got = _lit_points([nothing, red, nothing, green])
    assert got == [(0, 0, 0), (204, 0, 0), (204, 0, 0), (0, 204, 0)]
    assert tuple(glGetMaterialfv(GL_FRONT, GL_DIFFUSE)) == (0, 1, 0, 1)   # the last one stays


def test_shininess_and_specular_inside_begin():
    # Specular term (n.h)^s * s_cm: 0.8^1 = 0.8, 0.8^10 = 0.107 (Mesa 22's llvmpipe crashes
    # on GL_SHININESS inside glBegin/glEnd, so this is checked against the formula only).
    def spec(s):
        return lambda: (glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1)), glMaterialf(GL_FRONT, GL_SHININESS, s))
    got = _lit_points([spec(1.0), spec(10.0), lambda: glMaterialfv(GL_FRONT, GL_SPECULAR, (0, 0, 1, 1))])
    assert got == [(204, 204, 204), (27, 27, 27), (0, 0, 27)]


def test_color_material_inside_begin_follows_each_vertex():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glNormal3f(0.0, 0.0, 1.0)
    glBegin(GL_POINTS)
    for k, c in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        glColor3f(*c)
        glMaterialfv(GL_FRONT, GL_EMISSION, (0, 0, 0.2 * k, 1))
        glVertex2f(-1 + (2 + 4 * k + 0.5) / 8, (8.5 / 8) - 1)
    glEnd()
    got = [tuple(read_rgba()[8, 2 + 4 * k][:3]) for k in range(3)]
    assert got == [(255, 0, 0), (0, 255, 51), (0, 0, 255)]


def test_a_ctypes_scalar_reads_as_its_value():
    """PyOpenGL takes a ctypes scalar where the C call takes a pointer, as PyOpenGL-Demo's
    GLUT/tom/cone.py does with glMaterialfv(GL_FRONT, GL_SHININESS, GLfloat(50.0))."""
    new_ctx()
    glMaterialfv(GL_FRONT, GL_SHININESS, GLfloat(50.0))
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 50.0
    glMaterialiv(GL_BACK, GL_SHININESS, GLint(7))
    assert glGetMaterialfv(GL_BACK, GL_SHININESS) == 7.0
    # Out of range the same way as a Python float: GL_INVALID_VALUE, material untouched.
    assert error_of(glMaterialfv, GL_FRONT, GL_SHININESS, GLfloat(200.0)) == GL_INVALID_VALUE
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 50.0
