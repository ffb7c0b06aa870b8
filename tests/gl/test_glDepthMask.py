"""glDepthMask: enables depth writes; the depth test itself still runs (GL 1.5, 4.2.2)."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import full_quad, load_depth, new_ctx, pixel_space, quad, read_depth, read_rgba

W, H = 8, 6


def test_default_and_query(ctx):
    assert bool(glGetBooleanv(GL_DEPTH_WRITEMASK)) is True
    glDepthMask(GL_FALSE)
    assert bool(glGetBooleanv(GL_DEPTH_WRITEMASK)) is False
    glDepthMask(GL_TRUE)
    assert bool(glGetBooleanv(GL_DEPTH_WRITEMASK)) is True


def test_masked_draw_tests_but_does_not_write():
    new_ctx(W, H)
    pixel_space()
    xs = np.mgrid[0:H, 0:W][1]
    load_depth(np.where(xs < 3, 0.25, 0.75))
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    glDepthMask(GL_FALSE)
    glColor3f(1, 1, 1)
    full_quad(z=0.0)                                     # depth 0.5
    assert (read_rgba()[..., 0] == np.where(xs < 3, 0, 255)).all()
    assert np.allclose(read_depth(), np.where(xs < 3, 0.25, 0.75), atol=1e-6)


def test_unmasked_draw_writes_and_later_draws_see_it():
    new_ctx(W, H)
    pixel_space()
    load_depth(np.full((H, W), 1.0))
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    glColor3f(1, 0, 0)
    quad(0, 0, 4, H, z=0.0)                              # depth 0.5 on the left half
    glDepthMask(GL_FALSE)
    glColor3f(0, 1, 0)
    full_quad(z=-0.5)                                    # depth 0.25: passes everywhere, writes nothing
    glDepthMask(GL_TRUE)
    glColor3f(0, 0, 1)
    full_quad(z=0.5)                                     # depth 0.75: passes on the right only
    c = read_rgba()
    assert (c[:, :4, 1] == 255).all() and (c[:, 4:, 2] == 255).all()
    d = read_depth()
    assert np.allclose(d[:, :4], 0.5, atol=1e-6) and np.allclose(d[:, 4:], 0.75, atol=1e-6)


def test_mask_on_clear():
    new_ctx(W, H)
    load_depth(np.full((H, W), 0.25))
    glDepthMask(GL_FALSE)
    glClearDepth(0.75)
    glClear(GL_DEPTH_BUFFER_BIT)
    assert np.allclose(read_depth(), 0.25, atol=1e-6)
