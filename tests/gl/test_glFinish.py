"""glFinish / glFlush: glFinish returns once every earlier command has taken full effect on the
framebuffer (GL 1.5, 5.5). glemu may batch draws, so the framebuffer planes themselves
(ctx.fb) are checked here after glFinish, not through glReadPixels (which flushes on its own)."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, full_quad, new_ctx, pixel_space, read_stencil


def test_finish_completes_draws_into_the_framebuffer():
    c = new_ctx(8, 6)
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glColor4ub(10, 20, 30, 40)
    for _ in range(3):
        full_quad()
    glRecti(0, 0, 2, 2)
    assert glFinish() is None
    stencil = c.fb.stencil_values()
    want = np.full((6, 8), 3)
    want[0:2, 0:2] = 4
    assert (stencil == want).all()
    assert (c.fb.colors[-1] == (10, 20, 30, 40)).all()


def test_finish_completes_clears():
    c = new_ctx(8, 6)
    glClearStencil(9)
    glClearColor(1, 0, 0, 1)
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT)
    glFinish()
    assert (c.fb.stencil_values() == 9).all()
    assert (c.fb.colors[-1] == (255, 0, 0, 255)).all()


def test_flush_returns_and_drawing_goes_on():
    new_ctx(8, 6)
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    full_quad()
    assert glFlush() is None
    full_quad()
    glFlush()
    glFlush()
    assert (read_stencil() == 2).all()


def test_no_errors(ctx):
    with c_errors():
        glFinish()
        glFlush()
        glFinish()
        assert glGetError() == GL_NO_ERROR
