"""glColorMaterial and GL_COLOR_MATERIAL: the current colour takes the place of the named
material property per vertex (GL 1.5 2.14.3; checked on Mesa 22)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import error_of, new_ctx, read_rgba


def test_defaults_and_queries():
    new_ctx()
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE
    assert not glIsEnabled(GL_COLOR_MATERIAL)
    glColorMaterial(GL_BACK, GL_SPECULAR)
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_SPECULAR


def test_errors():
    new_ctx()
    assert error_of(glColorMaterial, GL_LEFT, GL_DIFFUSE) == GL_INVALID_ENUM
    assert error_of(glColorMaterial, GL_FRONT, GL_SHININESS) == GL_INVALID_ENUM
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE


def test_tracked_material_reads_as_current_colour():
    new_ctx()
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.5, 0.25, 0.125, 1.0)
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), (0.5, 0.25, 0.125, 1.0))
    assert np.allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), (0.8, 0.8, 0.8, 1.0))
    assert np.allclose(glGetMaterialfv(GL_FRONT, GL_AMBIENT), (0.2, 0.2, 0.2, 1.0))


@pytest.mark.parametrize("mode", [GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE, GL_EMISSION])
def test_per_vertex_colour_lights_the_vertex(mode):
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0, 0, 0, 1))
    glColorMaterial(GL_FRONT, mode)
    glEnable(GL_COLOR_MATERIAL)
    glShadeModel(GL_FLAT)
    glBegin(GL_TRIANGLES)
    glNormal3f(0.0, 0.0, 1.0)
    for colour, pts in (((1.0, 0.0, 0.0), ((-1, -1), (0, -1), (-1, 0))),
                        ((0.0, 0.5, 1.0), ((0, 0), (1, 0), (0, 1)))):
        glColor3f(*colour)
        for p in pts:
            glVertex2f(*p)
    glEnd()
    img = read_rgba()
    assert tuple(img[2, 2][:3]) == (255, 0, 0)
    assert tuple(img[10, 10][:3]) == (0, 128, 255)
    # the tracked property keeps the last colour once tracking stops
    glDisable(GL_COLOR_MATERIAL)
    row = {GL_DIFFUSE: GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE: GL_DIFFUSE, GL_EMISSION: GL_EMISSION}[mode]
    assert np.allclose(glGetMaterialfv(GL_FRONT, row), (0.0, 0.5, 1.0, 1.0))


def test_disabled_colour_material_ignores_colour():
    new_ctx()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex2f(x, y)
    glEnd()
    assert tuple(read_rgba()[8, 8][:3]) == (214, 214, 214)
