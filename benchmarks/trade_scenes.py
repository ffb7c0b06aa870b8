"""The scenes of bench_profiles.py, each drawable on Mesa (PyOpenGL) and on glemu.

A scene is built by `build(name, on_mesa, w, h, param, measure)` into a function of one
argument for tests/oracle.py's run_mesa / run_glemu, which create the context and read
the buffers back afterwards. Inside it the scene sets itself up (untimed), then hands its
frame to `measure(frame, finish)`, which times it; the buffers read afterwards are the
last frame's. Every frame starts with its own glClear, so repeating it gives the same
buffers (the comparison does not depend on how often a frame was timed).

- Samples: each GL sample's own source, run by tests/samples/samplehelp.py (PyOpenGL's GL
  and GLU on Mesa, glemu's names here), with the frame and window size its tests use.
- Stress scenes, drawn with vertex arrays (glDrawArrays) so that the figure is about the
  pipeline rather than Python's call cost (the samples already pay that), all under one
  gluPerspective so that depth varies non-linearly and depth rounding shows:
  tiny_tris (param triangles of about 2 px), huge_tris (param triangles that each cover
  the window, crossing one another) and overdraw (param window-sized layers drawn back
  to front, each passing the depth test, counted in the stencil with INCR).
"""
import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "tests", ROOT / "tests" / "samples"):   # samplehelp imports oracle
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

SAMPLES = ROOT / "samples"


# ---- samples: the frame each sample's tests draw ----------------------------------------
def _shadowfun_setup(ns, size, on_mesa):
    if on_mesa:   # PyOpenGL's feedback calls, adapted as the sample's test adapts them
        from test_shadowfun import mesa_feedback
        ns.update(mesa_feedback())
    ns["main"](["shadowfun.py"])


def _main(name, reshape=None, **settings):
    """setup(ns, size, on_mesa): main(), then reshape(size, size) if the test calls it,
    then the test's settings assigned to the sample's globals."""
    def setup(ns, size, on_mesa):
        ns["main"]([name])
        if reshape:
            ns[reshape](size, size)
        ns.update(settings)
    return setup


# name: (window size, accumulation bits, GLUT_ELAPSED_TIME ms, setup, frame function)
SAMPLE_FRAMES = {
    "stencil": (128, 0, 0, _main("stencil", "Reshape"), "Draw"),
    "dinoshade": (150, 0, 0, _main("dinoshade.py"), "redraw"),
    "halomagic": (150, 0, 0, _main("halomagic.py"), "redraw"),
    "multimirror": (128, 0, 1000, _main("multimirror", "reshape", draw_passes=8, headsUp=0), "draw"),
    "shadowfun": (150, 0, 0, _shadowfun_setup, "display"),
    "shadowvol": (256, 0, 0, _main("shadowvol.py", rendermode=3), "redraw"),
    "softshadow": (96, 16, 0, _main("softshadow", rendermode=1), "redraw"),
    "dissolve": (96, 0, 0, _main("dissolve", "reshape", angle=30.0), "redraw"),
    "decal": (96, 0, 0, _main("decal", angle=122), "redraw"),
    "csg": (64, 0, 0, _main("csg"), "redraw"),
    "complexity": (96, 0, 0, _main("complexity", "resize"), "redraw"),
}


def _sample(name, on_mesa, measure):
    import samplehelp
    size, _, elapsed, setup, frame = SAMPLE_FRAMES[name]

    def run(ns):
        setup(ns, size, on_mesa)
        measure(ns[frame], ns["glFinish"])
    return samplehelp.sample_scene(SAMPLES / f"{name}.py", run, on_mesa, elapsed_ms=elapsed,
                                   window=(size, size))


# ---- stress scenes ----------------------------------------------------------------------
FOVY, NEAR, FAR = 60.0, 1.0, 20.0


def _unproject(px, py, dist, w, h):
    """Eye-space points that gluPerspective(FOVY, w/h) puts at window (px, py), dist in
    front of the eye: building in window units keeps triangle sizes in pixels."""
    t = math.tan(math.radians(FOVY) / 2)
    x = (2 * px / w - 1) * dist * t * (w / h)
    y = (2 * py / h - 1) * dist * t
    return np.stack([x, y, -dist], axis=-1)


def tiny_tris(n, w, h, rnd):
    """n triangles with 2 px legs (area 2 px), any orientation, at depths 2..18, each
    vertex at its own depth (sloped planes)."""
    cx, cy = rnd.uniform(2, w - 2, n), rnd.uniform(2, h - 2, n)
    a = rnd.uniform(0, 2 * np.pi, n)
    px = np.stack([cx, cx + 2 * np.cos(a), cx - 2 * np.sin(a)], axis=1)
    py = np.stack([cy, cy + 2 * np.sin(a), cy + 2 * np.cos(a)], axis=1)
    dist = rnd.uniform(2, 18, n)[:, None] * rnd.uniform(0.97, 1.03, (n, 3))
    return _unproject(px, py, dist, w, h)


# One triangle whose window footprint covers the whole window (and more).
_BIG = (np.array([-0.1, 2.3, -0.1]), np.array([-0.1, -0.1, 2.3]))   # in units of (w, h)


def huge_tris(n, w, h, rnd):
    """n triangles each covering the window, each corner at its own depth (3..15), so the
    planes cross one another along lines that depth rounding decides."""
    px, py = _BIG[0] * w, _BIG[1] * h
    dist = rnd.uniform(3, 15, (n, 3))
    return _unproject(np.broadcast_to(px, (n, 3)), np.broadcast_to(py, (n, 3)), dist, w, h)


def overdraw(layers, w, h, rnd):
    """`layers` window-covering triangles drawn back to front (each passes GL_LESS), tilted
    by up to 0.6 of the spacing so that neighbours cross here and there."""
    step = 12.0 / layers
    base = 15.0 - step * np.arange(layers)
    dist = base[:, None] + rnd.uniform(-0.6, 0.6, (layers, 3)) * step
    px, py = _BIG[0] * w, _BIG[1] * h
    return _unproject(np.broadcast_to(px, (layers, 3)), np.broadcast_to(py, (layers, 3)), dist, w, h)


STRESS = {"tiny_tris": tiny_tris, "huge_tris": huge_tris, "overdraw": overdraw}


def _stress(name, w, h, param, measure):
    def scene(gl):
        rnd = np.random.default_rng(8)        # the same triangles for every implementation
        verts = STRESS[name](param, w, h, rnd).astype(np.float32).reshape(-1, 3)
        colours = np.repeat(rnd.uniform(0.1, 1.0, (len(verts) // 3, 3)), 3, axis=0)
        colours = (colours * rnd.uniform(0.8, 1.0, (len(verts), 1))).astype(np.float32)
        gl.glViewport(0, 0, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(FOVY, w / h, NEAR, FAR)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, verts)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
        clear = gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT

        def frame():
            gl.glClear(clear)
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(verts))
        measure(frame, gl.glFinish)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    return scene


# ---- one entry point --------------------------------------------------------------------
def build(name, on_mesa, w, h, param, measure):
    """(scene function, width, height, accumulation bits) for oracle.run_mesa / run_glemu."""
    if name in SAMPLE_FRAMES:
        size, accum = SAMPLE_FRAMES[name][:2]
        return _sample(name, on_mesa, measure), size, size, accum
    return _stress(name, w, h, param, measure), w, h, 0
