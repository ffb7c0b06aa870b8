"""glClearColor: components clamped to [0, 1] (GL 1.5, 4.2.3), written converted to 8 bits.

Mesa 22 (GL 4.5 compat, fixed-point colour buffer) also shows the clamped values in the query.
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, read_rgba


def _cc():
    return [float(v) for v in np.asarray(glGetFloatv(GL_COLOR_CLEAR_VALUE)).ravel()]


def test_default(ctx):
    assert _cc() == [0.0, 0.0, 0.0, 0.0]
    glClear(GL_COLOR_BUFFER_BIT)
    assert (read_rgba() == 0).all()


@pytest.mark.parametrize("rgba, clamped, stored", [
    ((0.2, 0.4, 0.6, 0.8), (0.2, 0.4, 0.6, 0.8), (51, 102, 153, 204)),
    ((2.0, -1.0, 1.0, 0.0), (1.0, 0.0, 1.0, 0.0), (255, 0, 255, 0)),
    ((1 / 255, 254 / 255, 100.0, -0.001), (1 / 255, 254 / 255, 1.0, 0.0), (1, 254, 255, 0)),
])
def test_clamped_query_and_buffer(rgba, clamped, stored):
    new_ctx(8, 6)
    glClearColor(*rgba)
    assert _cc() == pytest.approx(clamped, abs=1e-6)
    glClear(GL_COLOR_BUFFER_BIT)
    assert (read_rgba() == stored).all(), read_rgba()[0, 0]


def test_conversion_to_eight_bits_is_near():
    """Any v in [0, 1] is stored as round(v * 255), allowing one step for a converter's rounding."""
    new_ctx(4, 4)
    for v in np.linspace(0.0, 1.0, 37):
        glClearColor(v, 1 - v, v * v, 0.5)
        glClear(GL_COLOR_BUFFER_BIT)
        got = read_rgba()[0, 0]
        want = np.array([v, 1 - v, v * v, 0.5]) * 255
        assert (np.abs(got - want) <= 1.0).all(), f"clear {v}: {got} vs {want}"


def test_no_alpha_planes_read_alpha_as_one():
    """GL 1.5 4.3.2: with no alpha bitplanes, A reads as 1.0."""
    new_ctx(4, 4, alpha_bits=0)
    assert int(glGetIntegerv(GL_ALPHA_BITS)) == 0
    glClearColor(0.0, 0.0, 0.0, 0.25)
    glClear(GL_COLOR_BUFFER_BIT)
    assert (read_rgba()[..., 3] == 255).all()
