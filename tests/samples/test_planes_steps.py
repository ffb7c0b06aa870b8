"""The invisible planes of the samples (GLEMU_PLANES, GLEMU_STEPS) on both façades: the
stencil PNG's colours partition the pixels exactly as the stencil values read back do,
and the step log shows the counting volumes' INCR pass and DECR pass at work, its
counts equal to the differences between successive planes."""
import pathlib

import numpy as np
from PIL import Image

from glemu import glut
import samplehelp
from d3dsamplehelp import fresh_present, load, read_depth_stencil, render, start  # noqa: F401
from d3demu import present

SHADOWVOL = pathlib.Path(__file__).resolve().parents[2] / "samples" / "shadowvol.py"


def same_partition(rgb, values):
    codes = rgb[..., 0].astype(np.int64) << 16 | rgb[..., 1].astype(np.int64) << 8 | rgb[..., 2]
    pairs = np.unique(np.stack([codes.reshape(-1), values.reshape(-1)]), axis=1).shape[1]
    return pairs == len(np.unique(codes)) == len(np.unique(values))


def steps(root):
    """(lines split on tabs, planes) of a step record."""
    lines = [line.split("\t") for line in pathlib.Path(root + "_steps.txt").read_text().splitlines()]
    return lines, np.load(root + "_steps.npy")


def check_counts(lines, planes):
    changed = [int(f[3].split("=")[1]) for f in lines]
    assert changed[1:] == [int((planes[k] != planes[k - 1]).sum()) for k in range(1, len(planes))]
    for f, plane in zip(lines, planes):
        hist = dict(tuple(map(int, kv.split(":"))) for kv in f[4].split())
        values, counts = np.unique(plane, return_counts=True)
        assert hist == dict(zip(values.tolist(), counts.tolist()))


def volume_passes(lines, incr, decr):
    inc = [k for k, f in enumerate(lines) if f[2].startswith("stencil on") and f[2].endswith(incr)]
    dec = [k for k, f in enumerate(lines) if f[2].startswith("stencil on") and f[2].endswith(decr)]
    return inc, dec


def test_gl_shadowvol(monkeypatch, tmp_path):
    """Frame 2 (after the menu's "shadows") through the headless GLUT."""
    glut.configure_headless(output=str(tmp_path / "sv%d.png"), planes="stencil,depth", steps=2, quiet=True)
    samplehelp.run_headless(monkeypatch, SHADOWVOL, keys=["menu:3"], frames=2, write_png=True)
    stencil = samplehelp.read_stencil(512, 512)[::-1]
    png = np.asarray(Image.open(tmp_path / "sv1_stencil.png"))
    assert same_partition(png, stencil) and len(np.unique(stencil)) > 1
    assert np.array_equal(np.load(tmp_path / "sv1_stencil.npy"), stencil)
    lines, planes = steps(str(tmp_path / "sv1"))
    check_counts(lines, planes)
    inc, dec = volume_passes(lines, "ops=KEEP/KEEP/INCR", "ops=KEEP/KEEP/DECR")
    assert len(inc) == 1 and len(dec) == 1 and dec[0] == inc[0] + 1
    # The INCR pass raised exactly the pixels it changed; the DECR pass lowered some of
    # them back, leaving the shadow, which no later pass changes.
    before, after_incr, after_decr = planes[inc[0] - 1], planes[inc[0]], planes[dec[0]]
    assert (after_incr >= before).all() and int(lines[inc[0]][3].split("=")[1]) > 0
    assert (after_decr <= after_incr).all() and int(lines[dec[0]][3].split("=")[1]) > 0
    assert np.array_equal(after_decr, stencil)


def test_d3d_shadowvol(tmp_path):
    present.configure_headless(output=str(tmp_path / "d3d.png"), planes="stencil,depth", steps=1, quiet=True)
    app = start(load("d3d_shadowvol"), 160, 160)
    render(app)
    _, stencil = read_depth_stencil(app.g_pddsZBuffer)
    png = np.asarray(Image.open(tmp_path / "d3d_stencil.png"))
    assert same_partition(png, stencil) and len(np.unique(stencil)) > 1
    assert np.array_equal(np.load(tmp_path / "d3d_stencil.npy"), stencil)
    lines, planes = steps(str(tmp_path / "d3d"))
    check_counts(lines, planes)
    assert lines[0][1] == "Clear2"
    inc, dec = volume_passes(lines, "ops=KEEP/KEEP/INCR", "ops=KEEP/KEEP/DECR")
    assert len(inc) >= 1 and len(dec) >= 1
    assert all(int(lines[k][3].split("=")[1]) > 0 for k in inc + dec)
    assert np.array_equal(planes[-1], stencil)
    app.Cleanup()
