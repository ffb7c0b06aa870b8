"""A D3DVIEWPORT2 smaller than the target: its rectangle (y down) against glViewport (y up),
MinZ..MaxZ against glDepthRange, the half-pixel shift taken over the viewport's size, and
Clear2 rects clipped to the viewport against glScissor boxes clipped the same way."""
import math

import numpy as np

from d3demu import *  # noqa: F401,F403

from conformance_twins import (CLEAR_ALL, COUNTING, DEPTH_MAX, H, TL, W, Clear, Mesh, Viewport, assert_twins_agree, box,
                               perspective_fov_lh, rotation_x, rotation_y, states, translation)

PROJ = perspective_fov_lh(math.radians(60), W / H, 1.0, 20.0)
VIEW = translation(0.15, -0.4, 6.0) @ rotation_x(math.radians(-12))

VP = Viewport(9, 5, 41, 30)


def outside(s, vp=VP):
    mask = np.ones((H, W), bool)
    mask[vp.y:vp.y + vp.h, vp.x:vp.x + vp.w] = False
    return s[mask]


def test_pretransformed_draws_stop_at_the_viewport():
    """TL triangles reaching past the viewport on every side are cut at its rectangle
    (D3D) and at the twin's glOrtho box over the same rectangle (GL)."""
    scene = [CLEAR_ALL, VP, states(**COUNTING),
             TL(D3DPT_TRIANGLELIST, ((2.25, 1.5, 0.5), (61.75, 3.25, 0.5), (30.5, 46.75, 0.5),
                                     (5.25, 40.5, 0.25), (58.75, 44.25, 0.25), (33.5, 2.75, 0.25)))]
    s, _ = assert_twins_agree(scene)
    assert not outside(s).any() and s.max() == 2
    assert (s[VP.y:VP.y + VP.h, VP.x:VP.x + VP.w] > 0).mean() > 0.5


def test_clear2_rects_are_clipped_to_the_viewport():
    scene = [CLEAR_ALL, VP,
             Clear(D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, z=0.25, stencil=0x3C,
                   rects=((0, 0, 20, 20), (45, 30, 64, 48), (30, 10, 35, 15)))]
    s, d = assert_twins_agree(scene)
    assert not outside(s).any() and (outside(d) == DEPTH_MAX).all()
    assert s[5:20, 9:20].min() == 0x3C and s[30:35, 45:50].min() == 0x3C and s[10:15, 30:35].min() == 0x3C
    assert (s == 0x3C).sum() == 15 * 11 + 5 * 5 + 5 * 5


def test_untransformed_in_a_viewport_with_a_depth_range():
    """A box in perspective (aspect of the viewport) in a viewport with MinZ 0.2, MaxZ 0.7:
    the twin's glViewport(x, H - y - h, w, h), glDepthRange(0.2, 0.7) and the half-pixel
    shift over the viewport's w and h."""
    world = rotation_y(math.radians(-28)) @ rotation_x(math.radians(23))
    proj = perspective_fov_lh(math.radians(55), VP.w / VP.h, 1.0, 20.0)
    vp = Viewport(VP.x, VP.y, VP.w, VP.h, 0.2, 0.7)
    scene = [CLEAR_ALL, vp, states(STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, ZFUNC=D3DCMP_LESS,
                                   CULLMODE=D3DCULL_NONE),
             Mesh(D3DPT_TRIANGLELIST, box(-1.3, -1.2, -1.1, 1.2, 1.25, 1.3), world, VIEW, proj),
             Mesh(D3DPT_TRIANGLESTRIP, ((-9.1, -1.5, -4.3), (9.3, -1.5, -4.1), (-9.2, -1.5, 9.4), (9.25, -1.5, 9.35)),
                  np.eye(4), VIEW, proj)]
    s, d = assert_twins_agree(scene)
    drawn = d < DEPTH_MAX
    assert not outside(s).any() and drawn.sum() > 300
    assert d[drawn].min() >= 0.2 * DEPTH_MAX - 1 and d[drawn].max() <= 0.7 * DEPTH_MAX + 1


def test_viewport_changes_between_draws():
    """Draws under two viewports in turn, the same box in each: two copies, each cut to
    its own rectangle."""
    world = rotation_y(math.radians(40))
    solid = box(-1.5, -1.4, -1.3, 1.6, 1.5, 1.4)
    scene = [CLEAR_ALL, states(**COUNTING),
             Viewport(0, 0, 30, 24), Mesh(D3DPT_TRIANGLELIST, solid, world, VIEW, PROJ),
             Viewport(27, 20, 37, 28), Mesh(D3DPT_TRIANGLELIST, solid, world, VIEW, PROJ)]
    s, _ = assert_twins_agree(scene)
    assert s[:24, :30].any() and s[20:, 27:].any()
