"""samples/multilight.py (several boxes, three coloured point lights, shadow volumes per
light and additive lit passes; no C original): every pixel's colour must be the ambient
picture plus, for each light, that light's own contribution where that light reaches the
pixel. The parts are measured with renders of the same program: ambient only (all lights
off), each light alone without shadows (its contribution everywhere), each light alone
with shadows (its stencil mask, left in the stencil by its volume pass). The masks
themselves are checked against the true shadows (the segment from each pixel's point to
the light against every box, test_robustvol.shadow_truth). display() also runs on Mesa."""
import pathlib

import numpy as np
import pytest

import samplehelp
from samplehelp import assert_wrote_last_frame, read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa
from test_robustvol import settled, shadow_truth

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "multilight.py"
SIZE = samplehelp.SIZE
NLIGHTS = 3


def only(i):
    return {"lightSwitch": [int(j == i) for j in range(NLIGHTS)]}


NONE = {"lightSwitch": [0, 0, 0]}


def scene(settings, on_mesa, facts=None):
    def run(ns):
        ns["main"](["multilight.py"])
        ns.update(settings)
        ns["display"]()
        if facts is not None:
            facts["projection"] = np.asarray(ns["glGetDoublev"](ns["GL_PROJECTION_MATRIX"]),
                                             float).reshape(4, 4).T
            facts["modelview"] = np.asarray(ns["glGetDoublev"](ns["GL_MODELVIEW_MATRIX"]),
                                            float).reshape(4, 4).T
            facts["lights"] = [np.array(p[:3], float) for p in ns["lightPositions"]]
            facts["boxes"] = [(np.array(c, float), np.array(h, float)) for c, h, _ in ns["boxes"]]
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def ours(settings, facts=None):
    return run_glemu(scene(settings, False, facts), SIZE, SIZE)


def rgb(buffers):
    return buffers.color[..., :3].astype(int)


def parts():
    """(ambient picture, [light i's contribution], [light i reaches the pixel])."""
    ambient = rgb(ours(NONE))
    contribution = [rgb(ours(dict(only(i), renderShadows=0))) - ambient for i in range(NLIGHTS)]
    reaches = [ours(only(i)).stencil == 0 for i in range(NLIGHTS)]
    return ambient, contribution, reaches


def test_each_lights_mask_is_its_true_shadow():
    facts = {}
    buffers = ours(only(0), facts)
    drawn = buffers.depth < (1 << 24) - 1
    for i in range(NLIGHTS):
        single = ours(only(i))
        truth = np.zeros(drawn.shape, bool)
        for centre, half in facts["boxes"]:
            m = dict(facts, light=facts["lights"][i], box=(centre, half))
            in_shadow, _ = shadow_truth(single.depth, m)
            truth |= in_shadow
        keep = settled(truth, drawn)
        assert truth[keep].sum() > 300 and keep.sum() > SIZE * SIZE // 3
        assert ((single.stencil != 0) == truth)[keep].all()


def test_colour_is_the_sum_of_the_lights_that_reach_the_pixel():
    ambient, contribution, reaches = parts()
    picture = rgb(ours({}))
    expect = ambient + sum(c * r[..., None] for c, r in zip(contribution, reaches))
    # Every added pass rounds once to 8 bits: up to one step per light.
    assert np.abs(picture - expect).max() <= NLIGHTS
    # The shadows overlap: some pixels are reached by each number of lights, 0 to 3.
    reached = sum(r.astype(int) for r in reaches)
    drawn = ours({}).depth < (1 << 24) - 1
    for n in range(NLIGHTS + 1):
        assert ((reached == n) & drawn).sum() > 20
    # and each light's contribution is real (not lost in rounding) where it is added
    for c, r in zip(contribution, reaches):
        assert (c[r & drawn].max(axis=-1) > 10).mean() > 0.9


def test_uncleared_stencil_lets_earlier_shadows_block_later_lights():
    """Key 'c': the stencil is not cleared between lights, so light i is added only where
    no volume of lights 0..i reached: the shadows of light 1 take lights 2 and 3 too."""
    ambient, contribution, reaches = parts()
    bad = rgb(ours({"clearBetweenLights": 0}))
    expect = ambient.copy()
    blocked = np.zeros(reaches[0].shape, bool)
    for c, r in zip(contribution, reaches):
        blocked |= ~r
        expect += c * (~blocked)[..., None]
    assert np.abs(bad - expect).max() <= NLIGHTS
    good = rgb(ours({}))
    wrong = ~reaches[0] & (reaches[1] | reaches[2])
    assert wrong.sum() > 100
    assert (np.abs(bad - good).max(axis=-1)[wrong] > 10).all()


def run_sample(monkeypatch, argv=(), keys=()):
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}", *argv), keys,
                       write_png=True)
    return run.images[1][::-1, :, :3].astype(int), read_stencil(SIZE, SIZE), run


@pytest.mark.parametrize("argv, keys, settings", [
    ((), (), {}),
    ((), ("c",), {"clearBetweenLights": 0}),
    ((), ("1", "3"), {"lightSwitch": [0, 1, 0]}),
    (("-noshadows",), (), {"renderShadows": 0}),
    (("-light3", "-noclear"), ("s", "s"), dict(only(2), clearBetweenLights=0)),
], ids=["default", "key_c", "keys_1_3", "argv_noshadows", "argv_light3_keys_s_s"])
def test_program_keys_and_options(monkeypatch, argv, keys, settings):
    picture, stencil, run = run_sample(monkeypatch, argv, keys)
    assert run.reason == "frames"
    direct = ours(settings)
    assert (picture == rgb(direct)).all()
    assert (stencil == direct.stencil).all()
    assert_wrote_last_frame(run, picture, "multilight", keys)


@requires_mesa
@pytest.mark.parametrize("settings", [{}, {"clearBetweenLights": 0}, {"renderShadows": 0},
                                      only(1), NONE],
                         ids=["default", "uncleared", "no_shadows", "light2", "ambient"])
def test_display_matches_mesa(settings):
    mesa = run_mesa(scene(settings, True), SIZE, SIZE)
    glemu_ = ours(settings)
    assert (mesa.stencil == glemu_.stencil).all()
    assert np.abs(rgb(mesa) - rgb(glemu_)).max() <= 1
