"""The conversion rules against a real DirectX 6: GL twins of scenes that Wine 8.0's ddraw
drew (tests/d3d/wine: README.md describes the scenes, ref/ holds the buffers), drawn
through glemu and compared with Wine's buffers. d3demu is not involved: this checks the
rules of conformance_twins themselves (the pixel mapping, the projection conversion, the
culling mapping) and the statement of D3D's fill rule in `owned_pixels`.

Wine's depth comes from llvmpipe's float32 arithmetic and is up to 2.9 units off the exact
depth (tests/d3d/test_wine_reference.py measures it): depth is compared within 4 units.
"""
import pathlib

import numpy as np

from d3demu import *  # noqa: F401,F403

from conformance_twins import (CLEAR_ALL, COUNTING, TL, Mesh, owned_pixels, render_gl, scene_ties, screen_triangles,
                               states)

WINE = pathlib.Path(__file__).parent.parent / "d3d" / "wine"
WINE_DEPTH_ERROR = 4


def wine(scene, kind):
    return np.load(WINE / "ref" / f"{scene}_{kind}.npy").astype(np.int64)


def wine_matrix(name):
    """A matrix of info.txt (16 floats, _11 _12 ... _44), row vectors."""
    for line in (WINE / "info.txt").read_text().splitlines():
        words = line.split()
        if words and words[0] == name:
            return np.array(words[1:17], np.float64).reshape(4, 4)
    raise KeyError(name)


# scenes.c's begin_scene: the explicit states (those the twins translate), then the clear.
BEGIN = [states(ZENABLE=D3DZB_TRUE, ZFUNC=D3DCMP_LESSEQUAL, ZWRITEENABLE=1, ZBIAS=0, CULLMODE=D3DCULL_NONE,
                STENCILENABLE=0, STENCILFAIL=D3DSTENCILOP_KEEP, STENCILZFAIL=D3DSTENCILOP_KEEP,
                STENCILPASS=D3DSTENCILOP_KEEP, STENCILFUNC=D3DCMP_ALWAYS, STENCILREF=0, STENCILMASK=0xFFFFFFFF,
                STENCILWRITEMASK=0xFFFFFFFF), CLEAR_ALL]
BOX_FACES = ((0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5))


def wine_box(xs, ys, zs):
    """scenes.c's box: corner i is (i&1 ? x1 : x0, i&2 ? y1 : y0, i&4 ? z1 : z0), each face
    (a, b, c, d) drawn as (a, b, c), (a, c, d)."""
    c = [(xs[i & 1], ys[(i >> 1) & 1], zs[(i >> 2) & 1]) for i in range(8)]
    return tuple(c[i] for a, b, cc, d in BOX_FACES for i in (a, b, cc, a, cc, d))


def tl(*pts):
    return TL(D3DPT_TRIANGLELIST, tuple((x, y, 0.5) for x, y in pts))


def tl_quad(x0, y0, x1, y1):
    return tl((x0, y0), (x1, y0), (x0, y1), (x1, y0), (x1, y1), (x0, y1))


def model(scene, api, keep=lambda tri: True):
    """Counting by each API's stated fill rule, over the scene's triangles that `keep` keeps."""
    return sum(owned_pixels(t, api=api).astype(np.int64) for t in screen_triangles(scene) if keep(t))


# ---------------------------------------------------------------- fill rule and culling

def fill_convention():
    ring = [(12, 12), (20, 12), (28, 12), (28, 20), (28, 28), (20, 28), (12, 28), (12, 20), (12, 12)]
    return BEGIN + [states(**dict(COUNTING, CULLMODE=D3DCULL_NONE)),
                    TL(D3DPT_TRIANGLEFAN, tuple((x, y, 0.5) for x, y in [(20, 20)] + ring)),
                    tl_quad(30, 5, 40, 15), tl_quad(30.5, 20.5, 40.5, 30.5),
                    tl((45.25, 2), (62.75, 3.5), (46.125, 40)),
                    tl((2, 40), (20, 40), (20, 46)), tl((2, 40), (20, 46), (2, 46))]


def test_wine_owns_tie_pixels_by_the_stated_d3d_rule_and_the_twin_by_gls():
    """Wine's fill_convention stencil is counting by `owned_pixels(api="d3d")` (top-left in
    D3D's y-down screen) to the pixel; the GL twin of the same scene counts by
    `owned_pixels(api="gl")`; the two differ exactly on horizontal edges through centres."""
    scene = fill_convention()
    assert scene_ties(scene)
    ref = wine("fill_convention", "stencil")
    assert np.array_equal(ref, model(scene, "d3d"))
    gl, _ = render_gl(scene)
    assert np.array_equal(gl, model(scene, "gl"))
    assert not np.array_equal(gl, ref)


def clockwise_on_screen(tri):
    (ax, ay), (bx, by), (cx, cy) = tri
    return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay) > 0


def test_culling_rule_against_wine():
    """Wine's culling scene: per CULLMODE NONE, CW, CCW a clockwise and a counterclockwise
    triangle. Wine keeps what the rule says (CCW culls counterclockwise on the screen), and
    the GL twin (glCullFace(GL_FRONT) under GL_CCW for CCW, GL_BACK for CW) keeps the same
    triangles, each owning its pixels by GL's fill rule."""
    draws = []
    kept = []
    for i, mode in enumerate((D3DCULL_NONE, D3DCULL_CW, D3DCULL_CCW)):
        x0 = 21 * i + 1
        cw, ccw = ((x0, 2), (x0 + 18, 2), (x0, 20)), ((x0, 26), (x0, 44), (x0 + 18, 26))
        draws += [states(CULLMODE=mode), tl(*cw), tl(*ccw)]
        kept += [mode != D3DCULL_CW, mode != D3DCULL_CCW]
    scene = BEGIN + [states(**{k: v for k, v in COUNTING.items() if k != "CULLMODE"})] + draws
    tris = screen_triangles(scene)
    assert [clockwise_on_screen(t) for t in tris] == [True, False] * 3
    keep = dict(zip(tris, kept))
    ref = wine("culling", "stencil")
    assert np.array_equal(ref, model(scene, "d3d", keep.get))
    gl, _ = render_gl(scene)
    assert np.array_equal(gl, model(scene, "gl", keep.get))


# ---------------------------------------------------------------- untransformed scenes, off ties

def transformed():
    proj, view = wine_matrix("PROJECTION"), wine_matrix("transformed_VIEW")
    cube = wine_box((-1, 1), (-1, 1), (-1, 1))
    tris = ((-2.5, -2, 0), (0, 2, 0), (2.5, -2, 0), (-2.5, 1.5, -1.5), (2.5, 1.5, -1.5), (0, -2, 1.5))
    return BEGIN + [states(**dict(COUNTING, CULLMODE=D3DCULL_NONE, ZFUNC=D3DCMP_LESSEQUAL, ZWRITEENABLE=1)),
                    Mesh(D3DPT_TRIANGLELIST, cube, wine_matrix("transformed_WORLD_cube"), view, proj),
                    states(ZFUNC=D3DCMP_LESS, STENCILPASS=D3DSTENCILOP_REPLACE, STENCILREF=0x80,
                           STENCILZFAIL=D3DSTENCILOP_INCR),
                    Mesh(D3DPT_TRIANGLELIST, tris, np.eye(4), view, proj)]


def shadow_volume():
    """scenes.c's shadow_volume without its blend states (ZERO, ONE: colour only)."""
    proj, view = wine_matrix("PROJECTION"), wine_matrix("shadow_volume_VIEW")
    floor = ((-4, -1, -2), (-4, -1, 4), (4, -1, 4), (-4, -1, -2), (4, -1, 4), (4, -1, -2))
    box = wine_box((-1, 1), (-2, 0.5), (-1, 1))
    world = wine_matrix("shadow_volume_WORLD_box")
    return BEGIN + [Mesh(D3DPT_TRIANGLELIST, floor, np.eye(4), view, proj),
                    states(ZWRITEENABLE=0, ZFUNC=D3DCMP_LESSEQUAL, STENCILENABLE=1, STENCILFUNC=D3DCMP_ALWAYS,
                           STENCILZFAIL=D3DSTENCILOP_KEEP, CULLMODE=D3DCULL_CCW, STENCILPASS=D3DSTENCILOP_INCR),
                    Mesh(D3DPT_TRIANGLELIST, box, world, view, proj),
                    states(CULLMODE=D3DCULL_CW, STENCILPASS=D3DSTENCILOP_DECR),
                    Mesh(D3DPT_TRIANGLELIST, box, world, view, proj)]


def check_against_wine(name, scene):
    assert not scene_ties(scene), "these scenes are compared pixel for pixel: no ties"
    s, d = render_gl(scene)
    ref_s, ref_d = wine(name, "stencil"), wine(name, "depth")
    assert np.array_equal(s, ref_s), f"{(s != ref_s).sum()} pixels differ: {np.argwhere(s != ref_s)[:6].tolist()}"
    assert np.abs(d - ref_d).max() <= WINE_DEPTH_ERROR
    return s


def test_transformed_scene_twin_matches_wine():
    """A cube in perspective, then two triangles crossing it (REPLACE where they win, INCR
    where they lose): rule 3's projection, with its z range and half-pixel shift, puts
    every fragment where Wine's DX6 put it."""
    s = check_against_wine("transformed", transformed())
    assert {0x80, 0x81} <= set(np.unique(s))


def test_shadow_volume_scene_twin_matches_wine():
    """Depth-pass shadow volume: front faces (CULLMODE CCW keeps them) INCR, back faces DECR."""
    s = check_against_wine("shadow_volume", shadow_volume())
    assert s.any()
