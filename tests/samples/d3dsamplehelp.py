"""Helpers for the DX6 sample tests (samples/d3d_*.py): load a sample's source as a fresh
module, run its own initialisation and Render() headless, and read the buffers back the
way a DX6 program would, through Lock of the render target and of the Z/stencil surface,
decoding the words with the masks of the DDPIXELFORMAT that Lock describes."""
import importlib.util
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from core import compile_notice
from d3demu import (DD_OK, DDLOCK_READONLY, DDLOCK_WAIT, DDPF_STENCILBUFFER, DDSURFACEDESC2,
                    present, sizeof)

SAMPLES = pathlib.Path(__file__).resolve().parents[2] / "samples"
REPO = SAMPLES.parent


@pytest.fixture(autouse=True)
def fresh_present(monkeypatch, tmp_path):
    """Every DX6 sample test starts with no captured frames, writes no PNG unless asked,
    and runs in a temporary directory (default outputs land there)."""
    for name in ("GLEMU_FRAMES", "GLEMU_OUTPUT", "GLEMU_QUIET", "GLEMU_PLANES", "GLEMU_STEPS"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(SAMPLES))   # the samples import d3dutil
    present.reset()
    present.configure_headless(output=None, quiet=True)
    yield
    present.reset()


def load(name, **settings):
    """A fresh copy of samples/<name>.py as a module (its globals at their defaults), with
    `settings` assigned to its module globals."""
    spec = importlib.util.spec_from_file_location(f"{name}_under_test", SAMPLES / f"{name}.py")
    app = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(app)
    for key, value in settings.items():
        assert hasattr(app, key), key
        setattr(app, key, value)
    return app


def start(app, width, height, argv=()):
    """The sample's own WinMain steps up to the first frame: command line, InitDirectDraw,
    InitDirect3D, InitDeviceObjects."""
    app.ParseCommandLine([app.__name__, "-geometry", f"{width}x{height}", *argv])
    for step in (app.InitDirectDraw, app.InitDirect3D, app.InitDeviceObjects):
        hr = step()
        assert hr == DD_OK, (step.__name__, hex(hr & 0xFFFFFFFF))
    return app


def render(app):
    """One frame: Render() and ShowFrame(), as the sample's message loop does."""
    assert app.Render() == DD_OK
    assert app.ShowFrame() == DD_OK


def _locked(surface):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert surface.Lock(None, ddsd, DDLOCK_WAIT | DDLOCK_READONLY, None) == DD_OK
    try:
        pf = ddsd.ddpfPixelFormat
        bits = pf.dwZBufferBitDepth if pf.dwFlags & 0x400 else pf.dwRGBBitCount
        dtype = np.uint32 if bits == 32 else np.uint16
        mem = ddsd.lpSurface
        item = np.dtype(dtype).itemsize
        rows = np.stack([mem[y * ddsd.lPitch: y * ddsd.lPitch + ddsd.dwWidth * item].view(dtype)
                         for y in range(ddsd.dwHeight)]).astype(np.uint32)
        return rows, pf
    finally:
        assert surface.Unlock(None) == DD_OK


def _field(words, mask):
    if not mask:
        return np.zeros(words.shape, np.uint32)
    shift = (mask & -mask).bit_length() - 1
    return (words & mask) >> shift


def read_color(surface):
    """The render target as (h, w, 3) int16 RGB, top row first, scaled to 8 bits."""
    words, pf = _locked(surface)
    out = []
    for mask in (pf.dwRBitMask, pf.dwGBitMask, pf.dwBBitMask):
        top = (1 << bin(mask).count("1")) - 1
        out.append(_field(words, mask) * 255 // top)
    return np.stack(out, axis=-1).astype(np.int16)


def read_depth_stencil(surface):
    """(depth words, stencil values) of a Z/stencil surface, each (h, w), by its masks."""
    words, pf = _locked(surface)
    stencil = _field(words, pf.dwStencilBitMask) if pf.dwFlags & DDPF_STENCILBUFFER else None
    return _field(words, pf.dwZBitMask), stencil


def frame(app):
    """Render one frame; (rgb, stencil, depth) of the render target and its Z surface."""
    render(app)
    rgb = read_color(app.g_pddsBackBuffer)
    depth, stencil = read_depth_stencil(app.g_pddsZBuffer)
    return rgb, stencil.astype(np.int32), depth


def run_frame(name, width, height, argv=(), **settings):
    """A fresh sample, started and rendered once; (app, rgb, stencil, depth). The app is
    cleaned up by the caller (app.Cleanup()) or left to the next load."""
    app = start(load(name, **settings), width, height, argv)
    rgb, stencil, depth = frame(app)
    return app, rgb, stencil, depth


def run_program(name, tmp_path, *argv):
    """`python samples/<name>.py argv...` as a separate process in tmp_path; (stdout, stderr).
    stderr without core's compile notice, which depends on the kernel cache, not the program."""
    env = dict(os.environ)
    for key in ("GLEMU_FRAMES", "GLEMU_OUTPUT", "GLEMU_QUIET"):
        env.pop(key, None)
    proc = subprocess.run([sys.executable, str(SAMPLES / f"{name}.py"), *argv], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    stderr = "".join(line for line in proc.stderr.splitlines(keepends=True)
                     if line.rstrip("\n") != compile_notice.MESSAGE)
    return proc.stdout, stderr


def matrix_array(m):
    """A D3DMATRIX as a 4x4 float64 array (row r is _r1.._r4)."""
    return np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)], np.float64)


def screen_positions(app, points, world=None):
    """Screen (x, y) in D3D pixels and w of world points (n, 3), computed here from the
    transforms the sample set (read back with GetTransform) and its viewport: x right,
    y down, pixel centres on integers."""
    from d3demu import D3DMATRIX, D3DTRANSFORMSTATE_PROJECTION, D3DTRANSFORMSTATE_VIEW

    def matrix(kind):
        m = D3DMATRIX()
        assert app.g_pd3dDevice.GetTransform(kind, m) == DD_OK
        return matrix_array(m)

    p = np.c_[np.asarray(points, np.float64), np.ones(len(points))]
    if world is not None:
        p = p @ world
    clip = p @ matrix(D3DTRANSFORMSTATE_VIEW) @ matrix(D3DTRANSFORMSTATE_PROJECTION)
    w = clip[:, 3]
    x = (clip[:, 0] / w + 1.0) * app.g_dwWidth / 2.0
    y = (1.0 - clip[:, 1] / w) * app.g_dwHeight / 2.0
    # Direct3D samples pixel (i, j) at the screen point (i, j) itself.
    return np.c_[x, y], w


def inside_convex(poly, width, height, margin):
    """(inside, robust) boolean (h, w) arrays for the pixel centres of a convex polygon
    given on the screen (n, 2): robust where the centre is more than `margin` pixels
    from every edge line."""
    ys, xs = np.mgrid[0:height, 0:width].astype(np.float64)
    poly = np.asarray(poly, np.float64)
    area = np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1])
    sign = 1.0 if area > 0 else -1.0
    inside = np.ones((height, width), bool)
    near = np.zeros((height, width), bool)
    for a, b in zip(poly, np.roll(poly, -1, axis=0)):
        ex, ey = b - a
        length = np.hypot(ex, ey)
        dist = sign * (ex * (ys - a[1]) - ey * (xs - a[0])) / length
        inside &= dist > 0
        near |= np.abs(dist) <= margin
    return inside, ~near
