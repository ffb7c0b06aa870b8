"""glFog*: LINEAR, EXP, EXP2 (GL 1.1 3.10) with the fog coordinate |z_eye|; initial values,
queries, errors. C = f C_r + (1 - f) C_f with f clamped to [0, 1]; alpha is not fogged."""
import math

import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, read_rgba

FOG = (0.0, 1.0, 0.5, 1.0)


def _fogged(mode, z_eye, density=0.3, start=1.0, end=5.0):
    new_ctx(1, 1)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, 0, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, mode)
    glFogf(GL_FOG_DENSITY, density)
    glFogf(GL_FOG_START, start)
    glFogf(GL_FOG_END, end)
    glFogfv(GL_FOG_COLOR, FOG)
    glColor4f(1.0, 0.0, 0.0, 0.4)
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(x, y, -z_eye)
    glEnd()
    return read_rgba()[0, 0].astype(int)


@pytest.mark.parametrize("mode", [GL_LINEAR, GL_EXP, GL_EXP2])
@pytest.mark.parametrize("z", [0.5, 2.0, 4.0, 7.0])
def test_modes(mode, z):
    f = {GL_LINEAR: (5.0 - z) / 4.0, GL_EXP: math.exp(-0.3 * z), GL_EXP2: math.exp(-(0.3 * z) ** 2)}[mode]
    f = min(max(f, 0.0), 1.0)
    want = np.rint(np.array([f + (1 - f) * FOG[0], (1 - f) * FOG[1], (1 - f) * FOG[2], 0.4]) * 255)
    got = _fogged(mode, z)
    assert np.abs(got - want).max() <= 1, (got, want)


def test_initial_values_and_errors():
    new_ctx(1, 1)
    assert glGetIntegerv(GL_FOG_MODE) == GL_EXP
    assert glGetFloatv(GL_FOG_DENSITY) == 1.0
    assert glGetFloatv(GL_FOG_START) == 0.0
    assert glGetFloatv(GL_FOG_END) == 1.0
    assert np.allclose(glGetFloatv(GL_FOG_COLOR), 0.0)
    assert not glIsEnabled(GL_FOG)
    glFogiv(GL_FOG_MODE, [GL_LINEAR])
    assert glGetIntegerv(GL_FOG_MODE) == GL_LINEAR
    assert_raises_gl(GL_INVALID_ENUM, glFogi, GL_FOG_MODE, GL_NEAREST)
    assert_raises_gl(GL_INVALID_VALUE, glFogf, GL_FOG_DENSITY, -1.0)
    assert_raises_gl(GL_INVALID_ENUM, glFogf, GL_TEXTURE_ENV_MODE, 1.0)
