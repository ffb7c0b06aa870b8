"""glMatrixMode, glLoadIdentity, glLoadMatrix{f,d}, glMultMatrix{f,d} (GL 1.5, 2.11.2).

Matrices are given and returned column-major, as in C: element 12..14 is the translation.
glMultMatrix post-multiplies: C = C * M, so M acts on vertices first. Queries return the
16 values as PyOpenGL does (a 4x4 array whose row i is column i of the matrix).
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of, new_ctx, read_rgba

A = np.arange(1, 17, dtype=np.float64)          # column-major storage
B = np.array([2, 0, 1, 0, 0, 3, 0, 0, -1, 0, 1, 0, 5, -2, 0.5, 1], np.float64)


def math(colmajor):
    """Column-major storage -> the matrix as written on paper."""
    return np.asarray(colmajor, np.float64).reshape(4, 4).T


def stored(matrix):
    return matrix.T.ravel()


def get(pname=None):
    if pname is None:
        mode = int(glGetIntegerv(GL_MATRIX_MODE))
        pname = {GL_MODELVIEW: GL_MODELVIEW_MATRIX, GL_PROJECTION: GL_PROJECTION_MATRIX,
                 GL_TEXTURE: GL_TEXTURE_MATRIX}[mode]
    return np.asarray(glGetDoublev(pname), np.float64).ravel()


def test_default_mode_and_identities(ctx):
    assert int(glGetIntegerv(GL_MATRIX_MODE)) == GL_MODELVIEW
    for p in (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX):
        assert (get(p) == np.eye(4).ravel()).all()


def test_query_shape_is_pyopengl_4x4(ctx):
    glLoadMatrixd(A)
    m = np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX))
    assert m.shape == (4, 4)
    assert list(m[3]) == [13, 14, 15, 16]        # row 3 holds the fourth column: the translation


@pytest.mark.parametrize("load", ["glLoadMatrixf", "glLoadMatrixd"])
def test_load_matrix(ctx, load):
    getattr(glemu, load)(list(A))
    assert (get() == A).all()
    getattr(glemu, load)(A.reshape(4, 4))        # a 4x4 array is taken in memory order, as PyOpenGL does
    assert (get() == A).all()


@pytest.mark.parametrize("mult", ["glMultMatrixf", "glMultMatrixd"])
def test_mult_matrix_post_multiplies(ctx, mult):
    glLoadMatrixd(A)
    getattr(glemu, mult)(B)
    assert np.allclose(get(), stored(math(A) @ math(B)))


def test_load_identity_only_current_mode(ctx):
    glMatrixMode(GL_PROJECTION)
    glLoadMatrixf(A)
    glMatrixMode(GL_MODELVIEW)
    glLoadMatrixf(B)
    glLoadIdentity()
    assert (get(GL_MODELVIEW_MATRIX) == np.eye(4).ravel()).all()
    assert (get(GL_PROJECTION_MATRIX) == A).all()


def test_texture_mode_is_separate(ctx):
    glMatrixMode(GL_TEXTURE)
    assert int(glGetIntegerv(GL_MATRIX_MODE)) == GL_TEXTURE
    glLoadMatrixd(B)
    assert (get(GL_TEXTURE_MATRIX) == B).all()
    assert (get(GL_MODELVIEW_MATRIX) == np.eye(4).ravel()).all()


def test_loaded_matrix_moves_geometry():
    """Column-major translation in elements 12, 13: a point at the origin lands at NDC (0.5, -0.5)."""
    new_ctx(16, 12)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    m = np.eye(4)
    m[3, 0], m[3, 1] = 0.5 + 1 / 32, -0.5 + 1 / 24     # the centre of pixel (12, 3)
    glLoadMatrixf(m.ravel())
    glBegin(GL_POINTS)
    glVertex2f(0, 0)
    glEnd()
    red = read_rgba()[..., 0]
    assert red[3, 12] == 255 and red.sum() == 255


def test_projection_times_modelview_order():
    """The vertex goes through modelview first, then projection: P * M * v."""
    new_ctx(16, 12)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glScalef(0.5, 0.5, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(1.0 + 1 / 16, 1.0 + 1 / 12, 0)       # then scaled by 1/2: NDC (0.53125, 0.541666)
    glBegin(GL_POINTS)
    glVertex2f(0, 0)
    glEnd()
    red = read_rgba()[..., 0]
    # window x = (0.53125 + 1) * 8 = 12.25, y = (0.5416 + 1) * 6 = 9.25
    assert red[9, 12] == 255 and red.sum() == 255


@pytest.mark.parametrize("bad", [0x0404, 0x1703, 0x1234])
def test_bad_mode_invalid_enum_no_effect(ctx, bad):
    glMatrixMode(GL_PROJECTION)
    assert_raises_gl(GL_INVALID_ENUM, glMatrixMode, bad)
    assert error_of(glMatrixMode, bad) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_MATRIX_MODE)) == GL_PROJECTION
