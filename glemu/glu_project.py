"""GLU's projection helpers and strings: gluPickMatrix, gluProject, gluUnProject,
gluUnProject4, gluGetString, gluCheckExtension, computed as Mesa's libGLU (9.0) computes them.

PyOpenGL's conventions (OpenGL/GLU/projection.py): gluProject and gluUnProject take the
matrices and viewport as optional arguments (default: the current modelview, projection
and viewport) and return a tuple of floats; where libGLU returns GL_FALSE (w = 0, or a
singular matrix) they raise ValueError. Matrices are GL's 16 column-major values, or a
4x4 array holding them as glGetDoublev returns it.
"""
import numpy as np

from . import enums as E
from .matrices import glScalef, glTranslatef
from .queries import glGetDoublev, glGetIntegerv

GLU_VERSION = 100800
GLU_EXTENSIONS = 100801

# glemu implements neither NURBS nor their object-space sampling, which the two
# extensions of Mesa's libGLU are about: it lists none.
_STRINGS = {GLU_VERSION: b"1.3", GLU_EXTENSIONS: b""}


def gluGetString(name):
    """GLU_VERSION or GLU_EXTENSIONS as bytes; None for any other name (libGLU's NULL)."""
    return _STRINGS.get(name)


def gluCheckExtension(extName, extString):
    """GL_TRUE (1) when extName is one whole space-separated word of extString."""
    def as_bytes(s):
        return s.encode() if isinstance(s, str) else bytes(s)
    if extName is None or extString is None:
        return 0
    return int(as_bytes(extName) in as_bytes(extString).split(b" "))


def gluPickMatrix(x, y, delX, delY, viewport):
    """Restrict drawing to a delX x delY region around window (x, y): the region is
    scaled to fill the view volume. A non-positive size leaves the matrix unchanged.
    libGLU issues glTranslatef and glScalef, so the factors are rounded to float32."""
    if delX <= 0 or delY <= 0:
        return
    vx, vy, vw, vh = (int(v) for v in np.asarray(viewport).reshape(-1)[:4])
    f = np.float32
    glTranslatef(float(f((vw - 2 * (x - vx)) / delX)), float(f((vh - 2 * (y - vy)) / delY)), 0.0)
    glScalef(float(f(vw / delX)), float(f(vh / delY)), 1.0)


def _matrix(m, pname):
    """libGLU's matrix as the 4x4 that acts on column vectors."""
    if m is None:
        m = glGetDoublev(pname)
    return np.asarray(m, np.float64).reshape(16).reshape(4, 4).T


def _viewport(view):
    if view is None:
        view = glGetIntegerv(E.GL_VIEWPORT)
    return [float(v) for v in np.asarray(view).reshape(-1)[:4]]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Window (x, y, z) of an object-space point."""
    v = np.array([objX, objY, objZ, 1.0], np.float64)
    c = _matrix(proj, E.GL_PROJECTION_MATRIX) @ (_matrix(model, E.GL_MODELVIEW_MATRIX) @ v)
    if c[3] == 0.0:
        raise ValueError("Projection failed!")
    ndc = c[:3] / c[3]
    vx, vy, vw, vh = _viewport(view)
    return (float((ndc[0] * 0.5 + 0.5) * vw + vx), float((ndc[1] * 0.5 + 0.5) * vh + vy), float(ndc[2] * 0.5 + 0.5))


def _inverse(m):
    """None where libGLU gives up: an exactly zero determinant (it inverts by cofactors;
    LU gives the same inverse to rounding)."""
    det = np.linalg.det(m)
    if det == 0.0 or not np.isfinite(det):
        return None
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return None


def _unproject(win, model, proj, view, near=0.0, far=1.0):
    inv = _inverse(_matrix(proj, E.GL_PROJECTION_MATRIX) @ _matrix(model, E.GL_MODELVIEW_MATRIX))
    if inv is None:
        raise ValueError("Projection failed!")
    vx, vy, vw, vh = _viewport(view)
    ndc = np.array([(win[0] - vx) / vw * 2 - 1, (win[1] - vy) / vh * 2 - 1,
                    (win[2] - near) / (far - near) * 2 - 1, win[3]], np.float64)
    out = inv @ ndc
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Object-space (x, y, z) of a window point (depth winZ in [0, 1])."""
    out = _unproject((winX, winY, winZ, 1.0), model, proj, view)
    return tuple(float(c) for c in out[:3] / out[3])


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """GLU 1.3: object-space (x, y, z, w) of a window point with clip w and depth range
    [near, far]; not divided by w. (PyOpenGL 3.1's own wrapper of it fails to call libGLU.)"""
    out = _unproject((winX, winY, winZ, clipW), model, proj, view, near, far)
    return tuple(float(c) for c in out)


__all__ = ["GLU_VERSION", "GLU_EXTENSIONS", "gluGetString", "gluCheckExtension", "gluPickMatrix",
           "gluProject", "gluUnProject", "gluUnProject4"]
