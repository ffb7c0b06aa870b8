"""glColor{3,4}{f,d,ub}[v]: the current colour and what it draws (GL 1.5, 2.7 and 2.14).

Unsigned-byte components map c -> c / 255 (so 255 -> 1.0); glColor3 sets alpha to 1.
The current colour is not clamped when specified (Mesa 22 agrees: glColor4f(2, -1, ...) reads
back as given); the rasterized colour is clamped to [0, 1].
"""
import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403

from glhelpers import full_quad, new_ctx, pixel_space, read_rgba


def _current():
    return [float(c) for c in np.asarray(glGetFloatv(GL_CURRENT_COLOR)).ravel()]


def test_default_is_white(ctx):
    assert _current() == [1.0, 1.0, 1.0, 1.0]


FLOAT_CASES = [("glColor3f", (0.25, 0.5, 0.75), [0.25, 0.5, 0.75, 1.0]),
               ("glColor3d", (0.25, 0.5, 0.75), [0.25, 0.5, 0.75, 1.0]),
               ("glColor4f", (0.25, 0.5, 0.75, 0.125), [0.25, 0.5, 0.75, 0.125]),
               ("glColor4d", (0.25, 0.5, 0.75, 0.125), [0.25, 0.5, 0.75, 0.125]),
               ("glColor3ub", (255, 128, 0), [1.0, 128 / 255, 0.0, 1.0]),
               ("glColor4ub", (255, 128, 0, 1), [1.0, 128 / 255, 0.0, 1 / 255])]


@pytest.mark.parametrize("name, args, want", FLOAT_CASES + [(n + "v", a, w) for n, a, w in FLOAT_CASES],
                         ids=[c[0] for c in FLOAT_CASES] + [c[0] + "v" for c in FLOAT_CASES])
def test_sets_current_colour(ctx, name, args, want):
    fn = getattr(glemu, name)
    if name.endswith("v"):
        fn(list(args))
    else:
        fn(*args)
    assert _current() == pytest.approx(want, abs=1e-6)


@pytest.mark.parametrize("name, args, drawn", [("glColor3ub", (255, 128, 7), (255, 128, 7, 255)),
                                               ("glColor4ub", (0, 1, 254, 77), (0, 1, 254, 77)),
                                               ("glColor4f", (1.0, 0.0, 1.0, 0.2), (255, 0, 255, 51)),
                                               ("glColor3d", (0.2, 0.4, 0.6), (51, 102, 153, 255)),
                                               ("glColor4f", (2.0, -1.0, 0.2, 1.0), (255, 0, 51, 255))])
def test_drawn_colour(name, args, drawn):
    new_ctx(4, 4)
    pixel_space()
    getattr(glemu, name)(*args)
    full_quad()
    assert (read_rgba() == drawn).all(), read_rgba()[0, 0]


def test_unclamped_current_colour(ctx):
    glColor4f(2.0, -1.0, 0.5, 1.0)
    assert _current() == [2.0, -1.0, 0.5, 1.0]


def test_v_forms_take_numpy(ctx):
    glColor4ubv(np.array([255, 0, 51, 255], np.uint8))
    assert _current() == pytest.approx([1.0, 0.0, 0.2, 1.0], abs=1e-6)
    glColor3fv(np.array([0.5, 0.25, 0.0], np.float32))
    assert _current() == pytest.approx([0.5, 0.25, 0.0, 1.0], abs=1e-6)


@pytest.mark.parametrize("name, values, want", [
    ("glColor3bv", [127, -128, 0], [1.0, -1.0, 1 / 255, 1.0]),
    ("glColor4sv", [32767, 0, -32768, 32767], [1.0, 1 / 65535, -1.0, 1.0]),
    ("glColor3iv", [2 ** 31 - 1, 0, -2 ** 31], [1.0, 1 / (2 ** 32 - 1), -1.0, 1.0]),
    ("glColor3usv", [65535, 0, 13107], [1.0, 0.0, 0.2, 1.0]),
    ("glColor4uiv", [2 ** 32 - 1, 0, 0, 2 ** 32 - 1], [1.0, 0.0, 0.0, 1.0]),
])
def test_integer_v_forms_scale_as_scalar_forms(ctx, name, values, want):
    globals()[name](values)
    assert _current() == pytest.approx(want, abs=1e-6)


def test_integer_query_maps_linearly(ctx):
    """GL 1.5 6.1.2: colour components read as integers map [-1, 1] linearly onto the integer range."""
    glColor4ub(255, 128, 0, 255)
    got = [int(v) for v in np.asarray(glGetIntegerv(GL_CURRENT_COLOR)).ravel()]
    assert got[0] == 2 ** 31 - 1 and got[2] == 0 and got[3] == 2 ** 31 - 1
    # allowing for float32 storage of the colour (Mesa: 1077952639, 64 above the exact value)
    assert abs(got[1] - ((2 ** 32 - 1) * 128 / 255 - 1) / 2) <= 2 ** 31 * 2 ** -23


def test_colour_per_vertex_is_latched_at_glVertex():
    new_ctx(8, 4)
    pixel_space()
    glShadeModel(GL_FLAT)
    glBegin(GL_QUADS)
    glColor3f(1, 0, 0)
    glVertex2f(0, 0)
    glVertex2f(8, 0)
    glVertex2f(8, 4)
    glColor3f(0, 0, 1)          # the 4th vertex (provoking for GL_QUADS) is blue
    glVertex2f(0, 4)
    glColor3f(0, 1, 0)          # after the last vertex: no effect on this quad
    glEnd()
    assert (read_rgba()[..., :3] == (0, 0, 255)).all()
    assert _current()[:3] == [0.0, 1.0, 0.0]
