"""Line and polygon stipple against Mesa llvmpipe (GL 1.1 3.4.2, 3.5.2).

Polygon stipple: the 32x32 pattern is fixed to the window (x mod 32, y mod 32, from the
window's lower left corner), unpacked as bitmap data (GL_UNPACK_LSB_FIRST, alignment,
row length and skips apply), and masks filled polygons only: the fragments it removes
never reach the depth or stencil tests.

Line stipple: the counter restarts at each glBegin and at each GL_LINES segment and runs
on along strips and loops; each fragment of a thin line, and each column of a wide one,
takes bit floor(counter / factor) mod 16.
"""
import numpy as np
import pytest
from diffutil import compare, ortho_window

W, H = 64, 48

# A pattern without symmetry: distinct in every row and column, so bit order, row order
# and the origin all show.
PATTERN = bytes(((r * 37 + c * 91 + (r * c) % 7) * 13 + 5) % 256 for r in range(32) for c in range(4))


def clear(gl):
    ortho_window(gl, W, H)
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def shapes(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), c in (((1, 1), (1, 0, 0)), ((60, 5), (0, 1, 0)), ((20, 46), (0, 0, 1))):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColor3f(1, 1, 0.5)
    gl.glRectf(40, 20, 63, 47)


@pytest.mark.parametrize("lsb", [0, 1])
def test_polygon_stipple(lsb):
    def scene(gl):
        clear(gl)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, lsb)
        gl.glPolygonStipple(PATTERN)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        shapes(gl)
    compare(scene, width=W, height=H)


def test_polygon_stipple_is_fixed_to_the_window():
    """A viewport offset moves the polygons, not the pattern; lines, points and pixel
    rectangles are not stippled."""
    def scene(gl):
        clear(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glViewport(7, 3, W, H)
        shapes(gl)
        gl.glViewport(0, 0, W, H)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(0.5, 30.5)
        gl.glVertex2f(63.5, 38.5)
        gl.glEnd()
        gl.glPointSize(5)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(10.5, 40.5)
        gl.glEnd()
        gl.glRasterPos2i(30, 2)
        gl.glDrawPixels(6, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(96)))
    compare(scene, width=W, height=H, stencil=False)


def test_polygon_stipple_unpack_state():
    """Row length, skips and alignment apply to the pattern as to bitmap data."""
    big = bytes((k * 29 + 3) % 256 for k in range(40 * 8))

    def scene(gl):
        clear(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 48)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 3)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 5)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
        gl.glPolygonStipple(big)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        shapes(gl)
    compare(scene, width=W, height=H, stencil=False)


def test_polygon_stipple_with_polygon_mode():
    """Only filled polygons are stippled: faces drawn in line mode are not.

    With both faces in GL_LINE. (Where one face is filled and the other not, llvmpipe
    stipples the line-mode edges as well; the spec does not, and glemu follows the spec.)"""
    def scene(gl):
        clear(gl)
        gl.glPolygonStipple(PATTERN)
        gl.glEnable(gl.GL_POLYGON_STIPPLE)
        shapes(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(0, 1, 1)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((4.3, 20.6), (4.3, 44.2), (36.7, 44.2), (36.7, 20.6)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(scene, width=W, height=H, stencil=False)


def get_stipple(gl):
    """glGetPolygonStipple into a 128-byte buffer. PyOpenGL 3.1's wrapper fails on every
    form (its size converter is broken), so Mesa is called through the raw binding."""
    buf = np.zeros(128, np.uint8)
    if isinstance(gl.glGetPolygonStipple, type(lambda: 0)):
        gl.glGetPolygonStipple(buf)
    else:
        from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple
        glGetPolygonStipple(buf)
    return buf.tobytes()


def test_get_polygon_stipple_round_trip():
    from diffutil import glemu_only, mesa_only

    def scene(gl):
        gl.glPolygonStipple(PATTERN)
        for lsb in (1, 0):
            gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, lsb)
            scene.out.append(get_stipple(gl))
    scene.out = []
    mesa_only(scene)
    mesa = scene.out
    scene.out = []
    glemu_only(scene)
    assert mesa[1] == PATTERN
    assert scene.out == mesa


# --- line stipple ---------------------------------------------------------------------

def lines_scene(mode, pts, factor, pattern, width, begins=1):
    def scene(gl):
        clear(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(factor, pattern)
        gl.glLineWidth(width)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)   # stippled-out fragments touch nothing
        # begins > 1: the same vertices split over several glBegin/glEnd pairs, each of
        # which restarts the counter.
        per = -(-len(pts) // begins)
        for b in range(begins):
            gl.glBegin(getattr(gl, mode))
            for k, p in enumerate(pts[b * per:(b + 1) * per]):
                gl.glColor3f(1, 0.3 + 0.05 * k, 0.2)
                gl.glVertex2f(*p)
            gl.glEnd()
    return scene


# Ends off pixel centres, so a segment's length is not a whole number of pixels: Mesa
# counts ceil(major extent) per segment and gives each fragment the count of the unit of
# distance its diamond exit lies in (the spec's one count per fragment agrees where
# segments join at pixel centres; the spec lets the counter follow the implementation's
# fragments).
STRIP = [(2.2, 5.3), (13.7, 9.1), (30.4, 6.2), (33.1, 25.8), (60.3, 40.2)]
CENTRED = [(2.5, 5.5), (13.5, 5.5), (30.5, 5.5), (30.5, 20.5), (52.5, 31.2)]
REVERSED = [(60.1, 40.3), (13.7, 30.1), (10.4, 6.2)]
LINES = [(2.2, 5.3), (13.7, 9.1), (13.7, 12.1), (40.4, 16.2), (3.1, 25.8), (60.3, 40.2)]
LOOP = [(5.2, 5.3), (50.7, 9.1), (40.4, 40.2), (8.1, 30.8)]


@pytest.mark.parametrize("factor,pattern", [(1, 0x3F1D), (3, 0x3F1D), (2, 0x0F0F), (1, 0xAAAA)])
@pytest.mark.parametrize("pts", [STRIP, CENTRED, REVERSED], ids=["strip", "centred", "reversed"])
def test_line_strip_stipple(pts, factor, pattern):
    compare(lines_scene("GL_LINE_STRIP", pts, factor, pattern, 1), width=W, height=H)


@pytest.mark.parametrize("factor", [1, 3])
def test_lines_restart_per_segment(factor):
    compare(lines_scene("GL_LINES", LINES, factor, 0x3F1D, 1), width=W, height=H)


@pytest.mark.parametrize("factor", [1, 3])
def test_line_strip_restarts_at_each_begin(factor):
    compare(lines_scene("GL_LINE_STRIP", STRIP + REVERSED, factor, 0x3F1D, 1, begins=3), width=W, height=H)


def test_line_loop_stipple_continues_to_the_closing_segment():
    compare(lines_scene("GL_LINE_LOOP", LOOP, 3, 0x3F1D, 1), width=W, height=H)


@pytest.mark.parametrize("width", [2, 3])
@pytest.mark.parametrize("pts", [CENTRED, REVERSED], ids=["centred", "reversed"])
def test_wide_line_stipple(pts, width):
    """A wide line's column is one count: runs start and stop in the thin line's columns."""
    compare(lines_scene("GL_LINE_STRIP", pts, 2, 0x0F0F, width), width=W, height=H)


POLYS = {
    "triangles": ("GL_TRIANGLES", [(5.2, 5.3), (30.7, 6.1), (15.4, 30.2), (35.2, 10.3), (60.7, 12.1), (45.4, 44.2)]),
    "strip": ("GL_TRIANGLE_STRIP", [(5.2, 5.3), (8.1, 40.8), (30.7, 9.1), (32.4, 42.2), (58.1, 6.3)]),
    "quad": ("GL_QUADS", [(5.2, 5.3), (50.7, 9.1), (58.4, 40.2), (8.1, 35.8)]),
    "polygon": ("GL_POLYGON", [(5.2, 5.3), (50.7, 9.1), (58.4, 30.2), (30.1, 44.6), (4.3, 30.3)]),
}


@pytest.mark.parametrize("name", [
    "triangles", "strip",
    "quad", "polygon",
])
def test_polygon_mode_line_stipple(name):
    """Edges of polygons drawn in GL_LINE mode are stippled lines; Mesa restarts the counter
    at each polygon (each triangle of GL_TRIANGLES and of a strip) and runs it on along that
    polygon's edges in its edge order."""
    mode, pts = POLYS[name]

    def scene(gl):
        clear(gl)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glLineStipple(1, 0x0F0F)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(getattr(gl, mode))
        for p in pts:
            gl.glVertex2f(*p)
        gl.glEnd()
    compare(scene, width=W, height=H, stencil=False)


def test_line_stipple_in_display_list_and_attrib():
    def scene(gl):
        clear(gl)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glLineStipple(2, 0x33F0)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glEndList()
        gl.glPushAttrib(gl.GL_LINE_BIT)
        gl.glCallList(1)
        gl.glBegin(gl.GL_LINE_STRIP)
        for p in CENTRED:
            gl.glVertex2f(*p)
        gl.glEnd()
        gl.glPopAttrib()
        gl.glBegin(gl.GL_LINES)          # unstippled again
        gl.glVertex2f(1.5, 44.5)
        gl.glVertex2f(60.5, 44.5)
        gl.glEnd()
    compare(scene, width=W, height=H, stencil=False)
