"""samples/dinodraw.py (GLUT 3.7 progs/examples/dinodraw.c) through the headless GLUT, its
redraw() compared with Mesa (PyOpenGL + OSMesa) running the same source, and the
technique's invariants checked on the buffers:

- the right half's colour is the stencil count's bits: blue = bit 0, red = bit 1,
  green = bit 2, white where any of bits 3..7 is set (8 or more);
- the count is the depth complexity: the number of fragments the dinosaur and its
  stroked text put on each pixel, measured here another way (the same draws with
  additive blending of 1/255 per fragment, no depth or stencil test);
- the left half is the lit scene and does not touch the stencil.

Buffers: colour from the captured frame (last_run().images, flipped to GL's bottom-up
rows), stencil with glReadPixels after glutMainLoop returns (windows stay). Menu values:
1 toggle right light (GL_LIGHT0), 2 toggle left light (GL_LIGHT1), 5 quit."""
import pathlib

import numpy as np
import pytest

import glemu
from glemu import glut
from glemu.glut import fonts
import samplehelp
from samplehelp import read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "dinodraw.py"
# The program's own window (main() calls glutInitWindowSize(600, 300) after glutInit, which
# in GLUT 3.7 overrides a -geometry option), and a smaller one for the Mesa comparisons.
PW, PH = 600, 300
W, H = 240, 120
HALF = W // 2
# A left-button drag of 30 pixels to the right: a trackball spin about the y axis; the
# idle callback then keeps adding it (the C program spins on after the drag).
SPIN = ["mouse:left:down:150:150", "motion:180:150", "mouse:left:up:180:150"]


@pytest.fixture(autouse=True)
def samples_on_path(monkeypatch):
    monkeypatch.syspath_prepend(str(SAMPLE.parent))   # the sample imports trackball


def run_sample(monkeypatch, keys=(), frames=None):
    """Run the sample headless (600 x 300); return (rgb rows bottom-up, stencil, run)."""
    run = run_headless(monkeypatch, SAMPLE, (), keys, frames=frames)
    return run.images[max(run.images)][::-1, :, :3].astype(np.int16), read_stencil(PW, PH), run


def bits_as_colour(stencil):
    """The colour the three copy rectangles give a stencil count (on black)."""
    s = stencil.astype(np.int64)
    return np.stack([np.where(s & 0xfa, 255, 0), np.where(s & 0xfc, 255, 0),
                     np.where(s & 0xf9, 255, 0)], axis=-1)


def depth_complexity(ns):
    """Fragments per pixel of redraw()'s counting pass, counted by additive blending in the
    right viewport (the sample's own display list and showMessage, lighting off)."""
    gl = glemu
    gl.glViewport(HALF, 0, HALF, H)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3ub(1, 0, 0)
    gl.glCallList(ns["DINOSAUR"])
    ns["showMessage"](2, 7.1, 4.1, "Spin me.")
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_BLEND)
    rgba = np.asarray(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    return rgba.reshape(H, W, 4)[..., 0].astype(np.int16)


# ------------------------------------------------------------------ the program as such
def test_first_frame_shows_the_stencil_count_as_colour(monkeypatch):
    rgb, stencil, run = run_sample(monkeypatch)
    assert run.reason == "frames" and len(run.frames) == 1
    left, right = slice(0, PW // 2), slice(PW // 2, PW)
    # The lit scene does not count: its half of the stencil stays cleared.
    assert (stencil[:, left] == 0).all()
    # Side on, with back faces culled, the body, the near arm and leg and the eye overlap
    # up to three deep; the text's lines add one more.
    assert (stencil[:, right] > 0).sum() > 8000
    assert set(np.unique(stencil[:, right])) >= {0, 1, 2, 3}
    assert (rgb[:, right] == bits_as_colour(stencil[:, right])).all()
    # The left half is the lit green dinosaur with white text.
    green = (rgb[:, left, 1] > rgb[:, left, 0] + 40) & (rgb[:, left, 1] > rgb[:, left, 2] + 40)
    assert green.sum() > 8000
    assert ((rgb[:, left] == 255).all(axis=-1)).sum() > 300


def test_stencil_count_is_the_depth_complexity(monkeypatch):
    def run(ns):
        ns["main"](["dinodraw.py"])
        ns["myReshape"](W, H)
        ns["redraw"]()
        counted = glemu.glReadPixels(0, 0, W, H, glemu.GL_STENCIL_INDEX, glemu.GL_UNSIGNED_BYTE)
        ns["counted"] = np.asarray(counted).astype(np.int16).reshape(H, W)
        ns["measured"] = depth_complexity(ns)
    scene, ns = scene_with_namespace(run)
    run_glemu(scene, W, H)
    counted, measured = ns["counted"], ns["measured"]
    assert (counted[:, HALF:] == measured[:, HALF:]).all()
    assert measured.max() >= 3 and (measured > 0).sum() > 1500


def test_spinning_changes_the_view_and_keeps_the_invariant(monkeypatch):
    rgb0, stencil0, _ = run_sample(monkeypatch)
    glut.reset()
    rgb, stencil, run = run_sample(monkeypatch, SPIN, frames=4)
    assert len(run.frames) == 4
    assert (stencil != stencil0).sum() > 2000
    assert (rgb[:, PW // 2:] == bits_as_colour(stencil[:, PW // 2:])).all()
    assert (stencil[:, :PW // 2] == 0).all()


def test_light_menu_changes_the_scene_not_the_count(monkeypatch):
    rgb0, stencil0, _ = run_sample(monkeypatch)
    glut.reset()
    rgb, stencil, run = run_sample(monkeypatch, ["menu:1"])
    assert len(run.frames) == 2
    assert (stencil == stencil0).all()
    assert (rgb[:, PW // 2:] == rgb0[:, PW // 2:]).all()
    assert (rgb[:, :PW // 2] != rgb0[:, :PW // 2]).any(axis=-1).sum() > 5000


def test_quit_from_the_menu(monkeypatch):
    _, _, run = run_sample(monkeypatch, ["menu:Quit"])
    assert run.reason == "exit" and len(run.frames) == 1


# ------------------------------------------------------------------ the same redraw() on Mesa
def stroke_character_on_pyopengl(font, character):
    """GLUT 3.7's glutStrokeCharacter drawn through PyOpenGL (no GLUT window exists on
    OSMesa), from the same font table as glemu's."""
    from OpenGL import GL
    d = font.data
    c = int(character)
    if not (0 <= c < len(d["present"]) and d["present"][c]):
        return
    starts = d["strip_vertices"]
    for s in range(d["char_strips"][c], d["char_strips"][c + 1]):
        GL.glBegin(GL.GL_LINE_STRIP)
        for x, y in d["vertices"][starts[s]:starts[s + 1]].tolist():
            GL.glVertex2f(x, y)
        GL.glEnd()
    GL.glTranslatef(float(d["right"][c]), 0.0, 0.0)


def scene_with_namespace(run, on_mesa=False):
    box = {}

    def wrapped(ns):
        box.update(ns=ns)
        # samplehelp stubs every GLUT call (no window); the font call is drawing.
        ns["glutStrokeCharacter"] = stroke_character_on_pyopengl if on_mesa else glemu.glutStrokeCharacter
        ns["GLUT_STROKE_ROMAN"] = fonts.GLUT_STROKE_ROMAN
        run(ns)
    scene = samplehelp.sample_scene(SAMPLE, wrapped, on_mesa, window=(W, H))

    class Late(dict):
        def __getitem__(self, k):
            return box["ns"][k]
    return scene, Late()


def first_frame(on_mesa, line_width=None, text=True):
    """Buffers after main() and redraw() (optionally with another glLineWidth, or without
    the stroked text)."""
    def run(ns):
        ns["main"](["dinodraw.py"])
        if line_width:
            ns["glLineWidth"](line_width)
        if not text:
            ns["showMessage"] = lambda *args: None
        ns["myReshape"](W, H)
        ns["redraw"]()
    scene, _ = scene_with_namespace(run, on_mesa)
    return (run_mesa if on_mesa else run_glemu)(scene, W, H)


def colour_steps(a, b):
    return np.abs(a.color[..., :3].astype(int) - b.color[..., :3].astype(int)).max(axis=-1)


@requires_mesa
def test_first_frame_with_one_pixel_lines_matches_mesa():
    mesa, ours = first_frame(True, line_width=1.0), first_frame(False, line_width=1.0)
    assert (mesa.stencil[:, HALF:] > 0).sum() > 1500
    assert (mesa.stencil == ours.stencil).all()
    # Within one step, but for a few pixels where the lit colour inside a flat side depends
    # on how each GLU tessellator (libGLU's on Mesa, glemu's here) cut it (seen: 10 pixels,
    # up to 3 steps); at most 0.1% of the window.
    assert (colour_steps(mesa, ours) > 1).sum() <= W * H // 1000


@requires_mesa
def test_first_frame_matches_mesa_but_along_the_wide_text_lines():
    """The program's glLineWidth(2.0): llvmpipe and glemu put the fragments of 2-pixel lines
    differently at some line ends and joins (GL 1.x leaves wide-line ends loose). All
    differences lie on the text's strokes (one pixel around them), by at most two counts."""
    mesa, ours = first_frame(True), first_frame(False)
    plain = first_frame(False, text=False)
    text = (ours.stencil != plain.stencil) | (ours.color != plain.color).any(axis=-1)
    near_text = text.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near_text |= np.roll(np.roll(text, dy, axis=0), dx, axis=1)
    off = mesa.stencil != ours.stencil
    assert text[:, HALF:].sum() > 200
    assert not (off & ~near_text).any()
    assert np.abs(mesa.stencil.astype(int) - ours.stencil.astype(int)).max() <= 2
    assert off.sum() <= text.sum() // 4
    colour_off = colour_steps(mesa, ours) > 1
    assert (colour_off & ~near_text).sum() <= W * H // 1000
