"""samples/shadowvol.py (GLUT 3.7.6 progs/advanced/shadowvol.c) end to end through the
headless GLUT, the counting shadow volume checked on the buffers against the scene's own
geometry, and its redraw() run on Mesa (PyOpenGL + OSMesa) from the same source.

One run shows the menu's modes one after the other (0 no shadows, 1 no light, 2 show
volume, 3 shadows; the first frame is "no shadows"); every frame is written to a PNG in
tmp_path and read back (rows flipped to GL's bottom-up order). Depth and stencil are read
with glReadPixels after glutMainLoop returns (the window stays), so they belong to the
last frame."""
import pathlib
import runpy

import numpy as np
import pytest
from PIL import Image

import glemu
from glemu import glut
import samplehelp
from oracle import requires_mesa, run_glemu, run_mesa

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "shadowvol.py"
SIZE = 512  # glutInitWindowSize(512, 512) after glutInit wins over -geometry, as in GLUT

# glFrustum(-100, 100, -100, 100, 320, 640) with an identity modelview; the light and
# the shadowing triangle of the C program.
LEFT, NEAR, FAR = 100.0, 320.0, 640.0
LIGHT = np.array([50.0, 50.0, -340.0])
TRIANGLE = np.array([[30.0, 30.0, -350.0], [60.0, 20.0, -340.0], [40.0, 40.0, -400.0]])


def run_modes(monkeypatch, tmp_path, keys):
    """Frames (rgb, bottom-up) of the run, and the last frame's depth and stencil."""
    monkeypatch.setattr("sys.argv", [str(SAMPLE)])
    glut.configure_headless(keys=list(keys), output=str(tmp_path / "frame_%03d.png"))
    runpy.run_path(str(SAMPLE), run_name="__main__")
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 1 + len(keys)
    frames = [np.asarray(Image.open(f.path))[::-1].astype(np.int16) for f in run.frames]
    depth = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_DEPTH_COMPONENT,
                                          glemu.GL_FLOAT), np.float64).reshape(SIZE, SIZE)
    stencil = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_STENCIL_INDEX,
                                            glemu.GL_UNSIGNED_BYTE)).astype(np.int16)
    return frames, depth, stencil


def eye_points(depth):
    """Eye-space points of the pixel centres at their window depth (glFrustum inverted)."""
    n = depth.shape[0]
    c = (np.arange(n) + 0.5) / n * 2 - 1
    xn, yn = np.meshgrid(c, c)
    zn = 2 * depth - 1
    ze = 2 * FAR * NEAR / ((FAR - NEAR) * zn - (FAR + NEAR))
    return np.stack([xn * -ze * LEFT / NEAR, yn * -ze * LEFT / NEAR, ze], axis=-1)


def in_triangle_shadow(points):
    """Does the segment from the light to each point cross the triangle strictly before the
    point? Also: is the point on the triangle's plane (the occluder itself)?"""
    a, b, c = TRIANGLE
    normal = np.cross(b - a, c - a)
    d = points - LIGHT
    with np.errstate(divide="ignore", invalid="ignore"):
        s = ((a - LIGHT) @ normal) / (d @ normal)   # the crossing is LIGHT + s * d
    hit = LIGHT + s[..., None] * d
    # barycentric coordinates of the crossing
    v0, v1, v2 = b - a, c - a, hit - a
    d00, d01, d11 = v0 @ v0, v0 @ v1, v1 @ v1
    d20, d21 = v2 @ v0, v2 @ v1
    den = d00 * d11 - d01 * d01
    beta = (d11 * d20 - d01 * d21) / den
    gamma = (d00 * d21 - d01 * d20) / den
    inside = (beta > 0) & (gamma > 0) & (beta + gamma < 1)
    on_plane = np.abs(1 - s) < 1e-3
    return (s > 0) & (s < 1) & inside & ~on_plane, on_plane


def interior(mask):
    """Pixels whose 8 neighbours have the same value as they do."""
    same = np.ones(mask.shape, bool)
    p = np.pad(mask, 1, mode="edge")
    h, w = mask.shape
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            same &= p[dy:dy + h, dx:dx + w] == mask
    return same


def test_counting_shadow_volume(monkeypatch, tmp_path):
    (lit, unlit, shadowed), depth, stencil = run_modes(monkeypatch, tmp_path, ["menu:1", "menu:3"])
    # Counting with a convex volume (the triangle's shadow frustum): every ray enters it at
    # most once, so the stencil is 0 or 1; DECR saturates at 0 where a ray only leaves it.
    assert set(np.unique(stencil)) == {0, 1}
    inside = stencil == 1
    assert 20000 < inside.sum() < SIZE * SIZE // 3
    # The picture: unlit (ambient only) where the stencil is 1, lit where it is 0. Both
    # redraws with GL_LEQUAL repeat the depth pass's fragments, so every pixel is exactly
    # the one of the "no light" or of the "no shadows" frame.
    assert (shadowed[inside] == unlit[inside]).all()
    assert (shadowed[~inside] == lit[~inside]).all()
    assert changed(shadowed, lit).sum() > 20000
    # And the volume is where the geometry says: a pixel is in shadow exactly when the
    # segment from its surface point to the light crosses the triangle. Pixels within a
    # pixel of the volume's boundary (the scan conversion of its sides decides those) and
    # the triangle itself are left out.
    expect, occluder = in_triangle_shadow(eye_points(depth))
    sure = interior(expect) & ~occluder
    assert sure.mean() > 0.97
    assert (inside[sure] == expect[sure]).all()


def changed(a, b):
    return (a != b).any(axis=-1)


def test_show_volume_draws_its_front_faces(monkeypatch, tmp_path):
    """"Show Volume": the scene, then the volume quads in (0.2, 0.8, 0.4) unlit, front faces
    only (back faces culled) and depth tested against the scene; no stencil use."""
    (lit, volume), _, stencil = run_modes(monkeypatch, tmp_path, ["menu:2"])
    green = (volume == (51, 204, 102)).all(axis=-1)
    assert green.sum() > 10000
    assert (changed(volume, lit) == green).all()
    assert (stencil == 0).all()


# ------------------------------------------------------------------ the same redraw() on Mesa
MESA_SIZE = 256


def sample_scene(settings, on_mesa):
    """The sample's own main() (GL setup) and redraw() with `settings` assigned to its
    globals (tests/samples/samplehelp.py runs the source on glemu or PyOpenGL)."""
    def run(ns):
        ns["main"](["shadowvol.py"])
        ns.update(settings)
        ns["redraw"]()
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(MESA_SIZE, MESA_SIZE))


@requires_mesa
@pytest.mark.parametrize("mode", [0, 1, 2, 3], ids=["no_shadows", "no_light", "show_volume", "shadows"])
def test_redraw_matches_mesa(mode):
    mesa = run_mesa(sample_scene({"rendermode": mode}, True), MESA_SIZE, MESA_SIZE)
    ours = run_glemu(sample_scene({"rendermode": mode}, False), MESA_SIZE, MESA_SIZE)
    assert (mesa.stencil == ours.stencil).all()
    colour = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # The pixels that differ lie on the floor's left edge, which runs through pixel centres
    # (the window's diagonal): there s = 0 exactly, and GL_REPEAT with GL_NEAREST takes
    # texel 0 or texel 255 (the other checker colour) by the last bit of the interpolated
    # s, which the spec leaves to the implementation. At most one such pixel per row.
    rows, cols = np.nonzero(colour > 1)
    assert len(rows) <= MESA_SIZE
    assert (np.abs(rows - cols) <= 1).all()
