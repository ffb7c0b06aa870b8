"""glGetIntegerv / glGetFloatv / glGetDoublev / glGetBooleanv and the conversions of GL 1.5 6.1.2:

- to boolean: zero -> GL_FALSE, anything else -> GL_TRUE;
- boolean to number: 1 / 0;
- integer to float: the value;
- float to integer: rounded to nearest, except RGBA colour components, DepthRange values,
  depth clear values and normal coordinates, which map [-1, 1] linearly onto
  [-2^31, 2^31 - 1]: i = ((2^32 - 1) c - 1) / 2.
Return shapes follow PyOpenGL: a scalar for one value, an array for several, 4x4 for matrices.
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, c_errors

INT_MAX = 2 ** 31 - 1


def linear(c):
    return ((2 ** 32 - 1) * c - 1) / 2


def ints(v):
    return [int(x) for x in np.asarray(v).ravel()]


def floats(v):
    return [float(x) for x in np.asarray(v).ravel()]


def bools(v):
    return [bool(x) for x in np.asarray(v).ravel()]


def test_integer_state_through_every_getter(ctx):
    assert int(glGetIntegerv(GL_STENCIL_BITS)) == 8
    assert float(glGetFloatv(GL_STENCIL_BITS)) == 8.0
    assert float(glGetDoublev(GL_STENCIL_BITS)) == 8.0
    assert bool(glGetBooleanv(GL_STENCIL_BITS)) is True
    assert bool(glGetBooleanv(GL_ACCUM_RED_BITS)) is False
    assert int(glGetIntegerv(GL_DEPTH_BITS)) == 24
    assert [int(glGetIntegerv(getattr(glemu, f"GL_{c}_BITS"))) for c in ("RED", "GREEN", "BLUE", "ALPHA")] == [8] * 4


def test_enum_state_as_float(ctx):
    assert float(glGetFloatv(GL_DEPTH_FUNC)) == float(GL_LESS)
    assert float(glGetDoublev(GL_STENCIL_FAIL)) == float(GL_KEEP)


def test_scalar_and_array_shapes(ctx):
    assert np.asarray(glGetIntegerv(GL_STENCIL_BITS)).shape in ((), (1,))
    assert np.asarray(glGetIntegerv(GL_VIEWPORT)).shape == (4,)
    assert np.asarray(glGetFloatv(GL_COLOR_CLEAR_VALUE)).shape == (4,)
    assert np.asarray(glGetFloatv(GL_DEPTH_RANGE)).shape == (2,)
    assert np.asarray(glGetDoublev(GL_MODELVIEW_MATRIX)).shape == (4, 4)
    assert np.asarray(glGetBooleanv(GL_COLOR_WRITEMASK)).shape == (4,)


def test_integers_to_float_and_boolean(ctx):
    glViewport(0, 0, 64, 48)
    assert floats(glGetFloatv(GL_VIEWPORT)) == [0.0, 0.0, 64.0, 48.0]
    assert floats(glGetDoublev(GL_VIEWPORT)) == [0.0, 0.0, 64.0, 48.0]
    assert bools(glGetBooleanv(GL_VIEWPORT)) == [False, False, True, True]
    glScissor(-3, 0, 5, 7)
    assert ints(glGetIntegerv(GL_SCISSOR_BOX)) == [-3, 0, 5, 7]
    assert bools(glGetBooleanv(GL_SCISSOR_BOX)) == [True, False, True, True]


def test_booleans_to_numbers(ctx):
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
    assert ints(glGetIntegerv(GL_COLOR_WRITEMASK)) == [1, 0, 1, 0]
    assert floats(glGetFloatv(GL_COLOR_WRITEMASK)) == [1.0, 0.0, 1.0, 0.0]
    glDepthMask(GL_FALSE)
    assert int(glGetIntegerv(GL_DEPTH_WRITEMASK)) == 0
    assert float(glGetDoublev(GL_DEPTH_WRITEMASK)) == 0.0
    glEnable(GL_DEPTH_TEST)
    assert int(glGetIntegerv(GL_DEPTH_TEST)) == 1


def test_colour_to_integer_maps_linearly(ctx):
    glClearColor(1.0, 0.0, 0.5, 0.25)
    got = ints(glGetIntegerv(GL_COLOR_CLEAR_VALUE))
    assert got[0] == INT_MAX and got[1] == 0
    assert abs(got[2] - linear(0.5)) <= 1 and abs(got[3] - linear(0.25)) <= 1


def test_negative_colour_to_integer(ctx):
    """The current colour is unclamped. -1.0 maps to the most negative integer, -2^31 (spec;
    Mesa 22 gives -2^31 + 1, from i = c * (2^31 - 1))."""
    glColor4f(-1.0, -0.5, 0.25, 1.0)
    got = ints(glGetIntegerv(GL_CURRENT_COLOR))
    assert got[0] == -2 ** 31
    assert abs(got[1] - linear(-0.5)) <= 1 and abs(got[2] - linear(0.25)) <= 1 and got[3] == INT_MAX


def test_depth_values_to_integer_map_linearly(ctx):
    glDepthRange(0.25, 0.5)
    got = ints(glGetIntegerv(GL_DEPTH_RANGE))
    assert abs(got[0] - linear(0.25)) <= 1 and abs(got[1] - linear(0.5)) <= 1
    glClearDepth(1.0)
    assert int(glGetIntegerv(GL_DEPTH_CLEAR_VALUE)) == INT_MAX
    glClearDepth(0.25)
    assert abs(int(glGetIntegerv(GL_DEPTH_CLEAR_VALUE)) - linear(0.25)) <= 1


def test_normal_to_integer_maps_linearly(ctx):
    glNormal3f(0.0, 0.6, -0.8)
    got = ints(glGetIntegerv(GL_CURRENT_NORMAL))
    assert got[0] == 0 or abs(got[0] - linear(0.0)) <= 1
    assert abs(got[1] - linear(0.6)) <= 2 ** 31 * 2 ** -23          # float32 storage allowed
    assert abs(got[2] - linear(-0.8)) <= 2 ** 31 * 2 ** -23


def test_other_floats_round_to_nearest(ctx):
    glLineWidth(2.6)
    assert int(glGetIntegerv(GL_LINE_WIDTH)) == 3
    glLineWidth(2.4)
    assert int(glGetIntegerv(GL_LINE_WIDTH)) == 2
    glPointSize(3.3)
    assert int(glGetIntegerv(GL_POINT_SIZE)) == 3
    assert float(glGetFloatv(GL_POINT_SIZE)) == pytest.approx(3.3)


def test_matrix_to_integer_rounds(ctx):
    """Matrices are not in the linear-mapping list, so they round. (Mesa 22 returns INT_MIN for
    every element here; the spec wins.)"""
    glScalef(2.6, 2.4, -1.7)
    glTranslatef(0.5, 1.5, -0.4)     # translation column (1.3, 3.6, 0.68)
    got = np.asarray(glGetIntegerv(GL_MODELVIEW_MATRIX)).reshape(4, 4)
    assert got.tolist() == [[3, 0, 0, 0], [0, 2, 0, 0], [0, 0, -2, 0], [1, 4, 1, 1]]


def test_floats_to_boolean(ctx):
    glClearColor(0.0, 0.5, 1.0, 0.001)
    assert bools(glGetBooleanv(GL_COLOR_CLEAR_VALUE)) == [False, True, True, True]
    glDepthRange(0.0, 0.5)
    assert bools(glGetBooleanv(GL_DEPTH_RANGE)) == [False, True]


def test_doubles_are_exact(ctx):
    glDepthRange(0.1, 0.7)
    assert floats(glGetDoublev(GL_DEPTH_RANGE)) == pytest.approx([0.1, 0.7], abs=1e-7)
    glTranslated(0.1, 0.2, 0.3)
    assert floats(glGetDoublev(GL_MODELVIEW_MATRIX))[12:15] == pytest.approx([0.1, 0.2, 0.3], abs=1e-7)


GETTERS = ["glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv"]


@pytest.mark.parametrize("getter", GETTERS)
@pytest.mark.parametrize("bad", [0x1234, 0x0000, 0x0500])
def test_bad_pname_invalid_enum(ctx, getter, bad):
    fn = getattr(glemu, getter)
    assert_raises_gl(GL_INVALID_ENUM, fn, bad)
    with c_errors():
        fn(bad)
        assert glGetError() == GL_INVALID_ENUM


def test_state_enum_values():
    assert (GL_STENCIL_FUNC, GL_STENCIL_VALUE_MASK, GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL,
            GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_REF, GL_STENCIL_WRITEMASK, GL_STENCIL_BITS,
            GL_STENCIL_CLEAR_VALUE) == (0x0B92, 0x0B93, 0x0B94, 0x0B95, 0x0B96, 0x0B97, 0x0B98, 0x0D57, 0x0B91)


def test_pixel_store_state(ctx):
    """GL 1.1 tables 6.17/6.18: alignments start at 4, the rest at 0 / GL_FALSE; each reads
    back what glPixelStorei set (GLUT's bitmap fonts save and restore the unpack six)."""
    names = (GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
             GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,
             GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT)
    initial = [0, 0, 0, 0, 0, 4] * 2
    assert [int(glGetIntegerv(n)) for n in names] == initial
    values = [1, 1, 7, 2, 3, 8, 1, 0, 5, 1, 9, 2]
    for n, v in zip(names, values):
        glPixelStorei(n, v)
    assert [int(glGetIntegerv(n)) for n in names] == values
    assert bool(glGetBooleanv(GL_PACK_SWAP_BYTES)) and not bool(glGetBooleanv(GL_UNPACK_LSB_FIRST))
    assert float(glGetFloatv(GL_UNPACK_ROW_LENGTH)) == 5.0
