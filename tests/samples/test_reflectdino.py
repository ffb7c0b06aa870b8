"""samples/reflectdino.py (GLUT 3.7 progs/examples/reflectdino.c): the seed's planar
reflection with and without the stencil mask, checked on the buffers, and its redraw()
compared with the same source run on Mesa (PyOpenGL + OSMesa).

Which pixels are the reflection's: a frame drawn with the first drawDinosaur() call of
redraw() (the mirrored one) skipped, against the full frame. Where the floor is: the
floor's top drawn alone in white, under the same view and culling, with no stencil at all
(floor_footprint), so the stencil the program writes is checked against it, not used as
the answer. The program animates a jump from GLUT_ELAPSED_TIME; the scenes here run at
time 0 (jump 0)."""
import pathlib

import numpy as np
import pytest
from PIL import Image

from glemu import glut
import samplehelp
from samplehelp import read_stencil, run_headless
from oracle import requires_mesa, run_glemu, run_mesa

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "reflectdino.py"
SIZE = 128

# angle2 30 -> -10 degrees: the eye just below the floor plane's far part. The floor top
# is still seen at the back, the mirrored dinosaur hangs below the floor in plain view.
BELOW = {"angle2": -10}
# The same view through the program's mouse callbacks (angle2 += dy).
BELOW_DRAG = ["mouse:left:down:64:64", "motion:64:24", "mouse:left:up:64:24"]


def scene(settings, on_mesa, skip_reflection=False):
    def run(ns):
        ns["main"](["reflectdino.py"])
        ns.update(settings)
        if skip_reflection:
            real, calls = ns["drawDinosaur"], []

            def drawDinosaur():
                calls.append(1)
                if len(calls) > 1:  # the first call of redraw() draws the reflection
                    real()
            ns["drawDinosaur"] = drawDinosaur
        ns["redraw"]()
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(SIZE, SIZE))


def ours(settings, **kwargs):
    return run_glemu(scene(settings, False, **kwargs), SIZE, SIZE)


def floor_footprint(settings):
    """Pixels covered by the floor's top face: the floor alone, white, culled as redraw()
    culls it, in redraw()'s view, with no stencil test or write."""
    def run(ns):
        ns["main"](["reflectdino.py"])
        ns.update(settings)
        ns["glClear"](ns["GL_COLOR_BUFFER_BIT"] | ns["GL_DEPTH_BUFFER_BIT"])
        ns["glPushMatrix"]()
        ns["glRotatef"](ns["angle2"], 1.0, 0.0, 0.0)
        ns["glRotatef"](ns["angle"], 0.0, 1.0, 0.0)
        ns["glTranslatef"](-8, -8, -ns["bodyWidth"] / 2)
        ns["glColor3f"](1.0, 1.0, 1.0)
        ns["drawFloor"]()
        ns["glPopMatrix"]()
    buffers = run_glemu(samplehelp.sample_scene(SAMPLE, run, False, window=(SIZE, SIZE)), SIZE, SIZE)
    assert (buffers.stencil == 0).all()
    return (buffers.color[..., :3] == 255).all(axis=-1)


def rgb(buffers):
    return buffers.color[..., :3].astype(np.int16)


def changed(a, b):
    return (a != b).any(axis=-1)


@pytest.mark.parametrize("view", [{}, BELOW], ids=["default", "below"])
def test_stenciled_reflection_stays_on_the_floor(view):
    floor = floor_footprint(view)
    assert 1000 < floor.sum() < SIZE * SIZE
    stenciled = ours(dict(view, useStencil=1))
    # The stencil pass wrote 1 exactly on the floor's top (ALWAYS, REPLACE everywhere).
    assert (stenciled.stencil == floor).all()
    plain = rgb(ours(dict(view, useStencil=1), skip_reflection=True))
    reflection = changed(rgb(stenciled), plain)
    assert reflection.sum() > 200
    assert not (reflection & ~floor).any()


def test_unstenciled_reflection_falls_off_the_floor():
    """The C program's starting mode (useStencil 0), seen from below the floor plane: the
    mirrored dinosaur shows off the floor, in the same buffers; with the stencil it does not,
    and on the floor both frames are the same picture."""
    floor = floor_footprint(BELOW)
    plain = rgb(ours(BELOW, skip_reflection=True))
    loose = rgb(ours(BELOW))
    stenciled = rgb(ours(dict(BELOW, useStencil=1)))
    assert (changed(loose, plain) & ~floor).sum() > 200
    assert not (changed(stenciled, plain) & ~floor).any()
    assert (loose[floor] == stenciled[floor]).all()
    # From above the floor (the default view) the floor is large enough to hold the whole
    # reflection: there the bad version does not show.
    floor = floor_footprint({})
    assert not (changed(rgb(ours({})), rgb(ours({}, skip_reflection=True))) & ~floor).any()


def run_sample(monkeypatch, keys=(), write_png=False):
    run = run_headless(monkeypatch, SAMPLE, ("-geometry", f"{SIZE}x{SIZE}"), keys, write_png=write_png)
    return run.images[1][::-1, :, :3].astype(np.int16), read_stencil(SIZE, SIZE), run


def test_program_menu_and_drag(monkeypatch):
    """As a program: out/reflectdino.png is written; the scripted drag and "menu:3" reach
    the C callbacks (the frames equal redraw() run directly with those settings)."""
    glut.configure_headless(quiet=True, tick_ms=0)
    picture, _, run = run_sample(monkeypatch, write_png=True)
    assert (picture == rgb(ours({}))).all()
    assert run.reason == "frames"
    png = np.asarray(Image.open("out/reflectdino.png"))
    assert png.shape == (SIZE, SIZE, 3) and (png[::-1] == picture).all()
    for keys, settings in ((BELOW_DRAG, BELOW), (BELOW_DRAG + ["menu:3"], dict(BELOW, useStencil=1))):
        glut.reset()
        # A clock that stands still: idle() keeps jump at 0, as in the direct scene.
        glut.configure_headless(quiet=True, tick_ms=0)
        picture, stencil, run = run_sample(monkeypatch, keys)
        direct = ours(settings)
        assert (picture == rgb(direct)).all()
        if settings.get("useStencil"):
            assert (stencil == direct.stencil).all()


@requires_mesa
@pytest.mark.parametrize("settings", [{}, {"useStencil": 1}, BELOW, dict(BELOW, useStencil=1),
                                      {"angle": 110, "angle2": 60, "useStencil": 1}],
                         ids=["default", "stenciled", "below", "below_stenciled", "side"])
def test_redraw_matches_mesa(settings):
    mesa = run_mesa(scene(settings, True), SIZE, SIZE)
    glemu_ = ours(settings)
    if settings.get("useStencil"):
        # (Without it the program never clears the stencil: its contents are undefined.)
        # In the view from below one floor edge runs from a vertex far off the window
        # (x = -378) within 0.001 pixel of pixel (12, 15)'s centre: who covers that
        # centre is float rounding (Mesa does not, glemu does). One pixel is allowed.
        assert (mesa.stencil != glemu_.stencil).sum() <= 1
    colour = np.abs(mesa.color[..., :3].astype(int) - glemu_.color[..., :3].astype(int)).max(axis=-1)
    # Equal within one step, but on the arms and legs: the positional light's colours vary
    # across the dinosaur's flat sides, which each side triangulates with its own GLU
    # tessellator (libGLU's sweep on Mesa, glemu's here), so the Gouraud colours inside
    # differ a little (seen: 79 pixels, at most 5 steps, in the default view; 167, at most
    # 10, in the view from below), and the floor's edge pixel (12, 15) of the view from
    # below (see the stencil above) is floor on glemu and background on Mesa.
    assert (colour > 1).sum() <= SIZE * SIZE // 50
    assert (colour > 12).sum() <= 1
