"""Depth clamp (ARB_depth_clamp / NV_depth_clamp, GL 3.2): primitives are not clipped by
the near and far planes, and fragment depth is clamped to the depth range. The shadow
volume use: caps and sides that poke through the near plane still count. Compared with
Mesa llvmpipe: stencil bit for bit, depth within a unit (or judged against the exact
depth where llvmpipe's float32 setup strays, see diffutil)."""
import pytest

from diffutil import compare


def perspective(gl, near=1.0, far=10.0):
    gl.glViewport(0, 0, 64, 48)            # also tells exactdepth's recorder the window
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.4, 0.4, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def slanted_quads(gl):
    """A quad from in front of the near plane (z = -0.3) to beyond the far plane
    (z = -14), and a triangle lying wholly in front of the near plane."""
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-1.0, -0.345, -0.3)      # a planar trapezoid: y = -0.3 + 0.15 z
    gl.glVertex3f(0.4, -0.345, -0.3)
    gl.glVertex3f(3.0, -2.4, -14.0)
    gl.glVertex3f(-5.0, -2.4, -14.0)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.2, 0.0, -0.5)
    gl.glVertex3f(0.2, 0.05, -0.6)
    gl.glVertex3f(0.0, 0.2, -0.4)
    gl.glEnd()


def crossing_eye_plane(gl):
    """Triangles with vertices behind the eye (eye z > 0: clip w < 0): only the part in
    front of the eye is drawn; the w = 0 crossing must stay finite."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.6, -0.5, -3.0)
    gl.glVertex3f(0.5, -0.4, -2.0)
    gl.glVertex3f(0.1, -0.3, 2.0)
    gl.glVertex3f(0.3, 0.3, 1.0)
    gl.glVertex3f(-0.4, 0.2, -5.0)
    gl.glVertex3f(0.6, 0.1, -12.0)
    gl.glEnd()


def lines_and_points(gl):
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-0.3, 0.3, -0.2)
    gl.glVertex3f(0.3, 0.25, -20.0)
    gl.glVertex3f(-0.5, -0.1, -0.5)
    gl.glVertex3f(0.4, -0.2, -0.5)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.05, 0.05, -0.5)     # in front of the near plane
    gl.glVertex3f(-0.5, -0.5, -30.0)    # beyond the far plane
    gl.glVertex3f(0.0, 0.0, 0.5)        # behind the eye: discarded
    gl.glEnd()


SHAPES = {"slanted": slanted_quads, "eye_plane": crossing_eye_plane, "lines_points": lines_and_points}


@pytest.mark.parametrize("clamp", [True, False], ids=["clamp", "clip"])
@pytest.mark.parametrize("depth_range", [(0.0, 1.0), (0.2, 0.7), (0.9, 0.1)], ids=["full", "narrow", "reversed"])
@pytest.mark.parametrize("shape", SHAPES)
def test_depth_clamp_counts_and_clamps(shape, depth_range, clamp):
    def scene(gl):
        gl.glClearStencil(0)
        gl.glClearDepth(0.5)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glDepthRange(*depth_range)
        perspective(gl)
        if clamp:
            gl.glEnable(gl.GL_DEPTH_CLAMP)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glColor3f(0.9, 0.6, 0.3)
        SHAPES[shape](gl)

    # The long line's depth is steep (2^21 units over 30 pixels): llvmpipe's float32 strays
    # by up to 3 there, clamped or clipped alike, and exactdepth does not judge lines.
    mesa, ours = compare(scene, width=64, height=48, stencil_levels=2, color_levels=2,
                         depth_tol=3 if shape == "lines_points" else 1)
    if clamp:
        lo, hi = sorted(depth_range)
        assert mesa.depth.min() >= int(lo * 0xFFFFFF) - 1 and mesa.depth.max() <= int(hi * 0xFFFFFF) + 1
