"""samples/complexity.py (GLUT 3.7.6 progs/advanced97/complexity.c): depth complexity counted
in the stencil buffer and shown through the colour-index pixel maps, checked on the buffers,
and its redraw() run on Mesa (PyOpenGL + OSMesa) for comparison.

Menu values: 0 Draw Scene, 1 Show Stencil, 2 Toggle Depth Test (the C enum's order).
Starting with the depth test on and (KEEP, KEEP, INCR), one toggle counts every fragment
(depth test off), a second toggle counts the fragments that fail the depth test."""
import numpy as np
import pytest

from samplehelp import SAMPLES, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "complexity.py"
SIZE = 96
MAP = np.array([(0, 0, 0), (0, .25, 0), (0, .5, 0), (0, .75, 0), (0, 1, 0), (.25, 1, 0),
                (.5, 1, 0), (.75, 1, 0), (1, 1, 0), (1, .75, 0), (1, .5, 0), (1, .25, 0),
                (1, 0, 0), (1, 0, 0), (1, 0, 0), (1, 0, 0)])   # the C program's map[]


def draw(on_mesa=False, choices=(), udangle=0.0, lrangle=0.0):
    def run(ns):
        ns["main"](["complexity"])
        ns["resize"](SIZE, SIZE)
        ns.update(udangle=udangle, lrangle=lrangle)
        for c in choices:
            ns["menu"](c)
        ns["redraw"]()
    return run_frame(SAMPLE, run, on_mesa, size=SIZE)


TURNED = dict(udangle=35.0, lrangle=-50.0)

# The display list's solids, computed here: (vertices, position). GLUT 3.7's tetrahedron
# data are (+-T, +-T, +-T) with an even number of minus signs, T = sqrt(3), but its
# drawtriangle() goes through subdivide(), which normalizes the corners: radius 1 (scaled
# by .2 here); glutSolidSphere(.25, 8, 8) is gluSphere's rings at polar angles k pi / 8 and slices
# at j 2 pi / 8; glutSolidCube(.3) has corners +-.15. Positions accumulate the list's
# glTranslatef calls.
_T = np.sqrt(3.0)
_TETRA = .2 / 3 * np.array([[_T, _T, _T], [_T, -_T, -_T], [-_T, _T, -_T], [-_T, -_T, _T]])
_rho, _theta = np.meshgrid(np.arange(9) * np.pi / 8, np.arange(8) * 2 * np.pi / 8)
_SPHERE = .25 * np.c_[(np.sin(_rho) * np.cos(_theta)).ravel(), (np.sin(_rho) * np.sin(_theta)).ravel(),
                      np.cos(_rho).ravel()]
_CUBE = .15 * np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
SOLIDS = ([(_TETRA, (0, 0, 0))] +
          [(_SPHERE, p) for p in ((.4, 0, 0), (-.4, 0, 0), (0, -.4, 0), (0, .4, 0))] +
          [(_CUBE, p) for p in ((-.5, .5, 0), (.5, .5, 0), (.5, -.5, 0), (-.5, -.5, 0))])


def hull_equations(points):
    """Edge lines (n, d) of the convex hull of 2D points, counter-clockwise, outward unit
    normals: n . x + d <= 0 inside (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.round(points, 12)))

    def turns_left(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]) > 0

    def chain(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and not turns_left(out[-2], out[-1], p):
                out.pop()
            out.append(p)
        return out[:-1]
    hull = np.array(chain(pts) + chain(pts[::-1]))
    edges = np.roll(hull, -1, axis=0) - hull
    normals = np.c_[edges[:, 1], -edges[:, 0]] / np.linalg.norm(edges, axis=1)[:, None]
    return np.c_[normals, -(normals * hull).sum(axis=1)]


def surfaces_covering(udangle=0.0, lrangle=0.0, margin=0.05):
    """Per pixel centre, the number of surfaces of the nine closed convex solids along its
    ray (identity projection: window = (eye + 1) * SIZE / 2): two (a front and a back face)
    for each solid whose silhouette, the convex hull of its projected corners, holds the
    centre; -1 where a centre is within `margin` pixels of a silhouette."""
    a, b = np.radians(lrangle), np.radians(udangle)
    ry = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    rx = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    ys, xs = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    centres = np.c_[xs.ravel(), ys.ravel()]
    count = np.zeros(SIZE * SIZE, int)
    unsure = np.zeros(SIZE * SIZE, bool)
    for verts, pos in SOLIDS:
        eye = (verts + pos) @ (ry @ rx).T
        win = (eye[:, :2] + 1) * SIZE / 2
        eq = hull_equations(win)                # n . x + d <= 0 inside, |n| = 1
        dist = (centres @ eq[:, :2].T + eq[:, 2]).max(axis=1)
        count += 2 * (dist < 0)
        unsure |= np.abs(dist) < margin
    return np.where(unsure, -1, count).reshape(SIZE, SIZE)


@pytest.mark.parametrize("view", [{}, TURNED], ids=["front", "turned"])
def test_passed_plus_failed_fragments_are_all_fragments(view):
    passed = draw(choices=(), **view).stencil.astype(int)        # depth test on, zpass INCR
    total = draw(choices=(2,), **view).stencil.astype(int)       # depth test off, INCR
    failed = draw(choices=(2, 2), **view).stencil.astype(int)    # depth test on, zfail INCR
    assert (passed + failed == total).all()
    # Nine closed convex solids (none culled): every pixel they cover is crossed by one front
    # and one back face of each; all but a few pixels on silhouettes see an even count, and
    # (turned) the overlapping solids give counts of 4 and more.
    assert total.max() <= 2 * 9
    odd = (total % 2 == 1).sum()
    assert odd <= 0.1 * (total > 0).sum()
    assert (total >= 2).sum() > 1000
    if view:
        assert (total >= 4).sum() > 20
    # With the depth test on every covered pixel passes at least once (the nearest surface).
    assert ((passed >= 1) == (total >= 1)).all()


@pytest.mark.parametrize("view", [{}, TURNED, dict(udangle=-80.0, lrangle=120.0)],
                         ids=["front", "turned", "turned_more"])
def test_all_fragments_count_the_surfaces_covering_each_pixel(view):
    total = draw(choices=(2,), **view).stencil.astype(int)   # depth test off: every fragment
    want = surfaces_covering(**view)
    sure = want >= 0
    assert sure.mean() > 0.97
    assert (total[sure] == want[sure]).all()
    assert want.max() >= (4 if view else 2)


@pytest.mark.parametrize("choices", [(1,), (2, 1), (2, 2, 1)], ids=["passed", "all", "failed"])
def test_show_stencil_colours_each_pixel_by_its_count(choices):
    frame = draw(choices=choices, **TURNED)
    count = frame.stencil.astype(int)
    # GL_COLOR_INDEX through GL_PIXEL_MAP_I_TO_R/G/B (16 entries: the index masked to 4 bits).
    expect = np.round(MAP[count & 15] * 255)
    assert (np.abs(frame.color[..., :3] - expect) <= 1).all()
    assert len(np.unique(count)) >= 3


def test_program_show_stencil_from_the_menu(monkeypatch, tmp_path):
    run = run_headless(monkeypatch, SAMPLE, keys=["menu:Toggle Depth Test", "menu:Show Stencil"],
                       write_png=True)
    assert run.reason == "frames" and len(run.frames) == 3
    assert all((tmp_path / f.path).exists() for f in run.frames)
    picture = run.images[1][::-1, :, :3].astype(int)
    count = read_stencil(512, 512)
    # Seen from the front no solid overlaps another: 2 surfaces where any solid is.
    assert set(np.unique(count)) <= {0, 1, 2}
    assert (count == 2).sum() > 50000
    assert (picture[count == 2] == (0, 128, 0)).all()    # map[2] = (0, .5, 0)
    assert (picture[count == 0] == 0).all()


@requires_mesa
@pytest.mark.parametrize("choices", [(), (2,), (2, 2), (2, 1)], ids=["lit", "all", "failed", "show"])
def test_redraw_matches_mesa(choices):
    mesa = draw(True, choices, **TURNED)
    ours = draw(False, choices, **TURNED)
    assert (mesa.stencil != ours.stencil).sum() <= 4
    diff = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    if 1 in choices:   # the colour-coded counts
        assert (diff > 1).sum() <= 4
    else:
        # The lit scene: GL leaves the split of a quadrilateral to the implementation (Mesa
        # (v0, v1, v3), (v1, v2, v3); glemu (v0, v1, v2), (v0, v2, v3)); the cubes' faces
        # are GL_QUADS lit by a positional light, so their smooth colours differ inside
        # (seen: 18 pixels by 2 steps).
        assert (diff > 1).sum() <= 40 and diff.max() <= 4
