"""samples/multimirror.py (GLUT 3.7.6 progs/advanced97/multimirror.c): recursive planar
mirrors with nested stencil levels, checked on the buffers, and its draw() run on Mesa
(PyOpenGL + OSMesa) from the same source for comparison.

Level footprints are computed here in numpy from the C program's numbers (gluPerspective,
gluLookAt, the mirror quads and their reflections), not with glemu."""

import numpy as np
import pytest
from PIL import Image

from glemu import glut
from samplehelp import SAMPLES, SIZE, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "multimirror.py"
SECS = 1.0  # a fixed GLUT_ELAPSED_TIME for scene runs: the sphere at 36 degrees


def draw_frame(on_mesa=False, passes=8, viewpoint_passes=8, headsUp=0):
    """reshape() with draw_passes = viewpoint_passes (it sets the far plane), then draw()
    with draw_passes = passes, at SECS seconds."""
    def run(ns):
        ns["main"](["multimirror"])
        ns.update(draw_passes=viewpoint_passes, headsUp=headsUp)
        ns["reshape"](SIZE, SIZE)
        ns["draw_passes"] = passes
        ns["draw"]()
    return run_frame(SAMPLE, run, on_mesa, elapsed_ms=int(SECS * 1000))


def perspective(fovy, aspect, near, far):
    f = 1 / np.tan(np.radians(fovy) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                     [0, 0, -1, 0]])


def look_at(eye, center, up):
    eye, center, up = (np.asarray(v, float) for v in (eye, center, up))
    f = center - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    t = np.eye(4)
    t[:3, 3] = -eye
    return m @ t


MIRRORS = [  # (verts, scale, trans) of the C program's mirrors[]
    ([[-1, -.75, -.75], [-1, .75, -.75], [-1, .75, .75], [-1, -.75, .75]], [-1, 1, 1], [2, 0, 0]),
    ([[1, -.75, .75], [1, .75, .75], [1, .75, -.75], [1, -.75, -.75]], [-1, 1, 1], [-2, 0, 0]),
]


def reflection(j):
    _, scale, trans = MIRRORS[j]
    t = np.eye(4)
    t[:3, 3] = trans
    return np.diag([*scale, 1.0]) @ t


def footprint(matrix, verts, margin):
    """Pixel centres inside the projected convex polygon (clipped by the near plane, as GL
    clips), grown by `margin` pixels (positive) or shrunk (negative); and its signed area."""
    clip = np.c_[np.asarray(verts, float), np.ones(len(verts))] @ matrix.T
    near = clip[:, 2] + clip[:, 3]   # z >= -w inside
    poly = []
    for k in range(len(clip)):
        a, b, da, db = clip[k], clip[(k + 1) % len(clip)], near[k], near[(k + 1) % len(clip)]
        if da >= 0:
            poly.append(a)
        if (da >= 0) != (db >= 0):
            poly.append(a + (b - a) * (da / (da - db)))
    inside = np.zeros((SIZE, SIZE), bool)
    if len(poly) < 3:
        return inside, 0.0
    poly = np.array(poly)
    win = (poly[:, :2] / poly[:, 3:] + 1) * SIZE / 2
    n = len(win)
    area = sum(win[k, 0] * win[(k + 1) % n, 1] - win[(k + 1) % n, 0] * win[k, 1] for k in range(n))
    ys, xs = np.mgrid[0:SIZE, 0:SIZE] + 0.5
    inside[:] = True
    for k in range(n):
        (x0, y0), (x1, y1) = win[k], win[(k + 1) % n]
        dist = ((x1 - x0) * (ys - y0) - (y1 - y0) * (xs - x0)) * np.sign(area) / np.hypot(x1 - x0, y1 - y0)
        inside &= dist >= -margin
    return inside, area


def level_footprint(level, margin, passes=8, culled=False):
    """Where the mirrors drawn at stencil level `level` - 1 can be: the union over the
    chains of mirrors (no mirror twice in a row) of the last mirror through the reflections
    of the others, under the program's viewing matrix. culled: only the mirrors that face
    the eye there (the cull face is GL_BACK at even levels, flipped at every reflection)."""
    view = perspective(60, 1, .01, 4 + 2 * (passes // 2)) @ look_at((-2, 0, .75), (0, 0, 0), (0, 1, 0))
    out = np.zeros((SIZE, SIZE), bool)
    for first in range(2):
        chain = [first ^ (k & 1) for k in range(level)]
        m = view
        for j in chain[:-1]:
            m = m @ reflection(j)
        inside, area = footprint(m, MIRRORS[chain[-1]][0], margin)
        if not culled or (area > 0) == (level % 2 == 1):
            out |= inside
    return out


def test_program_writes_png_and_draws_from_idle(monkeypatch, tmp_path):
    """The idle callback draws once before GLUT's first reshape (GLUT 3.7 does the same:
    the expose arrives after the idle call), so the picture is the second frame; the
    __main__ block asks for two frames into out/multimirror.png (GLEMU_* defaults)."""
    monkeypatch.setenv("GLEMU_FRAMES", "2")
    monkeypatch.setenv("GLEMU_OUTPUT", "out/multimirror.png")
    run = run_headless(monkeypatch, SAMPLE, write_png=True)
    assert run.reason == "frames" and len(run.frames) == 2
    png = np.asarray(Image.open(tmp_path / "out" / "multimirror.png"))
    # glutInitWindowSize(256, 256) comes after glutInit, so it wins over -geometry (as in GLUT).
    assert png.shape == (256, 256, 3)
    assert (png == run.images[1][..., :3]).all()
    stencil = read_stencil(256, 256)
    assert stencil.max() >= 3  # at least three nested mirror levels
    orange = (png[..., 0] > 150) & (png[..., 1] > 40) & (png[..., 1] < 0.7 * png[..., 0]) & (png[..., 2] < 40)
    blue = (png[..., 2] > 120) & (png[..., 0] < 30)
    assert orange.sum() > 500 and blue.sum() > 1000  # the sphere and the cone


def test_heads_up_key_shows_red_floor(monkeypatch, tmp_path):
    """'h' toggles the heads-up view (stencil test off, red floor over the original room);
    the idle callback draws the next frame."""
    before = run_headless(monkeypatch, SAMPLE, frames=2).images[1][..., :3].astype(int)
    glut.reset()
    after = run_headless(monkeypatch, SAMPLE, keys=["h"], frames=3).images[1][..., :3].astype(int)
    red = lambda im: ((im[..., 0] > 200) & (im[..., 1] < 30) & (im[..., 2] < 30)).sum()
    assert red(before) == 0
    assert red(after) > 200  # the red floor of the middle room


def test_heads_up_view_without_stencil_shows_the_reflections_outside_the_room(monkeypatch, tmp_path):
    """The heads-up view is the C program's own look without the stencil test: from above,
    the reflected rooms, spheres and cones drawn at every level lie beside the real room
    (the red floor), where no mirror is; with the stencil (the normal view,
    test_reflections_only_inside_the_mirror_levels) each is kept inside its mirror."""
    im = run_headless(monkeypatch, SAMPLE, keys=["h"], frames=3).images[1][..., :3].astype(int)
    red = (im[..., 0] > 200) & (im[..., 1] < 30) & (im[..., 2] < 30)
    orange = (im[..., 0] > 150) & (im[..., 1] > 40) & (im[..., 1] < 0.7 * im[..., 0]) & (im[..., 2] < 40)
    blue = (im[..., 2] > 120) & (im[..., 0] < 30)
    room = np.nonzero(red.any(axis=0))[0]
    for shown in (orange, blue):
        xs = np.nonzero(shown)[1]
        left, right = xs < room.min(), xs > room.max()
        # copies on both sides of the real room
        assert left.sum() > 20 and right.sum() > 20


def test_stencil_levels_are_nested_inside_the_mirrors():
    frame = draw_frame()
    stencil = frame.stencil.astype(int)
    assert set(np.unique(stencil)) >= {0, 1, 2, 3}
    for level in range(1, stencil.max() + 1):
        marked = stencil >= level
        # Every pixel of level >= k lies inside a mirror seen at level k - 1 (1.5 pixels of
        # slack for the rasterizer's edge rule) ...
        assert not (marked & ~level_footprint(level, 1.5)).any(), level
        # ... and the mirrors are marked where they are seen: most of each footprint (the
        # rest is behind the sphere and cone of that level or beyond the far plane).
        core = level_footprint(level, -1.5, culled=True)
        if level <= 2:
            assert (marked & core).sum() > 0.6 * core.sum(), level


def test_reflections_only_inside_the_mirror_levels():
    deep = draw_frame(passes=8)
    flat = draw_frame(passes=1)   # one pass: the room alone, nothing stenciled
    one = draw_frame(passes=3)    # three: one pass in each mirror (the left one faces away)
    assert (flat.stencil == 0).all()
    # Where no mirror was marked, the 8-pass picture is the plain room ...
    level0 = deep.stencil == 0
    assert (deep.color[level0] == flat.color[level0]).all()
    # ... and inside the mirrors it shows something else (the reflected room and objects).
    assert (deep.color[~level0] != flat.color[~level0]).any(axis=-1).mean() > 0.5
    # A level-1 pixel shows the same reflection however deep the recursion goes below it.
    both1 = (deep.stencil == 1) & (one.stencil == 1)
    assert both1.sum() > 500
    assert (deep.color[both1] == one.color[both1]).all()
    assert set(np.unique(one.stencil)) == {0, 1}
    assert not ((one.stencil == 1) & ~level_footprint(1, 1.5)).any()


@requires_mesa
@pytest.mark.parametrize("headsUp", [0, 1], ids=["view", "heads_up"])
def test_draw_matches_mesa(headsUp):
    mesa = draw_frame(True, headsUp=headsUp)
    ours = draw_frame(False, headsUp=headsUp)
    assert (mesa.stencil != ours.stencil).sum() <= 4
    diff = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # GL leaves the split of a quadrilateral into triangles to the implementation: Mesa
    # draws GL_QUADS as (v0, v1, v3), (v1, v2, v3), glemu as (v0, v1, v2), (v0, v2, v3).
    # With smooth shading the lit colours of the room's large wall quads (white material,
    # so grey) differ inside each quad; everything else is within one step.
    grey = lambda c: (np.ptp(c[..., :3].astype(int), axis=-1) <= 1)
    off = diff > 1
    assert (off & ~(grey(mesa.color) & grey(ours.color))).sum() <= 4
    assert diff.max() <= 40
