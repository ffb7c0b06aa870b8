"""Perspective: glFrustum, gluPerspective, gluLookAt; clipping at the near and far planes,
w near 0, big coordinates, extreme far/near ratios, perspective-correct colours.

Depth in these scenes is judged against the exact float64 depth (exactdepth.py) wherever
llvmpipe and glemu differ by more than 1 unit: glemu must be within 1 unit of exact. In the
extreme scenes llvmpipe's float32 pipeline is far off the exact value (measured below, per
test); GL 1.5 2.1.1 only asks "about 1 part in 10^5" of each operation, so that is
imprecision, not a violation, and the tests bound llvmpipe's error loosely, with the
measured figure beside it, while holding glemu to the exact value.
"""
import numpy as np
import pytest

from diffutil import MESA_FLOAT32_DEPTH_ERROR, compare, glemu_only, mesa_only, near_edges, MESA_ONLY

W, H = 64, 48

CUBE_FACES = [  # (normal axis, sign) -> four corners counter-clockwise from outside
    [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
    [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)],
    [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)],
    [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
    [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)],
    [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
]
FACE_COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)]


def draw_cube(gl, smooth=False):
    gl.glBegin(gl.GL_QUADS)
    for f, (face, c) in enumerate(zip(CUBE_FACES, FACE_COLOURS)):
        for k, v in enumerate(face):
            if smooth:
                gl.glColor3f(*[(ci + 0.3 * k) % 1.0 for ci in c])
            else:
                gl.glColor3f(*c)
            gl.glVertex3f(*v)
    gl.glEnd()


def clear_all(gl):
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


@pytest.mark.parametrize("cull", [False, True])
def test_perspective_lookat_cube(cull):
    """gluPerspective + gluLookAt, a rotated cube; stencil INCR counts faces per pixel."""
    def scene(gl):
        clear_all(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(50.0, W / H, 1.5, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(3.0, 2.5, 4.2, 0.1, -0.2, 0.0, 0.0, 1.0, 0.0)
        gl.glRotatef(23.0, 0.3, 1.0, 0.2)
        gl.glEnable(gl.GL_DEPTH_TEST)
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
        draw_cube(gl, smooth=True)

    compare(scene, stencil_levels=2, color_levels=50, depth_levels=50)


def frustum_setup(gl, near=1.0, far=10.0):
    clear_all(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0 * near, 1.0 * near, -0.75 * near, 0.75 * near, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def smooth_triangle(gl, verts, colours):
    gl.glBegin(gl.GL_TRIANGLES)
    for v, c in zip(verts, colours):
        gl.glColor3f(*c)
        gl.glVertex3f(*v)
    gl.glEnd()


RGB = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]


def test_triangle_crossing_near_plane():
    """One vertex behind the eye, one between eye and near plane, one in view: clipped,
    with colour and depth interpolated at the clip points."""
    def scene(gl):
        frustum_setup(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        smooth_triangle(gl, [(-3.0, -2.0, -6.0), (2.5, -0.5, 1.5), (0.3, 2.0, -0.4)], RGB)
        smooth_triangle(gl, [(-2.0, 1.5, -0.2), (3.0, 1.0, -9.0), (-1.0, -3.0, -3.0)],
                        [(1, 1, 0), (0, 1, 1), (1, 0, 1)])

    compare(scene, stencil_levels=1, color_levels=50, depth_levels=50)


def test_triangle_crossing_far_plane():
    def scene(gl):
        frustum_setup(gl, 1.0, 10.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        smooth_triangle(gl, [(-8.0, -6.0, -14.0), (4.0, -2.0, -3.0), (0.5, 6.0, -25.0)], RGB)

    compare(scene, stencil_levels=1, color_levels=50, depth_levels=50)


@pytest.mark.parametrize("z", [0.0, 1e-6, -1e-6, 1e-3])
def test_w_near_zero(z):
    """A vertex on (or next to) the eye plane, where w = -z_eye is 0 or tiny."""
    def scene(gl):
        frustum_setup(gl, 0.5, 10.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        smooth_triangle(gl, [(0.2, 0.1, z), (-2.0, -1.0, -4.0), (2.0, -1.5, -3.0)], RGB)
        smooth_triangle(gl, [(0.0, 0.0, z), (1.5, 1.0, -2.0), (-1.0, 1.3, -2.5)],
                        [(1, 1, 0), (0, 1, 1), (1, 0, 1)])

    # z = 1e-3 (just behind the eye): near the tip of the clipped wedge llvmpipe's depth is
    # up to 808 units from exact (x=28, y=40: exact 2207528.3, llvmpipe 2206720)
    compare(scene, stencil_levels=2, color_levels=30, depth_levels=30, mesa_depth_error=2048)


@pytest.mark.parametrize("near,far", [(1e-4, 100.0), (0.01, 1e4), (1.0, 1.0001)])
def test_extreme_depth_ratios(near, far):
    """Far/near of a million, and a very thin depth range: depth still within 1 unit."""
    def scene(gl):
        clear_all(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-near, near, -0.75 * near, 0.75 * near, near, far)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_DEPTH_TEST)
        zn, zf = -near * 1.0001, -far * 0.9999       # eye-space z of the nearest and farthest edge
        zm = -(near * far) ** 0.5                     # geometric middle: mid-range window depth
        gl.glBegin(gl.GL_QUADS)                       # a plane from the near to the far plane
        gl.glColor3f(1, 0, 0)
        for x, y, z in [(-0.9, -0.5, zn), (0.9, -0.5, zn), (0.9, 0.5, zf), (-0.9, 0.5, zf)]:
            gl.glVertex3f(x * -z, y * -z, z)
        gl.glColor3f(0, 1, 0)                         # a quad at constant depth crossing it
        for x, y in [(-0.2, -0.3), (0.8, -0.3), (0.8, 0.6), (-0.2, 0.6)]:
            gl.glVertex3f(x * -zm, y * -zm, zm)
        gl.glEnd()

    # far/near = 1.0001: llvmpipe's float32 frustum matrix (-(f+n)/(f-n) = -20001) cancels
    # catastrophically; it is ~15600 units (0.1% of the range) from exact, uniformly
    # (x=3, y=8: exact 16515044.8, llvmpipe 16530627). Far/near = 1e6 stays within 64.
    compare(scene, stencil_levels=1, color_levels=2, depth_levels=20,
            mesa_depth_error=1 << 15 if far / near < 2 else MESA_FLOAT32_DEPTH_ERROR)


@pytest.mark.parametrize("scale", [1e3, 1e5, 1e7])
def test_big_coordinates_ortho(scale):
    """Triangles with vertices far outside the window (clipping / guard band)."""
    def scene(gl):
        clear_all(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, W, 0, H, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        smooth_triangle(gl, [(-scale, -scale * 0.3, 0.5), (scale, 10.0, -0.5), (20.5, scale, 0.0)], RGB)
        # a wedge with its tip in the window and its far corners far away to the left
        smooth_triangle(gl, [(40.5, 20.5, -0.9), (-scale, 20.5 + 0.3 * scale, 0.9), (-scale, 20.5 - 0.2 * scale, 0.9)],
                        [(1, 1, 1), (0, 0, 0), (1, 1, 1)])

    # The wedge's lower edge runs exactly through pixel centres (x=0 y=12, x=5 y=13, ...):
    # it is a right edge (interior to its left), so by the tie rule they are not covered.
    # glemu leaves them out; at scale 1e7 llvmpipe clips the wedge and the snapped clip
    # vertex tilts the edge by < 1/512 px, and it covers them. Exact ties on edges of
    # clipped triangles are below llvmpipe's precision and are not compared.
    # over a window this small the colour gradients of such huge triangles are nearly flat.
    # At 1e7 llvmpipe's depth plane for the wedge is meaningless (x=0, y=12: exact 8388606.6,
    # llvmpipe 15938294): its depth is not judged there, glemu's still is (within 1 of exact).
    wedge = [((40.5, 20.5), (-scale, 20.5 + 0.3 * scale), (-scale, 20.5 - 0.2 * scale))]
    compare(scene, stencil_levels=2, color_levels=2, depth_levels=10,
            mesa_depth_error=None if scale >= 1e7 else MESA_FLOAT32_DEPTH_ERROR,
            ignore=lambda m, o: near_edges(wedge, W, H))


AFFINE_CORNERS = [(-1, 1), (1, 1), (1, -1), (-1, -1)]


def affine_colour(x, z):
    """A colour field linear in (x, z): the same over a quad whichever way it is split."""
    return tuple(0.5 + bx * x + dz * z for bx, dz in ((0.4, 0.1), (-0.2, 0.3), (0.1, -0.4)))


def test_big_coordinates_perspective():
    """A ground plane extending to 1e6 in eye space, seen in perspective, clipped at the near
    and far planes. Its corner colours form a linear field, so the result does not depend on
    how the quad is split into triangles (see test_quad_split_crossing_window_edge)."""
    def scene(gl):
        clear_all(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPerspective(70.0, W / H, 0.5, 5000.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.gluLookAt(0.0, 2.0, 0.0, 0.0, 1.0, -10.0, 0.0, 1.0, 0.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_QUADS)
        for x, z in AFFINE_CORNERS:
            gl.glColor3f(*affine_colour(x, z))
            gl.glVertex3f(x * 1e6, 0.0, z * 1e6)
        gl.glEnd()

    # a plane 1e6 wide: llvmpipe is ~2300 units from exact (x=0, y=0: exact 13499789.7,
    # llvmpipe 13497515)
    compare(scene, stencil_levels=1, color_levels=2, depth_levels=20, mesa_depth_error=1 << 13)


def test_quad_split_crossing_window_edge():
    """GL 1.5 3.5.1 leaves the colour inside a polygon of more than three vertices open
    ("a convex combination of the values at the polygon's vertices"). Measured: llvmpipe
    splits a GL_QUADS quad (v0 v1 v2 v3) into (0 1 2)(0 2 3) while it lies inside the
    window, but into (0 1 3)(1 2 3) once it crosses a window edge (its clipping path), so
    with non-linear corner colours the same quad changes colour by up to ~240 steps when
    moved partly off-screen. glemu splits as llvmpipe does (glemu/quads.py;
    tests/mesa/test_diff_quads.py has the other cases): this test holds both to the spec's
    guarantee (every pixel a convex combination of the four corner colours, to 1 step),
    glemu to the (0 1 3)(1 2 3) interpolation (to 1 step of exact) and to Mesa's colours."""
    corners = [(-10.0, 3.0), (58.0, 9.0), (50.0, 45.0), (3.0, 38.0)]      # crosses x = 0
    cols = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)], float)

    def scene(gl):
        clear_all(gl)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, W, 0, H, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glBegin(gl.GL_QUADS)
        for v, c in zip(corners, cols):
            gl.glColor3f(*c)
            gl.glVertex2f(*v)
        gl.glEnd()

    mesa = mesa_only(scene)
    ours = None if MESA_ONLY else glemu_only(scene)
    compare(scene, stencil_levels=2, depth=False)
    lo, hi = cols.min(axis=0) * 255 - 1, cols.max(axis=0) * 255 + 1
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is None:
            continue
        c = buf.color[buf.stencil == 1][:, :3].astype(float)
        assert ((c >= lo) & (c <= hi)).all(), f"{name}: a colour outside the corners' convex hull"
    if ours is not None:
        # glemu: (0 1 3)(1 2 3), perspective-free so barycentric in window space
        ys, xs = np.nonzero(ours.stencil == 1)
        P = np.array(corners)
        bad = 0
        for y, x in zip(ys[::7], xs[::7]):
            p = np.array([x + 0.5, y + 0.5])
            for tri in ((0, 1, 3), (1, 2, 3)):
                A = P[list(tri)]
                l = np.linalg.solve(np.array([A[1] - A[0], A[2] - A[0]]).T, p - A[0])
                L = np.array([1 - l.sum(), *l])
                if L.min() >= -1e-9:
                    want = L @ cols[list(tri)] * 255
                    bad += int(np.abs(ours.color[y, x, :3] - want).max() > 1)
                    break
        assert bad == 0, f"glemu: {bad} sampled pixels are not the (0 1 3)(1 2 3) interpolation"


def test_perspective_correct_colour():
    """A long quad receding in depth with a colour gradient along it: GL 1.5 3.5.1 (3.4)
    interpolates colours with perspective correction."""
    def scene(gl):
        frustum_setup(gl, 1.0, 50.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(-1.2, -1.0, -1.2)
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(1.2, -1.0, -1.2)
        gl.glColor3f(0, 0, 1)
        gl.glVertex3f(1.2, -1.0, -40.0)
        gl.glColor3f(0, 0, 1)
        gl.glVertex3f(-1.2, -1.0, -40.0)
        gl.glEnd()

    # llvmpipe is up to 77 units from exact at the far end (x=57, y=2: exact 5617371.1,
    # llvmpipe 5617448)
    compare(scene, stencil_levels=1, color_levels=20, depth_levels=20, mesa_depth_error=256)


def test_matrix_stack_and_transforms():
    """glPushMatrix / glTranslatef / glRotatef / glScalef / glMultMatrixf, several cubes."""
    def scene(gl):
        frustum_setup(gl, 1.0, 30.0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glTranslatef(0.0, 0.0, -8.0)
        for k in range(5):
            gl.glPushMatrix()
            gl.glRotatef(72.0 * k, 0.0, 0.0, 1.0)
            gl.glTranslatef(2.2, 0.0, 0.3 * k)
            gl.glRotatef(30.0 * k + 10, 1.0, 1.0, 0.0)
            gl.glScalef(0.6, 0.8 + 0.1 * k, 0.5)
            if k == 4:
                shear = [1, 0, 0, 0, 0.4, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
                gl.glMultMatrixf(shear)
            draw_cube(gl)
            gl.glPopMatrix()

    compare(scene, stencil_levels=1, color_levels=4, depth_levels=50)
