"""The GLU pieces the classic samples use, computed as Mesa's libGLU computes them."""
import math

import numpy as np

from . import enums as E
from .matrices import glMultMatrixd, glOrtho, glTranslated
from .tess import *  # noqa: F401,F403
from .tess import __all__ as _tess_all
from .quadrics import *  # noqa: F401,F403
from .quadrics import __all__ as _quadrics_all
from .texture import gluBuild2DMipmaps  # noqa: F401

GLU_FALSE = 0
GLU_TRUE = 1


def gluPerspective(fovy, aspect, zNear, zFar):
    radians = math.radians(fovy / 2.0)
    delta_z = zFar - zNear
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return  # libGLU silently does nothing
    cotangent = math.cos(radians) / sine
    m = np.eye(4)
    m[0, 0] = cotangent / aspect
    m[1, 1] = cotangent
    m[2, 2] = -(zFar + zNear) / delta_z
    m[3, 2] = -1.0
    m[2, 3] = -2.0 * zNear * zFar / delta_z
    m[3, 3] = 0.0
    glMultMatrixd(m.T)


def _normalize(v):
    n = math.sqrt(float(v @ v))
    return v / n if n != 0.0 else v


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    forward = _normalize(np.array([centerx - eyex, centery - eyey, centerz - eyez], np.float64))
    up = np.array([upx, upy, upz], np.float64)
    side = _normalize(np.cross(forward, up))
    up = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3] = side
    m[1, :3] = up
    m[2, :3] = -forward
    glMultMatrixd(m.T)
    glTranslated(-eyex, -eyey, -eyez)


def gluOrtho2D(left, right, bottom, top):
    glOrtho(left, right, bottom, top, -1.0, 1.0)


# The strings libGLU returns.
_GLU_ERRORS = {E.GL_NO_ERROR: b"no error", E.GL_INVALID_ENUM: b"invalid enumerant",
               E.GL_INVALID_VALUE: b"invalid value", E.GL_INVALID_OPERATION: b"invalid operation",
               E.GL_STACK_OVERFLOW: b"stack overflow", E.GL_STACK_UNDERFLOW: b"stack underflow",
               E.GL_OUT_OF_MEMORY: b"out of memory"}


def gluErrorString(code):
    return _GLU_ERRORS.get(code)


__all__ = sorted(set([n for n in dir() if n.startswith(("glu", "GLU_"))] + list(_quadrics_all) + list(_tess_all)))
