"""glLightf/i/fv/iv and glGetLightfv/iv: defaults, the modelview at call time for
GL_POSITION and GL_SPOT_DIRECTION, integer colour mapping, and the spec's errors
(GL 1.5 2.14.1-2.14.2; values checked on Mesa 22)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors, error_of, new_ctx, read_rgba


def test_defaults():
    new_ctx()
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), (1, 1, 1, 1))
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_SPECULAR), (1, 1, 1, 1))
    for light in range(GL_LIGHT1, GL_LIGHT7 + 1):
        assert np.allclose(glGetLightfv(light, GL_DIFFUSE), (0, 0, 0, 1))
        assert np.allclose(glGetLightfv(light, GL_SPECULAR), (0, 0, 0, 1))
    assert np.allclose(glGetLightfv(GL_LIGHT3, GL_AMBIENT), (0, 0, 0, 1))
    assert np.allclose(glGetLightfv(GL_LIGHT3, GL_POSITION), (0, 0, 1, 0))
    assert np.allclose(glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION), (0, 0, -1))
    assert glGetLightfv(GL_LIGHT3, GL_SPOT_EXPONENT) == 0.0
    assert glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF) == 180.0
    assert glGetLightfv(GL_LIGHT3, GL_CONSTANT_ATTENUATION) == 1.0
    assert glGetLightfv(GL_LIGHT3, GL_LINEAR_ATTENUATION) == 0.0
    assert glGetLightfv(GL_LIGHT3, GL_QUADRATIC_ATTENUATION) == 0.0
    assert glGetIntegerv(GL_MAX_LIGHTS) == 8
    assert not glIsEnabled(GL_LIGHTING) and not glIsEnabled(GL_LIGHT0)


def test_position_and_spot_direction_use_modelview_at_call():
    new_ctx()
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(1, 2, 3)
    glScalef(2, 2, 2)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 1))
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (1, 0, 0))
    glLightfv(GL_LIGHT1, GL_POSITION, [0, 1, 0, 0])
    glLoadIdentity()     # later changes do not move the light
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (3, 4, 5, 1))
    # the direction goes through the upper 3x3 only, and is not renormalised
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION), (2, 0, 0))
    assert np.allclose(glGetLightfv(GL_LIGHT1, GL_POSITION), (0, 2, 0, 0))


def test_scalar_forms_and_results():
    new_ctx()
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 12.5)
    glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 45)
    glLightfv(GL_LIGHT2, GL_LINEAR_ATTENUATION, [0.25])
    glLight(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.5)
    glLight(GL_LIGHT2, GL_AMBIENT, (0.1, 0.2, 0.3, 0.4))
    r = glGetLightfv(GL_LIGHT2, GL_SPOT_EXPONENT)
    assert r == np.float32(12.5) and np.ndim(r) == 0
    assert glGetLightiv(GL_LIGHT2, GL_SPOT_CUTOFF) == 45
    assert glGetLightfv(GL_LIGHT2, GL_LINEAR_ATTENUATION) == 0.25
    assert glGetLightfv(GL_LIGHT2, GL_QUADRATIC_ATTENUATION) == 0.5
    assert np.allclose(glGetLightfv(GL_LIGHT2, GL_AMBIENT), (0.1, 0.2, 0.3, 0.4))
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180.0)
    assert glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF) == 180.0


def test_integer_colours_map_to_unit_range():
    new_ctx()
    glLightiv(GL_LIGHT1, GL_DIFFUSE, (2 ** 30, 0, -2 ** 31, 2 ** 31 - 1))
    assert np.allclose(glGetLightfv(GL_LIGHT1, GL_DIFFUSE), (0.5, 0.0, -1.0, 1.0), atol=1e-6)
    # and back: colours read as integers span the integer range (Mesa: 1.0 -> 2^31 - 1)
    assert list(glGetLightiv(GL_LIGHT0, GL_DIFFUSE)) == [2 ** 31 - 1] * 4
    # positions are not colours: integers are taken as they are
    glLightiv(GL_LIGHT1, GL_POSITION, (1, 2, 3, 1))
    assert list(glGetLightiv(GL_LIGHT1, GL_POSITION)) == [1, 2, 3, 1]


@pytest.mark.parametrize("pname, value", [
    (GL_SPOT_EXPONENT, -0.5), (GL_SPOT_EXPONENT, 128.5), (GL_SPOT_CUTOFF, -1.0),
    (GL_SPOT_CUTOFF, 90.5), (GL_SPOT_CUTOFF, 120.0), (GL_CONSTANT_ATTENUATION, -0.1),
    (GL_LINEAR_ATTENUATION, -1.0), (GL_QUADRATIC_ATTENUATION, -2.0)])
def test_invalid_values(pname, value):
    new_ctx()
    before = glGetLightfv(GL_LIGHT0, pname)
    assert error_of(glLightf, GL_LIGHT0, pname, value) == GL_INVALID_VALUE
    assert glGetLightfv(GL_LIGHT0, pname) == before   # no other effect
    assert_raises_gl(GL_INVALID_VALUE, glLightf, GL_LIGHT0, pname, value)


def test_limits_are_valid():
    new_ctx()
    for pname, value in ((GL_SPOT_EXPONENT, 0.0), (GL_SPOT_EXPONENT, 128.0), (GL_SPOT_CUTOFF, 0.0),
                         (GL_SPOT_CUTOFF, 90.0), (GL_CONSTANT_ATTENUATION, 0.0)):
        assert error_of(glLightf, GL_LIGHT0, pname, value) == GL_NO_ERROR


def test_invalid_enums():
    new_ctx()
    assert error_of(glLightf, GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0) == GL_INVALID_ENUM
    assert error_of(glLightfv, GL_TEXTURE_2D, GL_DIFFUSE, (1, 1, 1, 1)) == GL_INVALID_ENUM
    assert error_of(glLightfv, GL_LIGHT0, GL_SHININESS, (1,)) == GL_INVALID_ENUM
    # the scalar forms take only the scalar parameters
    assert error_of(glLightf, GL_LIGHT0, GL_DIFFUSE, 1.0) == GL_INVALID_ENUM
    assert error_of(glLighti, GL_LIGHT0, GL_POSITION, 1) == GL_INVALID_ENUM
    assert error_of(glGetLightfv, GL_LIGHT0 + 8, GL_DIFFUSE) == GL_INVALID_ENUM
    assert error_of(glGetLightfv, GL_LIGHT0, GL_EMISSION) == GL_INVALID_ENUM


def test_not_allowed_between_begin_and_end():
    new_ctx()
    with c_errors():
        glBegin(GL_TRIANGLES)
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT) == 0.0


def lit_quad(normal=(0.0, 0.0, 1.0)):
    glBegin(GL_QUADS)
    glNormal3f(*normal)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    return read_rgba()[8, 8]


def test_diffuse_and_ambient_terms():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    # default material: ambient 0.2 * model ambient 0.2 + diffuse 0.8 * n.L (1 here)
    assert tuple(lit_quad()[:3]) == (214, 214, 214)   # 0.84 * 255 = 214.2
    # a light from 60 degrees: n.L = 0.5
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, np.sqrt(3.0), 1.0, 0.0))
    assert tuple(lit_quad()[:3]) == (112, 112, 112)   # (0.04 + 0.4) * 255 = 112.2
    # the light behind the surface: ambient only
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, -1.0, 0.0))
    assert tuple(lit_quad()[:3]) == (10, 10, 10)


def test_positional_attenuation():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 2.0, 1.0))   # 2 units above the quad's centre
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25)
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0)
    # att = 1 / (0.25 * 4) = 1 at the centre: 0.8; the quad's corners get less, so the centre
    # pixel (interpolated) is a little below 0.8 * 255 but well above half of it
    c = int(lit_quad()[0])
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0)
    assert int(lit_quad()[0]) * 3 < c < 204


def test_spot_cutoff_excludes_the_surface():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 4.0, 1.0))   # corners 19.5 degrees off axis
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0.0, 0.0, 1.0))   # pointing away
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0)
    assert tuple(lit_quad()[:3]) == (0, 0, 0)
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))  # towards the quad
    assert lit_quad()[0] > 100


def test_a_ctypes_scalar_reads_as_its_value():
    """PyOpenGL takes a ctypes scalar for a pointer argument (GLfloat(45.0) for a float*)."""
    new_ctx()
    glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, GLfloat(45.0))
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 45.0
    glLightiv(GL_LIGHT1, GL_SPOT_EXPONENT, GLint(3))
    assert glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT) == 3.0
    assert error_of(glLightfv, GL_LIGHT0, GL_SPOT_CUTOFF, GLfloat(95.0)) == GL_INVALID_VALUE
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 45.0
