"""Fog: glFogi/f/iv/fv (GL 1.1 3.10). The fog coordinate is |z_eye| (the spec allows it in
place of the eye distance; Mesa's default, GL_EYE_PLANE_ABSOLUTE_NV, uses it too), made per
vertex by GLState.flush and interpolated; the factor is computed per fragment."""
import numpy as np

from core import texture as T

from . import enums as E
from ._call import Fail, check_enum, gl_call, pad_vector

# Completes a shorter colour (see _call.pad_vector): the initial (0, 0, 0, 0), but alpha 1.
_OPAQUE_BLACK = (0.0, 0.0, 0.0, 1.0)

FOG_MODES = {E.GL_LINEAR: T.FOG_LINEAR, E.GL_EXP: T.FOG_EXP, E.GL_EXP2: T.FOG_EXP2}


class FogState:
    def __init__(self):
        self.mode = E.GL_EXP
        self.density = 1.0
        self.start = 0.0
        self.end = 1.0
        self.color = (0.0, 0.0, 0.0, 0.0)
        self.index = 0.0


def fog_state(st):
    fs = getattr(st, "_fog", None)
    if fs is None:
        fs = st._fog = FogState()
    return fs


def apply_pipeline_state(st, ps, col):
    from core import state as S
    fs = fog_state(st)
    i, f = ps.i, ps.f
    i[S.I_FOG] = 1
    i[S.I_FOG_MODE] = FOG_MODES[fs.mode]
    i[S.I_FOG_COL] = col
    f[S.F_FOG_DENSITY], f[S.F_FOG_START], f[S.F_FOG_END] = fs.density, fs.start, fs.end
    f[S.F_FOG_COLOR:S.F_FOG_COLOR + 4] = fs.color


def _set(st, pname, values):
    fs = fog_state(st)
    if pname == E.GL_FOG_MODE:
        fs.mode = check_enum(int(values[0]), FOG_MODES)
    elif pname == E.GL_FOG_DENSITY:
        if values[0] < 0:
            raise Fail(E.GL_INVALID_VALUE)
        fs.density = float(values[0])
    elif pname == E.GL_FOG_START:
        fs.start = float(values[0])
    elif pname == E.GL_FOG_END:
        fs.end = float(values[0])
    elif pname == E.GL_FOG_INDEX:
        fs.index = float(values[0])
    elif pname == E.GL_FOG_COLOR:
        fs.color = tuple(min(max(c, 0.0), 1.0) for c in pad_vector(values[:4], _OPAQUE_BLACK))
    else:
        raise Fail(E.GL_INVALID_ENUM)


@gl_call()
def glFogf(st, pname, param):
    if pname == E.GL_FOG_COLOR:
        raise Fail(E.GL_INVALID_ENUM)
    _set(st, pname, (param,))


glFogi = glFogf


@gl_call()
def glFogfv(st, pname, params):
    _set(st, pname, np.atleast_1d(np.asarray(params, np.float64)))


@gl_call()
def glFogiv(st, pname, params):
    v = np.atleast_1d(np.asarray(params, np.float64))
    if pname == E.GL_FOG_COLOR:
        v = v / 2147483647.0
    _set(st, pname, v)


__all__ = [n for n in dir() if n.startswith("glFog")]
