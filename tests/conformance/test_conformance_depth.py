"""Depth through both APIs: every ZFUNC, ZBIAS against glPolygonOffset(-n, -n), rhw, and
untransformed vertices under a perspective projection converted from D3D's (row vectors,
clip z 0..w) to GL's (column vectors, clip z -w..w) by conformance_twins rule 3.

Depth is compared within one unit of the 24-bit buffer (the GL twin's window z goes
through its own matrices), stencil exactly.
"""
import math

import numpy as np
import pytest

from d3demu import *  # noqa: F401,F403

from conformance_twins import (CLEAR_ALL, DEPTH_MAX, H, TL, W, Clear, Mesh, assert_twins_agree, box,
                               perspective_fov_lh, quad, rotation_x, rotation_y, scene_ties, states, translation)

FUNCS = {"NEVER": D3DCMP_NEVER, "LESS": D3DCMP_LESS, "EQUAL": D3DCMP_EQUAL, "LESSEQUAL": D3DCMP_LESSEQUAL,
         "GREATER": D3DCMP_GREATER, "NOTEQUAL": D3DCMP_NOTEQUAL, "GREATEREQUAL": D3DCMP_GREATEREQUAL,
         "ALWAYS": D3DCMP_ALWAYS}
CMP = {D3DCMP_NEVER: lambda a, b: False, D3DCMP_LESS: lambda a, b: a < b, D3DCMP_EQUAL: lambda a, b: a == b,
       D3DCMP_LESSEQUAL: lambda a, b: a <= b, D3DCMP_GREATER: lambda a, b: a > b,
       D3DCMP_NOTEQUAL: lambda a, b: a != b, D3DCMP_GREATEREQUAL: lambda a, b: a >= b,
       D3DCMP_ALWAYS: lambda a, b: True}
BANDS = [0.25, 0.5, 0.75, 1.0]          # depth cleared in horizontal bands of H / 4 rows
BAND_H = H // len(BANDS)


def unit(z):
    return int(np.rint(z * DEPTH_MAX))


def banded_depth():
    return [CLEAR_ALL] + [Clear(D3DCLEAR_ZBUFFER, z=z, rects=((0, k * BAND_H, W, (k + 1) * BAND_H),))
                          for k, z in enumerate(BANDS)]


def full_quad(z_left, z_right=None):
    """The whole target (corners on pixel edges); depth from z_left at x = -0.5 to z_right."""
    zr = z_left if z_right is None else z_right
    x0, y0, x1, y1 = -0.5, -0.5, W - 0.5, H - 0.5
    return TL(D3DPT_TRIANGLELIST, ((x0, y0, z_left), (x1, y0, zr), (x0, y1, z_left),
                                   (x1, y0, zr), (x1, y1, zr), (x0, y1, z_left)))


RECORD = dict(STENCILENABLE=1, STENCILFUNC=D3DCMP_ALWAYS, STENCILPASS=D3DSTENCILOP_INCR,
              STENCILZFAIL=D3DSTENCILOP_DECR, CULLMODE=D3DCULL_NONE)


@pytest.mark.parametrize("zwrite", [1, 0])
@pytest.mark.parametrize("func", FUNCS.values(), ids=FUNCS.keys())
def test_every_depth_func_flat(func, zwrite):
    """A quad at 0.5 over bands at 0.25, 0.5, 0.75, 1.0: the stencil records pass (1) or
    depth fail (255), the depth the write; checked against the rule `incoming FUNC stored`."""
    scene = banded_depth() + [states(ZFUNC=func, ZWRITEENABLE=zwrite, **RECORD), full_quad(0.5)]
    s, d = assert_twins_agree(scene)
    for k, z in enumerate(BANDS):
        rows = slice(k * BAND_H, (k + 1) * BAND_H)
        passed = CMP[func](0.5, z)
        assert (s[rows] == (1 if passed else 0xFF)).all(), (z, passed)
        assert (d[rows] == unit(0.5 if passed and zwrite else z)).all()


@pytest.mark.parametrize("func", FUNCS.values(), ids=FUNCS.keys())
def test_every_depth_func_sloped(func):
    """Sloped depth (0.05 at the left to 0.95 at the right, then the other way) against the
    bands and against the first quad's written depth."""
    scene = banded_depth() + [states(ZFUNC=func, **RECORD), full_quad(0.05, 0.95),
                              states(STENCILPASS=D3DSTENCILOP_INCRSAT, STENCILZFAIL=D3DSTENCILOP_INVERT),
                              full_quad(0.9, 0.1)]
    s, d = assert_twins_agree(scene)
    if func not in (D3DCMP_NEVER, D3DCMP_ALWAYS, D3DCMP_EQUAL, D3DCMP_NOTEQUAL):
        assert len(np.unique(s)) >= 2


def test_depth_test_off():
    """ZENABLE FALSE: no depth test and no depth writes in either (GL_DEPTH_TEST off)."""
    scene = banded_depth() + [states(ZENABLE=D3DZB_FALSE, ZFUNC=D3DCMP_NEVER, **RECORD), full_quad(0.5)]
    s, d = assert_twins_agree(scene)
    assert (s == 1).all()
    assert all((d[k * BAND_H:(k + 1) * BAND_H] == unit(z)).all() for k, z in enumerate(BANDS))


def test_rhw_does_not_move_depth():
    """Pre-transformed sz is interpolated linearly on the screen whatever the rhw (a
    perspective weight for attributes); the twin passes rhw as glVertex4f's w."""
    pts = ((3.25, 2.5, 0.1, 1.0), (60.75, 5.25, 0.8, 0.25), (20.5, 45.75, 0.45, 4.0))
    flat = tuple(p[:3] for p in pts)
    record = [CLEAR_ALL, states(ZFUNC=D3DCMP_ALWAYS, **RECORD)]
    _, d_rhw = assert_twins_agree(record + [TL(D3DPT_TRIANGLELIST, pts)])
    _, d_one = assert_twins_agree(record + [TL(D3DPT_TRIANGLELIST, flat)])
    assert np.abs(d_rhw - d_one).max() <= 1 and (d_rhw < DEPTH_MAX).sum() > 500


# ---------------------------------------------------------------- ZBIAS and glPolygonOffset

SLOPED_TRI = ((4.25, 3.5, 0.2), (60.75, 9.25, 0.7), (15.5, 44.75, 0.55))


@pytest.mark.parametrize("zbias", [0, 1, 2, 5, 16])
def test_zbias_on_coplanar_sloped_triangle(zbias):
    """The same sloped triangle twice, the second with ZBIAS n under ZFUNC LESS: n = 0
    fails everywhere (equal depth), n > 0 passes everywhere (pulled forward by
    n * max slope + 2n units); the GL twin draws it with glPolygonOffset(-n, -n)."""
    tri = TL(D3DPT_TRIANGLELIST, SLOPED_TRI)
    scene = [CLEAR_ALL, states(CULLMODE=D3DCULL_NONE), tri,
             states(ZBIAS=zbias, ZFUNC=D3DCMP_LESS, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR), tri]
    s, d = assert_twins_agree(scene)
    covered = d < DEPTH_MAX
    assert covered.sum() > 500
    assert (s[covered] == (1 if zbias else 0)).all()


@pytest.mark.parametrize("zbias, passes", [(1, False), (3, True)])
def test_zbias_on_flat_quad_behind(zbias, passes):
    """A flat quad 4 depth units behind a drawn one: ZBIAS 1 (2 units) is not enough, ZBIAS
    3 (6 units) is, in both APIs (offset units scaled by r = 2 units, Mesa's r)."""
    behind = 0.5 + 4.0 / DEPTH_MAX
    scene = [CLEAR_ALL, states(CULLMODE=D3DCULL_NONE), quad(5.25, 5.5, 40.5, 30.5, 0.5),
             states(ZBIAS=zbias, ZFUNC=D3DCMP_LESS, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR),
             quad(5.25, 5.5, 40.5, 30.5, behind)]
    s, _ = assert_twins_agree(scene)
    assert s[10:30, 6:40].min() == s[10:30, 6:40].max() == (1 if passes else 0)


# ---------------------------------------------------------------- untransformed, in perspective

PROJ = perspective_fov_lh(math.radians(60), W / H, 1.0, 20.0)
VIEW = translation(0.15, -0.4, 6.0) @ rotation_x(math.radians(-12))
FLOOR = ((-5.1, -1.0, -4.3), (5.3, -1.0, -4.1), (-5.2, -1.0, 5.4), (5.25, -1.0, 5.35))


def perspective_scene():
    """A floor and a box floating above it; then a shadow-volume-like box crossing both,
    counted with depth-fail (Carmack's reverse): ZFAIL INCR on its back faces
    (counterclockwise on the screen, which CULLMODE CW keeps), then DECR on its front
    faces (CULLMODE CCW): the stencil is 1 where the volume holds visible surface.
    `box` winds its faces clockwise seen from outside, D3D's front."""
    world = rotation_y(math.radians(33)) @ rotation_x(math.radians(17))
    solid = box(-1.05, -0.45, -0.95, 1.1, 1.15, 1.05)
    volume = box(-0.55, -2.05, -2.45, 0.65, 2.1, 0.35)
    vol_world = rotation_y(math.radians(-21))
    return [CLEAR_ALL,
            states(CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_LESS),
            Mesh(D3DPT_TRIANGLESTRIP, FLOOR, np.eye(4), VIEW, PROJ),
            Mesh(D3DPT_TRIANGLELIST, solid, world, VIEW, PROJ),
            states(ZWRITEENABLE=0, STENCILENABLE=1, STENCILFUNC=D3DCMP_ALWAYS, STENCILPASS=D3DSTENCILOP_KEEP,
                   STENCILZFAIL=D3DSTENCILOP_INCR, CULLMODE=D3DCULL_CW),
            Mesh(D3DPT_TRIANGLELIST, volume, vol_world, VIEW, PROJ),
            states(STENCILZFAIL=D3DSTENCILOP_DECR, CULLMODE=D3DCULL_CCW),
            Mesh(D3DPT_TRIANGLELIST, volume, vol_world, VIEW, PROJ)]


def test_perspective_scene_off_ties():
    """The projected vertices (computed from the scene here) are not within rounding of a
    half subpixel, and their snapped edges miss every pixel centre: rounding in either
    transform decides nothing."""
    assert not scene_ties(perspective_scene())


def test_perspective_untransformed():
    s, d = assert_twins_agree(perspective_scene())
    assert 50 < (s != 0).sum() < W * H // 2, "the volume should hold part of the visible surface"
    assert set(np.unique(s)) == {0, 1}
    assert len(np.unique(d)) > 100


def test_perspective_depth_is_the_projected_z():
    """One floor vertex's window depth, from D3D's matrices by hand, is what both wrote
    near that vertex's pixel (z/w of [x y z 1] W V P)."""
    scene = [CLEAR_ALL, states(CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_ALWAYS),
             Mesh(D3DPT_TRIANGLESTRIP, FLOOR, np.eye(4), VIEW, PROJ)]
    _, d = assert_twins_agree(scene)
    centre = np.array([0.0, -1.0, 0.5, 1.0]) @ VIEW @ PROJ
    x = W * (1 + centre[0] / centre[3]) / 2
    y = H * (1 - centre[1] / centre[3]) / 2
    zw = centre[2] / centre[3]
    px, py = int(round(x)), int(round(y))
    assert abs(d[py, px] / DEPTH_MAX - zw) < 0.01


def test_perspective_culling_of_a_closed_box():
    """Seen from outside, a closed box shows at most three faces; CULLMODE CCW and CW
    each keep one half of its faces, and the two halves cover the same silhouette."""
    world = rotation_y(math.radians(33)) @ rotation_x(math.radians(17))
    solid = box(-1.05, -0.45, -0.95, 1.1, 1.15, 1.05)
    count = dict(STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, ZFUNC=D3DCMP_ALWAYS, ZWRITEENABLE=0)
    silhouettes = []
    for cull in (D3DCULL_CCW, D3DCULL_CW, D3DCULL_NONE):
        scene = [CLEAR_ALL, states(CULLMODE=cull, **count), Mesh(D3DPT_TRIANGLELIST, solid, world, VIEW, PROJ)]
        s, _ = assert_twins_agree(scene)
        silhouettes.append(s)
    ccw, cw, none = silhouettes
    assert ccw.max() == 1 and cw.max() == 1 and none.max() == 2
    assert np.array_equal(ccw != 0, cw != 0) and np.array_equal(ccw + cw, none)


def test_perspective_clipping_at_near_and_far():
    """A floor from behind the eye to beyond the far plane, and a wall crossing the near
    plane: D3D clips at z = 0 and z = w, the twin (z' = 2z - w) at z' = -w and z' = w, the
    same planes. The stencil counts what survives, the depth is z/w of what is drawn."""
    floor = ((-7.1, -1.0, -12.3), (7.3, -1.0, -12.1), (-7.2, -1.0, 31.4), (7.25, -1.0, 31.35))
    wall = ((-2.1, -1.3, -9.7), (-0.4, 2.2, -8.9), (-1.7, -1.1, 4.3), (0.6, 1.9, 3.7))
    scene = [CLEAR_ALL, states(CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_LESS, STENCILENABLE=1,
                               STENCILPASS=D3DSTENCILOP_INCR, STENCILZFAIL=D3DSTENCILOP_REPLACE, STENCILREF=9),
             Mesh(D3DPT_TRIANGLESTRIP, floor, np.eye(4), VIEW, PROJ),
             Mesh(D3DPT_TRIANGLESTRIP, wall, np.eye(4), VIEW, PROJ)]
    s, d = assert_twins_agree(scene)
    assert {0, 1, 2, 9} <= set(np.unique(s))
    # The far plane cuts the floor: rows near the horizon stay cleared above it.
    assert (d == DEPTH_MAX).any() and (d < DEPTH_MAX).sum() > W * H // 3
