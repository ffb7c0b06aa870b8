"""samples/d3d_complexity.py (the DX6 twin of complexity): its own code run headless, the
stencil read back with Lock and compared with a count of the scene's triangles over each
pixel centre made here from the geometry (a plain edge-function coverage test in numpy);
the picture shows each count in its colour-map colour; the bad variant (colour quads
without the stencil test) shows one colour everywhere."""
import re

import numpy as np
from PIL import Image

from d3demu import D3DVERTEX_DTYPE
from d3dsamplehelp import (fresh_present, frame, load, matrix_array, run_frame, run_program,  # noqa: F401
                           screen_positions, start)

NAME = "d3d_complexity"
SIZE = 160


def run(**settings):
    app, rgb, stencil, _ = run_frame(NAME, SIZE, SIZE, **settings)
    return app, rgb, stencil


def reference_counts(app, margin=0.02):
    """How many triangles (both faces: culling is off) cover each pixel centre, and where
    that is ambiguous (a centre within `margin` pixels of a covering triangle's edge, where
    the fill rule and the 1/256 subpixel snapping decide)."""
    count = np.zeros((SIZE, SIZE), np.int32)
    ambiguous = np.zeros((SIZE, SIZE), bool)
    for pVertices, dwCount, _, matWorld in app.g_Objects:
        verts = np.frombuffer(pVertices, D3DVERTEX_DTYPE, dwCount)
        pos = np.stack([verts["x"], verts["y"], verts["z"]], axis=1).astype(np.float64)
        screen, w = screen_positions(app, pos, matrix_array(matWorld))
        assert (w > 0).all()
        for a, b, c in screen.reshape(-1, 3, 2):
            area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
            if abs(area) < 1e-9:
                continue
            x0, x1 = int(np.floor(min(a[0], b[0], c[0]))) - 1, int(np.ceil(max(a[0], b[0], c[0]))) + 2
            y0, y1 = int(np.floor(min(a[1], b[1], c[1]))) - 1, int(np.ceil(max(a[1], b[1], c[1]))) + 2
            x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, SIZE), min(y1, SIZE)
            if x0 >= x1 or y0 >= y1:
                continue
            ys, xs = np.mgrid[y0:y1, x0:x1].astype(np.float64)
            dists = []
            for p, q in ((a, b), (b, c), (c, a)):
                e = (q[0] - p[0]) * (ys - p[1]) - (q[1] - p[1]) * (xs - p[0])
                dists.append(np.sign(area) * e / np.hypot(q[0] - p[0], q[1] - p[1]))
            d = np.stack(dists)
            count[y0:y1, x0:x1] += (d > margin).all(axis=0)
            ambiguous[y0:y1, x0:x1] |= (d > -margin).all(axis=0) & (np.abs(d) <= margin).any(axis=0)
    return count, ambiguous


def expected_colours(app, stencil):
    cmap = np.array([[int(v * 255) for v in rgb] for rgb in app.colormap], np.int16)   # D3DRGB truncates
    return cmap[np.minimum(stencil, app.mapsize - 1)]


def test_program_writes_its_png(tmp_path):
    stdout, stderr = run_program(NAME, tmp_path)
    assert stdout == ""
    png = np.asarray(Image.open(tmp_path / "out" / f"{NAME}.png"))
    assert png.shape == (480, 480, 3)
    frames, wrote = stderr.strip().split("\n")
    assert wrote == f"d3demu: wrote out/{NAME}.png"
    assert re.fullmatch(rf"{NAME}: 1 frame, [0-9.]+ ms per frame \(min [0-9.]+, max [0-9.]+\)", frames)


def test_counts_are_the_triangles_over_each_pixel():
    app, _, stencil = run()
    count, ambiguous = reference_counts(app)
    assert ambiguous.mean() < 0.05
    assert (stencil[~ambiguous] == count[~ambiguous]).all()
    # A real depth complexity: closed solids give two surfaces each, overlaps more.
    levels = set(np.unique(count[~ambiguous]))
    assert {0, 2, 4, 6} <= levels


def test_counts_follow_the_rotation():
    """Another view of the same scene (complexity.c's mouse): the counts still match."""
    app, _, stencil = run(g_fLRAngle=-65.0, g_fUDAngle=10.0)
    count, ambiguous = reference_counts(app)
    assert (stencil[~ambiguous] == count[~ambiguous]).all()
    assert count.max() >= 4


def test_each_level_is_shown_in_its_colour():
    app, rgb, stencil = run()
    assert (rgb == expected_colours(app, stencil)).all()
    assert len(np.unique(rgb.reshape(-1, 3), axis=0)) == len(np.unique(stencil))


def test_passed_and_failed_add_up_to_all():
    """complexity.c's depth-test toggle: the fragments that pass the depth test and those
    that fail it are, pixel for pixel, all of them."""
    _, _, every = run()
    _, _, passed = run(g_dwCountMode=1)
    _, _, failed = run(g_dwCountMode=2)
    assert (passed + failed == every).all()
    assert (passed != every).any() and (failed != 0).any()
    # every covered pixel has at least one fragment that passed (the nearest surface)
    assert ((passed > 0) == (every > 0)).all()


def test_without_the_stencil_test_the_last_level_covers_everything():
    app, good, stencil = run()
    _, bad, _ = run(g_bStencilTest=0)
    top = expected_colours(app, np.full_like(stencil, app.mapsize - 1))
    assert (bad == top).all()
    assert (good != bad).any(axis=-1).mean() > 0.5


def test_every_frame_starts_afresh():
    """Render() sets every state it relies on: a second frame gives the same buffers."""
    app = start(load(NAME), SIZE, SIZE)
    first = frame(app)
    second = frame(app)
    assert all((a == b).all() for a, b in zip(first, second))
