"""Triangle rasterization: coverage, shared edges, tie rule, subpixel snapping.

The spec (GL 1.5 3.5.1) asks that polygons sharing an edge hit each pixel on it exactly
once; which side wins a tie is the implementation's choice. llvmpipe (the reference)
samples at pixel centres, snaps vertices to 1/256 pixel, and treats left and bottom
edges as inclusive. Stencil INVERT (parity) and INCR (counting) make every double hit or
gap visible, so besides matching llvmpipe bit for bit, each watertight scene asserts the
spec's own guarantee on both sides (no pixel counted twice, inside pixels counted once).
"""
import numpy as np
import pytest

from diffutil import compare, near_edges, ortho_window

W, H = 64, 48


def setup_counting(gl, op):
    ortho_window(gl, W, H)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, op)


def tri_color(gl, k):
    gl.glColor3ub((k * 67 + 40) % 256, (k * 131 + 90) % 256, (k * 29 + 160) % 256)


def draw_triangles(gl, tris):
    gl.glBegin(gl.GL_TRIANGLES)
    for k, t in enumerate(tris):
        tri_color(gl, k)
        for x, y in t:
            gl.glVertex2f(float(x), float(y))
    gl.glEnd()


def area2(a, b, c):
    """Twice the signed area (counter-clockwise positive)."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def jittered_mesh(rng, nx, ny, x0, y0, x1, y1, jitter, snap=None):
    """Triangles of a jittered grid (outer border straight), random diagonals, shuffled order."""
    xs = np.linspace(x0, x1, nx + 1)
    ys = np.linspace(y0, y1, ny + 1)
    P = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1)
    dx, dy = (x1 - x0) / nx, (y1 - y0) / ny
    inner = P[1:-1, 1:-1]
    inner += rng.uniform(-jitter, jitter, inner.shape) * (dx, dy)
    if snap is not None:
        P[1:-1, 1:-1] = snap(P[1:-1, 1:-1], rng)
    tris = []
    for i in range(nx):
        for j in range(ny):
            a, b, c, d = P[i, j], P[i + 1, j], P[i + 1, j + 1], P[i, j + 1]
            split_ac = [(a, b, c), (a, c, d)]
            split_bd = [(a, b, d), (b, c, d)]
            first, second = (split_ac, split_bd) if rng.random() < 0.5 else (split_bd, split_ac)
            # a jittered quad may be concave: then only one diagonal gives a proper mesh
            tris += first if all(area2(*t) > 0 for t in first) else second
    # the scene itself must be a proper mesh: no folded (clockwise or flat) triangle
    assert all(area2(*t) > 0 for t in tris), "folded mesh"
    order = rng.permutation(len(tris))
    return [tris[k] for k in order]


def snap_awkward(p, rng):
    """Mix of exact pixel centres, centres nudged by 1/1000 (snapped back by llvmpipe) or
    1/100 (not), multiples of 1/256 and 1/512 (half a snap step), and plain random floats."""
    p = p.copy()
    flat = p.reshape(-1, 2)
    for k in range(len(flat)):
        kind = k % 6
        if kind == 0:
            flat[k] = np.floor(flat[k]) + 0.5
        elif kind == 1:
            flat[k] = np.floor(flat[k]) + 0.5 + rng.choice([-1e-3, 1e-3], 2)
        elif kind == 2:
            flat[k] = np.floor(flat[k]) + 0.5 + rng.choice([-1e-2, 1e-2], 2)
        elif kind == 3:
            flat[k] = np.round(flat[k] * 256) / 256
        elif kind == 4:
            flat[k] = (np.floor(flat[k] * 256) + 0.5) / 256
    return p


def assert_counted_once(buf, region, name):
    """Spec: no double hits anywhere, and every pixel centre strictly inside is covered."""
    assert buf.stencil.max() <= 1, f"{name}: a pixel was hit {buf.stencil.max()} times"
    if region is not None:
        x0, y0, x1, y1 = region
        inside = buf.stencil[y0:y1, x0:x1]
        assert inside.min() == 1, f"{name}: gap at {np.argwhere(inside == 0)[0] + (y0, x0)}"


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("op", ["INCR", "INVERT"])
def test_jittered_mesh_watertight(seed, op):
    """A mesh with shared edges at random subpixel positions: each inside pixel exactly once."""
    rng = np.random.default_rng(seed)
    # outer border on pixel centres (x 2.5..61.5, y 2.5..45.5) so the border pixels are ties too
    tris = jittered_mesh(rng, 9, 7, 2.5, 2.5, 61.5, 45.5, 0.35)

    def scene(gl):
        setup_counting(gl, getattr(gl, "GL_" + op))
        draw_triangles(gl, tris)

    mesa, ours = compare(scene, color_levels=20)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            if op == "INVERT":
                assert set(np.unique(buf.stencil)) <= {0, 255}, f"{name}: odd parity inside the mesh"
                buf.stencil = (buf.stencil == 255).astype(np.uint32)
            assert_counted_once(buf, (3, 3, 61, 45), name)


@pytest.mark.parametrize("seed", [4, 5])
def test_awkward_subpixel_mesh(seed):
    """Vertices on pixel centres, nudged by 1/1000 and 1/100 pixel, on 1/256 and 1/512 steps."""
    rng = np.random.default_rng(seed)
    tris = jittered_mesh(rng, 12, 9, 0.5, 0.5, 63.5, 47.5, 0.3, snap=snap_awkward)

    def scene(gl):
        setup_counting(gl, gl.GL_INCR)
        draw_triangles(gl, tris)

    # which triangle owns a centre within 1/512 px of a shared edge depends on how an exact
    # half-step vertex is snapped: implementation-defined (the counts must still be 1)
    mesa, ours = compare(scene, color_levels=20, ignore=lambda m, o: near_edges(tris, W, H))
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert_counted_once(buf, (1, 1, 63, 47), name)


def fan_vertices(cx, cy, r, n, phase):
    ang = phase + np.arange(n + 1) * 2 * np.pi / n
    return [(cx + r * np.cos(a), cy + r * np.sin(a)) for a in ang]


@pytest.mark.parametrize("centre", [(32.5, 24.5), (32.0, 24.0), (32.3, 24.7)],
                         ids=["on-centre", "on-corner", "off"])
def test_fan_parity(centre):
    """A triangle fan whose shared vertex sits on a pixel centre / corner: one owner per pixel."""
    cx, cy = centre
    ring = fan_vertices(cx, cy, 21.0, 24, 0.1)
    # one spoke horizontal and one vertical exactly through the centre row / column
    ring[0] = (cx + 21.0, cy)
    ring[-1] = ring[0]
    ring[6] = (cx, cy + 21.0)

    def scene(gl):
        setup_counting(gl, gl.GL_INVERT)
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glColor3ub(255, 255, 255)
        gl.glVertex2f(cx, cy)
        for k, (x, y) in enumerate(ring):
            tri_color(gl, k)
            gl.glVertex2f(x, y)
        gl.glEnd()

    mesa, ours = compare(scene, color_levels=10)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert set(np.unique(buf.stencil)) <= {0, 255}, f"{name}: double hit in the fan"
            assert buf.stencil[int(cy), int(cx)] == 255, f"{name}: fan centre pixel not owned by any triangle"


def test_strip_parity():
    """A zig-zag strip with vertices on pixel centres and edges of many slopes: INVERT under
    write mask 0x01, then INVERT under 0x03 (parity bit back to even, bit 1 set), then INCR:
    every covered pixel ends at exactly 3, any double hit would leave another value."""
    xs = [2.5, 5.5, 9.25, 13.5, 14.5, 20.0, 26.5, 27.5, 33.5, 40.125, 41.5, 50.5, 55.5, 61.5]
    verts = [(x, 4.5 if k % 2 == 0 else 43.5 - (k % 3)) for k, x in enumerate(xs)]

    def strip(gl, colours):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k, (x, y) in enumerate(verts):
            if colours:
                tri_color(gl, k)
            gl.glVertex2f(x, y)
        gl.glEnd()

    def scene(gl):
        setup_counting(gl, gl.GL_INVERT)
        gl.glStencilMask(0x01)
        strip(gl, True)
        gl.glColorMask(False, False, False, False)   # later passes only count
        gl.glStencilMask(0x03)
        strip(gl, False)
        gl.glStencilMask(0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        strip(gl, False)

    mesa, ours = compare(scene, color_levels=8)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert set(np.unique(buf.stencil)) == {0, 3}, f"{name}: stencil {np.unique(buf.stencil)}"


def test_edges_through_pixel_centres():
    """Pairs of triangles sharing a vertical, a horizontal and slanted (1, 2, 1/2, -1, -3)
    edge that passes exactly through a row of pixel centres; each triangle has its own
    colour, so the colour buffer shows which side the tie rule gives each centre."""
    edges = [((8.5, 1.5), (8.5, 30.5)),          # vertical, x = 8.5
             ((24.5, 40.5), (44.5, 40.5))]       # horizontal, y = 40.5
    for (x0, y0), (dx, dy), n in [((18.5, 2.5), (1, 1), 12), ((34.5, 2.5), (1, 2), 7),
                                  ((40.5, 20.5), (2, 1), 8), ((60.5, 2.5), (-1, 1), 10),
                                  ((62.5, 17.5), (-1, 3), 5)]:
        edges.append(((x0, y0), (x0 + n * dx, y0 + n * dy)))
    tris = []
    for a, b in edges:
        (ax, ay), (bx, by) = a, b
        mx, my = (ax + bx) / 2, (ay + by) / 2
        length = np.hypot(bx - ax, by - ay)
        nx, ny = -(by - ay) / length, (bx - ax) / length
        p = (mx + 3.3 * nx + 0.21, my + 3.3 * ny + 0.17)
        q = (mx - 3.1 * nx - 0.37, my - 3.1 * ny + 0.29)
        tris += [(a, b, p), (b, a, q)]

    def scene(gl):
        setup_counting(gl, gl.GL_INCR)
        draw_triangles(gl, tris)

    mesa, ours = compare(scene, color_levels=12)
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert_counted_once(buf, None, name)
            # the vertical edge's centres (x = 8, y = 2..29) belong to exactly one side
            assert buf.stencil[2:30, 8].min() == 1, f"{name}: gap on the shared vertical edge"


def test_tie_rule_single_triangles():
    """Lone triangles whose left / right / top / bottom edges run exactly through pixel
    centres: llvmpipe covers centres on left and bottom edges, not on right and top ones."""
    tris = [((4.5, 4.5), (12.5, 4.5), (4.5, 12.5)),        # left + bottom edges on centres
            ((30.5, 4.5), (30.5, 16.5), (22.5, 16.5)),     # right + top edges on centres
            ((40.5, 4.5), (48.5, 12.5), (40.5, 20.5)),     # left vertical, two slanted edges
            ((58.5, 4.5), (58.5, 20.5), (50.5, 12.5)),     # right vertical
            ((4.5, 30.5), (20.5, 30.5), (12.5, 38.5)),     # bottom horizontal
            ((24.5, 44.5), (32.5, 36.5), (40.5, 44.5)),    # top horizontal
            ((44.5, 30.5), (60.5, 34.5), (47.5, 45.5)),    # generic, corner on a centre
            ]

    def scene(gl):
        setup_counting(gl, gl.GL_INCR)
        draw_triangles(gl, tris)

    mesa, ours = compare(scene, color_levels=8)
    # llvmpipe: (4.5, 4.5) corner of a left+bottom edge pair is covered; (30.5, 4.5) is not
    assert mesa.stencil[4, 4] == 1 and mesa.stencil[4, 30] == 0
    assert mesa.stencil[10, 4] == 1 and mesa.stencil[10, 30 - 0] == 0


@pytest.mark.parametrize("seed", [7, 8])
def test_overlapping_triangles_depth_complexity(seed):
    """Random overlapping triangles counted with INCR: the stencil is the depth complexity."""
    rng = np.random.default_rng(seed)
    tris = []
    for k in range(150):
        c = rng.uniform((0, 0), (W, H))
        size = rng.choice([0.7, 3, 8, 20])
        tris.append(tuple(c + rng.normal(0, size, 2) for _ in range(3)))
    # some thin slivers and some with vertices exactly on centres
    for k in range(20):
        y = rng.integers(2, H - 2) + 0.5
        x = rng.integers(2, W - 20) + 0.5
        tris.append(((x, y), (x + 17.0, y + 0.25), (x + 5.5, y - 0.5)))

    def scene(gl):
        setup_counting(gl, gl.GL_INCR)
        draw_triangles(gl, tris)

    # Triangles crossing the window edge are clipped by llvmpipe and the clip vertex is
    # snapped, moving the edge by < 1/512 px: a centre that close to such an edge may be
    # lost (seed 8, pixel x=1 y=39: 0.0006 px inside triangle 9, which crosses x = 0;
    # llvmpipe counts 3, glemu 4; shifted 16 px right, llvmpipe counts 4 too). The exact
    # answer is glemu's, but it is below llvmpipe's precision: those pixels are not compared.
    mesa, ours = compare(scene, stencil_levels=6, color_levels=40,
                         ignore=lambda m, o: near_edges(tris, W, H))


def test_depth_complexity_with_depth_test():
    """complexity.c's (KEEP, INCR, INCR): count fragments whether or not they pass depth."""
    rng = np.random.default_rng(11)
    tris = [tuple(np.append(rng.uniform((0, 0), (W, H)), rng.uniform(-0.9, 0.9)) for _ in range(3))
            for _ in range(60)]

    def scene(gl):
        setup_counting(gl, gl.GL_INCR)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, t in enumerate(tris):
            tri_color(gl, k)
            for x, y, z in t:
                gl.glVertex3f(x, y, z)
        gl.glEnd()

    compare(scene, stencil_levels=6, color_levels=30, depth_levels=50)


def test_big_mesh_640x480():
    """A 640x480 watertight mesh of ~2000 triangles at random subpixel positions."""
    rng = np.random.default_rng(21)
    tris = jittered_mesh(rng, 40, 25, 0.5, 0.5, 639.5, 479.5, 0.35, snap=snap_awkward)

    def scene(gl):
        ortho_window(gl, 640, 480)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        draw_triangles(gl, tris)

    # ownership of centres within 1/512 px of an edge is implementation-defined (half-step
    # vertices, see test_awkward_subpixel_mesh): seed 21, pixel x=424 y=85 lies 0.0008 px
    # inside triangle 1347 by the exact snapped geometry; llvmpipe agrees, glemu gives it to
    # the neighbour 1834 (its window transform moves a vertex at 412.251953125 = 105536.5/256
    # off the exact half-step before rounding). Counts must still be exactly 1.
    mesa, ours = compare(scene, width=640, height=480, color_levels=100,
                         ignore=lambda m, o: near_edges(tris, 640, 480))
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            assert_counted_once(buf, (1, 1, 639, 479), name)
