"""samples/dissolve.py (GLUT 3.7.6 progs/advanced/dissolve.c): a dissolve between three
layers by stencil value, the stencil written by an alpha-tested glDrawPixels "eraser",
checked on the buffers, and its redraw() run on Mesa (PyOpenGL + OSMesa) for comparison.

The seed names the Mesa demos' dissolve.c (pattern from glDrawPixels(GL_STENCIL_INDEX),
two images drawn with GL_LESS / GL_GEQUAL); the GLUT 3.7.6 program ported here reaches the
same invariant by another road: every pixel shows the layer whose number the stencil holds.
The Mesa demos' own scheme is checked too, on this program's layers (the last tests)."""
import numpy as np
from PIL import Image
import pytest

from samplehelp import SAMPLES, read_stencil, requires_mesa, run_frame, run_headless

SAMPLE = SAMPLES / "dissolve.py"
SIZE = 96   # the eraser is SIZE/4 x SIZE/6 pixels, moved by (-SIZE/8, -SIZE/12): whole pixels


def scene_frames(on_mesa=False, erase=((1, 48, 48),), angle=30.0):
    """reshape, one redraw per (layer, x, y) with the eraser down there (GL window
    coordinates), then one redraw with the eraser up; on glemu also each layer drawn over
    the whole window (the stencil cleared to that layer). Returns the last frame's buffers,
    the stencil after the erasing frames and the layers' pictures."""
    out = {}

    def run(ns):
        gl = ns
        def read(fmt):  # PyOpenGL returns bytes, glemu an array
            data = gl["glReadPixels"](0, 0, SIZE, SIZE, fmt, gl["GL_UNSIGNED_BYTE"])
            data = np.frombuffer(data, np.uint8) if isinstance(data, bytes) else np.asarray(data, np.uint8)
            return data.reshape(SIZE, SIZE, -1)
        ns["main"](["dissolve"])
        ns["reshape"](SIZE, SIZE)
        ns["angle"] = angle
        # The texture is incomplete until drawlayer0's glTexParameteri (mipmapped minification
        # by default, one level given): the first frame's checkerboard is white, as in C.
        ns["redraw"]()
        for layer, x, y in erase:
            ns.update(eraser=1, layer=layer)
            ns["motion"](x, SIZE - y)
            ns["redraw"]()
        out["stencil"] = read(gl["GL_STENCIL_INDEX"])[..., 0].astype(int)
        out["eraser"] = np.frombuffer(bytes(ns["eraserpix"]), np.uint8).reshape(SIZE // 6, SIZE // 4, 4)
        ns["eraser"] = 0
        ns["redraw"]()
        out["frame"] = read(gl["GL_RGBA"])[..., :3].astype(int)
        out["stencil_after"] = read(gl["GL_STENCIL_INDEX"])[..., 0].astype(int)
        if not on_mesa:
            layers = []
            for k in range(3):
                gl["glClearStencil"](k)
                ns["clearstencil"] = 1
                ns["redraw"]()
                layers.append(read(gl["GL_RGBA"])[..., :3].astype(int))
            gl["glClearStencil"](2)
            out["layers"] = layers
    buffers = run_frame(SAMPLE, run, on_mesa, size=SIZE)
    return buffers, out


def test_program_erases_with_the_mouse(monkeypatch, tmp_path):
    """A left drag: the eraser writes 1 under it (where its alpha is not 0), the room layer
    shows there in the later frames; elsewhere the checkerboard (layer 2) stays."""
    keys = ["mouse:left:down:256:256", "motion:300:280", "mouse:left:up:300:280", "."]
    # frames: one per event and the first; the program's own default keeps only its second.
    run = run_headless(monkeypatch, SAMPLE, keys=keys, frames=len(keys) + 1, write_png=True)
    assert run.reason == "frames" and len(run.frames) == len(keys) + 1
    assert (tmp_path / "out" / "dissolve.png").exists()
    stencil = read_stencil(512, 512)
    assert set(np.unique(stencil)) == {1, 2}
    # The eraser rectangle is 128 x 85 pixels, drawn at (64, 42) (the position before any
    # motion) and around (300, 232): the stencil is 1 only inside those rectangles.
    ones = np.argwhere(stencil == 1)
    assert 5000 < len(ones) < 2 * 128 * 85
    picture = run.images[1][::-1, :, :3].astype(int)
    # Layer 2 is the luminance checkerboard (magnified with GL_LINEAR: greys at the edges).
    assert (np.ptp(picture[stencil == 2], axis=-1) == 0).all()


def test_each_pixel_shows_the_layer_its_stencil_names():
    _, out = scene_frames(erase=((1, 48, 48), (0, 30, 60), (1, 70, 20)))
    stencil, frame, layers = out["stencil"], out["frame"], out["layers"]
    assert set(np.unique(stencil)) == {0, 1, 2}
    assert (out["stencil_after"] == stencil).all()  # a frame without the eraser keeps it
    for k in range(3):
        at = stencil == k
        assert (frame[at] == layers[k][at]).all(), k
    # The layers are different pictures (checkerboard, room, spinning cone on black).
    assert (layers[0] != layers[1]).any(axis=-1).mean() > 0.5
    assert (layers[1] != layers[2]).any(axis=-1).mean() > 0.5


def test_eraser_writes_its_layer_where_its_alpha_is_not_zero():
    _, out = scene_frames(erase=((0, 48, 48),))
    stencil, pix = out["stencil"], out["eraser"]
    h, w = pix.shape[:2]
    x0, y0 = 48 - SIZE // 8, 48 - SIZE // 12   # glRasterPos2i then glBitmap's move
    expect = np.full((SIZE, SIZE), 2)
    expect[y0:y0 + h, x0:x0 + w] = np.where(pix[..., 3] != 0, 0, 2)
    assert (stencil == expect).all()
    assert 0.1 < (pix[..., 3] != 0).mean() < 0.9  # holes: 4 zero bytes after every 0..7 white ones


@requires_mesa
def test_redraw_matches_mesa():
    erase = ((1, 48, 48), (0, 30, 60), (1, 70, 20))
    mesa, m = scene_frames(True, erase)
    ours, o = scene_frames(False, erase)
    assert (m["stencil"] == o["stencil"]).all()
    assert (m["stencil_after"] == o["stencil_after"]).all()
    diff = np.abs(m["frame"] - o["frame"]).max(axis=-1)
    assert (diff > 1).sum() <= 4


def stencil_index_dissolve(on_mesa, pattern, ref):
    """The Mesa demos' dissolve (src/demos/dissolve.c) on this program's layers: the pattern
    written with glDrawPixels(GL_STENCIL_INDEX) (stencil func ALWAYS, as its
    InitStencilBuffer), then layer 2 drawn with GL_LESS against ref and layer 1 with
    GL_GEQUAL. On glemu also the two layers alone."""
    out = {}

    def run(ns):
        gl = ns
        ns["main"](["dissolve"])
        ns["reshape"](SIZE, SIZE)
        ns["redraw"]()   # completes the texture (drawlayer0's glTexParameteri)

        def frame(func2, func1):
            gl["glClear"](gl["GL_COLOR_BUFFER_BIT"] | gl["GL_DEPTH_BUFFER_BIT"])
            gl["glStencilFunc"](func2, ref, 0xff)
            ns["drawlayer2"]()
            gl["glStencilFunc"](func1, ref, 0xff)
            ns["drawlayer1"]()
            data = gl["glReadPixels"](0, 0, SIZE, SIZE, gl["GL_RGB"], gl["GL_UNSIGNED_BYTE"])
            data = np.frombuffer(data, np.uint8) if isinstance(data, bytes) else np.asarray(data, np.uint8)
            return data.reshape(SIZE, SIZE, 3).astype(int)
        if not on_mesa:
            out["layer2"] = frame(gl["GL_ALWAYS"], gl["GL_NEVER"])
            out["layer1"] = frame(gl["GL_NEVER"], gl["GL_ALWAYS"])
        gl["glStencilFunc"](gl["GL_ALWAYS"], 0, 0xff)
        gl["glStencilOp"](gl["GL_KEEP"], gl["GL_KEEP"], gl["GL_KEEP"])
        gl["glWindowPos2i"](0, 0)
        gl["glPixelStorei"](gl["GL_UNPACK_ALIGNMENT"], 1)
        gl["glDisable"](gl["GL_DEPTH_TEST"])
        gl["glDrawPixels"](SIZE, SIZE, gl["GL_STENCIL_INDEX"], gl["GL_UNSIGNED_BYTE"],
                           pattern.astype(np.uint8).tobytes())
        out["frame"] = frame(gl["GL_LESS"], gl["GL_GEQUAL"])
    buffers = run_frame(SAMPLE, run, on_mesa, size=SIZE)
    return buffers, out


def _patterns():
    iy, ix = np.mgrid[0:SIZE, 0:SIZE]
    noise = np.random.default_rng(1).integers(0, 256, (SIZE, SIZE))
    return {"wipe": (2 * ix + iy // 2) & 0xff, "random": noise}   # FillWipe, FillRandomPixels


@pytest.mark.parametrize("name", ["wipe", "random"])
@pytest.mark.parametrize("ref", [0, 100, 200])
def test_stencil_index_pattern_splits_the_two_scenes_at_the_threshold(name, ref):
    pattern = _patterns()[name]
    buffers, out = stencil_index_dissolve(False, pattern, ref)
    assert (buffers.stencil == pattern).all()   # glDrawPixels(GL_STENCIL_INDEX) wrote it
    checker = ref < pattern                      # GL_LESS: ref < stencil
    assert (out["frame"][checker] == out["layer2"][checker]).all()
    assert (out["frame"][~checker] == out["layer1"][~checker]).all()
    assert (out["layer1"] != out["layer2"]).any(axis=-1).mean() > 0.5


@requires_mesa
@pytest.mark.parametrize("name", ["wipe", "random"])
def test_stencil_index_dissolve_matches_mesa(name):
    pattern = _patterns()[name]
    mesa, m = stencil_index_dissolve(True, pattern, 100)
    ours, o = stencil_index_dissolve(False, pattern, 100)
    assert (mesa.stencil == ours.stencil).all()
    assert (np.abs(m["frame"] - o["frame"]).max(axis=-1) > 1).sum() <= 4


def test_program_picture_is_the_checkerboard(monkeypatch, tmp_path):
    """Run as a program, the sample keeps its second frame: the first one draws layer 2
    while the texture is still incomplete (white), as in C."""
    run = run_headless(monkeypatch, SAMPLE, write_png=True)
    assert run.reason == "frames" and len(run.frames) == 2
    picture = np.asarray(Image.open(tmp_path / "out" / "dissolve.png")).astype(int)
    assert (picture == 0).all(axis=-1).mean() > 0.3 and (picture == 255).all(axis=-1).mean() > 0.3
