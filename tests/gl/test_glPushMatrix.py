"""glPushMatrix / glPopMatrix: one stack per matrix mode (GL 1.5, 2.11.2).

Depth limits: GL_MAX_MODELVIEW_STACK_DEPTH >= 32, GL_MAX_PROJECTION_STACK_DEPTH >= 2,
GL_MAX_TEXTURE_STACK_DEPTH >= 2 (Mesa 22: 32, 32, 10). Pushing a full stack is
GL_STACK_OVERFLOW, popping the last entry GL_STACK_UNDERFLOW; neither changes anything.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, error_of

MODES = [("GL_MODELVIEW", "GL_MODELVIEW_MATRIX", "GL_MODELVIEW_STACK_DEPTH", "GL_MAX_MODELVIEW_STACK_DEPTH", 32),
         ("GL_PROJECTION", "GL_PROJECTION_MATRIX", "GL_PROJECTION_STACK_DEPTH", "GL_MAX_PROJECTION_STACK_DEPTH", 2),
         ("GL_TEXTURE", "GL_TEXTURE_MATRIX", "GL_TEXTURE_STACK_DEPTH", "GL_MAX_TEXTURE_STACK_DEPTH", 2)]


def _m(pname):
    return np.asarray(glGetDoublev(getattr(glemu, pname)), np.float64).ravel()


def _depth(pname):
    return int(glGetIntegerv(getattr(glemu, pname)))


@pytest.mark.parametrize("mode, mat, depth, maxdepth, minimum", MODES, ids=[m[0] for m in MODES])
def test_push_copies_pop_restores(ctx, mode, mat, depth, maxdepth, minimum):
    glMatrixMode(getattr(glemu, mode))
    assert _depth(depth) == 1
    glTranslatef(1, 2, 3)
    before = _m(mat)
    glPushMatrix()
    assert _depth(depth) == 2
    assert (_m(mat) == before).all()           # the new top is a copy
    glScalef(2, 2, 2)
    assert not (_m(mat) == before).all()
    glPopMatrix()
    assert _depth(depth) == 1
    assert (_m(mat) == before).all()


@pytest.mark.parametrize("mode, mat, depth, maxdepth, minimum", MODES, ids=[m[0] for m in MODES])
def test_overflow_and_underflow(ctx, mode, mat, depth, maxdepth, minimum):
    glMatrixMode(getattr(glemu, mode))
    limit = _depth(maxdepth)
    assert limit >= minimum
    for i in range(limit - 1):
        glTranslatef(1, 0, 0)
        glPushMatrix()
    assert _depth(depth) == limit
    top = _m(mat)
    assert_raises_gl(GL_STACK_OVERFLOW, glPushMatrix)
    assert error_of(glPushMatrix) == GL_STACK_OVERFLOW
    assert _depth(depth) == limit and (_m(mat) == top).all()
    for i in range(limit - 1):
        glPopMatrix()
    assert _depth(depth) == 1
    bottom = _m(mat)
    assert_raises_gl(GL_STACK_UNDERFLOW, glPopMatrix)
    assert error_of(glPopMatrix) == GL_STACK_UNDERFLOW
    assert _depth(depth) == 1 and (_m(mat) == bottom).all()


def test_modelview_limit_at_least_32(ctx):
    assert _depth("GL_MAX_MODELVIEW_STACK_DEPTH") >= 32
    for _ in range(31):
        glPushMatrix()
    assert error_of(glGetError) == GL_NO_ERROR
    assert _depth("GL_MODELVIEW_STACK_DEPTH") == 32


def test_stacks_are_independent(ctx):
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glPushMatrix()
    glMatrixMode(GL_PROJECTION)
    assert _depth("GL_PROJECTION_STACK_DEPTH") == 1
    assert error_of(glPopMatrix) == GL_STACK_UNDERFLOW
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()
    assert _depth("GL_MODELVIEW_STACK_DEPTH") == 2


def test_error_codes():
    assert (GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW) == (0x0503, 0x0504)
