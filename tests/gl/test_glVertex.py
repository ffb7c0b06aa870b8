"""glVertex{2,3,4}{f,d,i,s}[v]: each form puts a point where it says (GL 1.5, 2.7).

glVertex2* sets z = 0, w = 1; glVertex3* sets w = 1; glVertex4* gives w, divided out after
clipping. The v forms take a sequence or a numpy array (PyOpenGL's convention).
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, pixel_space, read_depth, read_rgba

W, H = 16, 12


def _setup():
    new_ctx(W, H)
    pixel_space()
    glTranslatef(0.5, 0.5, 0.0)           # integer vertices land on pixel centres
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glColor3f(1, 1, 1)


def _args(size, x, y, z, integer):
    if size == 2:
        return (x, y)
    if size == 3:
        return (x, y, z)
    return (2 * x, 2 * y, 2 * z, 2)          # w = 2: the same point after the divide


VARIANTS = [(size, t, v) for size in (2, 3, 4) for t in "fdis" for v in ("", "v")]


@pytest.mark.parametrize("size, t, v", VARIANTS, ids=[f"glVertex{s}{t}{v}" for s, t, v in VARIANTS])
def test_variant_places_point(size, t, v):
    _setup()
    name = f"glVertex{size}{t}{v}"
    fn = getattr(glemu, name)
    integer = t in "is"
    x, y = 5, 7
    z = 0 if integer else 0.5
    args = _args(size, x, y, z, integer)
    glBegin(GL_POINTS)
    if v:
        fn(list(args))
    else:
        fn(*args)
    glEnd()
    red = read_rgba()[..., 0]
    assert red[y, x] == 255 and red.sum() == 255, f"{name}{args}: lit {np.argwhere(red)[:, ::-1].tolist()}"
    want_depth = 0.5 if size == 2 else (z + 1) / 2
    assert read_depth()[y, x] == pytest.approx(want_depth, abs=1e-6)


@pytest.mark.parametrize("name, arr", [("glVertex2fv", np.array([3, 4], np.float32)),
                                       ("glVertex3dv", np.array([3, 4, 0.0])),
                                       ("glVertex4iv", np.array([6, 8, 0, 2], np.int32)),
                                       ("glVertex2sv", np.array([3, 4], np.int16)),
                                       ("glVertex3fv", (3.0, 4.0, 0.0))])
def test_v_forms_take_arrays(name, arr):
    _setup()
    glBegin(GL_POINTS)
    getattr(glemu, name)(arr)
    glEnd()
    red = read_rgba()[..., 0]
    assert red[4, 3] == 255 and red.sum() == 255


def test_negative_w_point_is_the_same_point():
    """(x, y, z, w) and (-x, -y, -z, -w) are the same projective point; with the default clip
    volume -w <= x, y, z <= w a negative w means it is clipped away (GL 1.5, 2.11)."""
    _setup()
    glBegin(GL_POINTS)
    glVertex4f(-10, -14, 0, -2)
    glEnd()
    assert read_rgba()[..., 0].sum() == 0


def test_vertices_outside_window_are_clipped():
    _setup()
    glBegin(GL_POINTS)
    glVertex2i(-1, 3)
    glVertex2i(W, 3)
    glVertex2i(3, H + 5)
    glEnd()
    assert read_rgba()[..., 0].sum() == 0
