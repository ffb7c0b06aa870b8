"""Pixel rectangles against Mesa: the dissolve pattern (stencil pixels, then two scenes
under GL_LESS / GL_GEQUAL), stencil pixels under the write mask, RGBA pixels under the
alpha, stencil and depth tests, zoomed and flipped pixels, colour-index pixels through
pixel maps (the depth-complexity read-back), copies, depth pixels, bitmaps, unpacking.

Raster positions are kept at pixel corners (and zoomed edges away from pixel centres), so
the spec's covering rule picks the same pixels whatever a driver rounds."""
import numpy as np
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48
ys, xs = np.mgrid[0:20, 0:24]
# Alphas are 8 mod 16, so none lies near the alpha test's reference 0.5 (127.5 / 255), where
# the spec leaves the comparison's precision open.
IMG = np.stack([xs * 10, ys * 12, 255 - xs * 5 - ys * 4, ((40 + (xs * ys * 3) % 200) & 0xF0) | 8],
               -1).astype(np.uint8)
PATTERN = ((xs * 7 + ys * 13) % 5 < 2).astype(np.uint8) + 2 * ((xs + ys) % 3 == 0)


def _quad(gl, x0, y0, x1, y1, z=0.0, color=(1.0, 1.0, 1.0, 1.0)):
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _background(gl):
    ortho_window(gl, W, H)
    gl.glClearColor(0.1, 0.2, 0.3, 0.5)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def test_dissolve():
    """dissolve.c: a stencil pattern drawn as pixels, then one scene where the stencil is
    below a reference and another where it is not."""
    def scene(gl):
        _background(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glEnable(gl.GL_STENCIL_TEST)
        # The stencil test does not apply to stencil pixels: NEVER would otherwise kill them.
        gl.glStencilFunc(gl.GL_NEVER, 0, 0xFF)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glRasterPos2i(5, 7)
        gl.glPixelZoom(2.0, 2.0)
        gl.glDrawPixels(24, 20, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, PATTERN)
        gl.glPixelZoom(1.0, 1.0)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glStencilFunc(gl.GL_LESS, 1, 0xFF)
        _quad(gl, 0, 0, W, H, color=(0.9, 0.2, 0.1, 1.0))
        gl.glStencilFunc(gl.GL_GEQUAL, 1, 0xFF)
        _quad(gl, 0, 0, W, H, color=(0.1, 0.3, 0.9, 1.0))
    compare(scene, stencil_levels=3, color_levels=2)


def test_stencil_pixels_write_mask_and_scissor():
    def scene(gl):
        _background(gl)
        gl.glClearStencil(0xA5)
        gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glStencilMask(0x3C)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(8, 4, 30, 30)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_NEVER)     # no effect on stencil pixels
        gl.glRasterPos2i(3, 2)
        gl.glDrawPixels(24, 20, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, (PATTERN * 77).astype(np.uint8))
        gl.glRasterPos2i(30, 20)
        gl.glDrawPixels(24, 20, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_SHORT, (PATTERN * 0x1234 + 3).astype(np.uint16))
    compare(scene, stencil_levels=3, color_levels=1)


TESTS = {
    "alpha": lambda gl: (gl.glEnable(gl.GL_ALPHA_TEST), gl.glAlphaFunc(gl.GL_GREATER, 0.5)),
    "stencil": lambda gl: (gl.glEnable(gl.GL_STENCIL_TEST), gl.glStencilFunc(gl.GL_EQUAL, 1, 1),
                           gl.glStencilOp(gl.GL_ZERO, gl.GL_INCR, gl.GL_REPLACE)),
    "depth": lambda gl: (gl.glEnable(gl.GL_DEPTH_TEST), gl.glDepthFunc(gl.GL_LESS)),
    "depth-stencil": lambda gl: (gl.glEnable(gl.GL_DEPTH_TEST), gl.glEnable(gl.GL_STENCIL_TEST),
                                 gl.glStencilFunc(gl.GL_ALWAYS, 7, 0xFF),
                                 gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_REPLACE)),
    "blend": lambda gl: (gl.glEnable(gl.GL_BLEND), gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)),
}


@pytest.mark.parametrize("name", TESTS)
def test_rgba_pixels_through_fragment_tests(name):
    """RGBA pixels are fragments at the raster position's depth (z = 0 here: window 0.5)."""
    def scene(gl):
        _background(gl)
        # A stencil pattern and a nearer and a farther quad for the tests to see.
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _quad(gl, 10, 5, 30, 40, z=0.5, color=(0.2, 0.8, 0.2, 1.0))      # window depth 0.25: nearer
        _quad(gl, 30, 5, 50, 40, z=-0.5, color=(0.8, 0.8, 0.2, 1.0))     # 0.75: farther
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glDisable(gl.GL_DEPTH_TEST)
        TESTS[name](gl)
        gl.glRasterPos3f(20, 12, 0.0)
        gl.glDrawPixels(24, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)
    compare(scene, stencil_levels=2, color_levels=4)


# Zooms in multiples of 0.2 from an integer origin: no image edge falls on a pixel centre,
# where the owner is left open (llvmpipe samples a texture there and goes either way).
@pytest.mark.parametrize("zoom", [(2.0, 3.0), (1.4, 0.6), (-1.0, 1.0), (1.0, -1.0), (-2.2, -1.2), (0.4, 0.4)])
def test_zoom(zoom):
    def scene(gl):
        _background(gl)
        # An integer origin: Mesa rounds the raster position before zooming, the spec does
        # not (tests/gl/test_glPixelZoom.py); at integers both agree.
        gl.glWindowPos2i(30, 24)
        gl.glPixelZoom(*zoom)
        gl.glDrawPixels(24, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)
    compare(scene, stencil=False, color_levels=20)


def test_color_index_through_pixel_maps():
    """Depth complexity: the stencil read back and drawn as colour indices through I_TO_R/G/B/A."""
    def scene(gl):
        _background(gl)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        for k in range(4):
            _quad(gl, 4 + 9 * k, 3 + 5 * k, 30 + 8 * k, 30 + 4 * k)
        gl.glDisable(gl.GL_STENCIL_TEST)
        s = gl.glReadPixels(0, 0, W, H, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 8, [0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.5, 0.2])
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_G, 8, [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.5, 0.4])
        gl.glPixelMapuiv(gl.GL_PIXEL_MAP_I_TO_B, 4, [0, 0, 0, 0xFFFFFFFF])
        gl.glPixelMapusv(gl.GL_PIXEL_MAP_I_TO_A, 2, [0xFFFF, 0x8000])
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(0, 0)
        gl.glDrawPixels(W, H, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, s)
    compare(scene, stencil_levels=4, color_levels=4)


@pytest.mark.parametrize("kind", ["GL_COLOR", "GL_DEPTH", "GL_STENCIL"])
def test_copy_pixels(kind):
    def scene(gl):
        _background(gl)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_INCR, gl.GL_INCR, gl.GL_INCR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0); gl.glVertex3f(2, 2, 0.9)
        gl.glColor3f(0, 1, 0); gl.glVertex3f(30, 4, -0.3)
        gl.glColor3f(0, 0, 1); gl.glVertex3f(10, 26, 0.2)
        gl.glEnd()
        _quad(gl, 5, 5, 20, 15, z=0.1, color=(0.5, 0.5, 0.5, 1.0))
        gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        gl.glColor3f(0.3, 0.6, 0.9)
        gl.glRasterPos2i(34, 40)
        gl.glPixelZoom(1.0, -1.0)
        gl.glCopyPixels(0, 0, 30, 28, getattr(gl, kind))
        gl.glPixelZoom(1.0, 1.0)
        # Overlapping source and destination.
        gl.glRasterPos2i(4, 1)
        gl.glCopyPixels(0, 0, 30, 28, getattr(gl, kind))
    # llvmpipe copies depth through a float texture: up to 2 units of 24 off (the spec does
    # not fix the conversion's precision), so depth is compared within 4.
    compare(scene, stencil_levels=3, color_levels=4, depth_levels=3, depth_tol=4)


def test_depth_pixels():
    """Depth pixels are fragments with the raster colour; they pass the tests and write depth."""
    d = ((xs + 2 * ys) / 64.0).astype(np.float32)

    def scene(gl):
        _background(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        _quad(gl, 0, 0, 40, 30, z=0.0, color=(0.2, 0.8, 0.2, 1.0))     # depth 0.5
        gl.glColor4f(0.9, 0.1, 0.4, 1.0)
        gl.glRasterPos2i(20, 10)
        gl.glDrawPixels(24, 20, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, d)
        gl.glRasterPos2i(2, 26)
        gl.glDrawPixels(24, 20, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT,
                        (d.astype(np.float64) * 0xFFFFFFFF).astype(np.uint32))
    # As for copies: llvmpipe's float path is up to 2 units of 24 bits off the exact value.
    compare(scene, stencil=False, color_levels=3, depth_levels=10, depth_tol=4)


@pytest.mark.parametrize("case", ["rgb-align4", "rgb-align1", "luminance-ushort", "rgba-float", "rgba-uint"])
def test_formats_and_unpacking(case):
    w, h = 5, 7
    rng = np.random.default_rng(3)
    data = rng.integers(0, 256, size=(h, w, 4)).astype(np.uint8)

    def scene(gl):
        _background(gl)
        gl.glRasterPos2i(10, 10)
        gl.glPixelZoom(3.0, 3.0)
        if case == "rgb-align4":
            rows = [data[r, :, :3].tobytes() + b"\x00" for r in range(h)]   # 15 bytes + 1 pad
            gl.glDrawPixels(w, h, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"".join(rows))
        elif case == "rgb-align1":
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glDrawPixels(w, h, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data[..., :3].tobytes())
        elif case == "luminance-ushort":
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
            gl.glDrawPixels(w, h, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT, (data[..., 0].astype(np.uint16) * 257).tobytes())
        elif case == "rgba-float":
            gl.glDrawPixels(w, h, gl.GL_RGBA, gl.GL_FLOAT, (data / 255.0).astype(np.float32))
        else:
            gl.glDrawPixels(w, h, gl.GL_RGBA, gl.GL_UNSIGNED_INT, data.astype(np.uint32) * 0x01010101)
    compare(scene, stencil=False, color_levels=10)


def test_bitmap():
    """Bitmap bits drawn with the raster colour at floor(raster - origin), then the move."""
    bits = np.array([0b10110011, 0b01000000, 0b11111111, 0b00000001,
                     0b00011000, 0b10000001, 0b01111110, 0b00100100], np.uint8)

    def scene(gl):
        _background(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glColor3f(1.0, 0.5, 0.0)
        gl.glRasterPos2f(10.3, 12.6)
        for k in range(5):
            gl.glBitmap(10, 4, 1.0, 2.0, 11.0, 3.0, bits)
        gl.glColor3f(0.0, 1.0, 1.0)     # the raster colour stays the one latched by glRasterPos
        gl.glBitmap(0, 0, 0, 0, -40.0, 10.0, None)
        gl.glBitmap(8, 8, 0, 0, 0, 0, bits)
        gl.glRasterPos2f(50.0, 3.0)     # now it is cyan
        gl.glBitmap(8, 8, 0, 0, 0, 0, bits)
    compare(scene, stencil=False, color_levels=3)


def test_raster_position_transform_and_validity():
    def scene(gl):
        gl.glViewport(0, 0, W, H)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-1, 1, -0.75, 0.75, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.2, -0.1, -3.0)
        gl.glRotatef(20, 0, 1, 0)
        gl.glColor3f(0.2, 0.9, 0.4)
        gl.glRasterPos3f(-0.5, -0.4, 0.3)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDrawPixels(24, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, IMG)
        gl.glColor3f(1, 1, 1)
        gl.glRasterPos3f(0.0, 0.0, 5.0)        # behind the eye: invalid, nothing drawn
        gl.glDrawPixels(24, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.full_like(IMG, 255))
    compare(scene, stencil=False, color_levels=10, depth_levels=2)

