"""samples/dinoshade.py (GLUT 3.7 progs/examples/dinoshade.c) end to end through the
headless GLUT, with the seed's promises checked on the buffers, and its redraw() run on
Mesa (PyOpenGL + OSMesa) from the same source for comparison.

Buffers: colour from the captured frame (last_run().images, flipped here to GL's
bottom-up rows), stencil with glReadPixels after glutMainLoop returns (windows stay).
Menu values (the C enum's order): 1 motion, 3 texture, 4 shadows, 5 reflection,
6 dinosaur, 7 reflection stenciling, 8 shadow stenciling, 9 shadow offset,
10 positional light, 13 shadow depth writes (an addition to the C program).
The program animates by default (idle callback); every scripted run starts with "menu:1"
(motion off) so that runs with different events show the same light and jump."""
import pathlib
import runpy

import numpy as np
import pytest
from PIL import Image

from glemu import glut
import samplehelp
from samplehelp import read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "dinoshade.py"
SIZE = 150

STOP = ["menu:1"]
# A left-button drag of 27 pixels upwards: angle2 30 -> 3 degrees, a view just above the
# floor, from which the reflected dinosaur reaches below the floor's front edge.
LOW_VIEW = ["mouse:left:down:75:75", "motion:75:48", "mouse:left:up:75:48"]
# A drag of 60 pixels upwards: angle2 30 -> -30 degrees, the floor seen from below.
BELOW_VIEW = ["mouse:left:down:75:75", "motion:75:15", "mouse:left:up:75:15"]
# lightAngle 0.03 -> 1.605 (light from +z) and the view from above (angle2 70): the arm
# and leg shadows fall onto the body's shadow.
SIDE_LIGHT = ["mouse:left:down:75:75", "motion:75:115", "mouse:left:up:75:115",
              "mouse:middle:down:75:75", "motion:138:75", "mouse:middle:up:138:75"]


def run_sample(monkeypatch, keys=(), write_png=False):
    """Run the sample headless at SIZE x SIZE; return (rgb rows bottom-up, stencil, run)."""
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}"), keys, write_png=write_png)
    return run.images[1][::-1, :, :3].astype(np.int16), read_stencil(SIZE, SIZE), run


def runs(monkeypatch, *key_lists):
    out = []
    for keys in key_lists:
        glut.reset()
        out.append(run_sample(monkeypatch, keys))
    return out


def changed(a, b):
    return (a != b).any(axis=-1)


def blended(after, before, alpha, tol=1):
    """Per pixel: is `after` = (1 - alpha) * before (alpha black over it), within tol steps?"""
    return (np.abs(after - (1 - alpha) * before) <= tol).all(axis=-1)


# ------------------------------------------------------------------ the program as such
def test_default_frame_writes_png(monkeypatch, tmp_path):
    rgb, stencil, run = run_sample(monkeypatch, write_png=True)
    assert run.reason == "frames" and len(run.frames) == 1
    png = np.asarray(Image.open(tmp_path / "out" / "dinoshade.png"))
    assert png.shape == (SIZE, SIZE, 3)
    assert (png[::-1] == rgb).all()
    # Stencil: 0 off the floor, 1 where only the stencil floor reached, 3 on the top of the
    # floor, 2 where the shadow pass went; nothing else.
    assert set(np.unique(stencil)) <= {0, 1, 2, 3}
    assert (stencil == 3).sum() > 3000 and (stencil == 2).sum() > 100
    # The floor is textured with green circles (GL_MODULATE of the 0.3 white top).
    colours = {tuple(int(v) for v in c) for c in rgb.reshape(-1, 3)}
    assert (0, 0, 0) in colours and (255, 255, 0) in colours  # background, light arrow
    green = (rgb[..., 1] > rgb[..., 0] + 20) & (rgb[..., 1] > rgb[..., 2] + 20)
    assert green.sum() > 500


def test_motion_animates_the_light(monkeypatch, tmp_path):
    """The idle callback moves the light (lightAngle += 0.03 per call) and makes the
    dinosaur jump: every frame is drawn anew and the pictures change."""
    monkeypatch.setattr("sys.argv", [str(SAMPLE), "-geometry", f"{SIZE}x{SIZE}"])
    glut.configure_headless(frames=6, output=str(tmp_path / "f_%03d.png"))
    runpy.run_path(str(SAMPLE), run_name="__main__")
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 6
    first, last = (np.asarray(Image.open(run.frames[i].path)) for i in (0, -1))
    assert changed(first, last).sum() > 100


def test_reflection_stays_inside_the_floor(monkeypatch):
    # Shadows off (menu 4), so that only the reflection's stencil pass writes stencil.
    base = STOP + ["menu:4"] + LOW_VIEW
    (plain, _, _), (refl, stencil, _), (loose, loose_stencil, _) = runs(
        monkeypatch, base + ["menu:5"], base, base + ["menu:7"])
    # The floor was drawn with ALWAYS 1, REPLACE on every outcome and no depth test: the
    # stencil is 1 on the floor's whole projected area and 0 elsewhere.
    floor = stencil == 1
    assert set(np.unique(stencil)) == {0, 1}
    assert 2000 < floor.sum() < SIZE * SIZE * 3 // 4
    seen = changed(refl, plain)
    assert seen.sum() > 500           # the reflection shows ...
    assert not (seen & ~floor).any()  # ... only on the floor
    # The seed's "bad" version: without reflection stenciling the reflected dinosaur also
    # shows below the floor's edge ...
    leak = changed(loose, plain) & ~floor
    assert leak.sum() > 50
    # ... while on the floor the picture is the same (depth test and the blended floor top).
    assert (loose[floor] == refl[floor]).all()
    # That frame neither clears nor writes the stencil: it still holds the floor of the
    # frame before, which is the stenciled run's last frame.
    assert (loose_stencil == stencil).all()


@pytest.mark.parametrize("view", [[], SIDE_LIGHT], ids=["default", "side_light"])
def test_shadow_is_blended_once_on_the_floor(monkeypatch, view):
    (base, _, _), (shadowed, stencil, _) = runs(
        monkeypatch, STOP + view + ["menu:4"], STOP + view)
    shadow = changed(shadowed, base)
    assert shadow.sum() > 150
    # 50% black, blended exactly once everywhere: uniform darkening, no darker spots.
    assert blended(shadowed[shadow], base[shadow], 0.5).all()
    # The floor top set stencil 3; the shadow pass (LESS 2, REPLACE on every outcome) set 2
    # wherever a shadow fragment reached, drawing only where the stencil was 3 before.
    assert set(np.unique(stencil)) <= {0, 1, 2, 3}
    assert (stencil[shadow] == 2).all()
    assert (stencil == 3).sum() > 3000


def test_stencil_not_the_depth_test_blends_the_shadow_once(monkeypatch):
    """The seed's dark spots (Not Quite So Easy (1)) on glemu: with the shadow's depth
    writes off (menu 13) the depth test no longer rejects a second coplanar shadow fragment,
    so the overlapping parts of the projected dinosaur (arms and legs over the body, seen
    with the side light) blend twice without shadow stenciling (menu 8), and exactly once
    with it: the stencil removes them."""
    keys = STOP + SIDE_LIGHT + ["menu:13"]
    (base, _, _), (good, stencil, _), (bad, _, _) = runs(
        monkeypatch, keys + ["menu:4"], keys, keys + ["menu:8"])
    shadow = changed(good, base)
    assert shadow.sum() > 300
    assert blended(good[shadow], base[shadow], 0.5).all()
    assert (stencil[shadow] == 2).all()
    # Without the stencil the same pixels darken, some of them twice (25% left) or more.
    spots = changed(bad, base)
    assert (spots == shadow).all()
    once = blended(bad, base, 0.5)
    twice = blended(bad, base, 0.75) & ~once & (base.max(axis=-1) > 20)
    assert (twice & spots).sum() > 50
    assert (bad[spots & ~once] <= good[spots & ~once]).all()


def test_shadow_stays_on_the_top_of_the_floor(monkeypatch):
    """Seen from below, the shadow must not show on the floor's blue bottom: only the top
    (front-facing from above) set stencil 3. With shadow stenciling off (menu 8) it does:
    the projected shadow, lifted towards the eye by the polygon offset, darkens the bottom."""
    (base, _, _), (good, _, _), (bad, _, _) = runs(
        monkeypatch, STOP + BELOW_VIEW + ["menu:4"], STOP + BELOW_VIEW, STOP + BELOW_VIEW + ["menu:8"])
    assert (good == base).all()
    spots = changed(bad, base)
    assert spots.sum() > 100
    assert blended(bad[spots], base[spots], 0.5).all()
    # what was darkened is the blue, textured floor bottom
    assert (base[spots][:, 2] > base[spots][:, 0]).all()


def test_offset_off_loses_the_shadow_to_the_floor(monkeypatch):
    """The seed's z-fighting: without polygon offset (menu 9) the shadow's depth equals the
    floor's and GL_LESS rejects it. How many pixels survive is left to the implementation
    (rounding of two triangles' depth at one point); on glemu the depths are equal and none
    do, on Mesa some 5% (test_offset_off_shadow_fights_on_mesa). With offset the whole
    shadow shows."""
    (base, _, _), (offset, _, _), (no_offset, _, _) = runs(
        monkeypatch, STOP + ["menu:4"], STOP, STOP + ["menu:9"])
    full = changed(offset, base).sum()
    assert full > 150
    assert changed(no_offset, base).sum() < full // 4


def test_texture_toggle(monkeypatch):
    """"Toggle texture" (menu 3): the floor loses its circles; what is left is the plain
    0.3 white top over the 0.7 reflection and the blue bottom colour."""
    (textured, _, _), (plain, _, _) = runs(monkeypatch, STOP + ["menu:4", "menu:5"],
                                            STOP + ["menu:4", "menu:5", "menu:3"])
    assert changed(textured, plain).sum() > 3000
    floor_top = plain[(plain == 76).all(axis=-1)]  # 0.3 * 255 = 76.5 -> 76
    assert len(floor_top) > 3000


# ------------------------------------------------------------------ the same redraw() on Mesa
def sample_scene(settings, on_mesa):
    """The sample's own main() (GL setup) and redraw() with `settings` assigned to its
    globals (tests/samples/samplehelp.py runs the source on glemu or PyOpenGL)."""
    def run(ns):
        ns["main"](["dinoshade.py"])
        ns.update(settings)
        ns["redraw"]()
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def on_mesa(settings):
    return run_mesa(sample_scene(settings, True), SIZE, SIZE)


SIDE = {"lightAngle": 1.575, "angle2": 70}


@requires_mesa
@pytest.mark.parametrize("settings", [
    {},
    {"renderShadow": 0},
    {"renderReflection": 0, "renderShadow": 0},
    {"stencilReflection": 0, "angle2": 3},
    {"useTexture": 0},
    SIDE,
    {"angle2": -30},
    {"directionalLight": 0, "renderDinosaur": 0},
], ids=["default", "no_shadow", "dinosaur_only", "reflection_unstenciled", "untextured",
        "side_light", "below", "positional_no_dino"])
def test_redraw_matches_mesa(settings):
    mesa = on_mesa(settings)
    ours = run_glemu(sample_scene(settings, False), SIZE, SIZE)
    assert (mesa.stencil == ours.stencil).all()
    colour = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # Equal within one step, but for a few pixels where the result is the implementation's:
    # with the positional light the lit colours vary across the dinosaur's flat sides, and
    # those are triangulated by each side's own GLU tessellator (libGLU's sweep on Mesa,
    # glemu's here), so the Gouraud colours inside them differ (seen: 12 pixels of the
    # reflection, up to 19 steps). At most 0.1% of the window.
    assert (colour > 1).sum() <= SIZE * SIZE // 1000


@requires_mesa
def test_unstenciled_shadow_double_blends_on_mesa():
    """The dark spots of the seed's "Not Quite So Easy (1)", on the reference: with shadow
    stenciling off, overlapping shadow polygons blend twice (25% of the floor left) where
    Mesa's per-triangle depth (its polygon offset slope is computed per triangle) lets a
    second coplanar fragment pass GL_LESS. glemu's offset depth is the same for every
    triangle of the shadow plane, so the depth test alone rejects second fragments and
    glemu shows no such spots (not asserted: the spec requires neither)."""
    base = on_mesa(dict(SIDE, renderShadow=0)).color[..., :3].astype(int)
    for stencil_shadow, expect_double in ((1, False), (0, True)):
        s = on_mesa(dict(SIDE, stencilShadow=stencil_shadow)).color[..., :3].astype(int)
        shadow = changed(s, base)
        assert shadow.sum() > 300
        double = blended(s[shadow], base[shadow], 0.75) & (base[shadow].max(axis=-1) > 20)
        assert double.any() == expect_double


@requires_mesa
def test_unstenciled_shadow_without_depth_writes_double_blends_on_mesa():
    """The same on the reference: with the shadow's depth writes off (menu 13) the spots
    come and go with shadow stenciling alone."""
    base = on_mesa(dict(SIDE, renderShadow=0)).color[..., :3].astype(int)
    for stencil_shadow, expect_double in ((1, 0), (0, 50)):
        s = on_mesa(dict(SIDE, depthWriteShadow=0, stencilShadow=stencil_shadow)).color[..., :3].astype(int)
        shadow = changed(s, base)
        assert shadow.sum() > 300
        double = blended(s, base, 0.75) & ~blended(s, base, 0.5) & (base.max(axis=-1) > 20)
        assert ((double & shadow).sum() > expect_double) == bool(expect_double)


@requires_mesa
def test_offset_off_shadow_fights_on_mesa():
    """Z-fighting on the reference: without polygon offset only a few, scattered shadow
    pixels win the depth test against the floor."""
    base = on_mesa(dict(SIDE, renderShadow=0)).color[..., :3].astype(int)
    full = changed(on_mesa(SIDE).color[..., :3].astype(int), base).sum()
    fought = changed(on_mesa(dict(SIDE, offsetShadow=0)).color[..., :3].astype(int), base).sum()
    assert 0 < fought < full // 4
