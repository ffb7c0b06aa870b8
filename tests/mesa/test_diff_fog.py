"""Fog against Mesa: LINEAR, EXP, EXP2 over a receding smooth-shaded floor and a tilted
quad, with and without texturing (fog comes after the texture environment), under the
alpha test path as well. The fog coordinate is |z_eye| on both sides (Mesa's default
GL_EYE_PLANE_ABSOLUTE_NV; the spec allows it for the eye distance)."""
import numpy as np
import pytest

from diffutil import compare

W, H = 64, 48


def scene_for(mode, textured=False, alpha_test=False):
    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-1, 1, -0.75, 0.75, 1, 30)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClearColor(0.2, 0.1, 0.0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
        gl.glFogfv(gl.GL_FOG_COLOR, (0.6, 0.7, 0.9, 1.0))
        gl.glFogf(gl.GL_FOG_DENSITY, 0.12)
        gl.glFogf(gl.GL_FOG_START, 2.0)
        gl.glFogf(gl.GL_FOG_END, 22.0)
        if textured:
            # A smooth (bilinear 2x2) texture: texel-boundary ties of NEAREST on the floor
            # are a matter of coordinate precision, tested elsewhere.
            img = np.array([[[255, 40, 0], [30, 200, 90]], [[0, 90, 255], [240, 240, 60]]], np.uint8)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
            gl.glEnable(gl.GL_TEXTURE_2D)
        if alpha_test:
            gl.glEnable(gl.GL_ALPHA_TEST)
            gl.glAlphaFunc(gl.GL_GREATER, 0.3)
        # Triangles, not a quad: the corner colours are not coplanar, and a quad's split is
        # not what this test is about.
        corners = ((-6, -1.2, (1, 0, 0, 1), 0, 0), (6, -1.2, (0, 1, 0, 0.2), 3, 0),
                   (6, -28, (0, 0, 1, 1), 3, 6), (-6, -28, (1, 1, 1, 0.6), 0, 6))
        gl.glBegin(gl.GL_TRIANGLES)
        for x, z, c, s, t in (corners[k] for k in (0, 1, 2, 0, 2, 3)):
            gl.glColor4f(*c)
            gl.glTexCoord2f(s, t)
            gl.glVertex3f(x, -1.5, z)
        gl.glEnd()
        gl.glPushMatrix()
        gl.glTranslatef(0.5, 0.5, -6)
        gl.glRotatef(50, 0, 1, 0)
        gl.glColor4f(1, 0.8, 0.2, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glTexCoord2f(0, 0)
        gl.glVertex3f(-3, -1, 0)
        gl.glTexCoord2f(1, 0)
        gl.glVertex3f(3, -1, 0)
        gl.glTexCoord2f(0.5, 1)
        gl.glVertex3f(0, 2, 0)
        gl.glEnd()
        gl.glPopMatrix()
    return scene


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
@pytest.mark.parametrize("textured", [False, True])
def test_fog_modes(mode, textured):
    compare(scene_for(mode, textured), color_tol=2, color_levels=16, stencil=False)


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP2"])
def test_fog_with_alpha_test(mode):
    compare(scene_for(mode, True, True), color_tol=2, color_levels=16, stencil=False)
