"""gluPickMatrix, gluProject, gluUnProject, gluGetString, gluCheckExtension, gluScaleImage
and gluBuild1DMipmaps against Mesa's libGLU (9.0) through PyOpenGL: the same calls on
both, the results compared (gluBuild1DMipmaps through the levels it draws).

With explicit float64 matrices both sides compute in float64 (libGLU inverts by
cofactors, glemu by LU): results agree to 1e-9. With the defaults, the matrices come from
the GL state, which Mesa keeps in float32 and glemu in float64: results agree to float32's
error (1e-4 in window pixels, 1e-6 in depth and object units). gluPickMatrix is compared
as the projection matrix it leaves (float32 factors on both sides).
"""
import numpy as np
import pytest

from oracle import requires_mesa, run_glemu, run_mesa

VIEWPORT = (3, 5, 50, 40)
POINTS = [(0.3, -0.2, 0.4), (-1.0, 0.5, 2.0), (0.0, 0.0, 0.0), (2.0, 1.0, -3.0)]
MODEL = np.array([[0.9, 0.1, -0.3, 0.0], [-0.2, 0.8, 0.4, 0.0], [0.3, -0.4, 0.7, 0.0], [0.5, -1.0, -6.0, 1.0]])
PROJ = np.array([[1.2, 0, 0, 0], [0, 1.6, 0, 0], [0.1, -0.05, -1.2, -1], [0, 0, -2.2, 0]])


def run_both(scene):
    out = {}

    def capture(side):
        def wrapped(gl):
            out[side] = scene(gl)
        return wrapped
    run_mesa(capture("mesa"))
    run_glemu(capture("glemu"))
    return out["mesa"], out["glemu"]


def setup_view(gl):
    gl.glViewport(*VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(55.0, 1.25, 0.5, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(1, 2, 6, 0, 0, 0, 0, 1, 0)


def try_call(fn, *args):
    try:
        return tuple(fn(*args))
    except ValueError:
        return "failed"


@requires_mesa
def test_project_unproject_explicit_matrices():
    def scene(gl):
        proj = [try_call(gl.gluProject, *p, MODEL, PROJ, VIEWPORT) for p in POINTS]
        unproj = [try_call(gl.gluUnProject, *w, MODEL, PROJ, VIEWPORT)
                  for w in ((10.0, 20.0, 0.5), (3.0, 5.0, 0.0), (52.5, 44.9, 0.999))]
        bad = [try_call(gl.gluProject, 0, 0, 0, np.eye(4), np.zeros((4, 4)), VIEWPORT),
               try_call(gl.gluUnProject, 1, 1, 1, np.eye(4), np.zeros((4, 4)), VIEWPORT)]
        return proj, unproj, bad
    mesa, ours = run_both(scene)
    assert mesa[2] == ours[2] == ["failed", "failed"]
    for m, g in zip(mesa[0] + mesa[1], ours[0] + ours[1]):
        assert np.allclose(m, g, rtol=1e-9, atol=1e-9), (m, g)


@requires_mesa
def test_project_unproject_current_state():
    def scene(gl):
        setup_view(gl)
        proj = [gl.gluProject(*p) for p in POINTS]
        unproj = [gl.gluUnProject(*w) for w in proj]
        return proj, unproj
    mesa, ours = run_both(scene)
    for m, g in zip(mesa[0], ours[0]):
        assert np.allclose(m[:2], g[:2], atol=1e-4) and abs(m[2] - g[2]) < 1e-6, (m, g)
    for m, g in zip(mesa[1], ours[1]):
        assert np.allclose(m, g, atol=1e-5), (m, g)


@requires_mesa
@pytest.mark.parametrize("pick", [(10.3, 20.7, 3.0, 5.0), (40.0, 10.0, 1.0, 1.0), (3.0, 5.0, 50.0, 40.0),
                                  (20.0, 20.0, 0.0, 4.0)])
def test_pick_matrix(pick):
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.gluPickMatrix(*pick, VIEWPORT)
        gl.gluPerspective(55.0, 1.25, 0.5, 30.0)
        return np.asarray(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), np.float64).reshape(4, 4)
    mesa, ours = run_both(scene)
    assert np.allclose(mesa, ours, rtol=1e-6, atol=1e-6), (mesa, ours)


@requires_mesa
def test_strings():
    def scene(gl):
        return (gl.gluGetString(gl.GLU_VERSION), gl.gluGetString(gl.GLU_EXTENSIONS) is not None,
                gl.gluGetString(5), gl.gluCheckExtension(b"GLU_EXT_a", b"GLU_EXT_ab GLU_EXT_a"),
                gl.gluCheckExtension(b"GLU_EXT", b"GLU_EXT_ab"), gl.gluCheckExtension(b"x", b""))
    mesa, ours = run_both(scene)
    # GLU_EXTENSIONS itself differs: Mesa lists its NURBS extensions, which glemu lacks.
    assert mesa == ours


# --- gluScaleImage, gluBuild1DMipmaps ---------------------------------------------------------
SCALE_TYPES = {0x1401: np.uint8, 0x1403: np.uint16, 0x1406: np.float32}


@requires_mesa
@pytest.mark.parametrize("sizes", [((5, 3), (8, 4)), ((8, 8), (4, 4)), ((7, 5), (3, 2)), ((3, 2), (7, 5)),
                                   ((6, 4), (3, 9)), ((1, 5), (3, 2))])
@pytest.mark.parametrize("types", [(0x1401, 0x1401), (0x1403, 0x1403), (0x1406, 0x1406), (0x1401, 0x1406)])
def test_scale_image(sizes, types):
    """libGLU computes the filter in float32, glemu in float64: enlarged images may differ
    by one 16-bit step (one ushort, or 1/65535 as a float; ubyte results agree)."""
    (wi, hi), (wo, ho) = sizes
    tin, tout = types
    rng = np.random.default_rng(wi * 10 + hi)
    data = (rng.random(wi * hi * 4).astype(np.float32) if tin == 0x1406 else
            rng.integers(0, np.iinfo(SCALE_TYPES[tin]).max + 1, wi * hi * 4).astype(SCALE_TYPES[tin]))

    def scene(gl):
        out = np.full(wo * ho * 4 * 4 + 16, 3, np.uint8)       # room to spare: nothing past the image is written
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        r = gl.gluScaleImage(gl.GL_RGBA, wi, hi, tin, data, wo, ho, tout, out)
        return r, out
    (mr, mout), (gr, gout) = run_both(scene)
    assert mr == gr == 0
    n = wo * ho * 4 * np.dtype(SCALE_TYPES[tout]).itemsize
    assert np.array_equal(mout[n:], gout[n:])
    a = mout[:n].view(SCALE_TYPES[tout]).astype(np.float64)
    b = gout[:n].view(SCALE_TYPES[tout]).astype(np.float64)
    step = 1.0 / 65535 if tout == 0x1406 else 1.0
    tol = 0 if tout == 0x1401 else step * 1.001
    assert np.abs(a - b).max() <= tol


@requires_mesa
@pytest.mark.parametrize("width", [8, 6, 1, 5])   # 6 and 5: scaled to 8 and 4 first
def test_build1d_mipmaps(width):
    """Each level shown on its own strip (REPLACE, NEAREST_MIPMAP_NEAREST, lambda = L - 0.25
    on strip L), level 0 magnified; compared as colour buffers."""
    from diffutil import compare as compare_buffers
    row = np.random.default_rng(width).integers(0, 256, (width, 4), dtype=np.uint8)

    def scene(gl):
        gl.glViewport(0, 0, 64, 48)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, 64, 0, 48, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        assert gl.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGBA, width, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                    row.tobytes()) == 0
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glBegin(gl.GL_QUADS)
        strips = [(0, 0, 32, 20, 1.0)] + [(34, 2 + 8 * (L - 1), 40, 8 + 8 * (L - 1), 6 * 2 ** (L - 0.25) / 8)
                                          for L in range(1, 5)]
        for x0, y0, x1, y1, s1 in strips:
            for x, y, s in ((x0, y0, 0), (x1, y0, s1), (x1, y1, s1), (x0, y1, 0)):
                gl.glTexCoord1f(s)
                gl.glVertex2f(x, y)
        gl.glEnd()

    # A 1-texel texture has one colour: the scene then shows it and the background only.
    compare_buffers(scene, color_tol=1, color_levels=2 if width == 1 else 3, stencil=False, depth=False)
