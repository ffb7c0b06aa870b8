"""glTexCoord*: the current texture coordinates (s, t, r, q); missing ones are t = r = 0,
q = 1; integer forms take the values as they are (no scaling, unlike colours)."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx


@pytest.mark.parametrize("name, args, want", [
    ("glTexCoord1i", (3,), [3, 0, 0, 1]),
    ("glTexCoord1fv", ([0.5],), [0.5, 0, 0, 1]),
    ("glTexCoord2iv", ([2, -1],), [2, -1, 0, 1]),
    ("glTexCoord3s", (1, 2, 3), [1, 2, 3, 1]),
    ("glTexCoord3dv", (np.array([0.25, 0.5, 0.75]),), [0.25, 0.5, 0.75, 1]),
    ("glTexCoord4i", (1, 2, 3, 4), [1, 2, 3, 4]),
    ("glTexCoord4sv", ([5, 6, 7, 8],), [5, 6, 7, 8]),
])
def test_forms_set_the_current_coordinates(name, args, want):
    new_ctx(4, 4)
    globals()[name](*args)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), want)
