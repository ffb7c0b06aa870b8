"""Rasterization through both APIs: pixel mapping, culling, strips and fans, and the
fill-rule ties where the two APIs differ on purpose.

Counting (the Wine scenes' setup: STENCILPASS INCR under ZFUNC ALWAYS) makes the stencil
the number of times each pixel was covered, so a pixel hit twice or missed shows.
"""
import math

import numpy as np
import pytest

from d3demu import *  # noqa: F401,F403
from glemu import GL_SUBPIXEL_BITS, glGetIntegerv

from conformance_twins import (CLEAR_ALL, COUNTING, SUBPIXEL_BITS, TL, assert_twins_agree, owned_pixels, render_d3d,
                               render_gl, scene_ties, screen_triangles, states)
from contexts import make_ctx

CULLS = {"NONE": D3DCULL_NONE, "CW": D3DCULL_CW, "CCW": D3DCULL_CCW}


def counting(*draws, cull=D3DCULL_NONE):
    return [CLEAR_ALL, states(**dict(COUNTING, CULLMODE=cull))] + list(draws)


def clockwise_on_screen(tri):
    """Positive area in D3D's y-down screen is clockwise as the eye sees it."""
    (ax, ay), (bx, by), (cx, cy) = tri
    return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay) > 0


def test_pixel_mapping():
    """A triangle around D3D screen point (7, 11) and nothing else covers D3D pixel (7, 11);
    its twin, around GL window point (7.5, H - 11.5), covers the GL pixel that is the same
    one after the vertical flip."""
    s, _ = assert_twins_agree(counting(TL(D3DPT_TRIANGLELIST, ((6.75, 10.75, 0.5), (7.5, 10.875, 0.5),
                                                                (6.875, 11.5, 0.5)))))
    assert [tuple(p) for p in np.argwhere(s)] == [(11, 7)]


# ---------------------------------------------------------------- culling

CW_TRI = ((3.25, 3.5, 0.5), (20.75, 4.25, 0.5), (4.5, 19.75, 0.5))          # clockwise on the screen
CCW_TRI = ((27.25, 3.5, 0.5), (29.5, 19.75, 0.5), (44.75, 4.25, 0.5))       # counterclockwise


def cull_scene(cull):
    return counting(
        TL(D3DPT_TRIANGLELIST, CW_TRI + CCW_TRI),
        # A clockwise strip: its triangles all have the first one's winding (the odd ones swapped).
        TL(D3DPT_TRIANGLESTRIP, ((3.25, 26.5, 0.5), (14.5, 25.75, 0.5), (10.75, 44.25, 0.5), (25.75, 26.25, 0.5),
                                 (22.25, 44.5, 0.5))),
        # A counterclockwise fan.
        TL(D3DPT_TRIANGLEFAN, ((45.25, 36.5, 0.5), (60.75, 44.25, 0.5), (61.5, 29.75, 0.5), (50.25, 24.5, 0.5),
                               (36.75, 26.25, 0.5))),
        # A strip folding over itself: its third triangle turns against the first two.
        TL(D3DPT_TRIANGLESTRIP, ((48.25, 3.5, 0.5), (49.5, 19.75, 0.5), (56.75, 4.25, 0.5), (57.5, 18.75, 0.5),
                                 (51.25, 11.5, 0.5))),
        cull=cull)


@pytest.mark.parametrize("cull", CULLS.values(), ids=CULLS.keys())
def test_culling(cull):
    """CULLMODE CCW removes what is counterclockwise on the screen, CW what is clockwise;
    the twin culls GL_FRONT (GL_CCW front faces) for CCW and GL_BACK for CW. Checked
    per triangle against the winding computed from the scene."""
    scene = cull_scene(cull)
    s, _ = assert_twins_agree(scene)
    kept = 0
    for tri in screen_triangles(scene):
        if cull == D3DCULL_NONE:
            expected = True
        else:
            expected = clockwise_on_screen(tri) != (cull == D3DCULL_CW)
        kept += expected
        alone = counting(TL(D3DPT_TRIANGLELIST, tuple((x, y, 0.5) for x, y in tri)), cull=cull)
        drawn = render_d3d(alone)[0].any()
        assert drawn == expected, (tri, cull)
    assert kept and (cull == D3DCULL_NONE or kept < len(screen_triangles(scene)))
    assert s.max() <= 2


# ---------------------------------------------------------------- strips and fans

def circle(cx, cy, r, n, turns=1.0, phase=0.1):
    angles = [phase + 2 * math.pi * turns * k / n for k in range(n + 1)]
    return tuple((cx + r * math.cos(a), cy + r * math.sin(a), 0.5) for a in angles)


def test_fan_covers_each_pixel_once():
    """A closed fan of 12 triangles: every shared edge is drawn once (count 1), in both."""
    scene = counting(TL(D3DPT_TRIANGLEFAN, ((32.25, 24.125, 0.5),) + circle(32.25, 24.125, 20.3, 12)))
    s, _ = assert_twins_agree(scene)
    assert s.max() == 1 and s.sum() > 1000


def test_fan_winding_twice_counts_two():
    rim = circle(32.25, 24.125, 20.3, 14, 2.0)
    s, _ = assert_twins_agree(counting(TL(D3DPT_TRIANGLEFAN, ((32.25, 24.125, 0.5),) + rim)))
    assert s.max() == 2 and (s[np.nonzero(s)] == 2).mean() > 0.9


def test_strip_zigzag_covers_each_pixel_once():
    top = [(2.25 + 6.125 * k, 6.5 + (k % 3) * 0.75) for k in range(10)]
    bottom = [(5.5 + 6.125 * k, 40.25 - (k % 2) * 1.125) for k in range(10)]
    pts = tuple((x, y, 0.5) for pair in zip(top, bottom) for x, y in pair)
    s, _ = assert_twins_agree(counting(TL(D3DPT_TRIANGLESTRIP, pts)))
    assert s.max() == 1 and s.sum() > 1000


@pytest.mark.parametrize("cull", CULLS.values(), ids=CULLS.keys())
def test_strip_folding_back(cull):
    """A strip that folds over itself: overlaps count 2, and the folded triangles have the
    other winding, so culling keeps either the folds or the rest."""
    pts = ((4.25, 10.5, 0.5), (4.75, 36.25, 0.5), (30.5, 12.25, 0.5), (29.75, 38.5, 0.5),
           (14.25, 16.5, 0.5), (12.5, 44.25, 0.5), (55.75, 8.5, 0.5), (58.25, 30.75, 0.5))
    s, _ = assert_twins_agree(counting(TL(D3DPT_TRIANGLESTRIP, pts), cull=cull))
    assert s.any()


def test_strip_and_fan_after_list_with_depth():
    """Strips and fans at different depths under ZFUNC LESS with writes: the nearer one
    wins, counted by the stencil; depth written by both APIs within one unit."""
    scene = [CLEAR_ALL,
             states(STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR, STENCILZFAIL=D3DSTENCILOP_INVERT,
                    ZFUNC=D3DCMP_LESS, CULLMODE=D3DCULL_NONE),
             TL(D3DPT_TRIANGLEFAN, ((30.25, 22.125, 0.25),)
                + tuple((x, y, 0.75) for x, y, _ in circle(30.25, 22.125, 18.7, 9))),
             TL(D3DPT_TRIANGLESTRIP, ((5.25, 10.5, 0.1), (6.75, 30.25, 0.9), (60.5, 12.25, 0.1), (58.75, 33.5, 0.9))),
             TL(D3DPT_TRIANGLELIST, ((10.25, 2.5, 0.6), (50.5, 45.25, 0.3), (15.75, 40.5, 0.45)))]
    s, d = assert_twins_agree(scene)
    assert len(np.unique(s)) >= 4 and len(np.unique(d)) > 100


# ---------------------------------------------------------------- fill-rule ties (the difference)

def tie_scene(*tris):
    return counting(TL(D3DPT_TRIANGLELIST, tuple((x, y, 0.5) for tri in tris for x, y in tri)))


def both(*tris):
    scene = tie_scene(*tris)
    assert scene_ties(scene), "the tie tests are about centres on edges"
    d3d = render_d3d(scene)[0]
    gl = render_gl(scene)[0]
    for api, got in (("d3d", d3d), ("gl", gl)):
        model = sum(owned_pixels(t, api=api).astype(np.int64) for t in tris)
        assert np.array_equal(got, model), \
            f"{api} does not own what its fill rule says: {np.argwhere(got != model)[:6]}"
    return d3d, gl


def rows_cols(s):
    nz = np.argwhere(s)
    return (nz[:, 0].min(), nz[:, 0].max()), (nz[:, 1].min(), nz[:, 1].max())


QUAD_TIES = (((10, 5), (20, 5), (10, 9)), ((20, 5), (20, 9), (10, 9)))


def test_horizontal_edges_through_centres_belong_to_different_rows():
    """The quad from (10, 5) to (20, 9), every edge through pixel centres. D3D (top-left
    rule, y down) owns the top edge y = 5 and the left edge x = 10: rows 5..8, columns
    10..19. GL (left and bottom edges, y up) gets the same quad at window y from H - 9.5 to
    H - 5.5, owns its bottom edge, which is D3D's y = 9: rows 6..9 after the flip, the same
    columns. Vertical edges agree, horizontal ones are one row apart."""
    d3d, gl = both(*QUAD_TIES)
    assert rows_cols(d3d) == ((5, 8), (10, 19)) and d3d.sum() == 40
    assert rows_cols(gl) == ((6, 9), (10, 19)) and gl.sum() == 40


def test_vertical_edges_through_centres_agree():
    """Only the left and right edges through centres: both APIs own the left column."""
    scene = tie_scene(((10, 5.5), (20, 5.5), (10, 9.5)), ((20, 5.5), (20, 9.5), (10, 9.5)))
    s, _ = assert_twins_agree(scene, allow_ties=True)
    assert rows_cols(s) == ((6, 9), (10, 19)) and s.sum() == 40


def test_sloped_edges_through_centres_agree_horizontal_ones_do_not():
    """A right triangle below a diagonal through centres (10, 5), (11, 6), ... (20, 15):
    the diagonal is a right edge in both windows (the flip keeps left and right), so
    neither owns it; the bottom edge y = 15 is D3D's bottom (not owned) and GL's bottom
    (owned). The other triangle has its horizontal edge on top: D3D owns it, GL not."""
    below = ((10, 5), (20, 15), (10, 15))
    d3d, gl = both(below)
    diff = np.argwhere(d3d != gl)
    assert {tuple(p) for p in diff} == {(15, c) for c in range(10, 20)} and (gl[15, 10:20] == 1).all()
    above = ((30, 5), (40, 5), (30, 15))
    d3d, gl = both(above)
    assert {tuple(p) for p in np.argwhere(d3d != gl)} == {(5, c) for c in range(30, 40)}
    assert (d3d[5, 30:40] == 1).all()


def test_shared_edges_through_centres_are_hit_once_in_each_api():
    """Two quads sharing the horizontal edge y = 9 and a diagonal through centres: each
    API covers each pixel of the union exactly once (no gap, no double hit); the unions
    are one row apart, the shared edges inside them agree."""
    d3d, gl = both(*QUAD_TIES, ((10, 9), (20, 9), (10, 13)), ((20, 9), (20, 13), (10, 13)))
    assert d3d.max() == 1 and gl.max() == 1
    assert rows_cols(d3d) == ((5, 12), (10, 19)) and d3d.sum() == 80
    assert rows_cols(gl) == ((6, 13), (10, 19)) and gl.sum() == 80
    assert np.array_equal(d3d[6:13], gl[6:13])


def test_ties_guard_refuses_scenes_on_centres():
    """assert_twins_agree refuses a scene with a tie rather than hide the difference."""
    with pytest.raises(AssertionError, match="pixel centres on edges"):
        assert_twins_agree(tie_scene(*QUAD_TIES))


# ---------------------------------------------------------------- snapping (what the tie guard assumes)

def test_gl_reports_the_subpixel_bits_the_tie_guard_assumes():
    make_ctx(4, 4, depth_bits=24, stencil_bits=8)
    assert glGetIntegerv(GL_SUBPIXEL_BITS) == SUBPIXEL_BITS


@pytest.mark.parametrize("beyond, covered", [(1 / 1024, False), (1 / 256, True)])
def test_both_snap_vertices_to_the_subpixel_grid(beyond, covered):
    """A rectangle whose right edge is `beyond` pixels right of the centres of column 20:
    1/1024 snaps onto the centres (a right edge owns no tie, in either API), 1/256 is one
    subpixel beyond them. Both APIs agree, so the guard may reason on snapped positions."""
    x1 = 20 + beyond
    tris = (((10.5, 5.5), (x1, 5.5), (10.5, 9.5)), ((x1, 5.5), (x1, 9.5), (10.5, 9.5)))
    scene = tie_scene(*tris)
    d3d, gl = render_d3d(scene)[0], render_gl(scene)[0]
    assert np.array_equal(d3d, gl)
    assert rows_cols(d3d) == ((6, 9), (11, 20 if covered else 19))
