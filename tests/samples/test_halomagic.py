"""samples/halomagic.py (GLUT 3.7 progs/examples/halomagic.c) end to end through the
headless GLUT, with the properties its stencil tricks promise checked on the buffers, and
its redraw() run on Mesa (PyOpenGL + OSMesa) from the same source for comparison.

Buffers: colour from the captured frame (last_run().images, PNG order, flipped here to GL's
bottom-up rows), stencil with glReadPixels after glutMainLoop returns (windows stay).
Menu values: 1 blended halo, 2 show halo, 7 shadows, 8 reflection, 9 object,
10 reflection stenciling, 11 shadow stenciling (the C enum's order)."""
import pathlib

import numpy as np
import pytest
from PIL import Image

import glemu
from glemu import glut
import samplehelp
from oracle import run_glemu, run_mesa
from samplehelp import read_stencil, requires_mesa, run_headless

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "halomagic.py"
SIZE = 150

HALO_YELLOW = (128, 128, 0)  # glColor3f(0.5, 0.5, 0.0), the cheap (unblended) halo
# A left-button drag of 20 pixels upwards: angle2 30 -> 10 degrees, a view just above the
# floor, from which the reflected model is seen below the floor's far edge.
LOW_VIEW = ["mouse:left:down:75:75", "motion:75:55", "mouse:left:up:75:55"]
# A middle-button drag of 63 pixels: lightAngle 0 -> 1.575 (light from +z), so the shadows
# of the arm and leg fall on the body's shadow; a left drag down: angle2 30 -> 70 (from above).
SIDE_LIGHT = ["mouse:left:down:75:75", "motion:75:115", "mouse:left:up:75:115",
              "mouse:middle:down:75:75", "motion:138:75", "mouse:middle:up:138:75"]




def run_sample(monkeypatch, tmp_path, keys=(), frames=None, write_png=False):
    """Run the sample headless at SIZE x SIZE; return (rgb rows bottom-up, stencil, run).
    write_png: keep the default output (out/halomagic.png in the test's directory)."""
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}"), keys, frames, write_png)
    return run.images[1][::-1, :, :3].astype(np.int16), read_stencil(SIZE, SIZE), run


def changed(a, b):
    return (a != b).any(axis=-1)


def blended_once(after, before, alpha, colour=(0, 0, 0), tol=1):
    """Per pixel: is `after` = alpha * colour + (1 - alpha) * before, within tol steps?"""
    expect = alpha * np.asarray(colour) * 255 + (1 - alpha) * before
    return (np.abs(after - expect) <= tol).all(axis=-1)


# ------------------------------------------------------------------ the program as such
def test_default_frame_writes_png_and_leaves_stencil_alone(monkeypatch, tmp_path):
    rgb, stencil, run = run_sample(monkeypatch, tmp_path, write_png=True)
    assert run.reason == "frames" and len(run.frames) == 1
    png = np.asarray(Image.open(tmp_path / "out" / "halomagic.png"))
    assert png.shape == (SIZE, SIZE, 3)
    assert (png[::-1] == rgb).all()
    # "Avoid clearing stencil when not using it": nothing touches the stencil by default.
    assert (stencil == 0).all()
    # Something of every part: black background, the grey floor top (0.3 white over black:
    # 76.5 -> 76), the green dinosaur, the yellow light arrow.
    colours = {tuple(int(v) for v in c) for c in rgb.reshape(-1, 3)}
    assert {(0, 0, 0), (76, 76, 76), (255, 255, 0)} <= colours
    assert (rgb == 76).all(axis=-1).sum() > 5000
    assert ((rgb[..., 1] > 2 * rgb[..., 0] + 40) & (rgb[..., 1] > 2 * rgb[..., 2] + 40)).sum() > 200


def test_halo_from_the_space_bar_is_drawn_only_outside_the_object(monkeypatch, tmp_path):
    # The space bar starts the idle callback; frame k shows haloTime 0.1 (k - 1), so frame 16
    # has haloScale 1 + 0.2 sin(1.5), close to the largest halo.
    plain, _, _ = run_sample(monkeypatch, tmp_path)
    glut.reset()
    halo, stencil, run = run_sample(monkeypatch, tmp_path, ["SPACE"], frames=16)
    assert run.reason == "frames" and len(run.frames) == 16
    ring = changed(halo, plain)
    assert ring.sum() > 300
    # Unblended halo: every changed pixel is exactly the halo colour ...
    assert (halo[ring] == HALO_YELLOW).all()
    # ... and the object is untouched: the model pass cleared bit 2 (0x4 of the clear value 4)
    # where the model is, the halo passes only where bit 2 is still set and INVERTs it.
    # So after the frame bit 2 is clear on the model and the ring, set everywhere else
    # (the light arrow is tagged too: the stencil test stays on, with the model's
    # ALWAYS/REPLACE, until the halo pass).
    bit2_clear = (stencil & 4) == 0
    assert bit2_clear[ring].all()
    model = bit2_clear & ~ring
    assert model.sum() > 1000
    assert (halo[model] == plain[model]).all()
    assert set(np.unique(stencil)) == {0, 4}  # no other bit is touched on this path
    # The ring surrounds the object: it touches the model's outline on the left and right.
    rows = np.nonzero(model.any(axis=1))[0]
    mid = rows[len(rows) // 2]
    cols = np.nonzero(model[mid])[0]
    assert ring[mid, :cols[0]].any() and ring[mid, cols[-1] + 1:].any()


@pytest.mark.parametrize("model", [1, 2, 3], ids=["sphere", "cube", "icosahedron"])
def test_halo_around_the_other_models(monkeypatch, tmp_path, model):
    """"Switch model" (menu 3) then "Show halo" (menu 2, haloScale 1 + maxHalo[model])."""
    switch = ["menu:3"] * model
    plain, _, _ = run_sample(monkeypatch, tmp_path, switch)
    glut.reset()
    halo, stencil, _ = run_sample(monkeypatch, tmp_path, switch + ["menu:2"])
    ring = changed(halo, plain)
    assert ring.sum() > 300
    assert (halo[ring] == HALO_YELLOW).all()
    bit2_clear = (stencil & 4) == 0
    assert bit2_clear[ring].all()
    model_px = bit2_clear & ~ring
    assert model_px.sum() > 500
    assert (halo[model_px] == plain[model_px]).all()


def test_texture_toggle(monkeypatch, tmp_path):
    """Texturing (glTexImage2D ...) lands with a later piece of issue 3; until then the
    sample's guard leaves "Toggle texture" (menu 6) without effect on the picture."""
    plain, _, _ = run_sample(monkeypatch, tmp_path)
    glut.reset()
    textured, _, run = run_sample(monkeypatch, tmp_path, ["menu:6"])
    assert run.reason == "frames" and len(run.frames) == 2
    if hasattr(glemu, "glTexImage2D"):
        # the floor shows the circles pattern (on Mesa, through the same source: 9291 pixels)
        assert changed(textured, plain).sum() > 1000
    else:
        assert (textured == plain).all()


def test_blended_halo_blends_each_pixel_once(monkeypatch, tmp_path):
    plain, _, _ = run_sample(monkeypatch, tmp_path)
    glut.reset()
    halo, stencil, _ = run_sample(monkeypatch, tmp_path, ["menu:1", "menu:2"])
    ring = changed(halo, plain)
    assert ring.sum() > 300
    # glColor4f(0.8, 0.8, 0.0, 0.3) over what was there, once: the INVERT of bit 2 makes
    # every later fragment of the enlarged model at that pixel fail EQUAL 0x4.
    assert blended_once(halo[ring], plain[ring], 0.3, (0.8, 0.8, 0.0)).all()
    assert ((stencil & 4) == 0)[ring].all()


def test_stenciled_reflection_stays_inside_the_floor(monkeypatch, tmp_path):
    plain, _, _ = run_sample(monkeypatch, tmp_path, LOW_VIEW)
    glut.reset()
    refl, stencil, _ = run_sample(monkeypatch, tmp_path, LOW_VIEW + ["menu:8"])
    glut.reset()
    loose, loose_stencil, _ = run_sample(monkeypatch, tmp_path, LOW_VIEW + ["menu:10", "menu:8"])
    # The floor was drawn with stencil ALWAYS 1, write mask 0x1 and no depth test: bit 0 is
    # the floor's whole projected area; nothing later writes bit 0.
    floor = (stencil & 1) == 1
    assert 2000 < floor.sum() < SIZE * SIZE // 2
    seen = changed(refl, plain)
    assert seen.sum() > 500  # the reflection shows ...
    assert not (seen & ~floor).any()  # ... only on the floor
    # Without reflection stenciling the reflected model also shows below the floor ...
    leak = changed(loose, plain) & ~floor
    assert leak.sum() > 50
    # ... while on the floor the picture is the same (depth test and the blended floor top).
    assert (loose[floor] == refl[floor]).all()
    assert (loose_stencil == 0).all()  # and the stencil is never cleared nor written


@pytest.mark.parametrize("view", [[], SIDE_LIGHT], ids=["default", "side_light"])
def test_stenciled_shadow_is_blended_once_on_the_floor(monkeypatch, tmp_path, view):
    # Reflection and shadows on (reflection stenciling puts the floor into bit 0).
    base, _, _ = run_sample(monkeypatch, tmp_path, view + ["menu:8"])
    glut.reset()
    shadowed, stencil, _ = run_sample(monkeypatch, tmp_path, view + ["menu:8", "menu:7"])
    shadow = changed(shadowed, base)
    assert shadow.sum() > 300
    # 50% black, blended exactly once everywhere: uniform darkening, no darker spots.
    assert blended_once(shadowed[shadow], base[shadow], 0.5).all()
    # Stencil: the floor top set bit 1 (0x2), the shadow passes NOTEQUAL 0 on bit 1 and
    # REPLACEs it with 0. So the shadowed pixels are exactly the floor pixels (bit 0) whose
    # bit 1 is clear again; every shadow pixel darkens something (the floor top is >= 0.3 white).
    floor = (stencil & 1) == 1
    assert ((floor & ((stencil & 2) == 0)) == shadow).all()


def test_stencil_not_the_depth_test_blends_the_shadow_once(monkeypatch, tmp_path):
    """The seed's dark spots on glemu: with the shadow's depth writes off (menu 16, an
    addition) the depth test no longer rejects a second coplanar shadow fragment, so where
    the projected parts overlap the shadow blends twice without shadow stenciling (menu 11),
    and once with it."""
    keys = SIDE_LIGHT + ["menu:8", "menu:16"]
    base, _, _ = run_sample(monkeypatch, tmp_path, keys)
    glut.reset()
    good, _, _ = run_sample(monkeypatch, tmp_path, keys + ["menu:7"])
    glut.reset()
    bad, _, _ = run_sample(monkeypatch, tmp_path, keys + ["menu:7", "menu:11"])
    shadow = changed(good, base)
    assert shadow.sum() > 300
    assert blended_once(good[shadow], base[shadow], 0.5).all()
    spots = changed(bad, base)
    assert (spots == shadow).all()
    once = blended_once(bad, base, 0.5)
    twice = blended_once(bad, base, 0.75) & ~once & (base.max(axis=-1) > 20)
    assert (twice & spots).sum() > 50


# ------------------------------------------------------------------ the same redraw() on Mesa
def sample_scene(settings, on_mesa):
    """The sample's own main() (GL setup) and redraw() with `settings` assigned to its
    globals (tests/samples/samplehelp.py runs the source on glemu or PyOpenGL)."""
    def run(ns):
        ns["main"](["halomagic.py"])
        ns.update(settings)
        ns["redraw"]()
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def on_both(settings):
    return (run_mesa(sample_scene(settings, True), SIZE, SIZE),
            run_glemu(sample_scene(settings, False), SIZE, SIZE))


@requires_mesa
@pytest.mark.parametrize("settings", [
    {},
    {"haloScale": 1.2},
    {"haloScale": 1.2, "blendedHalo": 1},
    {"renderReflection": 1},
    {"renderReflection": 1, "stencilReflection": 0, "angle2": 10},
    {"renderShadow": 1},
    {"renderShadow": 1, "renderReflection": 1, "haloScale": 1.2},
    {"renderShadow": 1, "renderReflection": 1, "lightAngle": 1.575, "angle2": 70},
], ids=["default", "halo", "blended_halo", "reflection", "reflection_unstenciled",
        "shadow", "all", "side_light"])
def test_redraw_matches_mesa(settings):
    mesa, ours = on_both(settings)
    colour = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # Up to 4 pixels differ: the ends of the 3-pixel-wide white line at the light arrow
    # (glLineWidth(3)), where glemu's wide-line fragments reach one step further than Mesa's.
    assert (colour > 1).sum() <= 4
    assert (mesa.stencil != ours.stencil).sum() <= 4


@requires_mesa
def test_unstenciled_shadow_double_blends_on_mesa():
    """The artifact shadow stenciling removes, on the reference: with stencilShadow off,
    overlapping shadow polygons blend twice (25% instead of 50% of the floor) where Mesa's
    depth values of coplanar triangles let a second fragment pass GL_LESS. glemu's
    interpolated depth is the same for every triangle of the shadow plane here, so the depth
    test alone already rejects second fragments: glemu shows no such spots (not asserted:
    the spec requires neither)."""
    settings = {"lightAngle": 1.575, "angle2": 70}
    base = run_mesa(sample_scene(settings, True), SIZE, SIZE).color[..., :3].astype(int)
    for stencil_shadow, expect_double in ((1, False), (0, True)):
        s = run_mesa(sample_scene(dict(settings, renderShadow=1, stencilShadow=stencil_shadow), True),
                     SIZE, SIZE).color[..., :3].astype(int)
        shadow = changed(s, base)
        assert shadow.sum() > 300
        double = blended_once(s[shadow], base[shadow], 0.75) & (base[shadow].max(axis=-1) > 20)
        assert double.any() == expect_double
