"""Texture coordinate generation: glTexGen{i,f,d}{,v}, glGetTexGen{iv,fv,dv} (GL 1.1 2.10.4).

Per coordinate (s, t, r, q) a mode and two planes. With GL_TEXTURE_GEN_<c> enabled, the
generated value replaces that component of the vertex's texture coordinate before the
texture matrix (state.py `submit` calls `generate` on each batch as it is queued, so the
modelview and the enables are those of the vertex's time):
- GL_OBJECT_LINEAR: p . v_object;
- GL_EYE_LINEAR: p' . v_eye, p' = p M^-1 with M the modelview when glTexGen was called;
- GL_SPHERE_MAP (s and t only): r = u - 2 n' (n' . u), u the unit vector to the vertex
  in eye space and n' the eye normal (normalised only under GL_NORMALIZE, rescaled under
  GL_RESCALE_NORMAL, as for lighting); m = 2 sqrt(r_x^2 + r_y^2 + (r_z + 1)^2);
  s = r_x / m + 1/2, t = r_y / m + 1/2. Like Mesa, u is the direction of the eye
  position's x, y, z (w is not divided out).
"""
import numpy as np

from . import enums as E
from ._call import Fail, check_enum, gl_call

COORDS = (E.GL_S, E.GL_T, E.GL_R, E.GL_Q)
ENABLES = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)
MODES = (E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR, E.GL_SPHERE_MAP)
_DEFAULT_PLANES = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0))


class TexgenState:
    """Initial values of GL 1.1 table 6.14: EYE_LINEAR; planes s = x, t = y, r = q = 0."""

    def __init__(self):
        self.modes = [E.GL_EYE_LINEAR] * 4
        self.object_planes = [np.array(p) for p in _DEFAULT_PLANES]
        self.eye_planes = [np.array(p) for p in _DEFAULT_PLANES]


def texgen_state(st):
    tg = getattr(st, "_texgen", None)
    if tg is None:
        tg = st._texgen = TexgenState()
    return tg


def _set(st, coord, pname, values):
    k = COORDS.index(check_enum(coord, COORDS))
    tg = texgen_state(st)
    if pname == E.GL_TEXTURE_GEN_MODE:
        mode = int(values[0]) if float(values[0]) == int(values[0]) else -1
        check_enum(mode, MODES)
        if mode == E.GL_SPHERE_MAP and coord in (E.GL_R, E.GL_Q):
            raise Fail(E.GL_INVALID_ENUM)
        tg.modes[k] = mode
    elif pname == E.GL_OBJECT_PLANE:
        tg.object_planes[k] = np.array(values[:4], np.float64)
    elif pname == E.GL_EYE_PLANE:
        mv = st.stacks[E.GL_MODELVIEW][-1]
        try:
            inv = np.linalg.inv(mv)
        except np.linalg.LinAlgError:
            inv = np.linalg.pinv(mv)
        tg.eye_planes[k] = np.array(values[:4], np.float64) @ inv
    else:
        raise Fail(E.GL_INVALID_ENUM)


@gl_call(kind="transform")
def glTexGeni(st, coord, pname, param):
    if pname != E.GL_TEXTURE_GEN_MODE:
        raise Fail(E.GL_INVALID_ENUM)      # the planes take a vector
    _set(st, coord, pname, (param,))


glTexGenf = glTexGend = glTexGeni


@gl_call(kind="transform")
def glTexGenfv(st, coord, pname, params):
    v = np.atleast_1d(np.asarray(params, np.float64)).ravel()
    if len(v) < (1 if pname == E.GL_TEXTURE_GEN_MODE else 4):
        raise Fail(E.GL_INVALID_VALUE)
    _set(st, coord, pname, v)


glTexGeniv = glTexGendv = glTexGenfv


def _get(st, coord, pname):
    k = COORDS.index(check_enum(coord, COORDS))
    tg = texgen_state(st)
    if pname == E.GL_TEXTURE_GEN_MODE:
        return tg.modes[k]
    if pname == E.GL_OBJECT_PLANE:
        return tg.object_planes[k].copy()
    if pname == E.GL_EYE_PLANE:
        return tg.eye_planes[k].copy()
    raise Fail(E.GL_INVALID_ENUM)


@gl_call(kind="read", immediate=True)
def glGetTexGeniv(st, coord, pname):
    v = _get(st, coord, pname)
    return v if pname == E.GL_TEXTURE_GEN_MODE else np.rint(v).astype(np.int32)


@gl_call(kind="read", immediate=True)
def glGetTexGenfv(st, coord, pname):
    v = _get(st, coord, pname)
    return np.float32(v) if pname == E.GL_TEXTURE_GEN_MODE else v.astype(np.float32)


@gl_call(kind="read", immediate=True)
def glGetTexGendv(st, coord, pname):
    v = _get(st, coord, pname)
    return float(v) if pname == E.GL_TEXTURE_GEN_MODE else v


def generating(st):
    """The coordinates (0..3) whose generation is enabled."""
    return [k for k in range(4) if st.enabled[ENABLES[k]]]


def generate(st, verts, normals, texcoords, modelview, coords):
    """The batch's texture coordinates (n, 4) with the components in coords generated from
    its object positions verts (n, 4) and normals (n, 3) under modelview."""
    from .state import transform
    v = np.asarray(verts, np.float64).reshape(-1, 4)
    tc = np.array(texcoords, np.float64).reshape(-1, 4)
    tg = texgen_state(st)
    modes = [tg.modes[k] for k in coords]
    eye = transform(v, modelview) if any(m != E.GL_OBJECT_LINEAR for m in modes) else None
    sphere = None
    if E.GL_SPHERE_MAP in modes:
        from .lighting import eye_normals
        n = eye_normals(st, np.asarray(normals, np.float64).reshape(-1, 3), modelview)
        e = eye[:, :3]
        length = np.sqrt((e * e).sum(axis=1, keepdims=True))
        u = np.divide(e, length, out=np.zeros_like(e), where=length != 0)
        r = u - 2.0 * n * (n * u).sum(axis=1, keepdims=True)
        m = 2.0 * np.sqrt(r[:, 0] ** 2 + r[:, 1] ** 2 + (r[:, 2] + 1.0) ** 2)
        inv_m = np.divide(1.0, m, out=np.zeros_like(m), where=m != 0)
        sphere = (r[:, 0] * inv_m + 0.5, r[:, 1] * inv_m + 0.5)
    for k, mode in zip(coords, modes):
        if mode == E.GL_OBJECT_LINEAR:
            tc[:, k] = (v * tg.object_planes[k]).sum(axis=1)
        elif mode == E.GL_EYE_LINEAR:
            tc[:, k] = (eye * tg.eye_planes[k]).sum(axis=1)
        else:
            tc[:, k] = sphere[k]
    return tc


__all__ = [n for n in dir() if n.startswith("glTexGen") or n.startswith("glGetTexGen")]
