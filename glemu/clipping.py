"""glClipPlane and glGetClipPlane (GL 1.5, 2.11): up to six user clip planes.

glClipPlane's plane is given in object coordinates and stored in eye coordinates,
p_eye = p_obj M^-1 with M the modelview matrix current at the call. The spec clips in eye
space (p_eye . v_eye >= 0); core clips in clip space, which is equivalent with the plane
p_clip = p_eye P^-1 (v_clip = P v_eye), P the projection the vertices go through. GLState
draws each pending batch under one projection when planes are on (submit flushes when
it changes), and `apply_clip_planes` fills core's slots at flush time.
"""
import numpy as np

from core import state as S

from . import enums as E
from ._call import Fail, check_enum, gl_call

PLANES = tuple(range(E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE0 + S.MAX_USER_PLANES))


@gl_call()
def glClipPlane(st, plane, equation):
    check_enum(plane, PLANES)
    eq = np.asarray(equation, np.float64).reshape(-1)
    if eq.size != 4:
        raise Fail(E.GL_INVALID_VALUE)
    mv = st.stacks[E.GL_MODELVIEW][-1]
    try:
        inv = np.linalg.inv(mv)
    except np.linalg.LinAlgError:
        inv = np.linalg.pinv(mv)
    st.clip_planes[plane - E.GL_CLIP_PLANE0] = eq @ inv


@gl_call(kind="read")
def glGetClipPlane(st, plane):
    check_enum(plane, PLANES)
    return np.array(st.clip_planes[plane - E.GL_CLIP_PLANE0], np.float64)


def enabled_mask(st):
    m = 0
    for p in range(S.MAX_USER_PLANES):
        if st.enabled[E.GL_CLIP_PLANE0 + p]:
            m |= 1 << p
    return m


def apply_clip_planes(st, ps, projection):
    """Write the enabled planes, in clip space for `projection`, into core's slots."""
    mask = enabled_mask(st)
    ps.i[S.I_CLIP_PLANES] = mask
    if not mask:
        return
    try:
        pinv = np.linalg.inv(projection)
    except np.linalg.LinAlgError:
        pinv = np.linalg.pinv(projection)
    for p in range(S.MAX_USER_PLANES):
        if mask >> p & 1:
            ps.f[S.F_CLIP_PLANE + 4 * p:S.F_CLIP_PLANE + 4 * p + 4] = st.clip_planes[p] @ pinv


__all__ = ["glClipPlane", "glGetClipPlane"]
