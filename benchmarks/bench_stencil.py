"""Stencil-pipeline benchmark: glemu against Mesa llvmpipe and softpipe (OSMesa), one run.

    python benchmarks/bench_stencil.py            # full run (a few minutes)
    python benchmarks/bench_stencil.py --quick    # fewer passes and repetitions

Measured at 640x480 with RGBA8 colour and D24S8 depth/stencil:
  (a) stencil-only full-screen passes: colour writes off (glColorMask), depth test on
      (GL_LEQUAL, so every pass passes), glStencilOp(KEEP, KEEP, INCR); Mpixel/s.
  (b) depth+stencil vs depth-only full-screen passes (colour writes off), the seed's claim
      that stencil is free when one already depth-tests: time(depth+stencil) / time(depth).
  (e) colour passes: full-screen Gouraud-shaded quads, depth test on (GL_LEQUAL), colour
      written, no blending; Mpixel/s (what every lit sample's fill costs).
  (c) 10k small triangles (~10 pixels each) in one glBegin(GL_TRIANGLES), and the same
      triangles as 1000 glBegin/glEnd blocks of 10 (classic programs draw like that);
      triangles/s, including each API's per-call cost (PyOpenGL for Mesa).
  (d) glemu start-up in a fresh process: import + context + first draw + glFinish, cold
      (empty NUMBA_CACHE_DIR) and warm (the same directory, populated).

glemu is measured once per precision profile (core/profiles.py), each in its own process.
PyOpenGL binds its driver once per process, so every implementation is measured in its
own subprocess (GALLIUM_DRIVER=llvmpipe / softpipe); the parent prints one table. Each
figure is the best of several repetitions after an untimed warm-up, timed between
glFinish calls: the machine is small and noisy, so compare ratios within one run.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import types

from trade_report import cpu

W, H = 640, 480
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


# ---- contexts -------------------------------------------------------------------------
def mesa_context():
    """An OSMesa RGBA context with D24S8, current; returns (namespace of GL/GLU names, keep-alive)."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    from OpenGL import GL, GLU, arrays, osmesa
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H)
    ns = types.SimpleNamespace()
    for mod in (GL, GLU):
        for k in dir(mod):
            if k.startswith(("gl", "GL", "glu", "GLU")):
                setattr(ns, k, getattr(mod, k))
    renderer = GL.glGetString(GL.GL_RENDERER)
    ns.renderer = renderer.decode() if isinstance(renderer, bytes) else str(renderer)
    return ns, (ctx, buf)


def glemu_context(profile):
    sys.path.insert(0, ROOT)
    import glemu
    from glemu import context
    c = context.create_context(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    context.make_current(c)
    glemu.set_profile(profile)
    glemu.renderer = f"glemu {profile}"
    return glemu, c


# ---- scenes ---------------------------------------------------------------------------
def setup_window(gl):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def fullscreen_quad(gl):
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(0, 0, 0.25)
    gl.glVertex3f(W, 0, 0.25)
    gl.glVertex3f(W, H, 0.25)
    gl.glVertex3f(0, H, 0.25)
    gl.glEnd()


def timed(gl, fn, reps):
    """Best wall time of `reps` runs of fn(), each bracketed by glFinish; one warm-up first."""
    fn()
    gl.glFinish()
    best = float("inf")
    for _ in range(reps):
        gl.glFinish()
        t0 = time.perf_counter()
        fn()
        gl.glFinish()
        best = min(best, time.perf_counter() - t0)
    return best


def fullscreen_passes(gl, passes, reps):
    """Seconds per full-screen pass (stencil INCR + depth, depth only), colour writes off,
    depth test on (LEQUAL). The two variants alternate within each repetition so that
    the machine's drifting load hits both alike."""
    setup_window(gl)
    gl.glColorMask(False, False, False, False)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)

    def run():
        for _ in range(passes):
            fullscreen_quad(gl)

    best = {True: float("inf"), False: float("inf")}
    for _ in range(reps):
        for stencil in (True, False):
            if stencil:
                gl.glEnable(gl.GL_STENCIL_TEST)
            else:
                gl.glDisable(gl.GL_STENCIL_TEST)
            best[stencil] = min(best[stencil], timed(gl, run, 1) / passes)
    gl.glColorMask(True, True, True, True)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glDisable(gl.GL_DEPTH_TEST)
    return best[True], best[False]


def colour_passes(gl, passes, reps):
    """Seconds per full-screen Gouraud-shaded pass, depth test on (LEQUAL), colour written."""
    setup_window(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glShadeModel(gl.GL_SMOOTH)

    def run():
        for _ in range(passes):
            gl.glBegin(gl.GL_QUADS)
            for (x, y), rgb in zip(((0, 0), (W, 0), (W, H), (0, H)), ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1))):
                gl.glColor3f(*rgb)
                gl.glVertex3f(x, y, 0.25)
            gl.glEnd()

    t = min(timed(gl, run, 1) for _ in range(reps)) / passes
    gl.glDisable(gl.GL_DEPTH_TEST)
    return t


def small_triangles(n, seed=1):
    """n triangles of about 10 pixels each, spread over the window (x, y, z per vertex)."""
    import random
    rnd = random.Random(seed)
    tris = []
    for _ in range(n):
        cx, cy = rnd.uniform(4, W - 4), rnd.uniform(4, H - 4)
        z = rnd.uniform(-0.9, 0.9)
        # right triangle with legs ~4.5 px: area ~10 px
        dx, dy = rnd.choice([(4.5, 4.5), (-4.5, 4.5), (4.5, -4.5), (-4.5, -4.5)])
        tris.append(((cx, cy, z), (cx + dx, cy, z), (cx, cy + dy, z)))
    return tris


def triangles_per_second(gl, tris, reps, block):
    setup_window(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glColor3f(0.8, 0.4, 0.2)
    glBegin, glEnd, glVertex3f, mode = gl.glBegin, gl.glEnd, gl.glVertex3f, gl.GL_TRIANGLES

    def run():
        for i in range(0, len(tris), block):
            glBegin(mode)
            for a, b, c in tris[i:i + block]:
                glVertex3f(*a)
                glVertex3f(*b)
                glVertex3f(*c)
            glEnd()

    t = timed(gl, run, reps)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glDisable(gl.GL_DEPTH_TEST)
    return len(tris) / t


def run_suite(gl, quick):
    passes = 5 if quick else 20
    reps = 2 if quick else 5
    ntris = 2000 if quick else 10000
    out = {"renderer": gl.renderer}
    t_st, t_z = fullscreen_passes(gl, passes, reps)
    out["stencil_mpix"] = W * H / t_st / 1e6
    out["depth_only_mpix"] = W * H / t_z / 1e6
    out["depth_stencil_over_depth"] = t_st / t_z
    out["colour_mpix"] = W * H / colour_passes(gl, passes, reps) / 1e6
    tris = small_triangles(ntris)
    out["tris_one_block"] = triangles_per_second(gl, tris, reps, block=len(tris))
    out["tris_blocks_of_10"] = triangles_per_second(gl, tris, reps, block=10)
    out["ntris"] = ntris
    return out


# ---- workers (run in subprocesses) ----------------------------------------------------
def worker(kind, quick):
    if kind.startswith("glemu:"):
        gl, keep = glemu_context(kind.split(":", 1)[1])
    else:
        gl, keep = mesa_context()
    res = run_suite(gl, quick)
    print("RESULT " + json.dumps(res))


STARTUP_SNIPPET = r"""
import os, sys, time
t0 = time.perf_counter()
sys.path.insert(0, {root!r})
import glemu
from glemu import context
t_import = time.perf_counter() - t0
c = context.create_context(64, 48, alpha_bits=8, depth_bits=24, stencil_bits=8)
context.make_current(c)
glemu.glEnable(glemu.GL_STENCIL_TEST)
glemu.glStencilOp(glemu.GL_KEEP, glemu.GL_KEEP, glemu.GL_INCR)
glemu.glEnable(glemu.GL_DEPTH_TEST)
glemu.glBegin(glemu.GL_TRIANGLES)
glemu.glColor3f(1, 0, 0)
glemu.glVertex3f(-1, -1, 0); glemu.glVertex3f(1, -1, 0); glemu.glVertex3f(0, 1, 0)
glemu.glEnd()
glemu.glFinish()
print("STARTUP", t_import, time.perf_counter() - t0)
"""


def startup_once(cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", STARTUP_SNIPPET.format(root=ROOT)], env=env,
                       capture_output=True, text=True, timeout=1800)
    wall = time.perf_counter() - t0
    for line in p.stdout.splitlines():
        if line.startswith("STARTUP"):
            _, t_import, t_total = line.split()
            return {"wall": wall, "import": float(t_import), "in_process": float(t_total)}
    raise RuntimeError(f"start-up probe failed:\n{p.stdout}\n{p.stderr}")


def startup(quick):
    """Cold: a fresh NUMBA_CACHE_DIR each time. Warm: the last cold run's directory, reused."""
    colds, warms = [], []
    for _ in range(1 if quick else 2):
        d = tempfile.mkdtemp(prefix="glemu-numba-cache-")
        try:
            colds.append(startup_once(d))
            for _ in range(2 if quick else 4):
                warms.append(startup_once(d))
        finally:
            shutil.rmtree(d, ignore_errors=True)
    best = lambda runs: min(runs, key=lambda r: r["wall"])  # noqa: E731
    return {"cold": best(colds), "warm": best(warms)}


def spawn(kind, quick):
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    if kind in ("llvmpipe", "softpipe"):
        env["GALLIUM_DRIVER"] = kind
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", kind] + (["--quick"] if quick else [])
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=3600)
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    print(f"[{kind} worker failed]\n{p.stdout[-2000:]}\n{p.stderr[-4000:]}", file=sys.stderr)
    return None


# ---- report ---------------------------------------------------------------------------
def fmt(v, unit=""):
    if v is None:
        return "-"
    if v >= 100:
        return f"{v:,.0f}{unit}"
    if v >= 10:
        return f"{v:.1f}{unit}"
    return f"{v:.3g}{unit}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer passes, triangles and repetitions")
    ap.add_argument("--no-glemu", action="store_true", help="measure Mesa only")
    ap.add_argument("--no-startup", action="store_true", help="skip the start-up measurement (d)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(args.worker, args.quick)
        return

    sys.path.insert(0, ROOT)
    from core.profiles import CODES
    glemus = [] if args.no_glemu else [f"glemu:{p}" for p in CODES]
    kinds = ["llvmpipe", "softpipe"] + glemus
    res = {}
    for k in kinds:
        print(f"measuring {k} ...", file=sys.stderr, flush=True)
        res[k] = spawn(k, args.quick)
    su = None
    if not args.no_glemu and not args.no_startup:
        print("measuring glemu start-up ...", file=sys.stderr, flush=True)
        try:
            su = startup(args.quick)
        except Exception as e:  # report, do not hide the other figures
            print(f"[start-up failed: {e}]", file=sys.stderr)

    lp, sp = res.get("llvmpipe"), res.get("softpipe")

    def val(r, key):
        return None if r is None else r.get(key)

    def ratio(a, b):
        return None if a is None or b is None else a / b

    model, simd = cpu()
    print(f"\nstencil benchmark, {W}x{H} RGBA8 + D24S8, {model} ({simd}), {os.cpu_count()} CPUs"
          f"{', quick' if args.quick else ''}; LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', 'default')}")
    for name, r in (("llvmpipe", lp), ("softpipe", sp)):
        if r:
            print(f"  {name}: {r['renderer']}")
    rows = [
        ("(a) stencil INCR passes, colour off", "stencil_mpix", " Mpix/s"),
        ("(b) depth-only passes, colour off", "depth_only_mpix", " Mpix/s"),
        ("(b) time depth+stencil / depth-only", "depth_stencil_over_depth", ""),
        ("(e) colour passes, depth test on", "colour_mpix", " Mpix/s"),
        ("(c) small tris, one glBegin", "tris_one_block", " tri/s"),
        ("(c) small tris, glBegin per 10", "tris_blocks_of_10", " tri/s"),
    ]
    names = [k.replace(":", " ") for k in glemus] + ["llvmpipe", "softpipe"]
    hdr = f"{'':38}" + "".join(f"{n:>16}" for n in names)
    hdr += "".join(f"{k.split(':')[1] + '/llvmp':>12}{k.split(':')[1] + '/softp':>12}" for k in glemus)
    print(hdr)
    print("-" * len(hdr))
    for label, key, unit in rows:
        own = key == "depth_stencil_over_depth"   # already a ratio within each implementation
        vals = [val(res.get(k), key) for k in glemus] + [val(lp, key), val(sp, key)]
        line = f"{label:38}" + "".join(f"{fmt(v, unit):>16}" for v in vals)
        for k in glemus:
            a = val(res.get(k), key)
            for ref in (lp, sp):
                line += f"{fmt(None if own else ratio(a, val(ref, key))):>12}"
        print(line)
    ntris = val(lp, "ntris") or next((val(res.get(k), "ntris") for k in glemus if res.get(k)), None)
    print(f"(ratios of rates: above 1 means glemu is faster; (b) ratio near 1 means stencil is free;"
          f" (c) used {ntris} triangles of ~10 px; numba threads: the default, {os.cpu_count()})")
    if su:
        print("(d) glemu start-up (fresh process: import + context + first draw)")
        for k in ("cold", "warm"):
            s = su[k]
            print(f"    {k:5}: {s['wall']:.2f} s wall, of which import {s['import']:.2f} s, "
                  f"import..first glFinish {s['in_process']:.2f} s")


if __name__ == "__main__":
    main()
