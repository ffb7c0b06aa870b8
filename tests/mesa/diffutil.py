"""Helpers for the differential tests: run a scene on Mesa llvmpipe and on glemu, compare.

Every comparison first checks that Mesa's buffers are non-trivial (a test must not pass
because both sides drew nothing), then compares with `oracle.assert_buffers_match`
(stencil bit-identical, depth within 1 unit, colour within 1 step) and, on a mismatch,
adds a description of where and how the buffers differ. Where depth differs by more than
1 unit, the pixel is judged against the exact float64 depth (exactdepth.py); a test may
also name pixels whose colour and stencil the spec leaves to the implementation (`ignore`,
e.g. `near_edges`), saying why at the call.

Set GLEMU_DIFF_MESA_ONLY=1 to run the scenes on Mesa alone (for developing a scene
before glemu can draw it).
"""
import os

import numpy as np
import pytest

import exactdepth
from oracle import assert_buffers_match, mesa_available, run_glemu, run_mesa

# Where llvmpipe and glemu disagree on depth by more than the tolerance, the pixel is judged
# against the exact float64 depth of the scene's polygons (see exactdepth.py): glemu must be
# within 1 unit of an exact value, and llvmpipe within its float32 error of the same value.
MESA_FLOAT32_DEPTH_ERROR = 64

MESA_ONLY = os.environ.get("GLEMU_DIFF_MESA_ONLY", "0") not in ("0", "", "no", "false")

def levels(a):
    """Number of distinct values (pixels for colour) in a buffer."""
    if a.ndim == 3:
        return len(np.unique(a.reshape(-1, a.shape[-1]), axis=0))
    return len(np.unique(a))


def assert_nontrivial(buf, *, stencil_levels=2, color_levels=2, depth_levels=0):
    """Mesa drew something: at least so many distinct stencil / colour / depth values."""
    if stencil_levels:
        assert levels(buf.stencil) >= stencil_levels, (
            f"scene is trivial: Mesa stencil has only values {np.unique(buf.stencil)[:8]}")
    if color_levels:
        assert levels(buf.color) >= color_levels, (
            f"scene is trivial: Mesa colour has only {levels(buf.color)} distinct pixels")
    if depth_levels:
        assert levels(buf.depth) >= depth_levels, (
            f"scene is trivial: Mesa depth has only {levels(buf.depth)} distinct values")


def describe_mismatch(mesa, ours, color_tol=1, depth_tol=1, max_list=6):
    """A human-readable list of where the buffers differ (rows are window y, bottom-up)."""
    out = []
    planes = [("stencil", mesa.stencil.astype(np.int64), ours.stencil.astype(np.int64), 0),
              ("depth", mesa.depth.astype(np.int64), ours.depth.astype(np.int64), depth_tol)]
    for name, a, b, tol in planes:
        if a.shape != b.shape:
            out.append(f"{name}: shapes differ {a.shape} vs {b.shape}")
            continue
        bad = np.argwhere(np.abs(a - b) > tol)
        if len(bad):
            y0, x0 = bad.min(axis=0)
            y1, x1 = bad.max(axis=0)
            items = ", ".join(f"(x={x},y={y}) mesa {a[y, x]} glemu {b[y, x]}" for y, x in bad[:max_list])
            out.append(f"{name}: {len(bad)} pixels differ (> {tol}), box x {x0}..{x1} y {y0}..{y1}: {items}")
    if mesa.color.shape == ours.color.shape:
        cd = np.abs(mesa.color.astype(np.int16) - ours.color.astype(np.int16)).max(axis=2)
        bad = np.argwhere(cd > color_tol)
        if len(bad):
            y0, x0 = bad.min(axis=0)
            y1, x1 = bad.max(axis=0)
            items = ", ".join(f"(x={x},y={y}) mesa {tuple(mesa.color[y, x])} glemu {tuple(ours.color[y, x])}"
                              for y, x in bad[:max_list])
            out.append(f"colour: {len(bad)} pixels differ (> {color_tol}), box x {x0}..{x1} y {y0}..{y1}: {items}")
    return "\n".join(out)


def compare(scene, *, width=64, height=48, depth_bits=24, stencil_bits=8, accum_bits=0,
            stencil_levels=2, color_levels=2, depth_levels=0,
            color_tol=1, depth_tol=1, stencil=True, color=True, depth=True,
            mesa_depth_error=MESA_FLOAT32_DEPTH_ERROR, ignore=None):
    """Run `scene` on Mesa and glemu, check Mesa is non-trivial, compare. Returns (mesa, ours).

    mesa_depth_error: how far llvmpipe may be from the exact depth where it and glemu
    disagree (None: llvmpipe's depth is not judged there, only glemu's against the exact).
    ignore: optional function (mesa, ours) -> boolean (h, w) mask of pixels whose colour and
    stencil are implementation-defined (the caller says why); they are left out of the
    bit-for-bit comparison, and the returned buffers are the unmodified ones."""
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    kw = dict(width=width, height=height, depth_bits=depth_bits, stencil_bits=stencil_bits,
              accum_bits=accum_bits)
    mesa = run_mesa(scene, **kw)
    assert_nontrivial(mesa, stencil_levels=stencil_levels if stencil and stencil_bits else 0,
                      color_levels=color_levels if color else 0,
                      depth_levels=depth_levels if depth and depth_bits else 0)
    if MESA_ONLY:
        return mesa, None
    ours = run_glemu(scene, **kw)
    depth_checked_exactly = False
    if depth and depth_bits:
        dd = np.abs(mesa.depth.astype(np.int64) - ours.depth.astype(np.int64))
        if (dd > depth_tol).any():
            judge_depth_exactly(scene, mesa, ours, width, height, depth_bits, depth_tol, mesa_depth_error)
            depth_checked_exactly = True
    cmp_ours = ours
    if ignore is not None:
        mask = ignore(mesa, ours)
        cmp_ours = type(ours)(ours.color.copy(), ours.depth, ours.stencil.copy())
        cmp_ours.color[mask] = mesa.color[mask]
        cmp_ours.stencil[mask] = mesa.stencil[mask]
    try:
        assert_buffers_match(mesa, cmp_ours, color_tol=color_tol, depth_tol=depth_tol,
                             stencil=stencil and bool(stencil_bits), color=color,
                             depth=depth and bool(depth_bits) and not depth_checked_exactly)
    except AssertionError as e:
        raise AssertionError(f"{e}\n{describe_mismatch(mesa, cmp_ours, color_tol, depth_tol)}") from None
    return mesa, ours


def _gl_constants():
    from oracle import _mesa_namespace
    return {k: int(v) for k, v in vars(_mesa_namespace()).items()
            if k.startswith(("GL_", "GLU_")) and isinstance(v, int)}


def judge_depth_exactly(scene, mesa, ours, width, height, depth_bits, depth_tol, mesa_depth_error):
    """Depth differs by more than depth_tol somewhere: decide those pixels by the exact depth."""
    rec = exactdepth.record(scene, _gl_constants())
    planes = exactdepth.planes_at(rec, width, height, depth_bits)
    err_ours, idx = exactdepth.nearest_plane_error(planes, ours.depth)
    exact = np.take_along_axis(planes, idx[None], axis=0)[0]
    err_mesa = np.abs(exact - mesa.depth)
    dd = np.abs(mesa.depth.astype(np.int64) - ours.depth.astype(np.int64))
    suspect = dd > depth_tol
    ok = err_ours <= 1.0
    if mesa_depth_error is not None:
        ok &= err_mesa <= mesa_depth_error
    bad = np.argwhere(suspect & ~ok)
    if len(bad):
        items = ", ".join(f"(x={x},y={y}) mesa {mesa.depth[y, x]} glemu {ours.depth[y, x]} "
                          f"nearest exact {exact[y, x]:.2f}" for y, x in bad[:6])
        raise AssertionError(f"depth differs from Mesa by > {depth_tol} and glemu is not within 1 unit of "
                             f"the exact depth (with Mesa within {mesa_depth_error}) at {len(bad)} "
                             f"pixels: {items}")


SNAP_TIE_DISTANCE = 2 ** 0.5 / 512 + 1e-6    # both coordinates of an end point half a step off


def near_edges(tris, width, height, dist=SNAP_TIE_DISTANCE):
    """Pixels whose centre lies within `dist` of an edge of one of the window-space
    triangles `tris` ((x, y) corners). With vertices snapped to 1/256 pixel, a vertex
    exactly half-way between two snap positions (or a clip vertex llvmpipe creates where a
    triangle crosses the window edge) may go either way, by up to 1/512 pixel in x and in
    y, moving any point of its edges by at most sqrt(2)/512 pixel: the owner of a centre
    that close to an edge is implementation-defined."""
    mask = np.zeros((height, width), bool)
    for t in tris:
        for i in range(3):
            (ax, ay), (bx, by) = t[i], t[(i + 1) % 3]
            x0, x1 = max(0, int(np.floor(min(ax, bx) - 1))), min(width, int(np.ceil(max(ax, bx) + 1)))
            y0, y1 = max(0, int(np.floor(min(ay, by) - 1))), min(height, int(np.ceil(max(ay, by) + 1)))
            if x0 >= x1 or y0 >= y1:
                continue
            ys, xs = np.mgrid[y0:y1, x0:x1] + 0.5
            dx, dy = bx - ax, by - ay
            ll = dx * dx + dy * dy
            tpar = np.clip(((xs - ax) * dx + (ys - ay) * dy) / ll, 0, 1) if ll else np.zeros_like(xs)
            d = np.hypot(xs - (ax + tpar * dx), ys - (ay + tpar * dy))
            mask[y0:y1, x0:x1] |= d <= dist
    return mask


def mesa_only(scene, **kw):
    """Run on Mesa alone (for assertions about what the spec requires of both)."""
    if not mesa_available():
        pytest.skip("Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")
    return run_mesa(scene, **kw)


def glemu_only(scene, **kw):
    return run_glemu(scene, **kw)


def ortho_window(gl, w, h, near=-1.0, far=1.0):
    """Object coordinates = window coordinates (x, y), depth = (1 - z) / 2 for near=-1, far=1."""
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
