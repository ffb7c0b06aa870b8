"""samples/hybrid.py (the seed's hybrid shadows; no C original): the projected floor
shadow must darken exactly the floor pixels that a box hides from the light, each once
(colour = 50% of the unshadowed picture), and the shadow volumes must shadow exactly the
box pixels that a box hides from the light; without the stencil the projected faces blend
two and three times. The truths are computed apart from the program: every pixel's point
rebuilt from its depth and the matrices, the floor as the points with y = 0, the shadow
as the segment to the light meeting a box (test_robustvol.shadow_truth). display() is
also run on Mesa."""
import pathlib

import numpy as np
import pytest

import samplehelp
from samplehelp import assert_wrote_last_frame, read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa
from test_robustvol import settled, shadow_truth

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "hybrid.py"
SIZE = samplehelp.SIZE
PLAIN = {"renderPlanar": 0, "renderVolumes": 0}


def scene(settings, on_mesa, facts=None, light_off=False):
    def run(ns):
        ns["main"](["hybrid.py"])
        ns.update(settings)
        if light_off:
            ns["glDisable"](ns["GL_LIGHT0"])
        ns["display"]()
        if facts is not None:
            facts["projection"] = np.asarray(ns["glGetDoublev"](ns["GL_PROJECTION_MATRIX"]),
                                             float).reshape(4, 4).T
            facts["modelview"] = np.asarray(ns["glGetDoublev"](ns["GL_MODELVIEW_MATRIX"]),
                                            float).reshape(4, 4).T
            facts["light"] = np.array(ns["lightPosition"][:3], float)
            facts["boxes"] = [(np.array(c, float), np.array(h, float)) for c, h, _ in ns["boxes"]]
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def ours(settings, **kwargs):
    return run_glemu(scene(settings, False, **kwargs), SIZE, SIZE)


def rgb(buffers):
    return buffers.color[..., :3].astype(int)


def changed(a, b):
    return (a != b).any(axis=-1)


def blended(after, before, alpha, tol=1):
    """Per pixel: is `after` = (1 - alpha) * before (alpha black over it), within tol?"""
    return (np.abs(after - (1 - alpha) * before) <= tol).all(axis=-1)


def truths():
    """(floor, in_shadow, drawn): the floor as the visible surface, the pixel's point hidden
    from the light by a box, geometry drawn; from the plain scene's depth."""
    facts = {}
    plain = ours(PLAIN, facts=facts)
    shadow = np.zeros((SIZE, SIZE), bool)
    for box in facts["boxes"]:
        in_shadow, drawn = shadow_truth(plain.depth, dict(facts, box=box))
        shadow |= in_shadow
    # the points rebuilt as shadow_truth does, to find the floor (y = 0) among them
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    ndc = np.stack([(xs + 0.5) / SIZE * 2 - 1, (ys + 0.5) / SIZE * 2 - 1,
                    plain.depth / ((1 << 24) - 1) * 2 - 1, np.ones((SIZE, SIZE))], axis=-1)
    world = ndc @ np.linalg.inv(facts["projection"] @ facts["modelview"]).T
    with np.errstate(divide="ignore", invalid="ignore"):
        y = world[..., 1] / world[..., 3]
    floor = drawn & (np.abs(y) < 1e-3)
    return floor, shadow, drawn


def test_floor_shadow_is_blended_once_where_the_floor_is_hidden_from_the_light():
    floor, shadow, drawn = truths()
    base = rgb(ours({"renderPlanar": 0}))
    picture = ours({})
    darkened = changed(rgb(picture), base)
    assert darkened.sum() > 500
    assert not (darkened & ~floor).any()               # only on the floor
    keep = settled(shadow, floor)
    assert (darkened == shadow)[keep].all()             # exactly its shadow
    assert blended(rgb(picture)[darkened], base[darkened], 0.5).all()   # once
    # The stencil: the floor's bit left where the floor is lit, cleared where darkened.
    assert (picture.stencil[floor & ~darkened] == 0x80).all()
    assert (picture.stencil[darkened] == 0).all()


def test_without_stencil_the_projected_faces_blend_twice():
    """Key 's': the flattened boxes' faces overlap; without the stencil each overlap is
    blended again (25%, 12.5% of the floor left), where the stencil blends once."""
    floor, shadow, _ = truths()
    base = rgb(ours({"renderPlanar": 0}))
    good = rgb(ours({}))
    bad = rgb(ours({"stencilPlanar": 0}))
    darkened = changed(bad, base) & floor
    twice = blended(bad, base, 0.75, tol=2) & darkened & (base.max(axis=-1) > 40)
    assert twice.sum() > 300
    assert not (blended(good, base, 0.75, tol=2) & floor & (base.max(axis=-1) > 40)).any()
    assert (changed(good, base) & floor <= darkened).all()


def test_volumes_shadow_the_boxes_only():
    floor, shadow, drawn = truths()
    boxes = drawn & ~floor
    picture = ours({})
    counted = (picture.stencil & 0x7f) != 0
    assert not (counted & floor).any()                 # the floor keeps a zero count
    keep = settled(shadow, boxes)
    assert shadow[keep].sum() > 100 and keep.sum() > 500
    assert (counted == shadow)[keep].all()
    # Counted box pixels show the unlit boxes, the others the lit ones.
    lit = rgb(ours(PLAIN))
    unlit = rgb(ours(PLAIN, light_off=True))
    colour = rgb(picture)
    assert (colour[boxes & counted] == unlit[boxes & counted]).all()
    assert (colour[boxes & ~counted] == lit[boxes & ~counted]).all()
    # Without the volumes (key 'v') the boxes are all lit, the floor shadow unchanged.
    no_volumes = rgb(ours({"renderVolumes": 0}))
    assert (no_volumes[boxes] == lit[boxes]).all()
    assert (no_volumes[floor] == colour[floor]).all()


def run_sample(monkeypatch, argv=(), keys=()):
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}", *argv), keys,
                       write_png=True)
    return run.images[1][::-1, :, :3].astype(int), read_stencil(SIZE, SIZE), run


@pytest.mark.parametrize("argv, keys, settings", [
    ((), (), {}),
    ((), ("s",), {"stencilPlanar": 0}),
    ((), ("v", "p"), PLAIN),
    (("-nostencil", "-novolumes"), ("s",), {"renderVolumes": 0}),
    (("-noplanar",), (), {"renderPlanar": 0}),
], ids=["default", "key_s", "keys_v_p", "argv_nostencil_novolumes_key_s", "argv_noplanar"])
def test_program_keys_and_options(monkeypatch, argv, keys, settings):
    picture, stencil, run = run_sample(monkeypatch, argv, keys)
    assert run.reason == "frames"
    direct = ours(settings)
    assert (picture == rgb(direct)).all()
    assert (stencil == direct.stencil).all()
    assert_wrote_last_frame(run, picture, "hybrid", keys)


@requires_mesa
@pytest.mark.parametrize("settings", [{}, {"stencilPlanar": 0}, {"renderVolumes": 0},
                                      {"renderPlanar": 0}],
                         ids=["default", "unstenciled", "no_volumes", "no_planar"])
def test_display_matches_mesa(settings):
    mesa = run_mesa(scene(settings, True), SIZE, SIZE)
    glemu_ = ours(settings)
    assert (mesa.stencil != glemu_.stencil).sum() <= 0
    assert np.abs(rgb(mesa) - rgb(glemu_)).max() <= 1
