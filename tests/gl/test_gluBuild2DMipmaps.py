"""gluBuild2DMipmaps: every level down to 1x1, each the libGLU box halving of the previous
((a + b + c + d + 2) / 4; (a + b) / 2 once a side is 1), compared with Mesa's libGLU by
sampling each level through GL_NEAREST_MIPMAP_NEAREST on axis-aligned quads."""
import numpy as np
import pytest

import sys, os  # noqa: E401
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "mesa"))
from diffutil import compare  # noqa: E402

from glhelpers import new_ctx  # noqa: E402
from glemu import *  # noqa: F401,F403,E402
from glemu import texture as _tex  # noqa: E402


def test_levels_are_libglu_halvings():
    new_ctx(8, 8)
    rng = np.random.default_rng(2)
    img = rng.integers(0, 256, (4, 8, 3), dtype=np.uint8)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    assert gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 8, 4, GL_RGB, GL_UNSIGNED_BYTE, img.tobytes()) == 0
    obj = _tex.texture_state(_current_state()).current()
    assert sorted(obj.levels) == [0, 1, 2, 3]
    a = img.astype(int)
    l1 = (a[0::2, 0::2] + a[0::2, 1::2] + a[1::2, 0::2] + a[1::2, 1::2] + 2) // 4
    l2 = (l1[0::2, 0::2] + l1[0::2, 1::2] + l1[1::2, 0::2] + l1[1::2, 1::2] + 2) // 4   # 1x2
    l3 = (l2[:, 0::2] + l2[:, 1::2]) // 2
    for lev, want in ((0, a), (1, l1), (2, l2), (3, l3)):
        got = np.rint(obj.levels[lev][..., :3] * 255).astype(int)
        assert got.shape[:2] == want.shape[:2]
        assert (got == want).all(), lev
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 1     # the caller's unpack state is restored


def _current_state():
    from glemu import context
    return context.current().state


@pytest.mark.parametrize("size", [(8, 8), (16, 4), (6, 5)])
def test_matches_mesa(size):
    """Each level shown on its own quad (REPLACE, NEAREST_MIPMAP_NEAREST; an axis-aligned
    quad per minification step, so successive quads show successive levels). (6, 5) goes through libGLU's scaling to 8 x 4."""
    w, h = size
    img = np.random.default_rng(5).integers(0, 256, (h, w, 4), dtype=np.uint8)

    def scene(gl):
        gl.glViewport(0, 0, 64, 48)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 64, 0, 48, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        # Level 0 magnified 4x (one quad), then a quad per level L >= 1 with lambda = L - 0.25.
        gl.glBegin(gl.GL_QUADS)
        for x0, y0, x1, y1, s1 in ((0, 0, 32, 24, 1.0),) + tuple(
                (34 + 7 * (L - 1), 30, 34 + 7 * (L - 1) + 6, 36, 6 * 2 ** (L - 0.25) / 16) for L in (1, 2, 3, 4)):
            for x, y, s, t in ((x0, y0, 0, 0), (x1, y0, s1, 0), (x1, y1, s1, s1), (x0, y1, 0, s1)):
                gl.glTexCoord2f(s, t)
                gl.glVertex2f(x, y)
        gl.glEnd()

    compare(scene, color_tol=1, color_levels=4, stencil=False)
