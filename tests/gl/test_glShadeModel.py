"""glShadeModel: GL_SMOOTH interpolates colours at pixel centres, GL_FLAT takes the provoking vertex's.

Spec (GL 1.5, 2.14.7, Table 2.12): the flat colour of primitive i comes from vertex
POINTS i, LINES 2i, LINE_STRIP i+1, LINE_LOOP i+1 (the closing segment: vertex 1),
TRIANGLES 3i, TRIANGLE_STRIP i+2, TRIANGLE_FAN i+2, QUADS 4i, QUAD_STRIP 2i+2, POLYGON 1
(1-based). Checked on Mesa 22.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, enum, error_of, new_ctx, pixel_space, read_rgba

W, H = 16, 12
COLS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]

# mode, vertices, [(pixel (x, y), index of the vertex whose colour it must have)]
FLAT_CASES = [
    ("GL_TRIANGLES", [(1, 1), (5, 1), (1, 5)], [((2, 1), 2), ((1, 3), 2)]),
    ("GL_POLYGON", [(1, 1), (5, 1), (5, 5), (1, 5)], [((2, 1), 0), ((4, 4), 0)]),
    ("GL_QUADS", [(1, 1), (5, 1), (5, 5), (1, 5)], [((2, 1), 3), ((4, 4), 3)]),
    ("GL_TRIANGLE_STRIP", [(1, 1), (5, 1), (1, 5), (5, 5)], [((2, 1), 2), ((4, 4), 3)]),
    ("GL_TRIANGLE_FAN", [(1, 1), (5, 1), (5, 5), (1, 5)], [((4, 1), 2), ((1, 4), 3)]),
    ("GL_QUAD_STRIP", [(1, 1), (5, 1), (1, 5), (5, 5)], [((2, 1), 3), ((4, 4), 3)]),
    ("GL_LINES", [(1.5, 1.5), (5.5, 1.5)], [((1, 1), 1), ((4, 1), 1)]),
    ("GL_LINE_STRIP", [(1.5, 1.5), (5.5, 1.5), (5.5, 5.5)], [((2, 1), 1), ((5, 3), 2)]),
    ("GL_LINE_LOOP", [(1.5, 1.5), (5.5, 1.5), (5.5, 5.5)], [((2, 1), 1), ((5, 3), 2), ((3, 3), 0)]),
    ("GL_POINTS", [(1.5, 1.5), (5.5, 1.5)], [((1, 1), 0), ((5, 1), 1)]),
]


@pytest.mark.parametrize("mode, verts, checks", FLAT_CASES, ids=[c[0] for c in FLAT_CASES])
def test_flat_provoking_vertex(mode, verts, checks):
    new_ctx(W, H)
    pixel_space()
    glShadeModel(GL_FLAT)
    glBegin(enum(mode))
    for c, v in zip(COLS, verts):
        glColor3ub(*c)
        glVertex2f(*v)
    glEnd()
    img = read_rgba()
    for (x, y), i in checks:
        assert tuple(img[y, x, :3]) == COLS[i], f"{mode} pixel ({x},{y}): {img[y, x, :3]} != vertex {i} {COLS[i]}"


def test_smooth_interpolates_at_pixel_centres():
    new_ctx(W, H)
    pixel_space()
    glBegin(GL_QUADS)
    glColor3f(0, 0, 0)
    glVertex2f(0, 0)
    glColor3f(1, 0, 0)
    glVertex2f(W, 0)
    glVertex2f(W, H)
    glColor3f(0, 0, 0)
    glVertex2f(0, H)
    glEnd()
    red = read_rgba()[..., 0]
    want = (np.arange(W) + 0.5) / W * 255
    assert (np.abs(red - want[None, :]) <= 1.0).all(), red[0]


def test_smooth_is_default_and_flat_differs():
    new_ctx(W, H)
    assert int(glGetIntegerv(GL_SHADE_MODEL)) == GL_SMOOTH
    pixel_space()
    for model in (GL_SMOOTH, GL_FLAT):
        glShadeModel(model)
        assert int(glGetIntegerv(GL_SHADE_MODEL)) == model
        glClear(GL_COLOR_BUFFER_BIT)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0)
        glVertex2f(0, 0)
        glColor3f(0, 1, 0)
        glVertex2f(W, 0)
        glColor3f(0, 0, 1)
        glVertex2f(0, H)
        glEnd()
        px = read_rgba()[1, 1, :3]
        if model == GL_FLAT:
            assert tuple(px) == (0, 0, 255)
        else:   # barycentric weights at the centre (1.5, 1.5)
            g, b = 1.5 / W, 1.5 / H
            assert (np.abs(px - np.array([1 - g - b, g, b]) * 255) <= 1.0).all(), px


@pytest.mark.parametrize("bad", [0x0404, 0x1D02, 0x1234])
def test_bad_mode(ctx, bad):
    glShadeModel(GL_FLAT)
    assert_raises_gl(GL_INVALID_ENUM, glShadeModel, bad)
    assert error_of(glShadeModel, bad) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_SHADE_MODEL)) == GL_FLAT
