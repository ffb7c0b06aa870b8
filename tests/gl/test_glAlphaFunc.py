"""glAlphaFunc and GL_ALPHA_TEST: alpha FUNC ref, before the stencil and depth tests.

Spec (GL 1.5, 4.1.4): ref is clamped to [0, 1] and compared at the colour buffer's
precision; a fragment failing the alpha test is discarded before the stencil test, so it
applies no stencil op and writes no depth. Initial state ALWAYS, 0, disabled.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import (FUNC_NAMES, STENCIL_FUNCS, assert_raises_gl, enum, error_of, load_depth,
                       load_stencil, new_ctx, pixel_space, read_depth, read_rgba, read_stencil)

W, H = 16, 2
ALPHAS = np.arange(16) / 15.0        # 17 * i in 8 bits: exact, so EQUAL is well defined


def _draw_columns():
    for i, a in enumerate(ALPHAS):
        glColor4f(1.0, 1.0, 1.0, a)
        glRectf(i, 0, i + 1, H)


@pytest.mark.parametrize("func", FUNC_NAMES)
@pytest.mark.parametrize("ref", [7 / 15, 0.0, 1.0, 0.5])
def test_function(func, ref):
    new_ctx(W, H)
    pixel_space()
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(enum(func), ref)
    _draw_columns()
    # 0.5 lies between 7/15 and 8/15 whatever the rounding, so it too is unambiguous here
    passed = STENCIL_FUNCS[func](ALPHAS, np.full(16, ref))
    got = read_rgba()[0, :, 0]
    assert (got == np.where(passed, 255, 0)).all(), f"{func} ref {ref}: drawn columns {np.nonzero(got)[0]}"


def test_failing_fragments_do_no_stencil_or_depth_work():
    new_ctx(W, H)
    pixel_space()
    load_stencil(np.zeros((H, W)))
    load_depth(np.ones((H, W)))
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.5)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 5, 0xFF)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    for i, a in enumerate(ALPHAS):
        glColor4f(1.0, 1.0, 1.0, a)
        glBegin(GL_QUADS)
        for x, y in ((i, 0), (i + 1, 0), (i + 1, H), (i, H)):
            glVertex3f(x, y, -0.5)                       # window depth 0.25
        glEnd()
    passed = ALPHAS >= 0.5
    assert (read_stencil() == np.where(passed, 5, 0)[None, :]).all()
    assert np.allclose(read_depth(), np.where(passed, 0.25, 1.0)[None, :], atol=1e-6)


def test_disabled_means_no_test():
    new_ctx(W, H)
    pixel_space()
    glAlphaFunc(GL_NEVER, 0.0)
    _draw_columns()
    assert (read_rgba()[..., 0] == 255).all()


def test_defaults(ctx):
    assert not glIsEnabled(GL_ALPHA_TEST)
    assert int(glGetIntegerv(GL_ALPHA_TEST_FUNC)) == GL_ALWAYS
    assert float(glGetFloatv(GL_ALPHA_TEST_REF)) == 0.0


@pytest.mark.parametrize("ref, shown", [(0.25, 0.25), (1.5, 1.0), (-1.5, 0.0)])
def test_ref_clamped(ctx, ref, shown):
    glAlphaFunc(GL_GREATER, ref)
    assert int(glGetIntegerv(GL_ALPHA_TEST_FUNC)) == GL_GREATER
    assert float(glGetFloatv(GL_ALPHA_TEST_REF)) == pytest.approx(shown, abs=1e-7)


def test_ref_above_one_acts_as_one():
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_LESS, 3.0)      # clamped to 1: everything but alpha 1 passes
    _draw_columns()
    assert (read_rgba()[0, :, 0] == np.where(ALPHAS < 1.0, 255, 0)).all()


@pytest.mark.parametrize("bad", [0x0208, 0x01FF, 0x0B10])
def test_bad_func_invalid_enum_no_effect(ctx, bad):
    glAlphaFunc(GL_LEQUAL, 0.25)
    assert_raises_gl(GL_INVALID_ENUM, glAlphaFunc, bad, 0.5)
    assert error_of(glAlphaFunc, bad, 0.5) == GL_INVALID_ENUM
    assert int(glGetIntegerv(GL_ALPHA_TEST_FUNC)) == GL_LEQUAL
    assert float(glGetFloatv(GL_ALPHA_TEST_REF)) == pytest.approx(0.25)
