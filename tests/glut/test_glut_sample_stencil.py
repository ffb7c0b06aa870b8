"""samples/stencil.py end to end through the headless GLUT, checked against what the
program's stencil logic implies and against the same functions run on Mesa."""
import importlib.util
import pathlib
import runpy

import numpy as np
import pytest
from PIL import Image

from oracle import run_mesa

import glemu
from glemu import glut

def mesa_works():
    """Can an OSMesa context be made? (oracle.requires_mesa asks bool() of a PyOpenGL
    function object, which is False before any context exists, so it always skips.)"""
    try:
        from OpenGL import GL, arrays, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 0, 8, 0, None)
        ok = bool(ctx) and bool(osmesa.OSMesaMakeCurrent(
            ctx, arrays.GLubyteArray.zeros((1, 1, 4)), GL.GL_UNSIGNED_BYTE, 1, 1))
        if ctx:
            osmesa.OSMesaDestroyContext(ctx)
        return ok
    except Exception:
        return False


requires_mesa = pytest.mark.skipif(not mesa_works(), reason="Mesa OSMesa through PyOpenGL is needed")

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "stencil.py"
SIZE = 300


def expected_regions():
    """Inside-masks (rows bottom-up, GL window order) of the triangle and the square,
    at pixel centres, from the sample's vertices and glOrtho(-5, 5, -5, 5)."""
    c = (np.arange(SIZE) + 0.5) / SIZE * 10.0 - 5.0  # object x (or y) of each pixel centre
    x, y = np.meshgrid(c, c)
    # Triangle (-4,-4) (4,-4) (0,4): above y=-4 and inside both slanted edges.
    tri = (y > -4) & (y < 2 * x + 4) & (y < -2 * x + 4)
    square = (np.abs(x) < 3) & (np.abs(y) < 3)
    # Pixel centres closer than half a pixel to an edge are left out of the comparison.
    h = 10.0 / SIZE
    near = ((np.abs(y + 4) < h) | (np.abs(y - 2 * x - 4) < 2.3 * h) |
            (np.abs(y + 2 * x - 4) < 2.3 * h) | (np.abs(np.abs(x) - 3) < h) |
            (np.abs(np.abs(y) - 3) < h))
    return tri, square, ~near


def run_sample(monkeypatch, tmp_path, *args, keys=None):
    monkeypatch.setattr("sys.argv", [str(SAMPLE), *args])
    glut.configure_headless(output=str(tmp_path / "stencil.png"), **({"keys": keys} if keys else {}))
    runpy.run_path(str(SAMPLE), run_name="__main__")
    return glut.last_run()


@pytest.mark.parametrize("args", [(), ("-db",)])
def test_sample_stencil_and_picture_follow_the_programs_logic(monkeypatch, tmp_path, args):
    run = run_sample(monkeypatch, tmp_path, *args)
    assert run.reason == "frames" and len(run.frames) == 1
    # GLUT_RGB | GLUT_STENCIL: an 8-bit stencil plane and no depth buffer at all.
    ctx = glut._state.current.ctx
    assert ctx.fb.ds_format.name == "S8" and ctx.double == ("-db" in args)
    stencil = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_STENCIL_INDEX,
                                            glemu.GL_UNSIGNED_BYTE)).reshape(SIZE, SIZE)
    tri, square, interior = expected_regions()
    # Stencil ends as 1 exactly on triangle XOR square (the write mask keeps bit 0 only).
    np.testing.assert_array_equal(stencil[interior], (tri ^ square)[interior].astype(np.uint8))
    assert set(np.unique(stencil)) == {0, 1}
    picture = np.asarray(Image.open(tmp_path / "stencil.png"))[::-1]  # to bottom-up rows
    want = np.zeros((SIZE, SIZE, 3), np.uint8)
    want[tri & ~square] = (200, 0, 0)    # red triangle, outside the square
    want[tri & square] = (0, 200, 0)     # green where the square met stencil 1
    want[square & ~tri] = (0, 0, 200)    # blue where the green pass set stencil to 1
    np.testing.assert_array_equal(picture[interior], want[interior])


@requires_mesa
def test_sample_matches_mesa(monkeypatch, tmp_path):
    run_sample(monkeypatch, tmp_path)
    ours_stencil = glut._state.current.ctx.fb.stencil_values()
    ours_color = glut._state.current.ctx.front_rgba()[::-1]

    # The same Init / Reshape / Draw, with PyOpenGL's GL names in the module's globals.
    spec = importlib.util.spec_from_file_location("stencil_on_mesa", SAMPLE)
    sample = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sample)

    def scene(gl):
        for name, value in vars(gl).items():
            setattr(sample, name, value)
        sample.doubleBuffer = 0  # single buffered: Draw ends with glFlush
        sample.Init()
        sample.Reshape(SIZE, SIZE)
        sample.Draw()

    mesa = run_mesa(scene, SIZE, SIZE, depth_bits=0, stencil_bits=8)
    np.testing.assert_array_equal(ours_stencil, mesa.stencil)
    np.testing.assert_array_equal(ours_color[..., :3], mesa.color[..., :3])


def test_sample_escape_exits_cleanly(monkeypatch, tmp_path):
    run = run_sample(monkeypatch, tmp_path, keys=["ESC"])
    assert (run.reason, run.exit_code) == ("exit", 0)
    assert (tmp_path / "stencil.png").is_file()
