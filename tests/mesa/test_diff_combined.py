"""One scene with the fixed-function stages together, against Mesa: per-vertex lighting
(a local light, specular), a mipmapped 2D texture under GL_MODULATE, linear and EXP fog,
texture coordinates generated (object-linear on a floor, sphere map on a sphere), all
drawn from display lists called under several modelviews.

The texture is smooth (low frequencies at every mip level), so the level-of-detail
approximation the spec allows (GL 1.1 3.8.5; llvmpipe takes derivatives per 2x2 quad)
moves colours by little; colour is compared within 2 steps (8-bit fixed-point filtering
in llvmpipe, float in glemu, lighting and fog rounding on top)."""
import numpy as np
import pytest

from diffutil import compare

W, H = 80, 60


def smooth_texture(n=16):
    y, x = np.mgrid[0:n, 0:n] / n
    img = np.stack([0.5 + 0.5 * np.cos(2 * np.pi * x), 0.5 + 0.5 * np.sin(2 * np.pi * y),
                    0.5 + 0.4 * np.cos(2 * np.pi * (x + y))], axis=-1)
    return np.rint(img * 255).astype(np.uint8)


def floor_list(gl, name):
    """A lit floor of 8 x 8 quads (normals up) whose s, t come from object-linear planes."""
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.25, 0.0, 0.05, 0.5))
    gl.glTexGenfv(gl.GL_T, gl.GL_OBJECT_PLANE, (0.0, 0.0, 0.25, 0.5))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.85, 0.8, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.4, 0.4, 0.4, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20)
    gl.glNormal3f(0, 1, 0)
    for i in range(8):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(9):
            x, z0, z1 = -4 + j, -4 + i, -3 + i
            gl.glVertex3f(x, 0, z1)
            gl.glVertex3f(x, 0, z0)
        gl.glEnd()
    gl.glEndList()


def sphere_list(gl, name):
    """A shiny sphere, sphere-mapped."""
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.8, 1.0, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 40)
    q = gl.gluNewQuadric()
    gl.gluSphere(q, 1.0, 20, 14)
    gl.gluDeleteQuadric(q)
    gl.glEndList()


CLEAR = (128, 140, 153)       # the clear colour, also the fog colour


def silhouettes(mesa, ours):
    """Pixels next to the background in Mesa's image. At a sphere's silhouette the normal is
    nearly perpendicular to the view, so the sphere-map coordinates change by a large part
    of the texture per pixel and float32 (llvmpipe) against float64 (glemu) picks visibly
    different texels: the spec does not ask for that precision."""
    bg = (np.abs(mesa.color[..., :3].astype(int) - CLEAR).max(axis=2) <= 1)
    near = bg.copy()
    near[1:] |= bg[:-1]
    near[:-1] |= bg[1:]
    near[:, 1:] |= bg[:, :-1]
    near[:, :-1] |= bg[:, 1:]
    return near & ~bg


# LINEAR_MIPMAP_LINEAR: with the NEAREST_* filters, texel and level ties (coordinate
# precision) would decide pixels, which test_diff_texture.py looks at on its own.
@pytest.mark.parametrize("fog_mode", ["GL_LINEAR", "GL_EXP"])
@pytest.mark.parametrize("min_f", ["GL_LINEAR_MIPMAP_LINEAR"])
def test_lit_textured_fogged_texgen_lists(fog_mode, min_f):
    img = smooth_texture()

    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClearColor(0.5, 0.55, 0.6, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 3.0, -2.0, 1.0))    # eye space, local
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.05)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, 16, 16, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_f))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
        gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.55, 0.6, 1))
        gl.glFogf(gl.GL_FOG_START, 3.0)
        gl.glFogf(gl.GL_FOG_END, 14.0)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.09)
        floor_list(gl, 1)
        sphere_list(gl, 2)
        # Looking down on the floor: at grazing angles the level of detail, which the
        # spec leaves approximate, would decide colours (test_diff_texture.py's subject).
        gl.glRotatef(35, 1, 0, 0)
        gl.glTranslatef(0, -4.0, -6)
        gl.glRotatef(15, 0, 1, 0)
        gl.glCallList(1)
        gl.glPushMatrix()
        gl.glTranslatef(1, 0, -8.5)              # the same floor again, farther: more fog
        gl.glCallList(1)
        gl.glPopMatrix()
        for x, z in ((-1.2, 0.5), (1.5, -2.0)):
            gl.glPushMatrix()
            gl.glTranslatef(x, 1.0, z)
            gl.glCallList(2)
            gl.glPopMatrix()

    # Colour only: exactdepth.py does not follow display lists or quadrics; depth of such
    # scenes is test_diff_lists.py's and test_diff_quadrics.py's subject.
    compare(scene, width=W, height=H, color_tol=2, color_levels=32, stencil=False, depth=False,
            ignore=silhouettes)
