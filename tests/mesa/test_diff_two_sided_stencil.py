"""Two-sided stencil: the depth-fail shadow volume of test_diff_infinite_volumes counted in
one pass, back faces incrementing and front faces decrementing, set up through
EXT_stencil_two_side (glActiveStencilFaceEXT) or GL 2.0's glStencil*Separate. Mesa's
stencil buffer is compared bit for bit, and it must equal the two-pass count (the
property the one-pass form promises). A depth-clamped variant replaces the infinite far
plane by an ordinary frustum with GL_DEPTH_CLAMP (the other robust setup)."""
import numpy as np
import pytest

from diffutil import compare
from oracle import run_mesa
from test_diff_infinite_volumes import (VIEWS, count_zfail_two_pass, darken_shadowed, infinite_frustum,
                                        occluders, volume)


def two_sided_ops(gl, how):
    """Back faces INCR_WRAP on depth fail, front faces DECR_WRAP, in one pass."""
    if how == "ext":
        gl.glEnable(gl.GL_STENCIL_TEST_TWO_SIDE_EXT)
        gl.glActiveStencilFaceEXT(gl.GL_BACK)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR_WRAP, gl.GL_KEEP)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilMask(0xFF)
        gl.glActiveStencilFaceEXT(gl.GL_FRONT)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_DECR_WRAP, gl.GL_KEEP)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    else:
        gl.glStencilFuncSeparate(gl.GL_FRONT_AND_BACK, gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_INCR_WRAP, gl.GL_KEEP)
        gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_DECR_WRAP, gl.GL_KEEP)


def make_scene(view, how, clamp=False):
    pitch, eye = VIEWS[view]

    def scene(gl):
        gl.glClearStencil(0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        if clamp:
            # A finite frustum whose near plane cuts the volume and whose far plane cuts the
            # floor: depth clamp keeps both in the count.
            gl.glLoadIdentity()
            gl.glFrustum(-0.4, 0.4, -0.3, 0.3, 0.5, 6.0)
            gl.glEnable(gl.GL_DEPTH_CLAMP)
        else:
            gl.glLoadMatrixf(infinite_frustum(-0.4, 0.4, -0.3, 0.3, 0.5))
        occluders(gl, pitch, eye)
        if how == "two_pass":
            count_zfail_two_pass(gl)
        else:
            two_sided_ops(gl, how)
            volume(gl)
        darken_shadowed(gl)     # front state: the rectangle faces the viewer
    return scene


@pytest.mark.parametrize("clamp", [False, True], ids=["infinite", "depth_clamp"])
@pytest.mark.parametrize("how", ["ext", "separate"])
@pytest.mark.parametrize("view", VIEWS)
def test_one_pass_zfail_volume(view, how, clamp):
    mesa, ours = compare(make_scene(view, how, clamp), width=80, height=60, stencil_levels=2,
                         color_levels=2, depth=False)
    assert set(np.unique(mesa.stencil)) <= {0, 1}
    assert (mesa.stencil == 1).sum() > 50
    two_pass = run_mesa(make_scene(view, "two_pass", clamp), width=80, height=60)
    assert (two_pass.stencil == mesa.stencil).all()


def test_two_side_disabled_uses_the_gl2_back_state():
    """EXT back state set but GL_STENCIL_TEST_TWO_SIDE_EXT off: back faces use the state
    glStencilFunc/Op set while the front face was active (both faces the same)."""
    def scene(gl):
        gl.glClearStencil(0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glActiveStencilFaceEXT(gl.GL_BACK)
        gl.glStencilFunc(gl.GL_ALWAYS, 9, 0xFF)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        gl.glActiveStencilFaceEXT(gl.GL_FRONT)
        gl.glStencilFunc(gl.GL_ALWAYS, 3, 0xFF)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((-0.9, -0.9), (-0.1, -0.9), (-0.5, 0.9)):      # front (CCW)
            gl.glVertex2f(x, y)
        for x, y in ((0.1, -0.9), (0.5, 0.9), (0.9, -0.9)):         # back (CW)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEnable(gl.GL_STENCIL_TEST_TWO_SIDE_EXT)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((0.2, -0.5), (0.5, 0.5), (0.8, -0.5)):         # back: now REPLACE 9
            gl.glVertex2f(x, y)
        gl.glEnd()

    mesa, ours = compare(scene, stencil_levels=3, color_levels=0, depth=False)
    assert set(np.unique(mesa.stencil)) == {0, 1, 9}
