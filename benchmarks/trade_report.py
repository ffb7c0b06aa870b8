"""What bench_profiles.py prints and plots: errors between buffers, the table, the
scaling exponents and the speed-against-error plot. No measuring happens here."""
import math
import os
import platform
import textwrap

import numpy as np


# ---- errors -----------------------------------------------------------------------------
def errors(a, b):
    """The error figures between two sets of buffers (dicts of color, depth, stencil arrays,
    rows bottom-up): stencil pixels differing; the largest depth difference in depth-buffer
    units, and the pixels whose depth differs by more than one unit (a pixel covered on one
    side only differs by up to the clear value, so the count tells a few coverage
    differences from rounding everywhere); pixels whose colour differs by more than one
    step in R, G or B (the step the sample tests allow)."""
    if a is None or b is None or a["depth"].shape != b["depth"].shape:
        return None
    colour = np.abs(a["color"][..., :3].astype(np.int16) - b["color"][..., :3].astype(np.int16))
    depth = np.abs(a["depth"].astype(np.int64) - b["depth"].astype(np.int64))
    return {"stencil": int((a["stencil"] != b["stencil"]).sum()), "depth": int(depth.max()),
            "depth_px": int((depth > 1).sum()), "colour": int((colour.max(axis=-1) > 1).sum())}


# ---- fits -------------------------------------------------------------------------------
def slope(xs, ys):
    """Least-squares slope of log(y) against log(x): the exponent of y ~ x^k."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x and y]
    if len(pts) < 2:
        return None
    lx, ly = np.array(pts).T
    return float(np.polyfit(lx, ly, 1)[0])


# ---- machine ----------------------------------------------------------------------------
def cpu():
    """(model name, widest SIMD extension the CPU reports)."""
    model, flags = platform.processor() or platform.machine(), set()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() == "model name":
                    model = value.strip()
                elif key.strip() == "flags":
                    flags = set(value.split())
    except OSError:
        pass
    simd = next((name for flag, name in (("avx512f", "AVX-512"), ("avx2", "AVX2"), ("avx", "AVX"),
                                         ("sse4_2", "SSE4.2"), ("sse2", "SSE2")) if flag in flags), "?")
    return model, simd


def header(machine, quick):
    lines = [f"precision profiles against Mesa, {machine['date']}{', quick' if quick else ''}",
             f"  CPU: {machine['cpu']} ({machine['simd']}), {os.cpu_count()} CPUs; "
             f"numba threads {machine.get('numba_threads', '?')}; "
             f"LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', 'default')}"]
    for kind in ("llvmpipe", "softpipe"):
        lines.append(f"  {kind}: {machine.get(kind) or 'missing (not measured)'}")
    for name, text in machine.get("profiles", {}).items():
        lines.append(textwrap.fill(f"glemu {name}: {text}", 110, initial_indent="  ", subsequent_indent="    "))
    return "\n".join(lines)


# ---- the table --------------------------------------------------------------------------
def _num(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, int):
        return str(v)
    return f"{v:.{digits}g}" if abs(v) < 100 else f"{v:,.0f}"


def _errs(e):
    keys = ("stencil", "depth", "depth_px", "colour")
    return ("-",) * len(keys) if e is None else tuple(str(e[k]) for k in keys)


def scene_table(rows):
    """rows: dicts with scene, size, impl, seconds, x_llvmpipe, x_softpipe, vs_exact,
    vs_llvmpipe (error dicts or None)."""
    errs = f"{'dmax':>8} {'d>1':>6} {'col':>5}"
    head = (f"{'scene':14} {'size':>7} {'impl':11} {'ms':>7} {'x llvmp':>7} {'x softp':>7} |"
            f" {'vs exact: sten':>14} {errs} | {'vs llvmpipe: sten':>17} {errs}")
    out = [head, "-" * len(head)]
    last = None
    for r in rows:
        scene = r["scene"] if r["scene"] != last else ""
        last = r["scene"]
        ms = None if r["seconds"] is None else r["seconds"] * 1e3
        ms = "failed" if r.get("failed") else _num(ms)
        cells = []
        for e, width in ((r["vs_exact"], 14), (r["vs_llvmpipe"], 17)):
            st, dm, dp, co = _errs(e)
            cells.append(f"{st:>{width}} {dm:>8} {dp:>6} {co:>5}")
        out.append(f"{scene:14} {r['size'] if scene else '':>7} {r['impl']:11} {ms:>7} "
                   f"{_num(r['x_llvmpipe']):>7} {_num(r['x_softpipe']):>7} | {cells[0]} | {cells[1]}")
    out.append("ms: best frame time. x llvmp, x softp: that driver's frame time / this one's (above 1:"
               " faster).\nErrors: sten, stencil pixels differing; dmax, largest depth difference"
               " (24-bit units); d>1, pixels whose depth\ndiffers by more than 1 unit; col, pixels"
               " whose colour is off by more than one step. failed: see stderr.")
    return "\n".join(out)


def geomean(values):
    values = [v for v in values if v]
    return math.exp(sum(map(math.log, values)) / len(values)) if values else None


def summary_table(rows, impls):
    """Geometric mean of x llvmpipe and x softpipe over the samples and over the stress scenes."""
    out = [f"{'geometric mean':26}" + "".join(f"{i:>14}" for i in impls)]
    for group in ("sample", "stress"):
        for key in ("x_llvmpipe", "x_softpipe"):
            cells = [geomean([r[key] for r in rows if r["impl"] == i and r["group"] == group]) for i in impls]
            label = {"sample": "samples", "stress": "stress scenes"}[group] + ", " + key.replace("_", " ")
            out.append(f"{label:26}" + "".join(f"{_num(c):>14}" for c in cells))
    return "\n".join(out)


def scaling_table(title, unit, points, times, impls):
    """times[impl][point] in seconds; the last column is the fitted exponent."""
    out = [title, f"{unit:>12}" + "".join(f"{i:>14}" for i in impls)]
    for p in points:
        ms = [None if times[i].get(p) is None else times[i][p] * 1e3 for i in impls]
        out.append(f"{p:>12,}" + "".join(f"{_num(m):>12}ms" for m in ms))
    out.append(f"{'exponent':>12}" + "".join(
        f"{_num(slope(points, [times[i].get(p) for p in points]), 3):>14}" for i in impls))
    return "\n".join(out)


# ---- the plot ---------------------------------------------------------------------------
def plot(path, rows, impls, machine):
    """Speed against error, one point per implementation and scene: x = speed relative to
    llvmpipe, y = the error; rows of panels: against exact, against llvmpipe; columns:
    depth max error, stencil pixels differing. Returns False when matplotlib is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    markers = "osD^v<>p*h"
    for col, (metric, label) in enumerate((("depth", "depth max error (24-bit units)"),
                                           ("stencil", "stencil pixels differing"))):
        for row, ref in enumerate(("vs_exact", "vs_llvmpipe")):
            ax = axes[row][col]
            for k, impl in enumerate(impls):
                pts = [(r["x_llvmpipe"], r[ref][metric]) for r in rows
                       if r["impl"] == impl and r[ref] is not None and r["x_llvmpipe"]]
                if pts:   # one colour and marker per implementation in every panel
                    xs, ys = zip(*pts)
                    ax.scatter(xs, ys, marker=markers[k % len(markers)], color=f"C{k}", alpha=0.75)
            ax.set_xscale("log")
            ax.set_yscale("symlog", linthresh=1)
            ax.set_ylim(bottom=-0.3)
            ax.axvline(1.0, color="grey", lw=0.6, ls=":")
            ax.set_ylabel(f"{label}\n{ref.replace('_', ' ')}")
            ax.grid(True, which="both", lw=0.3)
            if row == 1:
                ax.set_xlabel("speed relative to llvmpipe (llvmpipe time / time; right = faster)")
    handles = [plt.Line2D([], [], ls="", marker=markers[k % len(markers)], color=f"C{k}", label=impl)
               for k, impl in enumerate(impls)]
    fig.legend(handles=handles, loc="upper center", ncol=len(impls), fontsize=9, bbox_to_anchor=(0.5, 0.955))
    fig.suptitle(f"speed against error, one point per scene ({machine['cpu']}, {machine['date']})", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True
