"""Helpers for the sample tests: a sample's own source executed with GLUT's window calls
stubbed, once through glemu and once through PyOpenGL on Mesa (sample_scene, run_frame),
or run as a program through the headless GLUT (run_headless)."""
import pathlib
import runpy
import types

import numpy as np
import pytest
from PIL import Image

import glemu
from glemu import glut
from oracle import mesa_available, run_glemu, run_mesa

SAMPLES = pathlib.Path(__file__).resolve().parents[2] / "samples"
SIZE = 128

requires_mesa = pytest.mark.skipif(not mesa_available(),
                                   reason="Mesa OSMesa (libosmesa6) and PyOpenGL are needed")

_SHAPES = pathlib.Path(glut.__file__).with_name("shapes.py")
_KEEP = ("glutInit", "glutGet", "glutSwapBuffers", "glutLayerGet")


def _pyopengl_shapes():
    """GLUT 3.7's shapes as glemu.glut.shapes builds them, drawn through PyOpenGL (GLUT cannot
    open a window on OSMesa; freeglut's own shapes are not GLUT 3.7's): libGLU's quadrics,
    and glemu's quadric emission helper sending its calls to PyOpenGL, so both sides draw
    the same vertex stream and a comparison is about rasterization."""
    from OpenGL import GL, GLU
    from glemu import quadrics
    emit = types.FunctionType(quadrics._emit.__code__, dict(quadrics._emit.__globals__, _gl=GL),
                              "_emit", quadrics._emit.__defaults__)
    q = types.SimpleNamespace(**{k: getattr(GLU, k) for k in dir(GLU) if k.startswith(("glu", "GLU"))})
    q._emit = emit
    source = _SHAPES.read_text().replace(
        "from .. import enums as E\nfrom .. import gl as _gl\nfrom .. import quadrics as _q\n",
        "E = _gl = _GL\n_q = _Q\n")
    assert "_Q" in source
    ns = {"__name__": "shapes_on_mesa", "_GL": GL, "_Q": q}
    exec(compile(source, str(_SHAPES), "exec"), ns)
    return {k: v for k, v in ns.items() if k.startswith(("glutSolid", "glutWire"))}


def sample_scene(sample, run, on_mesa, elapsed_ms=0, window=(SIZE, SIZE)):
    """A scene for oracle.run_mesa / run_glemu: the sample's source executed (on Mesa with
    PyOpenGL's GL and GLU instead of `from glemu import *`), every GLUT window, callback and
    menu call stubbed (there is no window), glutGet answering the window size, 8 stencil
    bits and GLUT_ELAPSED_TIME = elapsed_ms; then run(ns) calls the sample's functions."""
    def scene(_names):
        source = pathlib.Path(sample).read_text()
        if on_mesa:
            source = source.replace("from glemu import *",
                                    "from OpenGL.GL import *\nfrom OpenGL.GLU import *")
        ns = {"__name__": pathlib.Path(sample).stem + "_scene"}
        ns.update({k: getattr(glut, k) for k in dir(glut) if k.startswith("GLUT_")})
        exec(compile(source, str(sample), "exec"), ns)
        ns.update({k: (lambda *a: None) for k in dir(glut)
                   if k.startswith("glut") and k not in _KEEP
                   and not k.startswith(("glutSolid", "glutWire"))})
        answers = {glut.GLUT_ELAPSED_TIME: elapsed_ms, glut.GLUT_WINDOW_WIDTH: window[0],
                   glut.GLUT_WINDOW_HEIGHT: window[1]}
        ns.update(glutInit=lambda argv: [a.encode() for a in argv],
                  glutGet=lambda what: answers.get(what, 8),
                  glutLayerGet=lambda what: 0, glutSwapBuffers=ns["glFinish"],
                  glutCreateMenu=lambda func: 1, glutCreateWindow=lambda title: 1)
        if on_mesa:
            ns.update(_pyopengl_shapes())
        run(ns)
    return scene


def run_frame(sample, run, on_mesa, size=SIZE, accum_bits=0, **kwargs):
    """Buffers (rows bottom-up) after run(ns) on Mesa or glemu."""
    scene = sample_scene(sample, run, on_mesa, window=(size, size), **kwargs)
    runner = run_mesa if on_mesa else run_glemu
    return runner(scene, size, size, accum_bits=accum_bits)


def run_headless(monkeypatch, sample, argv=(), keys=(), frames=None, write_png=False):
    """The sample as a program through the headless GLUT; returns the run (frames in
    run.images, window buffers still readable with glReadPixels)."""
    monkeypatch.setattr("sys.argv", [str(sample), *argv])
    settings = {"keys": list(keys)}
    if not write_png:
        settings["output"] = None
    if frames:
        settings["frames"] = frames
    glut.configure_headless(**settings)
    runpy.run_path(str(sample), run_name="__main__")
    return glut.last_run()


def assert_wrote_last_frame(run, picture, name, keys):
    """The program wrote its last frame, picture (bottom row first, RGB or RGBA), where the
    headless GLUT names it: out/<name>.png for one frame, out/<name>_NNN.png for one frame
    per scripted event."""
    path = run.frames[-1].path
    assert path == (f"out/{name}.png" if not keys else f"out/{name}_{len(keys):03d}.png")
    png = np.asarray(Image.open(path))
    assert (png[::-1] == picture[..., :3]).all()


def read_stencil(w, h):
    return np.asarray(glemu.glReadPixels(0, 0, w, h, glemu.GL_STENCIL_INDEX,
                                         glemu.GL_UNSIGNED_BYTE)).astype(np.int16).reshape(h, w)
