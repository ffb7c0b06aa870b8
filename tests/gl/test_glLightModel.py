"""glLightModelf/i/fv/iv: model ambient, local viewer, two-sided lighting (GL 1.5 2.14.1;
the queries as Mesa 22 answers them)."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import error_of, new_ctx, read_rgba


def test_defaults_and_queries():
    new_ctx()
    assert np.allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), (0.2, 0.2, 0.2, 1.0))
    assert glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER) == 0
    assert glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE) == 0
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.5, 0.25, 0.125, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 2.0)
    assert np.allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), (0.5, 0.25, 0.125, 1.0))
    assert glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER) == 1
    assert glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE) == 1
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, (2 ** 31 - 1, 0, 2 ** 30, 2 ** 31 - 1))
    assert np.allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), (1.0, 0.0, 0.5, 1.0), atol=1e-6)
    glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, [0.0])
    assert glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE) == 0


def test_errors():
    new_ctx()
    assert error_of(glLightModelf, GL_LIGHT_MODEL_AMBIENT, 1.0) == GL_INVALID_ENUM   # a vector
    assert error_of(glLightModelfv, GL_SHININESS, (1, 1, 1, 1)) == GL_INVALID_ENUM
    assert error_of(glLightModeli, GL_LIGHT0, 1) == GL_INVALID_ENUM


def quad(winding_ccw=True):
    pts = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    if not winding_ccw:
        pts = pts[::-1]
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for x, y in pts:
        glVertex2f(x, y)
    glEnd()
    return read_rgba()[8, 8]


def test_model_ambient_term():
    new_ctx()
    glEnable(GL_LIGHTING)        # no light enabled: emission + ambient * model ambient
    glMaterialfv(GL_FRONT, GL_AMBIENT, (1.0, 0.5, 0.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    assert tuple(quad()[:3]) == (128, 64, 0)


def test_two_side_back_material_and_negated_normal():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0, 1, 0, 1))
    # one-sided: a back face is lit with the front material and its normal as given
    assert tuple(quad(False)[:3]) == (255, 0, 0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
    # two-sided: back material, normal negated (facing away from the light: dark)
    assert tuple(quad(False)[:3]) == (0, 0, 0)
    assert tuple(quad(True)[:3]) == (255, 0, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, -1, 0))
    assert tuple(quad(False)[:3]) == (0, 255, 0)


def test_local_viewer_changes_the_highlight():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 0.0, 1.0, 0.0))
    glMatrixMode(GL_PROJECTION)
    glOrtho(0.49, 0.51, -0.01, 0.01, 0.5, 2.0)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0.5, 0.0, -1.0)    # the quad at (0.5, 0, -1) in eye coordinates
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-0.01, -0.01), (0.01, -0.01), (0.01, 0.01), (-0.01, 0.01)):
        glVertex2f(x, y)
    glEnd()
    infinite = read_rgba()[8, 8][0]
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-0.01, -0.01), (0.01, -0.01), (0.01, 0.01), (-0.01, 0.01)):
        glVertex2f(x, y)
    glEnd()
    local = read_rgba()[8, 8][0]
    # infinite viewer: h = L + (0, 0, 1), n.h = cos(22.5 degrees) = 0.924 -> 236
    assert infinite == 236
    # local viewer: V = unit(-0.5, 0, 1) turns h towards the normal, n.h = 0.987 -> 252
    assert local == 252
