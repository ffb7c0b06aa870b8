"""glPolygonOffset and GL_POLYGON_OFFSET_FILL (GL 1.5, 3.5.5).

A polygon's window depth is moved by o = factor * max(|dz/dx|, |dz/dy|) + units * r,
constant over the polygon. r is implementation-defined; glemu takes Mesa's (two units
of the depth buffer: 2 / (2^24 - 1) here, measured in tests/mesa/test_diff_offset.py).
The offset applies to polygons only (points and lines are offset only when a polygon is
rasterized in point or line mode), and only while the mode's enable is on.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import c_errors, full_quad, new_ctx, pixel_space, read_depth

W, H = 16, 8
UNIT = 1.0 / ((1 << 24) - 1)
R = 2 * UNIT


def _depth_of(draw):
    glClearDepth(1.0)
    glClear(GL_DEPTH_BUFFER_BIT)
    draw()
    return read_depth()


def _setup():
    new_ctx(W, H)
    pixel_space()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)


def _slope_quad():
    # window depth = (z + 1) / 2 with z = -0.5 + 0.02 x: dz/dx = 0.01, dz/dy = 0
    glBegin(GL_QUADS)
    for x, y in ((0, 0), (W, 0), (W, H), (0, H)):
        glVertex3f(x, y, -0.5 + 0.02 * x)
    glEnd()


def test_defaults_and_queries():
    new_ctx(W, H)
    assert not glIsEnabled(GL_POLYGON_OFFSET_FILL)
    assert not glIsEnabled(GL_POLYGON_OFFSET_LINE)
    assert not glIsEnabled(GL_POLYGON_OFFSET_POINT)
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == pytest.approx(0.0)
    assert glGetFloatv(GL_POLYGON_OFFSET_UNITS) == pytest.approx(0.0)
    glPolygonOffset(-1.5, 3.0)
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == pytest.approx(-1.5)
    assert glGetFloatv(GL_POLYGON_OFFSET_UNITS) == pytest.approx(3.0)


@pytest.mark.parametrize("units", [1.0, -3.0, 50.0])
def test_units_on_flat_polygon(units):
    _setup()
    # z = 0.3 puts the depth off a rounding tie; each side is within 1/2 unit of exact
    base = _depth_of(lambda: full_quad(0.3))
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(0.0, units)
    moved = _depth_of(lambda: full_quad(0.3))
    assert np.allclose(moved - base, units * R, atol=1.01 * UNIT)


@pytest.mark.parametrize("factor", [2.0, -1.0])
def test_factor_scales_max_slope(factor):
    _setup()
    base = _depth_of(_slope_quad)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(factor, 0.0)
    moved = _depth_of(_slope_quad)
    assert np.allclose(moved - base, factor * 0.01, atol=1.01 * UNIT)


def test_disabled_has_no_effect():
    _setup()
    base = _depth_of(_slope_quad)
    glPolygonOffset(4.0, 100.0)
    assert np.array_equal(_depth_of(_slope_quad), base)


def test_fill_offset_leaves_lines_and_points():
    _setup()

    def prims():
        glBegin(GL_LINES)
        glVertex3f(0, 2.5, 0.0)
        glVertex3f(W, 2.5, 0.0)
        glEnd()
        glBegin(GL_POINTS)
        glVertex3f(3.5, 5.5, 0.0)
        glEnd()
    base = _depth_of(prims)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glEnable(GL_POLYGON_OFFSET_LINE)
    glEnable(GL_POLYGON_OFFSET_POINT)
    glPolygonOffset(1.0, 100.0)
    assert np.array_equal(_depth_of(prims), base)


def test_decal_wins_with_negative_offset():
    _setup()
    glDepthFunc(GL_LESS)
    glClear(GL_DEPTH_BUFFER_BIT)
    _slope_quad()
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(-1.0, -1.0)
    glColor3f(1, 0, 0)
    glDepthMask(GL_FALSE)
    glClear(GL_COLOR_BUFFER_BIT)
    _slope_quad()
    c = glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE)
    assert (np.frombuffer(bytes(np.asarray(c, np.uint8)), np.uint8).reshape(H, W, 4)[..., 0] == 255).all()


def test_offset_is_clamped_to_depth_range():
    _setup()
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(0.0, -1e9)
    assert np.allclose(_depth_of(full_quad), 0.0)


def test_invalid_inside_begin():
    new_ctx(W, H)
    with c_errors():
        glBegin(GL_TRIANGLES)
        glPolygonOffset(1.0, 1.0)
        glEnd()
        err = glGetError()
    assert err == GL_INVALID_OPERATION
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == pytest.approx(0.0)
