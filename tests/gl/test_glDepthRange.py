"""glDepthRange: z_w = n + (f - n) * (z_ndc + 1) / 2; n and f clamped to [0, 1] (GL 1.5, 2.11.1)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import full_quad, new_ctx, pixel_space, read_depth

W, H = 8, 6


def _range():
    return [float(v) for v in np.asarray(glGetDoublev(GL_DEPTH_RANGE)).ravel()]


def test_default(ctx):
    assert _range() == [0.0, 1.0]


@pytest.mark.parametrize("n, f, shown", [(-1.0, 2.0, [0.0, 1.0]), (0.25, 0.75, [0.25, 0.75]),
                                         (1.0, 0.0, [1.0, 0.0]), (1.5, -0.5, [1.0, 0.0]),
                                         (0.5, 0.5, [0.5, 0.5])])
def test_query_clamped(ctx, n, f, shown):
    glDepthRange(n, f)
    assert _range() == pytest.approx(shown, abs=1e-7)


@pytest.mark.parametrize("n, f", [(0.25, 0.75), (1.0, 0.0), (-1.0, 2.0), (0.0, 0.5), (0.5, 0.5)])
@pytest.mark.parametrize("z", [-1.0, -0.5, 0.0, 0.5, 1.0])
def test_window_depth(n, f, z):
    new_ctx(W, H)
    pixel_space()
    glDepthRange(n, f)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    full_quad(z=z)
    cn, cf = min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0)
    want = cn + (cf - cn) * (z + 1) / 2
    assert np.allclose(read_depth(), want, atol=2e-7), f"range ({n}, {f}) z_ndc {z}: {read_depth()[0, 0]} != {want}"
