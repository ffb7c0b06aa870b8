"""GLU tessellator benchmark: glemu.tess against Mesa's libGLU (PyOpenGL's gluTess* calls), one run.

    python benchmarks/bench_tess.py            # all sizes
    python benchmarks/bench_tess.py --quick    # the small and middle sizes only

Inputs, each at a few sizes:
  star      a star polygon {n/k} with k near n/2: n(n-3)/2-ish crossings, each made by
            COMBINE; GLU_TESS_WINDING_ODD, filled.
  sphere    the projected triangles of a tilted sphere, one contour each, united under
            GLU_TESS_WINDING_NONZERO with GLU_TESS_BOUNDARY_ONLY: shadowfun.c's silhouette.
  shapes    overlapping random rectangles and triangles, one contour each, NONZERO, boundary
            only and filled: a silhouette with many proper crossings.
  outline   a 40-vertex concave outline tessellated 100 times (dinoshade.c's extrusions):
            the per-call cost.
Every figure is the best of a few repetitions after an untimed warm-up (which also loads
Numba's cache), with the same callbacks (a vertex counter, a COMBINE returning the
coordinates) for both; compare the ratio column, the machine is small and noisy. libGLU
needs no GL context, so both run in this process.
"""
import argparse
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")


def star(n, r=100.0):
    step = n // 2 - (1 if n % 2 == 0 else 0)
    while math.gcd(n, step) != 1:
        step -= 1
    return [[(r * math.cos(0.1 + 2 * math.pi * step * k / n), r * math.sin(0.1 + 2 * math.pi * step * k / n), 0.0)
             for k in range(n)]]


def sphere(n_lat, n_lon, r=100.0, tilt=0.4):
    def at(i, j):
        th, ph = math.pi * i / n_lat, 2 * math.pi * j / n_lon
        x, y, z = math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)
        return (round(r * x, 6), round(r * (y * math.cos(tilt) - z * math.sin(tilt)), 6), 0.0)
    out = []
    for i in range(n_lat):
        for j in range(n_lon):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            for tri in ([a, b, d], [b, c, d]):
                ar = (tri[1][0] - tri[0][0]) * (tri[2][1] - tri[0][1]) - (tri[1][1] - tri[0][1]) * (tri[2][0] - tri[0][0])
                if ar != 0:
                    out.append(tri if ar > 0 else tri[::-1])
    return out


def shapes(n, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        if k % 2:
            x, y = rng.uniform(0, 100, 2)
            w, h = rng.uniform(3, 20, 2)
            out.append([(x, y, 0.0), (x + w, y, 0.0), (x + w, y + h, 0.0), (x, y + h, 0.0)])
        else:
            p = rng.uniform(0, 100, (3, 2))
            ar = (p[1, 0] - p[0, 0]) * (p[2, 1] - p[0, 1]) - (p[1, 1] - p[0, 1]) * (p[2, 0] - p[0, 0])
            pts = [(float(a), float(b), 0.0) for a, b in p]
            out.append(pts if ar > 0 else pts[::-1])
    return out


def outline(n=40):
    return [[(50 + 40 * math.cos(2 * math.pi * k / n) * (1 + 0.3 * math.cos(10 * math.pi * k / n)),
              50 + 40 * math.sin(2 * math.pi * k / n) * (1 + 0.3 * math.cos(10 * math.pi * k / n)), 0.0)
             for k in range(n)]]


def tessellate(glu, contours, rule, boundary, times=1):
    """The same calls through either module; returns the number of vertex callbacks."""
    count = [0]

    def vertex(d):
        count[0] += 1
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, lambda ty: None)
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, vertex)
    glu.gluTessCallback(t, glu.GLU_TESS_END, lambda: None)
    glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, lambda c, d, w: (c[0], c[1], c[2]))
    glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
    glu.gluTessProperty(t, glu.GLU_TESS_BOUNDARY_ONLY, 1 if boundary else 0)
    for _ in range(times):
        glu.gluTessBeginPolygon(t, None)
        for c in contours:
            glu.gluTessBeginContour(t)
            for p in c:
                glu.gluTessVertex(t, p, p)
            glu.gluTessEndContour(t)
        glu.gluTessEndPolygon(t)
    glu.gluDeleteTess(t)
    return count[0]


def best(fn, reps):
    fn()
    t = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def cases(quick):
    out = []
    for n in ((31, 101) if quick else (31, 101, 201)):
        out.append((f"star n={n}", star(n), "GLU_TESS_WINDING_ODD", False, 1))
    for a, b in ((8, 12), (16, 24)) if quick else ((8, 12), (16, 24), (32, 48)):
        out.append((f"sphere {2 * a * b} tris, boundary", sphere(a, b), "GLU_TESS_WINDING_NONZERO", True, 1))
    for n in ((40, 120) if quick else (40, 120, 300)):
        out.append((f"shapes {n}, boundary", shapes(n), "GLU_TESS_WINDING_NONZERO", True, 1))
        out.append((f"shapes {n}, filled", shapes(n), "GLU_TESS_WINDING_NONZERO", False, 1))
    out.append(("outline 40 x 100 calls", outline(), "GLU_TESS_WINDING_ODD", False, 100))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    import glemu
    from OpenGL import GLU
    reps = 2 if args.quick else 3
    print(f"{'input':32s} {'glemu ms':>10s} {'libGLU ms':>10s} {'ratio':>7s}  vertices (glemu / libGLU)")
    for name, contours, rule, boundary, times in cases(args.quick):
        counts = [tessellate(m, contours, rule, boundary, times) for m in (glemu, GLU)]
        t_ours = best(lambda: tessellate(glemu, contours, rule, boundary, times), reps)
        t_mesa = best(lambda: tessellate(GLU, contours, rule, boundary, times), reps)
        print(f"{name:32s} {t_ours * 1e3:10.1f} {t_mesa * 1e3:10.1f} {t_ours / t_mesa:7.2f}  {counts[0]} / {counts[1]}",
              flush=True)
    print("ratio = glemu time / libGLU time (lower is faster). libGLU emits fans and strips and keeps\n"
          "interior edges; glemu emits GL_TRIANGLES of the region's boundary vertices, hence the counts.")


if __name__ == "__main__":
    main()
