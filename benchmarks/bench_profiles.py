"""Speed against accuracy: every precision profile beside Mesa llvmpipe and softpipe, one run.

    python benchmarks/bench_profiles.py                 # full run (about five minutes on 2 cores)
    python benchmarks/bench_profiles.py --quick         # fewer scenes, small sizes, 2 repetitions
    python benchmarks/bench_profiles.py --json out.json --plot docs/profiles_trade.png

For each scene (every GL sample in samples/ at the frame and window size its tests use,
and the stress scenes of trade_scenes.py: tiny triangles, huge crossing triangles, deep
overdraw counted with stencil INCR), for llvmpipe, softpipe and glemu in each profile of
core.profiles.CODES: the best frame time, that time's ratio to each Mesa driver, and the
error against glemu's exact profile and against llvmpipe (stencil pixels differing, depth
max error in units, colour pixels off by more than one step). Then the cost's growth with
resolution (a fill-bound overdraw) and with triangle count, as log-log exponents.

PyOpenGL binds its driver once per process, so each Mesa driver (GALLIUM_DRIVER, through
OSMesa) and glemu run in their own subprocess; the parent prints the table. Each frame is
drawn once untimed (glemu's first frame compiles Numba kernels), then timed best of N,
bracketed by glFinish (a full run takes the better of two rounds, the profiles taking
turns). The machine is small and shared: compare ratios within one run. Without Mesa
(OSMesa or PyOpenGL missing) glemu is measured alone; a driver that crashes on a scene
(softpipe on shadowfun's feedback pass) is marked failed there and measured on the rest.
"""
import argparse
import datetime
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import trade_report as report
import trade_scenes as scenes

MESA = ("llvmpipe", "softpipe")


# ---- what to measure --------------------------------------------------------------------
def plan(quick):
    """Jobs: (id, group, scene, w, h, param, compare). compare: keep the buffers for the
    error figures; the scaling points are timed only."""
    samples = ["stencil", "dinoshade", "shadowvol", "complexity"] if quick else list(scenes.SAMPLE_FRAMES)
    w, h = (320, 240) if quick else (640, 480)
    stress = [("tiny_tris", 5000 if quick else 20000), ("huge_tris", 8), ("overdraw", 20 if quick else 50)]
    sizes = [(160, 120), (320, 240), (640, 480)] + ([] if quick else [(1280, 960)])
    counts = [1000, 4000, 16000] if quick else [1000, 2000, 4000, 8000, 16000, 32000]
    jobs = [dict(id=s, group="sample", scene=s, w=0, h=0, param=0, compare=True) for s in samples]
    jobs += [dict(id=f"{s}_{p}", group="stress", scene=s, w=w, h=h, param=p, compare=True) for s, p in stress]
    jobs += [dict(id=f"res_{a}x{b}", group="res", scene="overdraw", w=a, h=b, param=10, compare=False)
             for a, b in sizes]
    jobs += [dict(id=f"tris_{n}", group="tris", scene="tiny_tris", w=w, h=h, param=n, compare=False)
             for n in counts]
    return {"reps": 2 if quick else 5, "rounds": 1 if quick else 2, "jobs": jobs}


# ---- the worker (one per implementation, in its own process) ------------------------------
def best_of(frame, finish, reps):
    """Best wall time of reps frames after one untimed frame, each bracketed by glFinish."""
    frame()
    finish()
    best = float("inf")
    for _ in range(reps):
        finish()
        t0 = time.perf_counter()
        frame()
        finish()
        best = min(best, time.perf_counter() - t0)
    return best


def measure_job(kind, runner, job, profile, reps, outdir):
    """One job on one implementation (profile None for Mesa): its best frame time, its
    size and, when the job compares, the path of its buffers; or why it failed."""
    impl = kind if profile is None else f"glemu {profile}"
    if profile is not None:
        import glemu
        glemu.set_profile(profile)   # no context is current here: it applies to the next
    got = {}

    def measure(frame, finish):
        if profile is not None:
            got["profile"] = glemu.get_profile()
        got["seconds"] = best_of(frame, finish, reps)
    scene, w, h, accum = scenes.build(job["scene"], kind != "glemu", job["w"], job["h"], job["param"], measure)
    try:
        buf = runner(scene, w, h, accum_bits=accum)
    except Exception as e:   # one failing scene must not lose the others' figures
        print(f"[{impl} {job['id']} failed: {type(e).__name__}: {e}]", file=sys.stderr)
        return {"failed": f"{type(e).__name__}: {e}"}
    if profile is not None and got.get("profile") != profile:
        raise RuntimeError(f"asked for profile {profile}, the context has {got.get('profile')}")
    got["size"] = f"{w}x{h}"
    if job["compare"]:
        got["buffers"] = os.path.join(outdir, f"{impl.replace(' ', '-')}-{job['id']}.npz")
        np.savez_compressed(got["buffers"], color=buf.color, depth=buf.depth, stencil=buf.stencil)
    print(f"  {impl:12} {job['id']:16} {got['seconds'] * 1e3:9.2f} ms", file=sys.stderr, flush=True)
    return got


def worker(kind, plan_path, outdir):
    """Measures the plan's jobs; stdout carries one line per event (INFO, START, JOB or
    MISSING) as it happens, so that a driver that crashes loses only the job it died in."""
    from oracle import mesa_available, run_glemu, run_mesa
    work = json.load(open(plan_path))
    info = {}
    if kind == "glemu":
        import numba
        from core import profiles
        runner, names = run_glemu, list(profiles.CODES)
        info["numba_threads"] = numba.get_num_threads()
        info["profiles"] = dict(profiles.DESCRIPTIONS)
    else:
        if not mesa_available():
            print("MISSING OSMesa or PyOpenGL", flush=True)
            return
        runner, names = run_mesa, [None]
        run_mesa(lambda gl: info.update(renderer=gl.glGetString(gl.GL_RENDERER).decode()), 8, 8)
    print("INFO " + json.dumps(info), flush=True)
    best = {}
    # Rounds alternate the profiles (exact, fast, exact, fast) so that the shared machine's
    # drifting load hits each alike; a job's figure is its best round.
    for job, _, name in ((j, r, n) for j in work["jobs"] for r in range(work["rounds"]) for n in names):
        key = (kind if name is None else f"glemu {name}", job["id"])
        print("START " + json.dumps(key), flush=True)
        got = measure_job(kind, runner, job, name, work["reps"], outdir)
        if key not in best or got.get("seconds", float("inf")) < best[key].get("seconds", float("inf")):
            best[key] = got
        print("JOB " + json.dumps([*key, best[key]]), flush=True)


def spawn(kind, work, tmp):
    """(info, results) of one implementation's worker; when the worker dies (softpipe
    crashes on some feedback scenes), the job it died in is marked failed and a new
    worker goes on with the jobs after it."""
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    if kind in MESA:
        env["GALLIUM_DRIVER"] = kind
    info, results, jobs = None, {}, list(work["jobs"])
    while jobs:
        plan_path = os.path.join(tmp, f"plan-{kind}.json")
        json.dump(dict(work, jobs=jobs), open(plan_path, "w"))
        cmd = [sys.executable, os.path.abspath(__file__), "--worker", kind, plan_path, tmp]
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True, timeout=7200)
        started = None
        for line in p.stdout.splitlines():
            tag, _, rest = line.partition(" ")
            if tag == "MISSING":
                print(f"{kind}: {rest} missing; not measured", file=sys.stderr)
                return None, {}
            if tag == "INFO":
                info = json.loads(rest)
            elif tag == "START":
                started = json.loads(rest)
            elif tag == "JOB":
                impl, job_id, got = json.loads(rest)
                results.setdefault(impl, {})[job_id] = got
                started = None
        if p.returncode == 0 or started is None:
            if p.returncode:
                print(f"[{kind} worker failed, exit {p.returncode}]\n{p.stdout[-2000:]}", file=sys.stderr)
            break
        impl, job_id = started
        print(f"[{impl} died in {job_id} (exit {p.returncode}); going on without it]", file=sys.stderr)
        results.setdefault(impl, {})[job_id] = {"failed": f"the process died (exit {p.returncode})"}
        jobs = jobs[[j["id"] for j in jobs].index(job_id) + 1:]
    return info, results


# ---- the parent: collect, compare, print --------------------------------------------------
def load(entry):
    if not entry or "buffers" not in entry:
        return None
    with np.load(entry["buffers"]) as z:
        return {k: z[k] for k in ("color", "depth", "stencil")}


def scene_rows(work, results, impls):
    rows = []
    for job in (j for j in work["jobs"] if j["compare"]):
        got = {i: results.get(i, {}).get(job["id"]) for i in impls}
        bufs = {i: load(got[i]) for i in impls}
        secs = {i: (got[i] or {}).get("seconds") for i in impls}
        for i in impls:
            ratio = lambda ref: secs[ref] / secs[i] if secs.get(ref) and secs[i] else None  # noqa: E731
            rows.append({"scene": job["id"], "group": job["group"], "impl": i, "failed": (got[i] or {}).get("failed"),
                         "size": (got[i] or {}).get("size", "-"), "seconds": secs[i],
                         "x_llvmpipe": ratio("llvmpipe"), "x_softpipe": ratio("softpipe"),
                         "vs_exact": None if i == "glemu exact" else report.errors(bufs[i], bufs.get("glemu exact")),
                         "vs_llvmpipe": None if i == "llvmpipe" else report.errors(bufs[i], bufs.get("llvmpipe"))})
    return rows


def scaling(work, results, impls, group, key):
    jobs = [j for j in work["jobs"] if j["group"] == group]
    points = [key(j) for j in jobs]
    times = {i: {key(j): (results.get(i, {}).get(j["id"]) or {}).get("seconds") for j in jobs} for i in impls}
    return points, times


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer scenes, small sizes, 2 repetitions")
    ap.add_argument("--json", metavar="PATH", help="write every figure to PATH")
    ap.add_argument("--plot", metavar="PATH", help="write speed against error to PATH (needs matplotlib)")
    ap.add_argument("--worker", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        worker(*args.worker)
        return

    work = plan(args.quick)
    model, simd = report.cpu()
    machine = {"cpu": model, "simd": simd, "date": datetime.date.today().isoformat()}
    results = {}
    with tempfile.TemporaryDirectory(prefix="bench-profiles-") as tmp:
        for kind in MESA + ("glemu",):
            print(f"measuring {kind} ...", file=sys.stderr, flush=True)
            info, got = spawn(kind, work, tmp)
            results.update(got)
            if info:
                machine.update({k: v for k, v in info.items() if k != "renderer"})
                if "renderer" in info:
                    machine[kind] = info["renderer"]
        impls = [i for i in MESA if i in results] + [i for i in results if i not in MESA]
        rows = scene_rows(work, results, impls)
    res = scaling(work, results, impls, "res", lambda j: j["w"] * j["h"])
    tris = scaling(work, results, impls, "tris", lambda j: j["param"])

    print()
    print(report.header(machine, args.quick))
    print(report.scene_table(rows))
    print()
    print(report.summary_table(rows, impls))
    print()
    print(report.scaling_table("cost against resolution (overdraw, 10 layers): frame time, exponent of"
                               " time ~ pixels^k", "pixels", *res, impls))
    print()
    size = next((f"{j['w']}x{j['h']}" for j in work["jobs"] if j["group"] == "tris"), "-")
    print(report.scaling_table(f"cost against triangle count (2 px triangles at {size}): frame time,"
                               " exponent of time ~ triangles^k", "triangles", *tris, impls))
    if args.json:
        fits = {g: {i: report.slope(pts, [t[i].get(p) for p in pts]) for i in impls}
                for g, (pts, t) in (("resolution", res), ("triangles", tris))}
        with open(args.json, "w") as f:
            json.dump({"machine": machine, "quick": args.quick, "plan": work, "rows": rows,
                       "scaling": {"resolution": res, "triangles": tris}, "exponents": fits}, f, indent=1)
    if args.plot and not report.plot(args.plot, rows, impls, machine):
        print('matplotlib is missing: pip install ".[plot]" to get the plot', file=sys.stderr)


if __name__ == "__main__":
    main()
