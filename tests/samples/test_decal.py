"""samples/decal.py (GLUT 3.7.6 progs/advanced/decal.c): a co-planar decal drawn where the
base wrote stencil 1, with the depth test passing always, checked on the buffers against
the decal's outline computed here, and its redraw() run on Mesa (PyOpenGL + OSMesa)."""
import numpy as np
import pytest

from samplehelp import SAMPLES, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "decal.py"
SIZE = 96
FACING = 122   # angle + 58.285 close to 180: the decal's face (and the decal) face the eye


def draw(on_mesa=False, angle=FACING, stencil=1, coplanar=0):
    def run(ns):
        ns["main"](["decal"])
        ns["angle"] = angle
        ns["useStencil"], ns["coplanar"] = stencil, coplanar
        ns["redraw"]()
    return run_frame(SAMPLE, run, on_mesa, size=SIZE)


def decal_outline(angle, margin, distance=7.265):
    """Pixel centres inside the decal's two quads (the T), grown by margin pixels: the quads
    lie in z = -distance turned by angle + 58.285 degrees about y; glOrtho(-10, 10, ...)."""
    t = np.radians(angle + 58.285)
    c = -10 + (np.arange(SIZE) + 0.5) * 20 / SIZE
    ye, xe = np.meshgrid(c, c, indexing="ij")
    m = margin * 20 / SIZE
    out = np.zeros((SIZE, SIZE), bool)
    for (x0, x1), (y0, y1) in (((-2, 2), (2, 3)), ((-.5, .5), (-3, 2))):
        # eye x = x cos t + (-7.265) sin t (x = +-a maps to an interval)
        ex = sorted((x0 * np.cos(t) - distance * np.sin(t), x1 * np.cos(t) - distance * np.sin(t)))
        out |= (xe >= ex[0] - m) & (xe <= ex[1] + m) & (ye >= y0 - m) & (ye <= y1 + m)
    return out


def green(colour):
    c = colour[..., :3].astype(int)
    return (c[..., 1] > 20) & (c[..., 0] == 0) & (c[..., 2] == 0)


@pytest.mark.parametrize("angle", [FACING, 100, 140])
def test_decal_covers_its_outline_on_the_base_only(angle):
    frame = draw(angle=angle)
    decal = green(frame.color)
    base = frame.stencil == 1
    assert base.sum() > 2000
    assert not (decal & ~base).any()            # never outside the base
    # Exactly the T, whatever the depth values of the face under it (GL_ALWAYS): every
    # pixel well inside it is decal, none well outside it.
    assert decal[decal_outline(angle, -1)].all()
    assert not decal[~decal_outline(angle, 1)].any()


@pytest.mark.parametrize("angle", [FACING, 100, 140])
def test_coplanar_decal_needs_the_stencil(angle):
    """The seed's point, with the decal in its face's plane ('c'): through the stencil it
    covers exactly its outline; depth-tested instead ('s'), the face under it wins much of
    it (z-fighting), in the same colour buffer the other tests read."""
    distance = 6.8819
    inner = decal_outline(angle, -1, distance)
    good = green(draw(angle=angle, coplanar=1).color)
    assert good[inner].all() and not good[~decal_outline(angle, 1, distance)].any()
    bad = green(draw(angle=angle, coplanar=1, stencil=0).color)
    lost = inner & ~bad
    assert lost.sum() > 0.1 * inner.sum()
    # decal.c's own decal floats 0.38 in front of the face: there the stencil changes nothing.
    assert (green(draw(angle=angle, stencil=0).color) == green(draw(angle=angle).color)).all()


def test_decal_on_a_face_turned_away_is_culled():
    frame = draw(angle=0)
    assert not green(frame.color).any()
    assert (frame.stencil == 1).sum() > 2000


def test_program_writes_the_first_frame(monkeypatch, tmp_path):
    run = run_headless(monkeypatch, SAMPLE, write_png=True)
    assert run.reason == "frames" and len(run.frames) == 1
    assert (tmp_path / "out" / "decal.png").exists()
    stencil = read_stencil(512, 512)
    assert set(np.unique(stencil)) == {0, 1}
    picture = run.images[1][::-1, :, :3].astype(int)
    assert (picture[stencil == 0] == 0).all()   # black around the base


@requires_mesa
@pytest.mark.parametrize("angle", [FACING, 140])
def test_redraw_matches_mesa(angle):
    mesa = draw(True, angle)
    ours = draw(False, angle)
    assert (mesa.stencil != ours.stencil).sum() <= 4
    diff = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    assert (diff > 1).sum() <= 4
