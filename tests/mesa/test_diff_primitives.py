"""Every glBegin primitive type and glRect, counted with stencil INCR, against llvmpipe.

Points (non-antialiased): GL 1.5 3.3 fixes the square exactly (odd sizes centred on
(floor(x)+1/2, floor(y)+1/2), even sizes on (floor(x+1/2), floor(y+1/2))); llvmpipe
follows it on window coordinates snapped to 1/256 pixel, so points compare bit for bit
with it and with that rule written out here.

Lines: GL 1.5 3.4.1 prefers the diamond-exit rule but only requires an implementation to
stay within its allowances (each fragment within one pixel of a diamond-exit fragment,
at most one fragment more or fewer, one fragment per column (x-major) or row (y-major)).
Measured: llvmpipe's width-1 lines are exactly diamond exit (40 of 40 random segments),
so width-1 lines compare bit for bit with it and with a diamond-exit model. Its wide
lines are not exactly the spec's construction (3.4.2: diamond exit of the segment offset
by -(w-1)/2 in the minor direction, each fragment replicated into a run of w): for w = 2
about a third of random segments differ at an end. Wide lines are therefore checked
against the spec's allowances (on both sides), not bit for bit.
"""
import numpy as np
import pytest

from diffutil import compare, mesa_only, glemu_only, MESA_ONLY, ortho_window

W, H = 64, 48


def setup_counting(gl, w=W, h=H):
    ortho_window(gl, w, h)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)


def colour(gl, k):
    gl.glColor3ub((k * 67 + 40) % 256, (k * 131 + 90) % 256, (k * 29 + 160) % 256)


# ---- points ---------------------------------------------------------------------------
SUBPIXEL = 256   # llvmpipe's window-coordinate precision (8 subpixel bits), as for triangles


def point_positions(rng, n, near_half=False):
    """Positions on pixel centres, on pixel corners, at quarter points, and random; with
    near_half, positions 1/1000 pixel off a half-pixel (where snapping decides)."""
    pts = []
    for k in range(n):
        x, y = rng.uniform(3, W - 3), rng.uniform(3, H - 3)
        kind = k % 4
        if near_half:
            x, y = np.floor(x) + 0.5 + rng.choice([-1e-3, 1e-3]), np.floor(y) + 0.5 + rng.choice([-1e-3, 1e-3])
        elif kind == 0:
            x, y = np.floor(x) + 0.5, np.floor(y) + 0.5
        elif kind == 1:
            x, y = np.floor(x), np.floor(y)
        elif kind == 2:
            x, y = np.floor(x) + 0.25, np.floor(y) + 0.75
        pts.append((float(x), float(y)))
    return pts


def spec_point_coverage(pts, size):
    """GL 1.5 3.3, non-antialiased points: count of squares covering each pixel centre.

    The rule is applied to window coordinates as the implementation holds them, snapped to
    1/256 pixel: llvmpipe moves a size-2 point at x = 10.499 to the square of x = 10.5
    (pixels 10..11), as the snapped coordinate says; floor() on the unsnapped value would
    choose pixels 9..10. The spec leaves the precision of window coordinates open; glemu
    snaps triangle vertices to the same 1/256 grid, and points must agree with triangles
    drawn at the same coordinates."""
    m = np.zeros((H, W), np.uint32)
    cx_px = np.arange(W) + 0.5
    cy_px = np.arange(H) + 0.5
    for x, y in pts:
        x, y = np.round(x * SUBPIXEL) / SUBPIXEL, np.round(y * SUBPIXEL) / SUBPIXEL
        if size % 2:
            cx, cy = np.floor(x) + 0.5, np.floor(y) + 0.5
        else:
            cx, cy = np.floor(x + 0.5), np.floor(y + 0.5)
        inx = np.abs(cx_px - cx) < size / 2
        iny = np.abs(cy_px - cy) < size / 2
        m += (iny[:, None] & inx[None, :]).astype(np.uint32)
    return m


def check_points(pts, size):
    def scene(gl):
        setup_counting(gl)
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for k, (x, y) in enumerate(pts):
            colour(gl, k)
            gl.glVertex2f(x, y)
        gl.glEnd()

    spec = spec_point_coverage(pts, size)
    mesa = mesa_only(scene)
    ours = None if MESA_ONLY else glemu_only(scene)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            bad = np.argwhere(buf.stencil != spec)
            assert len(bad) == 0, (f"{name}: point coverage differs from GL 1.5 3.3 (on 1/256-snapped "
                                   f"coordinates) at {len(bad)} pixels, first (row, col) {bad[:4].tolist()}")
    compare(scene, color_levels=10)


@pytest.mark.parametrize("size", [1, 2, 3, 4])
def test_points(size):
    check_points(point_positions(np.random.default_rng(size), 40), size)


@pytest.mark.parametrize("size", [2, 4])
def test_points_snapped_like_triangles(size):
    """Even sizes 1/1000 pixel off a half-pixel: the square follows the snapped coordinate."""
    check_points(point_positions(np.random.default_rng(20 + size), 30, near_half=True), size)


# ---- lines ----------------------------------------------------------------------------
def _l1_distance_to_segment(pa, pb, c):
    """min over the segment of |x - cx| + |y - cy| (piecewise linear: check the breakpoints)."""
    d = pb - pa
    ts = [0.0, 1.0]
    for k in range(2):
        if d[k] != 0:
            t = (c[k] - pa[k]) / d[k]
            if 0 < t < 1:
                ts.append(t)
    return min(np.abs(pa + t * d - c).sum() for t in ts)


def diamond_exit(pa, pb, w, h):
    """GL 1.5 3.4.1: fragment f is produced iff the segment meets the diamond
    |x - xc| + |y - yc| < 1/2 around f's centre, except when pb lies inside that diamond.
    Segments through diamond corners (end points on pixel centres, slopes like 1/10) are
    decided as the spec says: both end points perturbed by -(eps, eps^2)."""
    eps = 1e-6
    pa = np.asarray(pa, float) - (eps, eps * eps)
    pb = np.asarray(pb, float) - (eps, eps * eps)
    m = np.zeros((h, w), np.uint32)
    x0, x1 = int(max(0, np.floor(min(pa[0], pb[0])) - 1)), int(min(w, np.ceil(max(pa[0], pb[0])) + 1))
    y0, y1 = int(max(0, np.floor(min(pa[1], pb[1])) - 1)), int(min(h, np.ceil(max(pa[1], pb[1])) + 1))
    for py in range(y0, y1):
        for px in range(x0, x1):
            c = np.array([px + 0.5, py + 0.5])
            if _l1_distance_to_segment(pa, pb, c) < 0.5 and not np.abs(pb - c).sum() < 0.5:
                m[py, px] = 1
    return m


def spec_wide_line(pa, pb, width, w, h):
    """GL 1.5 3.4.2: diamond exit of the segment offset by -(width-1)/2 in the minor
    direction; each fragment is the lowest (leftmost) of a run of `width` fragments."""
    pa, pb = np.asarray(pa, float), np.asarray(pb, float)
    xmajor = abs(pb[0] - pa[0]) >= abs(pb[1] - pa[1])
    off = np.array([0.0, -(width - 1) / 2]) if xmajor else np.array([-(width - 1) / 2, 0.0])
    base = diamond_exit(pa + off, pb + off, w, h)
    m = np.zeros((h, w), np.uint32)
    for py, px in np.argwhere(base):
        for k in range(width):
            y, x = (py + k, px) if xmajor else (py, px + k)
            if 0 <= y < h and 0 <= x < w:
                m[y, x] += 1
    return m, xmajor


def line_allowance_violations(cov, pa, pb, width, w, h):
    """What GL 1.5 3.4.1/3.4.2 requires of a (non-antialiased) line, whatever the algorithm:
    a run of exactly `width` fragments at each major position, at most one major position
    more or fewer than the spec's construction, and every run within one pixel of the
    construction's run at the same or a neighbouring major position. [] if conformant."""
    spec, xmajor = spec_wide_line(pa, pb, width, w, h)
    out = []
    if cov.max(initial=0) > 1:
        out.append("a fragment produced twice")

    def runs(m):
        m = m if xmajor else m.T           # rows of m.T are x: index [major][minor] below
        r = {}
        for major in range(m.shape[1]):
            minor = np.nonzero(m[:, major])[0]
            if len(minor):
                r[major] = minor
        return r

    got, want = runs(cov > 0), runs(spec > 0)
    for major, minor in got.items():
        if len(minor) != width or minor[-1] - minor[0] != width - 1:
            out.append(f"at major {major}: run {minor.tolist()} is not {width} contiguous fragments")
    if abs(len(got) - len(want)) > 1:
        out.append(f"{len(got)} major positions, the spec's construction has {len(want)}")
    for major, minor in got.items():
        near = [want[m][0] for m in (major - 1, major, major + 1) if m in want]
        if not near:
            out.append(f"major position {major} is not next to the spec's construction")
        elif min(abs(minor[0] - n) for n in near) > 1:
            out.append(f"at major {major}: run starts at {minor[0]}, the spec's near {near}")
    return out


def random_segments(rng, n, lo=3.0, hi=29.0):
    segs = []
    for k in range(n):
        p0 = rng.uniform(lo, hi, 2)
        p1 = rng.uniform(lo, hi, 2)
        kind = k % 5
        if kind == 0:                        # end points on pixel centres
            p0, p1 = np.floor(p0) + 0.5, np.floor(p1) + 0.5
        elif kind == 1:                      # horizontal, between rows of centres
            p1[1] = p0[1] = np.floor(p0[1]) + 0.3
        elif kind == 2:                      # vertical, off-centre
            p1[0] = p0[0] = np.floor(p0[0]) + 0.7
        segs.append((tuple(map(float, p0)), tuple(map(float, p1))))
    return segs


def one_segment_scene(p0, p1, width, size=32):
    def scene(gl):
        setup_counting(gl, size, size)
        gl.glLineWidth(width)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(*p0)
        gl.glVertex2f(*p1)
        gl.glEnd()
    return scene


def test_lines_width1_diamond_exit():
    """Width-1 segments one at a time: bit for bit with llvmpipe and with diamond exit."""
    for p0, p1 in random_segments(np.random.default_rng(31), 24):
        scene = one_segment_scene(p0, p1, 1)
        de = diamond_exit(p0, p1, 32, 32)
        mesa = mesa_only(scene, width=32, height=32)
        assert (mesa.stencil == de).all(), f"llvmpipe is not diamond exit for {p0} -> {p1}"
        if MESA_ONLY:
            continue
        ours = glemu_only(scene, width=32, height=32)
        extra = [(int(x), int(y)) for y, x in np.argwhere((ours.stencil > 0) & (de == 0))]
        missing = [(int(x), int(y)) for y, x in np.argwhere((ours.stencil == 0) & (de > 0))]
        assert not extra and not missing, (
            f"segment {p0} -> {p1}: glemu differs from diamond exit (= llvmpipe): extra (x, y) {extra}, "
            f"missing {missing}; allowances: {line_allowance_violations(ours.stencil, p0, p1, 1, 32, 32) or 'met'}")


@pytest.mark.parametrize("width", [1, 2, 3])
def test_lines_within_spec_allowances(width):
    """Every segment alone, on both sides: the conditions GL 1.5 3.4 puts on any algorithm."""
    for p0, p1 in random_segments(np.random.default_rng(40 + width), 16):
        scene = one_segment_scene(p0, p1, width)
        bufs = [("mesa", mesa_only(scene, width=32, height=32))]
        if not MESA_ONLY:
            bufs.append(("glemu", glemu_only(scene, width=32, height=32)))
        for name, buf in bufs:
            v = line_allowance_violations(buf.stencil, p0, p1, width, 32, 32)
            assert not v, f"{name}: width {width} segment {p0} -> {p1}: {v}"


def test_lines_width1_scene():
    """Many width-1 lines with colours, overlapping: bit for bit with llvmpipe.

    A square window: with glOrtho(0, 64, 0, 64) llvmpipe's float32 transform returns the
    window coordinates written here exactly. In 64x48, y = 38.5 comes back a few ulp off,
    which moves end points lying exactly on pixel centres in or out of their diamonds:
    a float32 artefact the spec does not ask us to copy."""
    segs = random_segments(np.random.default_rng(11), 18, 3.0, 45.0)

    def scene(gl):
        setup_counting(gl, 64, 64)
        gl.glBegin(gl.GL_LINES)
        for k, (p0, p1) in enumerate(segs):
            colour(gl, k)
            gl.glVertex2f(*p0)
            gl.glVertex2f(*p1)
        gl.glEnd()

    compare(scene, color_levels=10, stencil_levels=3, width=64, height=64)


STRIP = [(3.5, 4.5), (20.5, 9.5), (33.2, 12.7), (47.5, 20.5), (60.1, 22.3), (50.5, 40.5),
         (30.0, 44.0), (12.3, 38.8), (5.5, 25.5), (18.2, 30.1), (40.7, 8.3), (22.9, 19.4)]


def strip_scene(mode, width, verts=STRIP):
    def scene(gl):
        setup_counting(gl)
        gl.glLineWidth(width)
        gl.glBegin(getattr(gl, mode))
        for k, v in enumerate(verts):
            colour(gl, k)
            gl.glVertex2f(*v)
        gl.glEnd()
    return scene


@pytest.mark.parametrize("mode", ["GL_LINE_STRIP", "GL_LINE_LOOP"])
def test_line_strip_and_loop_width1(mode):
    """Shared vertices of width-1 strips and loops: bit for bit with llvmpipe (diamond exit
    gives each joint pixel to exactly one segment)."""
    compare(strip_scene(mode, 1), color_levels=8, stencil_levels=2)


@pytest.mark.parametrize("mode", ["GL_LINE_STRIP", "GL_LINE_LOOP"])
def test_wide_line_strip_and_loop(mode):
    """Width 2: each segment has its own allowance, so the union is compared as a coverage
    set: every pixel one side covers is within one pixel of a pixel the other covers, and
    the counts differ by at most 2 runs (2 * width fragments) per segment."""
    mesa = mesa_only(strip_scene(mode, 2))
    assert (mesa.stencil > 0).sum() > 100
    if MESA_ONLY:
        return
    ours = glemu_only(strip_scene(mode, 2))
    a, b = mesa.stencil > 0, ours.stencil > 0

    def dilate(m):
        p = np.pad(m, 1)
        return np.logical_or.reduce([p[1 + dy:1 + dy + H, 1 + dx:1 + dx + W]
                                     for dy in (-1, 0, 1) for dx in (-1, 0, 1)])

    assert not (b & ~dilate(a)).any(), f"glemu covers pixels far from llvmpipe's: {np.argwhere(b & ~dilate(a))[:4]}"
    assert not (a & ~dilate(b)).any(), f"glemu misses a stretch llvmpipe covers: {np.argwhere(a & ~dilate(b))[:4]}"
    nseg = len(STRIP) - (1 if mode == "GL_LINE_STRIP" else 0)
    assert abs(int(mesa.stencil.sum()) - int(ours.stencil.sum())) <= 2 * 2 * nseg


def test_monotonic_strip_has_no_duplicates():
    """A left-to-right x-major strip: spec rule 4 forbids duplicates and gaps at joints."""
    verts = [(2.5, 10.5), (14.25, 14.75), (30.5, 20.5), (41.0, 22.0), (61.5, 30.3)]

    def scene(gl):
        setup_counting(gl)
        gl.glColor3f(1, 1, 0)
        gl.glBegin(gl.GL_LINE_STRIP)
        for v in verts:
            gl.glVertex2f(*v)
        gl.glEnd()

    mesa, ours = compare(scene, color_levels=2)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert buf.stencil.max() == 1, f"{name}: duplicate fragment at a joint"
            cols = np.unique(np.argwhere(buf.stencil)[:, 1])
            assert list(cols) == list(range(cols[0], cols[-1] + 1)), f"{name}: gap in the strip"


# ---- polygons -------------------------------------------------------------------------
def ring(cx, cy, r, n, phase=0.3):
    a = phase + np.arange(n) * 2 * np.pi / n
    return [(float(cx + r * np.cos(t)), float(cy + r * np.sin(t))) for t in a]


POLYGON_CASES = {
    "GL_TRIANGLES": [(2.5, 2.5), (30.25, 5.5), (12.0, 40.7), (30.25, 5.5), (60.5, 30.5), (12.0, 40.7),
                     (40.3, 40.1), (62.0, 46.0), (36.0, 46.5)],
    "GL_TRIANGLE_STRIP": [(2.5, 2.5), (4.0, 40.5), (15.5, 6.0), (18.25, 44.0), (31.7, 3.3),
                          (33.5, 42.5), (47.5, 8.5), (50.0, 45.0), (61.5, 2.5)],
    "GL_TRIANGLE_FAN": [(32.5, 24.5)] + ring(32.5, 24.5, 22.0, 11) + [ring(32.5, 24.5, 22.0, 11)[0]],
    "GL_QUADS": [(2.5, 2.5), (20.5, 4.5), (22.0, 20.0), (3.0, 18.5),
                 (30.5, 5.5), (60.5, 2.5), (58.0, 22.0), (34.0, 20.5),
                 (5.0, 26.0), (40.0, 28.5), (45.5, 46.0), (6.5, 44.0)],
    "GL_QUAD_STRIP": [(2.5, 3.5), (3.5, 44.5), (12.5, 6.0), (13.0, 40.25), (25.7, 2.2), (26.0, 46.0),
                      (40.5, 8.5), (41.5, 38.5), (61.5, 3.5), (60.5, 44.5)],
    "GL_POLYGON": ring(32.0, 24.0, 21.3, 9, 0.1),
}


@pytest.mark.parametrize("mode", list(POLYGON_CASES))
def test_polygon_primitives(mode):
    verts = POLYGON_CASES[mode]

    def scene(gl):
        setup_counting(gl)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glBegin(getattr(gl, mode))
        for k, v in enumerate(verts):
            colour(gl, k)
            gl.glVertex2f(*v)
        gl.glEnd()

    mesa, ours = compare(scene, color_levels=20)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert buf.stencil.max() == 1, f"{name}: {mode} hit a pixel twice (shared edges)"


def test_glrect():
    """glRecti / glRectf / glRectd / glRectfv, corners on and off pixel centres, reversed corners."""
    def scene(gl):
        setup_counting(gl)
        gl.glColor3f(1, 0, 0)
        gl.glRecti(2, 2, 12, 10)
        gl.glColor3f(0, 1, 0)
        gl.glRectf(14.5, 2.5, 25.5, 12.5)          # corners on pixel centres
        gl.glColor3f(0, 0, 1)
        gl.glRectd(40.3, 20.7, 28.1, 3.2)          # reversed corners (clockwise)
        gl.glColor3f(1, 1, 0)
        gl.glRectf(44.0, 2.0, 44.0, 20.0)          # zero width: nothing
        gl.glColor3f(1, 0, 1)
        gl.glRecti(12, 30, 2, 40)                  # reversed x
        gl.glColor3f(0, 1, 1)
        gl.glRectfv([46.25, 30.75], [62.0, 46.0])
        gl.glColor3f(0.5, 0.5, 0.5)
        gl.glRecti(10, 8, 20, 35)                  # overlaps: counted twice

    mesa, ours = compare(scene, stencil_levels=3, color_levels=6)
    assert mesa.stencil[9, 11] == 2
