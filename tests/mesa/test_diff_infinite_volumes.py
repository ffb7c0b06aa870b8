"""Robust stenciled shadow volumes (Everitt and Kilgard 2002, beyond the seed): an infinite
far plane, a volume extruded to infinity with w = 0 vertices and capped at both ends,
counted on depth fail with the wrapping stencil ops (GL 1.4), the eye inside the volume.
The stencil count is compared with Mesa bit for bit: it is the property the technique
promises (non-zero exactly where the floor lies in the shadow), whatever the eye sees."""
import numpy as np
import pytest

from diffutil import compare

LIGHT = np.array([0.3, 4.0, -4.5])            # a point light above the occluder
TRIANGLE = np.array([[-0.6, 1.0, -4.0], [0.7, 1.2, -4.3], [0.0, 1.1, -5.2]])


def infinite_frustum(l, r, b, t, n):
    """glFrustum's matrix with the far plane at infinity (column-major for glLoadMatrix)."""
    m = np.zeros((4, 4))
    m[0, 0], m[0, 2] = 2 * n / (r - l), (r + l) / (r - l)
    m[1, 1], m[1, 2] = 2 * n / (t - b), (t + b) / (t - b)
    m[2, 2], m[2, 3] = -1.0, -2 * n
    m[3, 2] = -1.0
    return m.T.reshape(-1)


def volume(gl):
    """The occluder triangle's volume: the triangle (near cap), its image at infinity from
    the light (far cap, w = 0) and the three sides, all wound outward."""
    tri = TRIANGLE
    far = tri - LIGHT                                   # directions away from the light
    # The triangle seen from the light: wind the caps so that they face out of the volume.
    normal = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    order = [0, 1, 2] if normal @ (LIGHT - tri[0]) > 0 else [0, 2, 1]
    tri, far = tri[order], far[order]
    gl.glBegin(gl.GL_TRIANGLES)
    for p in tri:                                       # near cap faces the light
        gl.glVertex4f(*p, 1.0)
    for p in far[::-1]:                                 # far cap faces away
        gl.glVertex4f(*p, 0.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i in range(3):
        j = (i + 1) % 3
        gl.glVertex4f(*tri[j], 1.0)
        gl.glVertex4f(*tri[i], 1.0)
        gl.glVertex4f(*far[i], 0.0)
        gl.glVertex4f(*far[j], 0.0)
    gl.glEnd()


def floor(gl):
    gl.glBegin(gl.GL_QUADS)
    for x, z in [(-3, -1), (3, -1), (3, -9), (-3, -9)]:
        gl.glVertex3f(x, -0.5, z)
    gl.glEnd()


# (pitch down in degrees, eye position): above the scene, and under the occluder, inside its
# volume, where the near plane cuts the volume (the case depth-pass counting gets wrong).
VIEWS = {"outside": (35.0, (0.0, 3.0, 0.0)), "inside": (40.0, (0.1, 0.4, -4.3))}


def occluders(gl, pitch, eye):
    """The view, the floor and the occluding triangle in depth; then colour and depth
    writes off and the stencil test on, for counting a volume."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(pitch, 1.0, 0.0, 0.0)
    gl.glTranslatef(-eye[0], -eye[1], -eye[2])
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.8, 0.8, 0.8)
    floor(gl)
    gl.glColor3f(0.2, 0.2, 0.9)
    gl.glBegin(gl.GL_TRIANGLES)
    for p in TRIANGLE:
        gl.glVertex3f(*p)
    gl.glEnd()
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glEnable(gl.GL_STENCIL_TEST)


def count_zfail_two_pass(gl):
    """Depth-fail counting: back faces increment, front faces decrement where they lie
    behind the scene, one culled pass each."""
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR_WRAP, gl.GL_KEEP)
    volume(gl)
    gl.glCullFace(gl.GL_BACK)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_DECR_WRAP, gl.GL_KEEP)
    volume(gl)
    gl.glDisable(gl.GL_CULL_FACE)


def darken_shadowed(gl):
    """Shadowed pixels darkened, once each (a window-filling rectangle facing the viewer)."""
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glStencilFunc(gl.GL_NOTEQUAL, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(0.0, 0.0, 0.0)
    gl.glRectf(-1, -1, 1, 1)


@pytest.mark.parametrize("view", VIEWS)
def test_zfail_counting_with_infinite_far_plane(view):
    pitch, eye = VIEWS[view]

    def scene(gl):
        gl.glClearStencil(0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(infinite_frustum(-0.4, 0.4, -0.3, 0.3, 0.5))
        occluders(gl, pitch, eye)
        count_zfail_two_pass(gl)
        darken_shadowed(gl)

    mesa, ours = compare(scene, width=80, height=60, stencil_levels=2, color_levels=2,
                         depth=False)
    # The count is 0 or 1 everywhere: the floor is either in the single volume or not.
    assert set(np.unique(mesa.stencil)) <= {0, 1}
    assert (mesa.stencil == 1).sum() > 50
