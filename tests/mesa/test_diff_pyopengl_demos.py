"""Programs written for PyOpenGL (tests/mesa/pyopengl_style/, in the style of PyOpenGL-Demo's
GLUT/tom/cone.py, GLUT/gears.py and the NeHe lessons) against Mesa, with only their import
lines changed: each runs once with PyOpenGL on Mesa and once with `from glemu import *`, its
own init / reshape / keyboard / display called in the order GLUT calls them. They use the
argument forms that broke glemu when PyOpenGL-Demo was run on it: ctypes values for
pointer arguments, as_8_bit keys, numpy bytes images, glGetIntegerv's answer as a number.
Each is also run as a program through the headless GLUT."""
import pathlib
import runpy

import pytest

import glemu

from diffutil import compare

PROGRAMS = pathlib.Path(__file__).with_name("pyopengl_style")
GL_IMPORTS = ("from OpenGL.GL import *\n", "from OpenGL.GLU import *\n")
GLUT_IMPORT = "from OpenGL.GLUT import *\n"
W, H = 64, 48


def ported(name):
    """The program's source with `from glemu import *` for its three PyOpenGL imports."""
    source = (PROGRAMS / name).read_text()
    for line in GL_IMPORTS + (GLUT_IMPORT,):
        assert line in source, f"{name} lacks {line!r}"
    source = source.replace(GL_IMPORTS[0], "from glemu import *\n")
    return source.replace(GL_IMPORTS[1], "").replace(GLUT_IMPORT, "")


def program(name, on_mesa):
    """The program's functions, on Mesa (PyOpenGL's GL and GLU; PyOpenGL's GLUT cannot open
    a window on OSMesa) or on glemu; GLUT's buffer swap is a glFinish, a redisplay request a
    no-op: the test calls display itself."""
    path = PROGRAMS / name
    source = path.read_text().replace(GLUT_IMPORT, "") if on_mesa else ported(name)
    ns = {"__name__": path.stem + "_under_test"}
    exec(compile(source, str(path), "exec"), ns)
    ns.update(glutSwapBuffers=ns["glFinish"], glutPostRedisplay=lambda: None)
    return ns


def scene_of(name, keys=()):
    def scene(gl):
        ns = program(name, on_mesa=gl is not glemu)     # run_glemu hands the scene glemu
        ns["init"]()
        ns["reshape"](W, H)
        for k in keys:
            ns["keyboard"](k, 0, 0)
        ns["display"]()
    return scene


CASES = {
    # ctypes arrays and a ctypes scalar for float* arguments; lit, smooth-shaded quadric.
    "cone": ("cone.py", (), 20),
    # tuple / list vectors inside display lists; keys compared with as_8_bit("z") turn the
    # scene by 3 x 5 - 5 = 10 degrees.
    "gears": ("gears.py", (b"z", b"z", b"Z", b"z"), 3),
    # numpy bytes image, glGetIntegerv's number formatted with %d, glGenTextures(1)'s name.
    "checker": ("checker.py", (), 3),
}


@pytest.mark.parametrize("case", CASES)
def test_frame_matches_mesa(case):
    name, keys, color_levels = CASES[case]
    # Depth within 3 units, not 1 with the exact-depth judge: that judge replays the scene
    # through its own recording namespace, and these programs bring their own GL names
    # (their import lines) instead of drawing through the one they are handed. 2-3 units is
    # llvmpipe's float32 error in a plain perspective scene (exactdepth.py).
    compare(scene_of(name, keys), width=W, height=H, stencil=False, stencil_levels=0,
            color_levels=color_levels, depth_levels=3, depth_tol=3)


def test_gears_keys_turn_the_scene():
    """The keyboard callback's comparisons with as_8_bit keys hold on glemu: the keys change
    the frame (the match with Mesa above then covers what they change it to)."""
    from oracle import run_glemu
    still = run_glemu(scene_of("gears.py"), W, H)
    turned = run_glemu(scene_of("gears.py", (b"z", b"z", b"Z", b"z")), W, H)
    assert (still.color != turned.color).any()


@pytest.mark.parametrize("case", CASES)
def test_runs_as_a_program_through_headless_glut(case, monkeypatch, tmp_path):
    from glemu import glut
    name, keys, _ = CASES[case]
    script = tmp_path / name
    script.write_text(ported(name))
    monkeypatch.setattr("sys.argv", [str(script)])
    glut.reset()
    try:
        glut.configure_headless(quiet=True, output=None, keys=list(keys))
        runpy.run_path(str(script), run_name="__main__")
        run = glut.last_run()
        # The first frame, then one per key (each asks for a redisplay): the default count.
        assert run.reason == "frames" and len(run.frames) == 1 + len(keys)
        (image,) = run.images.values()
        assert len({tuple(p) for p in image.reshape(-1, image.shape[-1])}) >= 3
    finally:
        glut.reset()
