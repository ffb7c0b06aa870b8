"""samples/softshadow.py (GLUT 3.7.6 progs/advanced/softshadow.c): soft shadows as the
average of 25 jittered hard shadows in the accumulation buffer, checked on the buffers, and
its redraw() run on Mesa (PyOpenGL + OSMesa, 16-bit accumulation buffer) for comparison."""
import numpy as np
import pytest

from samplehelp import SAMPLES, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "softshadow.py"
SIZE = 96
JITTER = [(dx, dz) for dz in range(-4, 5, 2) for dx in range(-4, 5, 2)]  # redraw()'s loops


def frames(on_mesa=False, rendermode=1):
    """The accumulated picture of redraw() and, on glemu, the 25 hard-shadow renders."""
    out = {}

    def run(ns):
        ns["main"](["softshadow"])
        ns["rendermode"] = rendermode
        read = lambda: np.asarray(ns["glReadPixels"](0, 0, SIZE, SIZE, ns["GL_RGBA"], ns["GL_UNSIGNED_BYTE"]),
                                  np.uint8).reshape(SIZE, SIZE, 4)[..., :3].astype(int)
        if not on_mesa and rendermode == 1:
            hard = []
            for dx, dz in JITTER:
                ns["render"](float(dx), 0.0, float(dz))
                hard.append(read())
            out["hard"] = np.array(hard)
        ns["redraw"]()
    buffers = run_frame(SAMPLE, run, on_mesa, size=SIZE, accum_bits=16)
    return buffers, out.get("hard")


def test_program_shadows_from_the_menu(monkeypatch, tmp_path):
    run = run_headless(monkeypatch, SAMPLE, keys=["menu:Shadows"], write_png=True)
    assert run.reason == "frames" and len(run.frames) == 2
    assert (tmp_path / "out" / "softshadow_000.png").exists()
    assert (tmp_path / "out" / "softshadow_001.png").exists()
    picture = run.images[1][..., :3].astype(int)
    assert picture.shape == (512, 512, 3)  # glutInitWindowSize after glutInit wins over -geometry
    # The last pass tagged the left wall (ALWAYS, 1, REPLACE where the wall passes the depth test).
    stencil = read_stencil(512, 512)
    assert set(np.unique(stencil)) == {0, 1}
    assert 10000 < (stencil == 1).sum() < 512 * 512 // 4
    # Penumbra on the floor: greys strictly between black and the lit floor.
    grey = (np.ptp(picture, axis=-1) <= 2) & (picture[..., 0] > 20) & (picture[..., 0] < 200)
    assert grey.sum() > 500


def test_soft_shadow_is_the_average_of_the_hard_shadows():
    soft, hard = frames()
    soft = soft.color[..., :3].astype(int)
    assert hard.shape == (25, SIZE, SIZE, 3)
    mean = hard.mean(axis=0)
    # 25 glAccum(GL_ACCUM, 1/25) and glAccum(GL_RETURN, 1) in a 16-bit accumulation buffer:
    # the average rounded, within one step.
    assert np.abs(soft - mean).max() <= 1
    # Where the hard shadows disagree the soft shadow is a penumbra: strictly between the
    # darkest and the brightest of them (black shadow over a grey or white surface).
    lo, hi = hard.min(axis=0), hard.max(axis=0)
    penumbra = (hi - lo).max(axis=-1) > 40
    assert penumbra.sum() > 100
    between = ((soft > lo + 2) & (soft < hi - 2)).any(axis=-1)
    assert between[penumbra].mean() > 0.9
    # Every hard shadow is shadow colour (black) or the lit scene: no blending inside a pass.
    lit = frames(rendermode=0)[0].color[..., :3].astype(int)
    assert ((hard == 0).all(axis=-1) | (hard == lit).all(axis=-1)).all()


def test_shadows_only_darken():
    lit, _ = frames(rendermode=0)
    soft, _ = frames(rendermode=1)
    assert (lit.stencil == 0).all()  # "No Shadows" never enables the stencil test
    lit, soft = (b.color[..., :3].astype(int) for b in (lit, soft))
    # Black shadow polygons only: every pixel of the soft picture is the lit one or darker.
    assert (soft <= lit + 1).all()
    assert ((soft < lit - 20).any(axis=-1)).sum() > 200


@requires_mesa
@pytest.mark.parametrize("rendermode", [0, 1], ids=["no_shadows", "shadows"])
def test_redraw_matches_mesa(rendermode):
    mesa, _ = frames(True, rendermode)
    ours, _ = frames(False, rendermode)
    assert (mesa.stencil != ours.stencil).sum() <= 4
    diff = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    assert (diff > 1).sum() <= 4
