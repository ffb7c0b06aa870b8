"""samples/d3d_dissolve.py (the DX6 twin of Mesa's dissolve demo): its own code run
headless. The pattern it writes through Lock is read back through Lock and compared with
the pattern computed here (the Microsoft C rand() sequence, rows bottom-up as
glDrawPixels reads them); each pixel then shows the first scene where the reference is
below the pattern and the second elsewhere, checked against each scene drawn alone (the
stencil set by the test, through Lock, so that one scene passes everywhere)."""
import math
import re

import numpy as np
import pytest
from PIL import Image

from d3demu import DD_OK, DDLOCK_WAIT, DDSURFACEDESC2, present, sizeof
from d3dsamplehelp import fresh_present, frame, load, read_depth_stencil, run_program, start  # noqa: F401

NAME = "d3d_dissolve"
SIZE = 120


def ms_rand(n, seed=1):
    """n values of the Microsoft C run-time's rand() after srand(seed)."""
    out = np.empty(n, np.int64)
    state = seed
    for i in range(n):
        state = (state * 214013 + 2531011) & 0xFFFFFFFF
        out[i] = (state >> 16) & 0x7FFF
    return out


def expected_pattern(mode, w=SIZE, h=SIZE):
    """dissolve.c's pattern of `mode` as stencil rows top first (its rows run bottom-up)."""
    iy, ix = np.mgrid[0:h, 0:w]
    if mode == 0:
        b = (ms_rand(w * h) & 0xFF).reshape(h, w)
    elif mode == 2:
        b = (2 * ix + iy // 2) & 0xFF
    elif mode == 3:
        b = ((ix // 2) * (ix // 2) - (iy // 2) * (iy // 2)) & 0xFF
    elif mode == 4:
        x = 8.0 * 3.1415 * ix / float(w)
        b = (np.trunc(25.0 * np.sin(x)).astype(np.int64) - iy * 2) & 0xFF
    else:
        raise ValueError(mode)
    return b[::-1]


def write_stencil(zsurf, values):
    """Set the stencil bits of every pixel to `values` (h, w) through Lock, as the
    pixel format's dwStencilBitMask places them; the depth bits stay."""
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert zsurf.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    pf = ddsd.ddpfPixelFormat
    assert pf.dwZBufferBitDepth == 32
    mask = pf.dwStencilBitMask
    shift = (mask & -mask).bit_length() - 1
    for y in range(ddsd.dwHeight):
        row = ddsd.lpSurface[y * ddsd.lPitch: y * ddsd.lPitch + 4 * ddsd.dwWidth].view(np.uint32)
        row[:] = (row & np.uint32(~mask & 0xFFFFFFFF)) | ((values[y].astype(np.uint32) << shift) & mask)
    assert zsurf.Unlock(None) == DD_OK


def scenes(app):
    """(scene 0 alone, scene 1 alone) at the app's current state, the pattern put back."""
    _, pattern = read_depth_stencil(app.g_pddsZBuffer)
    ref = app.StencilRef
    write_stencil(app.g_pddsZBuffer, np.full((SIZE, SIZE), 255))
    app.StencilRef = 0               # LESS: 0 < 255 everywhere, GREATEREQUAL nowhere
    first, _, _ = frame(app)
    app.StencilRef = 255             # GREATEREQUAL: 255 >= anything
    second, _, _ = frame(app)
    write_stencil(app.g_pddsZBuffer, pattern)
    app.StencilRef = ref
    return first, second


def test_program_writes_its_png(tmp_path):
    stdout, stderr = run_program(NAME, tmp_path)
    assert stdout == ""
    png = np.asarray(Image.open(tmp_path / "out" / f"{NAME}.png"))
    assert png.shape == (400, 400, 3)
    frames, wrote = stderr.strip().split("\n")
    assert wrote == f"d3demu: wrote out/{NAME}.png"
    assert re.fullmatch(rf"{NAME}: 1 frame, [0-9.]+ ms per frame \(min [0-9.]+, max [0-9.]+\)", frames)


@pytest.mark.parametrize("mode", [0, 2, 3, 4])
def test_pattern_is_written_into_the_stencil_bits(mode):
    """Right after InitStencilBuffer (before any frame): the stencil bits hold the pattern,
    the depth bits of the new surface are still 0; after a frame the pattern is still there
    and the depth is cleared."""
    app = start(load(NAME, Mode=mode), SIZE, SIZE)
    assert app.g_ddpfZBuffer.dwStencilBitDepth == 8
    depth, stencil = read_depth_stencil(app.g_pddsZBuffer)
    assert (stencil == expected_pattern(mode)).all()
    assert (depth == 0).all()
    _, after, depth = frame(app)
    assert (after == expected_pattern(mode)).all()
    assert (depth == app.g_ddpfZBuffer.dwZBitMask).sum() > SIZE * SIZE // 2


@pytest.mark.parametrize("mode,ref", [(0, 128), (0, 0), (0, 255), (0, 77), (3, 128), (4, 200)])
def test_each_pixel_shows_the_scene_the_pattern_picks(mode, ref):
    app = start(load(NAME, Mode=mode, StencilRef=ref), SIZE, SIZE)
    first, second = scenes(app)
    assert (first != second).any(axis=-1).mean() > 0.5
    rgb, stencil, _ = frame(app)
    pattern = expected_pattern(mode)
    assert (stencil == pattern).all()
    # STENCILFUNC LESS: (ref & mask) < (stencil & mask) picks the first scene.
    want = np.where((ref < pattern)[..., None], first, second)
    assert (rgb == want).all()
    if mode == 0 and 0 < ref < 255:
        share = (ref < pattern).mean()
        assert abs(share - (255 - ref) / 256) < 0.03


def test_without_the_stencil_test_the_second_scene_covers_all():
    app = start(load(NAME), SIZE, SIZE)
    first, second = scenes(app)
    good, _, _ = frame(app)
    app.g_bStencilTest = 0
    bad, _, _ = frame(app)
    assert (bad == second).all()
    assert ((good == first).all(axis=-1) & (first != second).any(axis=-1)).mean() > 0.2


def test_frames_step_the_reference(tmp_path):
    """The message loop: GLEMU_FRAMES frames, the reference rising by 16 each (a byte)."""
    app = load(NAME)
    present.configure_headless(frames=3, output=str(tmp_path / "f_%03d.png"))
    assert app.main([NAME, "-geometry", f"{SIZE}x{SIZE}", "-ref", "250"]) == 0
    pictures = present.captured()
    assert len(pictures) == 3 and all((tmp_path / f"f_{k:03d}.png").exists() for k in range(3))
    assert app.StencilRef == (250 + 3 * 16) & 0xFF
    # 250, then 10 (wrapped): nearly all the second scene, then nearly all the first.
    checks = [((p[..., :3] == 0) | (p[..., :3] == 255)).all(axis=-1).mean() for p in pictures]
    assert checks[0] < 0.2 and checks[1] > 0.8
    assert not math.isclose(checks[1], checks[2])
