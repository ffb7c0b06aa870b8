"""glEnable(GL_DEPTH_CLAMP) (ARB_depth_clamp, NV_depth_clamp: same value 0x864F): the near
and far clip planes are off and fragment depth is clamped to the depth range. Primitives
crossing the eye plane (w = 0) are still drawn only where w > 0."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, read_depth, read_stencil


def _setup():
    new_ctx()
    glViewport(0, 0, 16, 16)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)


def _square(z, half=None):
    h = -z if half is None else half            # covers the window at eye depth -z
    glBegin(GL_QUADS)
    for x, y in ((-h, -h), (h, -h), (h, h), (-h, h)):
        glVertex3f(x, y, z)
    glEnd()


def test_default_query_and_extensions():
    new_ctx()
    assert not glIsEnabled(GL_DEPTH_CLAMP)
    assert GL_DEPTH_CLAMP == GL_DEPTH_CLAMP_NV == 0x864F
    glEnable(GL_DEPTH_CLAMP_NV)
    assert glIsEnabled(GL_DEPTH_CLAMP) and int(glGetIntegerv(GL_DEPTH_CLAMP)) == 1
    ext = glGetString(GL_EXTENSIONS).split()
    assert b"GL_ARB_depth_clamp" in ext and b"GL_NV_depth_clamp" in ext


@pytest.mark.parametrize("z", [-0.5, -20.0], ids=["before_near", "beyond_far"])
def test_geometry_outside_near_and_far_is_drawn_only_with_the_clamp(z):
    _setup()
    _square(z)
    assert (read_stencil() == 0).all()
    glEnable(GL_DEPTH_CLAMP)
    _square(z)
    assert (read_stencil() == 1).all()


@pytest.mark.parametrize("near, far", [(0.0, 1.0), (0.25, 0.75), (0.8, 0.3)])
def test_depth_is_clamped_to_the_depth_range(near, far):
    _setup()
    glEnable(GL_DEPTH_CLAMP)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glDepthRange(near, far)
    glViewport(0, 0, 8, 16)
    _square(-0.5)                               # in front of the near plane: depth = near
    glViewport(8, 0, 8, 16)
    _square(-20.0)                              # beyond the far plane: depth = far
    d = read_depth()
    assert np.allclose(d[:, :8], near, atol=1e-6) and np.allclose(d[:, 8:], far, atol=1e-6)


def test_points_and_lines_outside_near_and_far():
    _setup()
    glEnable(GL_DEPTH_CLAMP)
    glBegin(GL_POINTS)
    glVertex3f(0.0, 0.0, -0.5)
    glVertex3f(0.0, 0.0, 0.5)                   # behind the eye: not drawn
    glEnd()
    glBegin(GL_LINES)
    glVertex3f(-10.0, -5.0, -20.0)
    glVertex3f(10.0, -5.0, -20.0)
    glEnd()
    s = read_stencil()
    # The point at the window centre; the line at eye depth 20 spans ndc x -0.5..0.5, y -0.25:
    # window y = 6, a pixel edge, where llvmpipe's line rule takes the row below (row 5).
    assert s.sum() == 1 + 8 and s[8, 8] == 1 and (s[5, 4:12] == 1).all()


def test_triangle_crossing_the_eye_plane_is_cut_at_w_zero():
    """Two vertices in front of the eye, one behind it: the drawn part is the triangle's
    part in front of the eye, finite, and the same however the vertices are ordered."""
    _setup()
    glEnable(GL_DEPTH_CLAMP)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    tri = [(-1.0, -1.0, -2.0), (1.0, -1.0, -2.0), (0.0, 1.0, 1.0)]
    glBegin(GL_TRIANGLES)
    for v in tri:
        glVertex3f(*v)
    glEnd()
    first = read_stencil().copy()
    d = read_depth()
    assert first.max() == 1 and 20 < first.sum() < 256
    assert np.isfinite(d).all() and d.min() >= 0.0 and d.max() <= 1.0
    glClear(GL_STENCIL_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    for v in tri[1:] + tri[:1]:
        glVertex3f(*v)
    glEnd()
    assert (read_stencil() == first).all()


def test_vertex_at_the_eye_point():
    """A vertex at the eye (clip x = y = w = 0) gives no division by zero. Such a triangle
    is seen edge-on (its plane holds the eye): at most a sliver of the bottom row."""
    _setup()
    glEnable(GL_DEPTH_CLAMP)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glBegin(GL_TRIANGLES)
    glVertex3f(0.0, 0.0, 0.0)
    glVertex3f(-3.0, -3.0, -3.0)
    glVertex3f(3.0, -3.0, -3.0)
    glEnd()
    glBegin(GL_LINES)
    glVertex3f(0.0, 0.0, 0.0)
    glVertex3f(1.0, 1.0, -5.0)
    glEnd()
    s = read_stencil()
    d = read_depth()
    assert not s[1:].any() and np.isfinite(d).all()


def test_push_attrib_saves_it_with_transform_and_enable_bits():
    new_ctx()
    for bit in (GL_TRANSFORM_BIT, GL_ENABLE_BIT):
        glPushAttrib(bit)
        glEnable(GL_DEPTH_CLAMP)
        glPopAttrib()
        assert not glIsEnabled(GL_DEPTH_CLAMP)
