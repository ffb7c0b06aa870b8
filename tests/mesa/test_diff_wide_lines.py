"""Wide (and thin) lines on integer and half-integer coordinates against llvmpipe, pixel
for pixel: widths 1..10 and fractional ones, sixteen directions, ends on pixel edges,
centres and quarters, stippled too, as the red book's lines.c draws them (glLineWidth(5)
between integer coordinates: the line's middle lies exactly between two pixel centres).

llvmpipe draws a line as a parallelogram (lp_setup_line.c; core/points_lines.py
llvmpipe_line_quad): which of two rows equally near the line it covers, and which end
pixels, follows from its diamond-exit end shifts and its fill convention, not from a
rule the spec states. Every scene is compared on stencil (the fragment count, bit for
bit: each pixel once), colour (smooth, within 1 step) and depth.

The window is 64x64 with glOrtho(0, 64, 0, 64): llvmpipe's float32 transform returns
these coordinates exactly (tests/mesa/test_diff_primitives.py explains why 64x48 does
not for every decimal).
"""
import pytest

from diffutil import compare, ortho_window

W = H = 64
DIRECTIONS = [(20, 0), (0, 20), (-20, 0), (0, -20), (20, 20), (-20, 20), (20, -20), (-20, -20),
              (20, -7), (7, 20), (-7, -20), (-20, 7), (13, 5), (5, -13), (-13, -5), (-5, 13)]
# Where the first end lies relative to the pixel grid (added to (30, 30)).
OFFSETS = {"edges": (0.0, 0.0), "centres": (0.5, 0.5), "quarters": (0.25, 0.25),
           "edge_x_centre_y": (0.0, 0.5), "centre_x_edge_y": (0.5, 0.0)}


def lines_scene(width, segments, stipple=None, mode="GL_LINES"):
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_ALWAYS)
        gl.glLineWidth(width)
        if stipple:
            gl.glEnable(gl.GL_LINE_STIPPLE)
            gl.glLineStipple(*stipple)
        gl.glBegin(getattr(gl, mode))
        for k, (x, y) in enumerate(segments):
            gl.glColor3f(0.2 + 0.1 * (k % 8), 1.0 - 0.1 * (k % 8), 0.5)
            gl.glVertex3f(x, y, 0.25 - 0.05 * (k % 8))
        gl.glEnd()
    return scene


def compare_lines(width, segments, stipple=None, mode="GL_LINES"):
    compare(lines_scene(width, segments, stipple, mode), width=W, height=H, stencil_levels=2, color_levels=2)


@pytest.mark.parametrize("offset", list(OFFSETS))
@pytest.mark.parametrize("width", [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 1.5, 2.5, 4.5])
def test_wide_lines_equal_llvmpipe(width, offset):
    ox, oy = OFFSETS[offset]
    for dx, dy in DIRECTIONS:
        a = (30 + ox, 30 + oy)
        compare_lines(width, [a, (a[0] + dx, a[1] + dy)])


@pytest.mark.parametrize("stipple", [(1, 0x0F0F), (3, 0x00FF), (2, 0xAAAA), (1, 0x1C47)])
@pytest.mark.parametrize("width", [1, 2, 3, 5, 8])
def test_stippled_wide_lines_equal_llvmpipe(width, stipple):
    """gallium's stipple stage cuts the line into its "on" runs of whole pixels, each drawn
    as a line of its own (so each run has its own ends)."""
    for off in (0.0, 0.5, 0.25):
        for dx, dy in DIRECTIONS[::2] + [(17.3, 4.1)]:
            a = (30 + off, 30 + off)
            compare_lines(width, [a, (a[0] + dx, a[1] + dy)], stipple)


def lines_c_scene(gl):
    """The red book's lines.c display() in its own 400x150 window (gluOrtho2D(0, w, 0, h)
    in its reshape): stippled and wide lines between integer coordinates, pixel edges."""
    gl.glViewport(0, 0, 400, 150)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluOrtho2D(0.0, 400.0, 0.0, 150.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glColor3f(1.0, 1.0, 1.0)

    def line(x1, y1, x2, y2):     # lines.c's drawOneLine
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(x1, y1)
        gl.glVertex2f(x2, y2)
        gl.glEnd()
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x0101)
    line(50.0, 125.0, 150.0, 125.0)
    gl.glLineStipple(1, 0x00FF)
    line(150.0, 125.0, 250.0, 125.0)
    gl.glLineStipple(1, 0x1C47)
    line(250.0, 125.0, 350.0, 125.0)
    gl.glLineWidth(5.0)
    gl.glLineStipple(1, 0x0101)
    line(50.0, 100.0, 150.0, 100.0)
    gl.glLineStipple(1, 0x00FF)
    line(150.0, 100.0, 250.0, 100.0)
    gl.glLineStipple(1, 0x1C47)
    line(250.0, 100.0, 350.0, 100.0)
    gl.glLineWidth(1.0)
    gl.glLineStipple(1, 0x1C47)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(7):
        gl.glVertex2f(50.0 + i * 50.0, 75.0)
    gl.glEnd()
    for i in range(6):
        line(50.0 + i * 50.0, 50.0, 50.0 + (i + 1) * 50.0, 50.0)
    gl.glLineStipple(5, 0x1C47)
    line(50.0, 25.0, 350.0, 25.0)


def test_lines_c_equals_llvmpipe():
    compare(lines_c_scene, width=400, height=150, stencil_levels=2, color_levels=2, depth=False)


@pytest.mark.parametrize("mode", ["GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("width", [1, 3, 6])
def test_wide_strips_on_the_grid_equal_llvmpipe(mode, width):
    """Joints of strips and loops on integer and half-integer vertices: the stencil counts
    where consecutive segments overlap, bit for bit."""
    pts = [(8, 8), (40, 8), (40.5, 30.5), (20, 50), (8.5, 30), (56, 56), (56, 20.5)]
    compare_lines(width, pts, mode=mode)
    compare_lines(width, pts, stipple=(2, 0x3F1D), mode=mode)


@pytest.mark.parametrize("width", [2, 5])
def test_wide_lines_cut_by_the_window_equal_llvmpipe(width):
    """A line the window's edge cuts ends there (gallium clips lines against the view
    volume, not a guard band): nothing of its width beyond the cut shows."""
    segs = [(-10, 20), (30, 20), (50, 70), (50, 30), (60, 62.5), (70, 62.5), (10, 65), (60, 63)]
    compare_lines(width, segs)
