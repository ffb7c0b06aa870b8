"""Textured quads against Mesa: filters, wraps, environment modes, base formats, mipmaps,
perspective, the texture matrix and flat shading.

llvmpipe filters in 8-bit fixed point (weights quantised to 1/256), glemu in float: colour
is compared within 2 steps. Mipmap level selection (lambda) is left by the spec to the
implementation within bounds (GL 1.1 3.8.5: rho may be approximated, and llvmpipe takes
derivatives per 2x2 quad); scenes that depend on it are compared with a looser bound on a
minimum fraction of pixels that still fails for a wrong level or filter."""
import numpy as np
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48


def checker(n, m, seed=1, comps=4):
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (m, n, comps), dtype=np.uint8)


def setup_texture(gl, img, fmt=None, internal=None, min_f="GL_NEAREST", mag_f="GL_NEAREST",
                  wrap="GL_REPEAT", env="GL_MODULATE"):
    h, w, c = img.shape
    fmt = fmt or {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB, 4: gl.GL_RGBA}[c]
    internal = internal if internal is not None else c
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_f))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, getattr(gl, wrap))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
    gl.glEnable(gl.GL_TEXTURE_2D)
    return tex


def quad(gl, x0, y0, x1, y1, s0, t0, s1, t1, colors=None):
    colors = colors or [(1, 1, 1, 1)] * 4
    gl.glBegin(gl.GL_QUADS)
    for (x, y, s, t), c in zip(((x0, y0, s0, t0), (x1, y0, s1, t0), (x1, y1, s1, t1), (x0, y1, s0, t1)), colors):
        gl.glColor4f(*c)
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


GRADIENT = [(1, 0.2, 0.4, 1), (0.3, 1, 0.5, 0.6), (0.2, 0.4, 1, 0.2), (1, 1, 0.3, 0.8)]


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
def test_filter_wrap(filt, wrap):
    """An 8x4 texture magnified over the window with coordinates beyond [0, 1]. The quad's
    edges are at pixel boundaries, so coordinates at pixel centres are not at texel ties."""
    img = checker(8, 4)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        setup_texture(gl, img, min_f=filt, mag_f=filt, wrap=wrap, env="GL_REPLACE")
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 1.0))
        quad(gl, 0, 0, W, H, -0.61, -0.33, 1.57, 1.41)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND"])
@pytest.mark.parametrize("fmt", ["GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_RGB", "GL_RGBA", "GL_ALPHA",
                                 "GL_INTENSITY"])
def test_env_modes(env, fmt):
    """Each environment over each base format, on a smooth-shaded quad, with blending on so
    the alpha result shows in the colour."""
    comps = {"GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2, "GL_RGB": 3, "GL_RGBA": 4, "GL_ALPHA": 1,
             "GL_INTENSITY": 1}[fmt]
    img = checker(4, 4, seed=3, comps=comps)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0.1, 0.3, 0.5, 0.7)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        data_fmt = gl.GL_ALPHA if fmt == "GL_ALPHA" else gl.GL_LUMINANCE if fmt == "GL_INTENSITY" else None
        setup_texture(gl, img, fmt=data_fmt, internal=getattr(gl, fmt), env=env)
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.9, 0.1, 0.6, 0.3))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        quad(gl, 0, 0, W, H, 0, 0, 1, 1, GRADIENT)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_alpha_test_sees_texture_alpha():
    """Texturing precedes the alpha test: texels with alpha < 0.5 are discarded."""
    img = checker(8, 8, seed=5)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        setup_texture(gl, img, env="GL_MODULATE")
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.5)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        quad(gl, 0, 0, W, H, 0, 0, 1, 1)

    compare(scene, color_tol=2, color_levels=8)


def test_flat_shading_keeps_texcoords_smooth():
    img = checker(8, 8, seed=7)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glShadeModel(gl.GL_FLAT)
        setup_texture(gl, img, min_f="GL_LINEAR", mag_f="GL_LINEAR", env="GL_MODULATE")
        quad(gl, 0, 0, W, H, 0, 0, 1, 1, GRADIENT)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_texture_matrix():
    img = checker(8, 8, seed=8)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        setup_texture(gl, img, env="GL_REPLACE")
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glTranslatef(0.25, 0.1, 0)
        gl.glScalef(2, 1.5, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(gl, 0, 0, W / 2, H, 0.01, 0.01, 0.99, 0.99)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()          # no flush in between: the first quad keeps its matrix
        gl.glMatrixMode(gl.GL_MODELVIEW)
        quad(gl, W / 2, 0, W, H, 0.01, 0.01, 0.99, 0.99)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_incomplete_texture_disables_texturing():
    """The default min filter needs mipmaps: with only level 0 the texture is incomplete and
    the quad keeps its vertex colours."""
    img = checker(8, 8, seed=9)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        setup_texture(gl, img, min_f="GL_NEAREST_MIPMAP_LINEAR")
        quad(gl, 0, 0, W, H, 0, 0, 1, 1, GRADIENT)

    compare(scene, color_levels=8, stencil=False)


def perspective_floor(gl, w, h, y0=0):
    gl.glViewport(0, y0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 50)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_QUADS)
    for x, z, s, t in ((-6, -1.2, 0, 0), (6, -1.2, 6, 0), (6, -40, 6, 20), (-6, -40, 0, 20)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1.5, z)
    gl.glEnd()


def test_perspective_floor_nearest():
    """A receding floor (as dinoshade's) magnified near the viewer: perspective-correct s, t."""
    img = checker(16, 16, seed=11)

    def scene(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        setup_texture(gl, img, min_f="GL_LINEAR", mag_f="GL_LINEAR", env="GL_REPLACE")
        perspective_floor(gl, W, H)

    # Far rows are minified below a texel per pixel: LINEAR without mipmaps aliases, and
    # llvmpipe's 8-bit weights change which side of a texel boundary wins there.
    mesa, ours = compare(scene, color_tol=255, color_levels=8, stencil=False)
    d = np.abs(mesa.color.astype(int) - ours.color.astype(int)).max(axis=2)
    near = d[:H // 3]
    assert (near <= 2).mean() > 0.97, f"near rows: {(near > 2).sum()} pixels differ by more than 2"


def mip_levels(gl, n, seed=13):
    """Explicit levels of distinct flat colours, so the chosen level shows."""
    rng = np.random.default_rng(seed)
    size = n
    level = 0
    while size >= 1:
        c = rng.integers(0, 256, 4, dtype=np.uint8)
        img = np.broadcast_to(c, (size, size, 4)).copy()
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        img.tobytes())
        size //= 2
        level += 1


@pytest.mark.parametrize("min_f", ["GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
                                   "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"])
def test_mipmap_levels(min_f):
    """Quads of one texture at several minifications (1/1 .. 1/16): each must take the
    level(s) Mesa takes. Lambda is implementation-approximated: 90% of pixels within 3 steps."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        mip_levels(gl, 32)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_f))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        # 12x12 pixel quads showing 32 * k texels across: lambda = log2(32 k / 12)
        for n, k in enumerate((0.5, 1, 1.5, 2, 3)):
            quad(gl, 12 * n, 0, 12 * n + 12, 12, 0, 0, k, k)
        perspective_floor(gl, W, H - 12, 12)

    mesa, ours = compare(scene, color_tol=255, color_levels=5, stencil=False)
    d = np.abs(mesa.color.astype(int) - ours.color.astype(int)).max(axis=2)
    # Between-level blends carry the lambda approximation straight into the colour: llvmpipe
    # takes lambda per 2x2 quad from finite differences and its own log2, which on the
    # perspective floor moves the fraction by up to ~0.2. A wrong level differs by tens of
    # steps (the levels are random colours); the affine quads, where finite differences are
    # exact, are held to a tighter bound.
    linear = min_f.endswith("MIPMAP_LINEAR")
    quads = d[:12, :60]
    assert (quads <= (12 if linear else 3)).mean() > 0.95, f"quads: {(quads > 3).sum()} pixels differ"
    tol = 40 if linear else 3
    assert (d <= tol).mean() > 0.93, f"{(d > tol).sum()} pixels differ by more than {tol}"


# --- 1D textures and borders -----------------------------------------------------------------
def texture_1d(gl, img, min_f="GL_NEAREST", mag_f="GL_NEAREST", wrap="GL_REPEAT", border=0):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, img.shape[0], border, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    img.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, min_f))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, getattr(gl, mag_f))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, getattr(gl, wrap))
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)     # must not matter
    gl.glTexParameterfv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 1.0))
    gl.glEnable(gl.GL_TEXTURE_1D)


@pytest.mark.parametrize("filt", ["GL_NEAREST", "GL_LINEAR"])
@pytest.mark.parametrize("wrap", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])
def test_1d_filter_wrap(filt, wrap):
    """An 8-texel 1D texture with s beyond [0, 1] and t far outside it (t is ignored)."""
    img = checker(8, 1)[0]

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        texture_1d(gl, img, filt, filt, wrap)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        quad(gl, 0, 0, W, H, -0.61, -2.3, 1.57, 3.1, GRADIENT)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_1d_mipmaps_sub_image_and_2d_precedence():
    """A mipmapped 1D texture minified on a perspective floor; then a 2D texture enabled
    as well takes precedence on a second quad; glTexSubImage1D changes a texel run."""
    def scene(gl):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for lev in range(4):
            img = checker(8 >> lev, 1, seed=20 + lev)[0]
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glTexImage1D(gl.GL_TEXTURE_1D, lev, gl.GL_RGBA, 8 >> lev, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            img.tobytes())
        gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 2, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([250, 5, 120] * 3))
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        ortho_window(gl, W, H)
        # s runs over 1 texel per pixel for level 0, then 2, 4, 8 per pixel in bands of rows
        for band in range(4):
            quad(gl, 0, 6 * band, W, 6 * band + 6, 0.0, 0.0, (W / 8) * (1 << band) + 0.001, 1.0)
        setup_texture(gl, checker(2, 2, seed=9), env="GL_REPLACE")      # binds and enables 2D
        quad(gl, 0, 30, W, H, 0, 0, 1, 1)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


@pytest.mark.parametrize("case", ["nearest_clamp", "linear_clamp_to_edge", "linear_repeat",
                                  "linear_clamp_border_as_colour"])
def test_border_where_llvmpipe_agrees(case):
    """llvmpipe strips a texture's border at upload (Mesa's StripTextureBorder: the border
    texels are dropped, GL_TEXTURE_BORDER reads 0) and GL_CLAMP + LINEAR then blends with the
    border colour; the spec (and glemu) blends with the border texels. The scenes here
    check the inner texels' addressing where the two cannot differ: NEAREST, CLAMP_TO_EDGE
    and REPEAT never read the border; for CLAMP + LINEAR the border texels are made equal
    to the border colour. tests/gl/test_glTexImage2D.py tests the border blend itself."""
    filt = "GL_NEAREST" if case == "nearest_clamp" else "GL_LINEAR"
    wrap = {"nearest_clamp": "GL_CLAMP", "linear_clamp_to_edge": "GL_CLAMP_TO_EDGE",
            "linear_repeat": "GL_REPEAT", "linear_clamp_border_as_colour": "GL_CLAMP"}[case]
    img = checker(10, 6, seed=31)         # 8 x 4 inside a border of 1
    bc = np.array([51, 230, 102, 255], np.uint8)
    if case == "linear_clamp_border_as_colour":
        img[0, :] = img[-1, :] = bc
        img[:, 0] = img[:, -1] = bc

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 10, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
        for p, v in ((gl.GL_TEXTURE_MIN_FILTER, filt), (gl.GL_TEXTURE_MAG_FILTER, filt),
                     (gl.GL_TEXTURE_WRAP_S, wrap), (gl.GL_TEXTURE_WRAP_T, wrap)):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, getattr(gl, v))
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, bc / 255.0)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glEnable(gl.GL_TEXTURE_2D)
        quad(gl, 0, 0, W, H, -0.61, -0.33, 1.57, 1.41)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_copy_tex_sub_image_2d():
    """glCopyTexSubImage2D replaces a texel block from the framebuffer, then the texture
    is drawn over the window."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0.1, 0.2, 0.3, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        setup_texture(gl, checker(8, 8, seed=41), env="GL_REPLACE")
        gl.glDisable(gl.GL_TEXTURE_2D)
        quad(gl, 2, 3, 5, 6, 0, 0, 1, 1, [(0.9, 0.5, 0.1, 1)] * 4)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 2, 0, 0, 6, 5)
        gl.glEnable(gl.GL_TEXTURE_2D)
        quad(gl, 0, 0, W, H, 0, 0, 1, 1)

    compare(scene, color_tol=2, color_levels=8, stencil=False)


def test_push_pop_texture_bit():
    """glPushAttrib(GL_TEXTURE_BIT) saves the enables, the bindings, the bound objects'
    filters, wraps and border colour, the environment and texgen; what is drawn after the
    pop shows the saved state (the image changed in between stays changed)."""
    img = checker(8, 8, seed=51)

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        tex = setup_texture(gl, img, min_f="GL_LINEAR", mag_f="GL_LINEAR", wrap="GL_CLAMP", env="GL_MODULATE")
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.1, 1.0))
        gl.glPushAttrib(gl.GL_TEXTURE_BIT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.0, 0.0, 1.0, 1.0))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 2, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes([255] * 16))
        other = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, other)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glPopAttrib()
        assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == tex
        quad(gl, 0, 0, W, H, -0.3, -0.2, 1.3, 1.2, GRADIENT)

    compare(scene, color_tol=2, color_levels=8, stencil=False)
