"""glRect{f,d,i,s}[v]: the polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0 (GL 1.5, 2.9).

Its winding follows the corner order, so culling sees it (checked on Mesa 22).
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, pixel_space, read_depth, read_rgba, read_stencil

W, H = 16, 12
VARIANTS = [t + v for t in "fdis" for v in ("", "v")]


@pytest.mark.parametrize("variant", VARIANTS, ids=["glRect" + v for v in VARIANTS])
def test_variant_covers_rectangle(variant):
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    fn = getattr(glemu, "glRect" + variant)
    x1, y1, x2, y2 = 3, 2, 11, 9
    if variant.endswith("v"):
        fn([x1, y1], [x2, y2])
    else:
        fn(x1, y1, x2, y2)
    want = np.zeros((H, W), int)
    want[2:9, 3:11] = 1
    assert (read_stencil() == want).all()
    assert np.allclose(read_depth()[want == 1], 0.5, atol=1e-6)


def test_reversed_corners_cover_the_same_pixels():
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_INCR, GL_INCR, GL_INCR)
    glRectf(11.0, 9.0, 3.0, 2.0)
    glRectf(3.0, 9.0, 11.0, 2.0)
    want = np.zeros((H, W), int)
    want[2:9, 3:11] = 2
    assert (read_stencil() == want).all()


@pytest.mark.parametrize("corners, drawn", [((2, 2, 6, 6), True), ((6, 6, 2, 2), True),
                                            ((6, 2, 2, 6), False), ((2, 6, 6, 2), False)])
def test_winding_follows_corners(corners, drawn):
    """x1 < x2, y1 < y2 is counter-clockwise; swapping one axis makes it clockwise (culled as back)."""
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_CULL_FACE)
    glRectf(*corners)
    assert bool(read_rgba()[3, 3, 0]) is drawn


def test_fractional_corners_follow_pixel_centres():
    new_ctx(W, H)
    pixel_space()
    glRectf(2.5, 2.5, 6.5, 6.4)
    red = read_rgba()[..., 0]
    want = np.zeros((H, W), int)
    want[2:6, 2:6] = 255          # centres 2.5..5.5 in x (left edge inclusive), 2.5..5.5 in y
    assert (red == want).all()


def test_rect_uses_current_colour_and_modelview():
    new_ctx(W, H)
    pixel_space()
    glTranslatef(4, 3, 0)
    glColor3ub(10, 200, 30)
    glRecti(0, 0, 2, 2)
    img = read_rgba()
    assert tuple(img[3, 4, :3]) == (10, 200, 30) and tuple(img[4, 5, :3]) == (10, 200, 30)
    assert img[..., 1].astype(bool).sum() == 4
