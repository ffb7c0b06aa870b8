"""samples/csg.py (GLUT 3.7.6 progs/advanced/csg.c): CSG of a cone (A) and a sphere (B)
with stencil parity, checked against the CSG of the analytic solids computed here in numpy
along each pixel's ray, and its redraw() run on Mesa (PyOpenGL + OSMesa) for comparison.

What the C program draws: sub(a, b) culls GL_FRONT for a (so it draws a's back faces where
they lie inside b), then b's front faces outside a. That is the surface of b - a, so the
menu's "A sub B" (sub(cone, sphere)) shows sphere - cone and "B sub A" shows cone - sphere.
The port keeps this (it is the C program's behaviour, also on Mesa); the checks below name
the solid that is drawn."""
import numpy as np
import pytest

from samplehelp import SAMPLES, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "csg.py"
SIZE = 64
CSG_A, CSG_B, CSG_A_OR_B, CSG_A_AND_B, CSG_A_SUB_B, CSG_B_SUB_A = range(6)

# The solid each menu entry draws, as a function of (inside cone, inside sphere).
SOLID = {CSG_A: lambda a, b: a, CSG_B: lambda a, b: b, CSG_A_OR_B: np.logical_or,
         CSG_A_AND_B: np.logical_and,
         CSG_A_SUB_B: lambda a, b: b & ~a,    # sub(cone, sphere): sphere - cone (see above)
         CSG_B_SUB_A: lambda a, b: a & ~b}    # sub(sphere, cone): cone - sphere


def draw(on_mesa=False, **settings):
    def run(ns):
        ns["main"](["csg"])
        ns.update(settings)
        ns["redraw"]()
    return run_frame(SAMPLE, run, on_mesa, size=SIZE)


def analytic(op, viewangle=0.0, cone=(0, 0, 0), sphere=(0, 0, 0), slack=0.0):
    """Per pixel: 0 nothing, 1 the nearest surface of the solid is the cone's, 2 the
    sphere's, -1 both at once. glOrtho(-50, 50, ...) with the eye looking down -z; the
    modelview turns the scene by viewangle about y; slack grows both solids (radii)."""
    step = 0.2   # along the ray; the robustness margins below are 0.4
    c = (-50 + (np.arange(SIZE) + 0.5) * 100 / SIZE).astype(np.float32)
    ze = np.arange(50, -50, -step, dtype=np.float32)
    ye, xe, ze = np.meshgrid(c, c, ze, indexing="ij")
    t = np.radians(viewangle)   # object = R_y(-viewangle) eye
    x = np.cos(t) * xe - np.sin(t) * ze
    z = np.sin(t) * xe + np.cos(t) * ze
    y = ye
    h = z - cone[2] + 30        # height along the cone's axis (+z), base at 0, apex at 60
    r = np.hypot(x - cone[0], y - cone[1])
    in_a = (h >= -slack) & (h <= 60 + slack) & (r <= 15 * (1 - h / 60) + slack)
    in_b = (x - sphere[0]) ** 2 + (y - sphere[1]) ** 2 + (z - sphere[2]) ** 2 <= (20 + slack) ** 2
    solid = SOLID[op](in_a, in_b)
    solid[..., 0] = False
    first = solid.argmax(axis=-1)
    hit = solid.any(axis=-1)
    idx = np.ix_(np.arange(SIZE), np.arange(SIZE))
    a_changed = in_a[idx + (first,)] != in_a[idx + (first - 1,)]
    b_changed = in_b[idx + (first,)] != in_b[idx + (first - 1,)]
    owner = np.where(a_changed & b_changed, -1, np.where(a_changed, 1, 2))
    return np.where(hit, owner, 0)


def classify(colour):
    """0 background (black), 1 cone colour (blue), 2 sphere colour (orange)."""
    c = colour[..., :3].astype(int)
    return np.where(c.max(axis=-1) < 8, 0, np.where(c[..., 2] > c[..., 0], 1, 2))


CASES = [
    (CSG_A_OR_B, 0.0, (0, 0, 0), (0, 0, 0)),
    (CSG_A_AND_B, 0.0, (0, 0, 0), (0, 0, 0)),
    (CSG_A_SUB_B, 0.0, (0, 0, 0), (0, 0, 0)),
    (CSG_B_SUB_A, 0.0, (0, 0, 0), (0, 0, 0)),
    (CSG_A_AND_B, -60.0, (0, 0, 0), (8, 6, 0)),
    (CSG_A_SUB_B, -60.0, (0, 0, 0), (8, 6, 0)),
    (CSG_B_SUB_A, -60.0, (0, 0, 0), (8, 6, 0)),
    (CSG_B_SUB_A, 30.0, (5, -5, 0), (0, 0, 0)),
]
IDS = ["or", "and", "A_sub_B", "B_sub_A", "and_turned", "A_sub_B_turned", "B_sub_A_turned",
       "B_sub_A_moved"]


def settings(op, viewangle, cone, sphere):
    return dict(csg_op=op, viewangle=viewangle, coneX=cone[0], coneY=cone[1], coneZ=cone[2],
                sphereX=sphere[0], sphereY=sphere[1], sphereZ=sphere[2])


@pytest.mark.parametrize("op, viewangle, cone, sphere", CASES, ids=IDS)
def test_drawn_surface_is_the_solids_nearest_surface(op, viewangle, cone, sphere):
    seen = classify(draw(**settings(op, viewangle, cone, sphere)).color)
    want = analytic(op, viewangle, cone, sphere)
    # Judge only pixels whose answer does not change when the solids grow or shrink by
    # 0.4 units (about 0.4 pixel): the quadrics are polygons (64 slices) inside the true
    # surfaces, and rasterization decides silhouette pixels by their centres.
    robust = ((want == analytic(op, viewangle, cone, sphere, 0.4)) &
              (want == analytic(op, viewangle, cone, sphere, -0.4)) & (want >= 0))
    assert robust.mean() > 0.8
    bad = robust & (seen != want)
    assert bad.sum() <= 2, np.argwhere(bad)[:5]
    assert (want > 0).sum() > 100


def test_difference_shows_nothing_of_the_subtracted_solid_in_front():
    """Cone - sphere ("B sub A"), looking down the cone's axis (the cone's surface at distance
    r from the axis is at z = 30 - 4r, the sphere spans |z| <= sqrt(400 - r^2)): the apex
    pokes out of the sphere for r < 2.54, blue; then the cone's surface is inside the sphere
    and what is left of the cone is below it, seen through the sphere's back faces (orange,
    two-sided lighting) down to r = 11.58, where the cone's surface passes below the sphere:
    blue again out to r = 15; nowhere the sphere's front; nothing outside the cone."""
    frame = draw(csg_op=CSG_B_SUB_A)
    seen = classify(frame.color)
    c = -50 + (np.arange(SIZE) + 0.5) * 100 / SIZE
    r = np.hypot(*np.meshgrid(c, c, indexing="ij"))
    assert (seen[r > 15.6] == 0).all()
    assert (seen[r < 1.8] == 1).all()
    assert (seen[(r > 3.3) & (r < 10.8)] == 2).all()
    assert (seen[(r > 12.4) & (r < 14.4)] == 1).all()


def test_program_menu_and_keys(monkeypatch, tmp_path):
    run = run_headless(monkeypatch, SAMPLE, keys=["menu:A and B", "s", "s", "s"], write_png=True)
    assert run.reason == "frames" and len(run.frames) >= 4
    assert all((tmp_path / f.path).exists() for f in run.frames)
    picture = run.images[1][::-1]
    seen = classify(picture)
    big = analytic(CSG_A_AND_B, 30.0)   # three "s": viewangle 30, at SIZE pixels here
    assert picture.shape[:2] == (512, 512)
    assert 0.8 < (seen > 0).sum() / ((big > 0).sum() * (512 / SIZE) ** 2) < 1.2
    assert read_stencil(512, 512).max() <= 2


@requires_mesa
@pytest.mark.parametrize("op, viewangle, cone, sphere", CASES, ids=IDS)
def test_redraw_matches_mesa(op, viewangle, cone, sphere):
    mesa = draw(True, **settings(op, viewangle, cone, sphere))
    ours = draw(False, **settings(op, viewangle, cone, sphere))
    diff = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # The same triangles, the same fragments: at most a pixel or two may differ where an
    # edge passes exactly through a pixel centre (seen: none).
    assert (diff > 1).sum() <= 2
    assert (mesa.stencil != ours.stencil).sum() <= 2
