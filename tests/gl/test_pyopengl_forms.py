"""PyOpenGL's generic forms, typed image variants, ctypes arrays and colour-index calls
(glemu/pyopengl_names.py), and short vectors for colour parameters (_call.pad_vector)."""
import ctypes

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.fixture(autouse=True)
def _ctx():
    new_ctx(8, 8)


def _matrix():
    return np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4)


def test_glRotate_glTranslate_glScale_are_the_d_forms():
    glLoadIdentity()
    glTranslate(1, 2, 3)
    glRotate(90, 0, 0, 1)
    glScale(2, 2, 2)
    a = _matrix()
    glLoadIdentity()
    glTranslated(1, 2, 3)
    glRotated(90, 0, 0, 1)
    glScaled(2, 2, 2)
    assert np.allclose(a, _matrix())


def test_glNormal_glTexCoord_glRasterPos_glColor_glVertex():
    glNormal(0.0, 1.0, 0.0)
    assert np.allclose(glGetFloatv(GL_CURRENT_NORMAL), (0, 1, 0))
    glTexCoord(0.25, 0.5)
    assert np.allclose(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), (0.25, 0.5, 0, 1))
    glColor((0.5, 0.25, 1.0))
    assert np.allclose(glGetFloatv(GL_CURRENT_COLOR), (0.5, 0.25, 1.0, 1.0))
    glColor(GLfloat_4(0.1, 0.2, 0.3, 0.4))
    assert np.allclose(glGetFloatv(GL_CURRENT_COLOR), (0.1, 0.2, 0.3, 0.4))
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRasterPos((0.0, 0.0))
    assert np.allclose(glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2], (4, 4))
    glBegin(GL_POINTS)
    glVertex(0.0, 0.0)
    glVertex(GLdouble_3(0.0, 0.0, 0.0))
    glEnd()


def test_glTexParameter_dispatches_on_the_value():
    glBindTexture(GL_TEXTURE_2D, 1)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    assert glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER) == GL_NEAREST
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5)
    assert np.isclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY), 0.5)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0.25, 0.5, 0.75, 1.0))
    assert np.allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), (0.25, 0.5, 0.75, 1.0))


def test_ctypes_arrays_are_accepted_by_vector_calls():
    assert GLfloat_4 is not None and issubclass(GLfloat_4, ctypes.Array) and GLfloat_4._length_ == 4
    glLightfv(GL_LIGHT1, GL_DIFFUSE, GLfloat_4(0.1, 0.2, 0.3, 0.4))
    assert np.allclose(glGetLightfv(GL_LIGHT1, GL_DIFFUSE), (0.1, 0.2, 0.3, 0.4))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (GLfloat * 4)(1, 1, 1, 1))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_SPECULAR), (1, 1, 1, 1))
    glLight(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0)
    assert np.isclose(glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT), 3.0)


def test_typed_draw_and_read_pixels():
    # PyOpenGL's convention: width = shape[0], height = shape[1] of the array.
    img = np.zeros((8, 8, 4), np.uint8)
    img[..., 0] = 255
    img[..., 3] = 255
    glRasterPos2i(-1, -1)
    glDrawPixelsub(GL_RGBA, img)
    out = np.asarray(glReadPixelsub(0, 0, 8, 8, GL_RGBA)).reshape(8, 8, 4)
    assert (out[..., 0] == 255).all() and (out[..., 1] == 0).all()
    f = np.asarray(glReadPixelsf(0, 0, 8, 8, GL_RED)).reshape(-1)
    assert np.allclose(f, 1.0)


def test_typed_tex_image_and_get_tex_image():
    glBindTexture(GL_TEXTURE_2D, 2)
    img = np.full((4, 2, 3), 0.5, np.float32)            # width 4, height 2
    glTexImage2Df(GL_TEXTURE_2D, 0, GL_RGB, 0, GL_RGB, img)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 4
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT) == 2
    glTexSubImage2Dub(GL_TEXTURE_2D, 0, 0, 0, GL_RGB, np.full((1, 1, 3), 255, np.uint8))
    got = np.asarray(glGetTexImageub(GL_TEXTURE_2D, 0, GL_RGB)).reshape(-1, 3)
    assert tuple(got[0]) == (255, 255, 255) and tuple(got[1]) in ((127, 127, 127), (128, 128, 128))


@pytest.mark.parametrize("fmt", [GL_RGB5, GL_RGBA4, GL_ALPHA12, GL_LUMINANCE6_ALPHA2, GL_INTENSITY16,
                                 GL_RGB10_A2, GL_RGBA2])
def test_sized_internal_formats_of_gl_1_1(fmt):
    glBindTexture(GL_TEXTURE_2D, 3)
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(16))
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == fmt


def test_colour_index_calls_are_harmless_in_rgba():
    glIndexi(3)
    glIndexfv((2.0,))
    glClearIndex(1.0)
    glIndexMask(0xFF)
    glBegin(GL_POINTS)
    glIndexf(1.0)
    glEnd()
    assert glInitGl10VERSION() and glInitGl11VERSION()


# --- short vectors ------------------------------------------------------------------------
def test_short_light_colour_takes_alpha_1():
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.7, 0.7, 0.7))
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_AMBIENT), (0.7, 0.7, 0.7, 1.0))
    glLightfv(GL_LIGHT2, GL_SPECULAR, [0.5])
    assert np.allclose(glGetLightfv(GL_LIGHT2, GL_SPECULAR), (0.5, 0.0, 0.0, 1.0))
    glLightiv(GL_LIGHT3, GL_DIFFUSE, (2 ** 31 - 1, 0, 0))
    assert np.allclose(glGetLightfv(GL_LIGHT3, GL_DIFFUSE), (1.0, 0.0, 0.0, 1.0))


def test_short_light_position_takes_the_initial_w():
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0))
    assert np.allclose(glGetLightfv(GL_LIGHT0, GL_POSITION), (1.0, 2.0, 3.0, 0.0))


def test_short_material_and_light_model_colours():
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.1, 0.2, 0.3))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.1, 0.2, 0.3, 1.0))
    glMaterial(GL_FRONT, GL_EMISSION, (0.4, 0.4, 0.4))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_EMISSION), (0.4, 0.4, 0.4, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3))
    assert np.allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), (0.3, 0.3, 0.3, 1.0))


def test_short_fog_env_and_border_colours_are_opaque():
    glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.5))
    assert np.allclose(glGetFloatv(GL_FOG_COLOR), (0.5, 0.5, 0.5, 1.0))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.4, 0.6))
    assert np.allclose(glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR), (0.2, 0.4, 0.6, 1.0))
    glBindTexture(GL_TEXTURE_2D, 4)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1.0, 0.0, 0.0))
    assert np.allclose(glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR), (1.0, 0.0, 0.0, 1.0))


def test_short_vector_lights_a_quad():
    """The PyOpenGL program's call draws: a lit quad with a 3-component ambient."""
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.0, 0.0, 0.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.7, 0.7, 0.7))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (1.0, 1.0, 1.0))
    glRectf(-1, -1, 1, 1)
    px = np.asarray(glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE)).reshape(-1)
    assert abs(int(px[0]) - 178) <= 1


def test_empty_vector_is_still_invalid_value():
    from glhelpers import error_of
    assert error_of(glLightfv, GL_LIGHT0, GL_AMBIENT, ()) == GL_INVALID_VALUE
    assert error_of(glFogfv, GL_FOG_COLOR, ()) == GL_INVALID_VALUE


def test_as_8_bit_is_pyopengls():
    """OpenGL.GL and OpenGL.GLUT export as_8_bit; PyOpenGL-Demo's gears.py compares its
    keyboard callback's key with as_8_bit("z")."""
    for x in ("z", b"Z", "\u00e9", 3, 2.5):
        assert isinstance(as_8_bit(x), bytes)
    assert (as_8_bit("z"), as_8_bit(b"Z"), as_8_bit("\u00e9"), as_8_bit(3)) == (b"z", b"Z", b"\xc3\xa9", b"3")
    real = pytest.importorskip("OpenGL._bytes", reason="PyOpenGL absent: nothing to compare with")
    for x in ("z", b"Z", "\u00e9", 3, 2.5, "\u00e9", "latin"):
        assert as_8_bit(x) == real.as_8_bit(x)
    assert as_8_bit("\u00e9", "latin-1") == real.as_8_bit("\u00e9", "latin-1") == b"\xe9"
