"""samples/d3d_shadowvol.py (the DX6 twin of shadowvol): its own code run headless, the
stencil read back with Lock and checked against an independent ray cast of the scene
(how many occluders stand between each visible point and the light), and the picture
checked against the lit and unlit renderings: the lit colour exactly where the count is 0,
the unlit one elsewhere. The bad variant (parity, INVERT) lights where two volumes overlap."""
import re

import numpy as np
from PIL import Image

from d3demu import (D3DMATRIX, D3DSTENCILOP_DECRSAT, D3DSTENCILOP_INCRSAT, D3DTRANSFORMSTATE_PROJECTION,
                    D3DTRANSFORMSTATE_VIEW, DD_OK)
from d3dsamplehelp import fresh_present, frame, load, run_frame, run_program, start  # noqa: F401

NAME = "d3d_shadowvol"
SIZE = 160


def run(**settings):
    app, rgb, stencil, _ = run_frame(NAME, SIZE, SIZE, **settings)
    return app, rgb, stencil


# ------------------------------------------------------------------ the independent count
def _matrix(app, kind):
    m = D3DMATRIX()
    assert app.g_pd3dDevice.GetTransform(kind, m) == DD_OK
    return np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)], np.float64)


def _eye_rays(app, dx, dy):
    """Origins and directions (h*w, 3) of the eye rays through the points (i + dx, j + dy)
    of the screen (Direct3D samples pixel (i, j) at (i, j))."""
    inv = np.linalg.inv(_matrix(app, D3DTRANSFORMSTATE_VIEW) @ _matrix(app, D3DTRANSFORMSTATE_PROJECTION))
    ys, xs = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    nx = 2.0 * (xs.ravel() + dx) / SIZE - 1.0
    ny = 1.0 - 2.0 * (ys.ravel() + dy) / SIZE
    ends = []
    for z in (0.0, 1.0):
        p = np.c_[nx, ny, np.full_like(nx, z), np.ones_like(nx)] @ inv
        ends.append(p[:, :3] / p[:, 3:4])
    return ends[0], ends[1] - ends[0]


def _triangle_t(orig, d, tri):
    """Möller-Trumbore: the ray parameter of the hit with triangle tri, inf where none."""
    a, b, c = (np.asarray(p, np.float64) for p in tri)
    e1, e2 = b - a, c - a
    p = np.cross(d, e2)
    det = p @ e1
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = orig - a
    u = (s * p).sum(1) * inv
    q = np.cross(s, e1)
    v = (d * q).sum(1) * inv
    t = (q @ e2) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1)
    return np.where(hit, t, np.inf)


def _box_t(orig, d, box):
    x0, y0, z0, x1, y1, z1 = box
    lo, hi = np.array([x0, y0, z0]), np.array([x1, y1, z1])
    with np.errstate(divide="ignore", invalid="ignore"):
        ta, tb = (lo - orig) / d, (hi - orig) / d
    tmin = np.nanmax(np.minimum(ta, tb), axis=1)
    tmax = np.nanmin(np.maximum(ta, tb), axis=1)
    return np.where((tmax >= tmin) & (tmin > 0), tmin, np.inf)


def _classify(app, dx, dy):
    """(surface id, occluder count) per pixel: what the eye ray meets first (-1 nothing,
    0 floor, 1 box, 2 + k occluder k) and how many occluders block the light from there."""
    orig, d = _eye_rays(app, dx, dy)
    s = app.FLOOR_SIZE
    with np.errstate(divide="ignore", invalid="ignore"):
        tf = -orig[:, 1] / d[:, 1]
    pf = orig + tf[:, None] * d
    tf = np.where((tf > 0) & (np.abs(pf[:, 0]) <= s) & (np.abs(pf[:, 2]) <= s), tf, np.inf)
    ts = [tf, _box_t(orig, d, app.BOX)] + [_triangle_t(orig, d, tri) for tri in app.g_vOccluders]
    ts = np.stack(ts, axis=1)
    nearest = ts.min(1)
    surface = np.where(np.isfinite(nearest), ts.argmin(1), -1)
    x = orig + np.where(np.isfinite(nearest), nearest, 0.0)[:, None] * d
    light = np.array([app.g_vLightPos.x, app.g_vLightPos.y, app.g_vLightPos.z])
    count = np.zeros(len(x), np.int32)
    for tri in app.g_vOccluders:
        t = _triangle_t(x, light - x, tri)
        count += (t > 1e-6) & (t < 1.0 - 1e-9)
    count[surface < 0] = 0
    return surface.reshape(SIZE, SIZE), count.reshape(SIZE, SIZE)


def occluder_counts(app):
    """The count at each pixel centre, and where it is robust: the same surface and count
    0.6 pixels away in each direction (so rasterization rules cannot change the answer)."""
    surface, count = _classify(app, 0.0, 0.0)
    robust = np.ones_like(count, bool)
    for dx, dy in ((0.6, 0), (-0.6, 0), (0, 0.6), (0, -0.6)):
        s2, c2 = _classify(app, dx, dy)
        robust &= (s2 == surface) & (c2 == count)
    return count, robust


# ------------------------------------------------------------------ tests
def test_program_writes_its_png(tmp_path):
    stdout, stderr = run_program(NAME, tmp_path)
    assert stdout == ""
    png = np.asarray(Image.open(tmp_path / "out" / f"{NAME}.png"))
    assert png.shape == (300, 300, 3)
    frames, wrote = stderr.strip().split("\n")
    assert wrote == f"d3demu: wrote out/{NAME}.png"
    assert re.fullmatch(rf"{NAME}: 1 frame, [0-9.]+ ms per frame \(min [0-9.]+, max [0-9.]+\)", frames)


def test_stencil_counts_the_volumes_around_each_visible_point():
    app, _, stencil = run()
    count, robust = occluder_counts(app)
    assert robust.mean() > 0.9
    assert (count[robust] == 1).sum() > 1000 and (count[robust] == 2).sum() > 100
    # Zero outside every volume, 1 inside one, 2 where two overlap.
    assert (stencil[robust] == count[robust]).all()
    assert set(np.unique(stencil)) <= {0, 1, 2}


def test_lit_where_the_count_is_zero_unlit_elsewhere():
    _, lit, _ = run(g_dwRenderMode=0)        # NONE: the light everywhere
    _, unlit, _ = run(g_dwRenderMode=1)      # NOLIGHT
    _, rgb, stencil = run()
    assert (rgb[stencil == 0] == lit[stencil == 0]).all()
    assert (rgb[stencil != 0] == unlit[stencil != 0]).all()
    # The shadow is a real darkening: the light reaches those pixels when nothing blocks it.
    dark = stencil != 0
    assert (lit[dark].sum(-1) > unlit[dark].sum(-1)).mean() > 0.95


def test_parity_lights_where_two_volumes_overlap():
    """The bad variant: INVERT on both passes (parity) sees an even count where two volumes
    overlap and lights it; counting keeps it in shadow."""
    app, lit, _ = run(g_dwRenderMode=0)
    count, robust = occluder_counts(app)
    _, unlit, _ = run(g_dwRenderMode=1)
    _, good, _ = run()
    _, bad, parity = run(g_bCounting=0)
    two = robust & (count == 2)
    assert two.sum() > 100
    assert (good[two] == unlit[two]).all()
    assert (bad[two] == lit[two]).all() and (bad[two] != unlit[two]).any(axis=-1).all()
    # Parity: the stencil's bits all flipped (INVERT) an odd number of times, or not at all.
    odd = robust & (count % 2 == 1)
    assert (parity[odd] == (1 << app.g_ddpfZBuffer.dwStencilBitDepth) - 1).all()
    assert (parity[robust & (count % 2 == 0)] == 0).all()


def test_no_stencil_no_shadow():
    """Without the stencil passes (the program's "no shadows"), every shadowed pixel shows
    the lit colour: the shadow is missing exactly where the volumes count."""
    app, lit, _ = run(g_dwRenderMode=0)
    count, robust = occluder_counts(app)
    _, good, stencil = run()
    missing = (lit != good).any(axis=-1)
    assert not (missing & (stencil == 0)).any()
    assert (missing[robust & (count > 0)]).mean() > 0.95


def test_saturating_ops_count_the_same_when_front_faces_go_first():
    """A device without the wrapping ops gets INCRSAT / DECRSAT: with the front faces first
    and the eye outside the volumes, the counts are the same."""
    app = start(load(NAME), SIZE, SIZE)
    _, wrap, _ = frame(app)
    app.g_dwIncrOp, app.g_dwDecrOp = D3DSTENCILOP_INCRSAT, D3DSTENCILOP_DECRSAT
    _, sat, _ = frame(app)
    assert (wrap == sat).all()


def test_every_frame_starts_afresh():
    """Render() sets every state it relies on: a second frame gives the same buffers."""
    app = start(load(NAME), SIZE, SIZE)
    first = frame(app)
    second = frame(app)
    assert all((a == b).all() for a, b in zip(first, second))
