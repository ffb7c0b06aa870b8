"""Matrix stacks. Matrices are kept as 4x4 arrays acting on column vectors (clip = P M v);
GL's column-major 16-value arrays are transposed at this edge."""
import math

import numpy as np

from . import enums as E
from ._call import Fail, check_enum, gl_call
from .state import MAX_STACK


def as_matrix(m):
    """A GL column-major matrix (16 values, or a 4x4 array as PyOpenGL passes it) as a 4x4 array."""
    a = np.asarray(m, np.float64).reshape(-1)
    if a.size != 16:
        raise Fail(E.GL_INVALID_VALUE)
    return a.reshape(4, 4).T.copy()


@gl_call(kind="transform")
def glMatrixMode(st, mode):
    st.matrix_mode = check_enum(mode, MAX_STACK)


@gl_call(kind="transform")
def glLoadIdentity(st):
    st.set_matrix(np.eye(4))


@gl_call(kind="transform")
def glLoadMatrixf(st, m):
    st.set_matrix(as_matrix(m))


@gl_call(kind="transform")
def glMultMatrixf(st, m):
    st.set_matrix(st.matrix() @ as_matrix(m))


glLoadMatrixd = glLoadMatrixf
glMultMatrixd = glMultMatrixf


@gl_call(kind="transform")
def glLoadTransposeMatrixf(st, m):
    # GL 1.3: the matrix given in row-major order.
    st.set_matrix(as_matrix(m).T.copy())


@gl_call(kind="transform")
def glMultTransposeMatrixf(st, m):
    st.set_matrix(st.matrix() @ as_matrix(m).T)


glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf


@gl_call(kind="transform")
def glPushMatrix(st):
    stack = st.stacks[st.matrix_mode]
    if len(stack) >= MAX_STACK[st.matrix_mode]:
        raise Fail(E.GL_STACK_OVERFLOW)
    stack.append(stack[-1].copy())


@gl_call(kind="transform")
def glPopMatrix(st):
    stack = st.stacks[st.matrix_mode]
    if len(stack) <= 1:
        raise Fail(E.GL_STACK_UNDERFLOW)
    stack.pop()


def mult(st, m):
    # A NaN or infinite argument (glScalef(inf, ...)) is the program's to give: inf * 0 in
    # the product is NaN, which the vertices then carry and core drops; no numpy warning.
    with np.errstate(invalid="ignore", over="ignore"):
        st.set_matrix(st.matrix() @ m)


@gl_call(kind="transform")
def glTranslatef(st, x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    mult(st, m)


@gl_call(kind="transform")
def glScalef(st, x, y, z):
    mult(st, np.diag((float(x), float(y), float(z), 1.0)))


@gl_call(kind="transform")
def glRotatef(st, angle, x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0:
        return  # no axis: Mesa leaves the matrix unchanged
    x, y, z = x / n, y / n, z / n
    a = math.radians(angle)
    c, s = math.cos(a), math.sin(a)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = ((x * x * t + c, x * y * t - z * s, x * z * t + y * s),
                 (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
                 (z * x * t - y * s, z * y * t + x * s, z * z * t + c))
    mult(st, m)


glTranslated = glTranslatef
glScaled = glScalef
glRotated = glRotatef


@gl_call(kind="transform")
def glFrustum(st, left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        raise Fail(E.GL_INVALID_VALUE)
    mult(st, frustum_matrix(left, right, bottom, top, near, far))


def frustum_matrix(l, r, b, t, n, f):
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * n / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = 2.0 * n / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -2.0 * f * n / (f - n)
    m[3, 2] = -1.0
    return m


@gl_call(kind="transform")
def glOrtho(st, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        raise Fail(E.GL_INVALID_VALUE)
    mult(st, ortho_matrix(left, right, bottom, top, near, far))


def ortho_matrix(l, r, b, t, n, f):
    m = np.eye(4)
    m[0, 0] = 2.0 / (r - l)
    m[1, 1] = 2.0 / (t - b)
    m[2, 2] = -2.0 / (f - n)
    m[:3, 3] = (-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n))
    return m


__all__ = [n for n in dir() if n.startswith("gl")]
