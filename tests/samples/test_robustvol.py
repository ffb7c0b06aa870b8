"""samples/robustvol.py (robust stenciled shadow volumes, Everitt and Kilgard 2002; no C
original): the stencil count after the volume passes checked against the true shadow,
computed independently for every pixel: the pixel's point is rebuilt from its depth and
the window, projection and modelview, and the segment from it to the light is tested
against the box (shadow_truth). The robust method (depth fail, capped volume, infinite far
plane or depth clamp, wrapping ops) must give it with the eye outside the volume and
inside it, in one two-sided pass and in two culled passes alike; the seed's depth-pass
counting gives it only with the eye outside. display() is also run on Mesa."""
import pathlib
import sys

import numpy as np
import pytest

import samplehelp
from samplehelp import assert_wrote_last_frame, read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa

sys.path.append(str(pathlib.Path(__file__).resolve().parents[1] / "mesa"))
from test_diff_infinite_volumes import infinite_frustum  # noqa: E402  (the Mesa tests' helper)

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "robustvol.py"
SIZE = 128
INFINITE, CLAMPED, FINITE = range(3)
INSIDE, OUTSIDE = {"eyeInside": 1}, {"eyeInside": 0}


def scene(settings, on_mesa, matrices=None):
    def run(ns):
        ns["main"](["robustvol.py"])
        ns.update(settings)
        ns["display"]()
        if matrices is not None:
            matrices["projection"] = np.asarray(ns["glGetDoublev"](ns["GL_PROJECTION_MATRIX"]),
                                                float).reshape(4, 4).T
            matrices["modelview"] = np.asarray(ns["glGetDoublev"](ns["GL_MODELVIEW_MATRIX"]),
                                               float).reshape(4, 4).T
            matrices["light"] = np.array(ns["lightPosition"][:3], float)
            matrices["box"] = (np.array(ns["boxCenter"], float), float(ns["boxHalf"]))
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def ours(settings):
    matrices = {}
    buffers = run_glemu(scene(settings, False, matrices), SIZE, SIZE)
    return buffers, matrices


def shadow_truth(depth, m):
    """(in_shadow, drawn): per pixel, whether the surface point seen there has the box
    between it and the light; drawn is False where no geometry was drawn (depth 1)."""
    drawn = depth < (1 << 24) - 1
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    ndc = np.stack([(xs + 0.5) / SIZE * 2 - 1, (ys + 0.5) / SIZE * 2 - 1,
                    depth / ((1 << 24) - 1) * 2 - 1, np.ones(depth.shape)], axis=-1)
    world = ndc @ np.linalg.inv(m["projection"] @ m["modelview"]).T
    centre, half = m["box"]
    with np.errstate(divide="ignore", invalid="ignore"):
        # (background pixels, depth 1, are at infinity under the infinite far plane: w = 0)
        p = world[..., :3] / world[..., 3:]
        d = m["light"] - p                  # the segment p + t d, t in [0, 1], to the light
        t1, t2 = (centre - half - p) / d, (centre + half - p) / d
    t_in = np.minimum(t1, t2).max(axis=-1)
    t_out = np.maximum(t1, t2).min(axis=-1)
    # Points on the box's lit faces leave it at t = 0: a small start keeps them lit
    # (the depth buffer places points to some 1e-5 of the segment's length).
    return drawn & (t_out > np.maximum(t_in, 1e-3)) & (t_in < 1.0), drawn


def settled(mask, drawn):
    """Pixels whose 3x3 neighbourhood is all drawn and all on one side of the true shadow's
    edge: there the answer does not hang on a pixel's rounding."""
    pad_m = np.pad(mask, 1, mode="edge")
    pad_d = np.pad(drawn, 1, mode="edge")
    same = np.ones(mask.shape, bool)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            same &= (pad_m[dy:dy + SIZE, dx:dx + SIZE] == mask) & pad_d[dy:dy + SIZE, dx:dx + SIZE]
    return same


def check_against_truth(settings):
    buffers, m = ours(settings)
    truth, drawn = shadow_truth(buffers.depth, m)
    keep = settled(truth, drawn)
    assert truth[keep].sum() > 200 and (~truth[keep]).sum() > 500  # both shadow and light in view
    assert keep.sum() > SIZE * SIZE // 3
    return buffers, truth, keep


@pytest.mark.parametrize("far", [INFINITE, CLAMPED], ids=["infinite", "depth_clamp"])
@pytest.mark.parametrize("eye", [INSIDE, OUTSIDE], ids=["eye_inside", "eye_outside"])
def test_depth_fail_count_is_the_true_shadow(eye, far):
    one_pass, truth, keep = check_against_truth(dict(eye, farMode=far))
    assert ((one_pass.stencil != 0) == truth)[keep].all()
    # The volume is one closed box volume: counts are 0 or 1, nothing wrapped.
    assert set(np.unique(one_pass.stencil)) <= {0, 1}
    two_pass, _ = ours(dict(eye, farMode=far, twoSided=0))
    assert (two_pass.stencil == one_pass.stencil).all()
    assert (two_pass.color == one_pass.color).all()
    # The infinite far plane: the matrix is glFrustum's with the far plane at infinity.
    if far == INFINITE:
        _, m = ours(dict(eye, farMode=far))
        n = 0.1
        top = n * np.tan(np.radians(30.0))
        expect = np.asarray(infinite_frustum(-top, top, -top, top, n)).reshape(4, 4).T
        assert np.allclose(m["projection"], expect, rtol=1e-6)


def test_depth_pass_counts_right_only_with_the_eye_outside():
    outside, truth, keep = check_against_truth(dict(OUTSIDE, zfail=0))
    assert ((outside.stencil != 0) == truth)[keep].all()
    # Eye inside the volume: every count starts one short. Where the true shadow is, the
    # count is 0 (lit); everywhere else -1 (255 wrapped: shadowed): the shadow inside out.
    for two_sided in (1, 0):
        inside, truth, keep = check_against_truth(dict(INSIDE, zfail=0, twoSided=two_sided))
        assert (inside.stencil[keep & truth] == 0).all()
        assert (inside.stencil[keep & ~truth] == 255).all()
    robust, _ = ours(INSIDE)
    assert (robust.color != inside.color).any(axis=-1).sum() > SIZE * SIZE // 4


def test_finite_far_plane_without_clamp_loses_counts():
    """Key 'f' twice: an ordinary frustum, no depth clamp. The far cap (at infinity) and
    the far ends of the sides are clipped away, and depth-fail counts go missing wherever
    the volume's exit from behind the floor lies beyond the far plane."""
    broken, truth, keep = check_against_truth(dict(OUTSIDE, farMode=FINITE))
    wrong = ((broken.stencil != 0) != truth) & keep
    clamped, _, _ = check_against_truth(dict(OUTSIDE, farMode=CLAMPED))
    assert wrong.sum() > 50
    assert (clamped.stencil[wrong] != broken.stencil[wrong]).all()


def test_lit_pass_draws_where_the_count_is_zero():
    """Stage 3: where the stencil is 0 the lit scene replaced the ambient one; where it is
    not, the ambient colour is left."""
    shadowed, _ = ours(INSIDE)
    bright = shadowed.color[..., :3].astype(int).sum(axis=-1)
    drawn = shadowed.depth < (1 << 24) - 1
    lit = (shadowed.stencil == 0) & drawn
    dark = (shadowed.stencil != 0) & drawn
    assert lit.sum() > 1000 and dark.sum() > 1000
    assert bright[lit].min() > bright[dark].max()


def run_sample(monkeypatch, argv=(), keys=(), write_png=False):
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}", *argv), keys,
                       write_png=write_png)
    return run.images[1][::-1].astype(np.int16), read_stencil(SIZE, SIZE), run


@pytest.mark.parametrize("argv, keys, settings", [
    ((), (), {}),
    ((), ("z",), {"zfail": 0}),
    (("-zpass", "-twopass"), (), {"zfail": 0, "twoSided": 0}),
    (("-outside",), ("f", "v"), {"eyeInside": 0, "farMode": CLAMPED, "showVolume": 1}),
    (("-finite",), ("e", "2"), {"eyeInside": 0, "farMode": FINITE, "twoSided": 0}),
], ids=["default", "key_z", "argv_zpass_twopass", "outside_clamp_volume", "finite_keys"])
def test_program_keys_and_options(monkeypatch, argv, keys, settings):
    picture, stencil, run = run_sample(monkeypatch, argv, keys, write_png=True)
    assert run.reason == "frames"
    direct, _ = ours(settings)
    assert (picture[..., :3] == direct.color[..., :3].astype(np.int16)).all()
    assert (stencil == direct.stencil).all()
    assert_wrote_last_frame(run, picture, "robustvol", keys)


@requires_mesa
@pytest.mark.parametrize("settings", [
    {}, {"twoSided": 0}, {"zfail": 0}, dict(OUTSIDE), dict(OUTSIDE, zfail=0, twoSided=0),
    {"farMode": CLAMPED}, dict(OUTSIDE, farMode=FINITE), dict(OUTSIDE, showVolume=1),
], ids=["default", "two_pass", "zpass_inside", "outside", "outside_zpass_two_pass",
        "clamped", "finite", "volume_shown"])
def test_display_matches_mesa(settings):
    mesa = run_mesa(scene(settings, True), SIZE, SIZE)
    glemu_, _ = ours(settings)
    assert (mesa.stencil != glemu_.stencil).sum() <= 0
    colour = np.abs(mesa.color[..., :3].astype(int) - glemu_.color[..., :3].astype(int)).max(axis=-1)
    assert (colour > 1).sum() <= 0
