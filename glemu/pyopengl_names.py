"""The names PyOpenGL's `from OpenGL.GL import *` gives a GL 1.x program besides the gl*
entry points: its ctypes type names, its generic forms (glRotate, glTexParameter, ...), the
typed image variants (glDrawPixelsub, glTexImage2Df, glReadPixelsf, ...) and the colour
index calls of GL 1.0.

tests/gl/test_pyopengl_names.py compares glemu's names with PyOpenGL's and lists, with the
reasons, the PyOpenGL names glemu deliberately lacks.
"""
import ctypes

import numpy as np

from . import enums as E
from ._call import gl_call
from .matrices import glRotated, glScaled, glTranslated
from .immediate import glNormal3d, glTexCoord2d
from .pixels import glDrawPixels
from .readback import glReadPixels
from .stipple import glGetPolygonStipple
from .texture import (glGetTexImage, glTexImage1D, glTexImage2D, glTexParameterf, glTexParameterfv,
                      glTexParameteri, glTexSubImage1D, glTexSubImage2D)

# --- GL type names: the ctypes types of PyOpenGL's OpenGL.raw.GL._types ---------------------
GLvoid = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLshort = ctypes.c_short
GLint = ctypes.c_int
GLsizei = ctypes.c_uint      # as PyOpenGL declares it (C says int)
GLubyte = ctypes.c_ubyte
GLushort = ctypes.c_ushort
GLuint = ctypes.c_uint
GLulong = ctypes.c_ulong
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = GLcharARB = ctypes.c_char
GLfixed = GLclampx = ctypes.c_int
GLhalfARB = GLhalfNV = ctypes.c_ushort
GLhandle = GLhandleARB = ctypes.c_uint
GLint64 = GLint64EXT = GLintptr = GLintptrARB = GLvdpauSurfaceNV = ctypes.c_long
GLuint64 = GLuint64EXT = GLsizeiptr = GLsizeiptrARB = ctypes.c_ulong
GLvoidp = GLsync = GLeglImageOES = GLeglClientBufferEXT = ctypes.c_void_p
# The fixed-size arrays PyOpenGL defines; glemu's vector calls accept them as any sequence.
GLfloat_2, GLfloat_3, GLfloat_4 = (GLfloat * n for n in (2, 3, 4))
GLdouble_2, GLdouble_3, GLdouble_4 = (GLdouble * n for n in (2, 3, 4))
GLubyte_3 = GLubyte * 3


# --- PyOpenGL's generic forms (OpenGL/GL/__init__.py and exceptional.py) ---------------------
# Plain aliases in PyOpenGL, so the same fixed argument counts here.
glRotate = glRotated
glTranslate = glTranslated
glScale = glScaled
glNormal = glNormal3d
glTexCoord = glTexCoord2d
glGetPolygonStippleub = glGetPolygonStipple


def glTexParameter(target, pname, parameter):
    """As PyOpenGL: a float -> glTexParameterf, an int -> glTexParameteri, else glTexParameterfv."""
    if isinstance(parameter, float):
        return glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return glTexParameteri(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


def glInitGl10VERSION():
    """PyOpenGL's availability check of the GL 1.0 entry points: always there."""
    return True


def glInitGl11VERSION():
    return True


# --- typed image variants (OpenGL/GL/images.py) ----------------------------------------------
# The image's type comes from the suffix; for the drawing/loading ones the width (and height)
# too, from the array's shape as PyOpenGL reads it: width = shape[0], height = shape[1]
# (PyOpenGL's convention, whatever the array holds), the data passed on in memory order.
_SUFFIX_TYPES = {"b": (E.GL_BYTE, np.int8), "f": (E.GL_FLOAT, np.float32), "i": (E.GL_INT, np.int32),
                 "s": (E.GL_SHORT, np.int16), "ub": (E.GL_UNSIGNED_BYTE, np.uint8),
                 "ui": (E.GL_UNSIGNED_INT, np.uint32), "us": (E.GL_UNSIGNED_SHORT, np.uint16)}
_READ_TYPES = dict(_SUFFIX_TYPES, d=(E.GL_DOUBLE, np.float64))


def _dims(pixels, dtype, rank):
    a = np.ascontiguousarray(np.asarray(pixels, dtype=dtype))
    shape = a.shape + (1,) * max(0, rank - a.ndim)
    return a.reshape(-1), shape[:rank]


def _typed(suffix):
    gltype, dtype = _SUFFIX_TYPES[suffix]

    def draw_pixels(format, pixels):
        data, (w, h) = _dims(pixels, dtype, 2)
        return glDrawPixels(w, h, format, gltype, data)

    def tex_image_1d(target, level, internalformat, border, format, pixels):
        data, (w,) = _dims(pixels, dtype, 1)
        return glTexImage1D(target, level, internalformat, w, border, format, gltype, data)

    def tex_image_2d(target, level, internalformat, border, format, pixels):
        data, (w, h) = _dims(pixels, dtype, 2)
        return glTexImage2D(target, level, internalformat, w, h, border, format, gltype, data)

    def tex_sub_image_1d(target, level, xoffset, format, pixels):
        data, (w,) = _dims(pixels, dtype, 1)
        return glTexSubImage1D(target, level, xoffset, w, format, gltype, data)

    def tex_sub_image_2d(target, level, xoffset, yoffset, format, pixels):
        data, (w, h) = _dims(pixels, dtype, 2)
        return glTexSubImage2D(target, level, xoffset, yoffset, w, h, format, gltype, data)

    return {"glDrawPixels": draw_pixels, "glTexImage1D": tex_image_1d, "glTexImage2D": tex_image_2d,
            "glTexSubImage1D": tex_sub_image_1d, "glTexSubImage2D": tex_sub_image_2d}


def _typed_read(suffix):
    default_type = _READ_TYPES[suffix][0]

    def read_pixels(x, y, width, height, format, type=default_type, array=None, outputType=bytes):
        return glReadPixels(x, y, width, height, format, type, array)

    def get_tex_image(target, level, format, type=default_type, array=None, outputType=bytes):
        return glGetTexImage(target, level, format, type, array)

    return {"glReadPixels": read_pixels, "glGetTexImage": get_tex_image}


for _suffix in _READ_TYPES:
    _forms = _typed_read(_suffix)
    if _suffix in _SUFFIX_TYPES:
        _forms.update(_typed(_suffix))
    for _base, _fn in _forms.items():
        _fn.__name__ = _fn.__qualname__ = _base + _suffix
        globals()[_base + _suffix] = _fn
del _suffix, _forms, _base, _fn


# --- colour index state (GL 1.0) --------------------------------------------------------------
# glemu has RGBA visuals only; there the current index, the clear index and the index mask are
# state without effect on drawing (spec 2.7, 4.2.2, 4.2.3), which is what these keep.
@gl_call(kind="transform", in_begin=True)
def glIndexf(st, c):
    st.current_index = float(c)


glIndexd = glIndexi = glIndexs = glIndexub = glIndexf


def glIndexfv(c):
    glIndexf(c[0])


glIndexdv = glIndexiv = glIndexsv = glIndexubv = glIndexfv


@gl_call()
def glClearIndex(st, c):
    st.clear_index = float(c)


@gl_call()
def glIndexMask(st, mask):
    st.index_mask = int(mask) & 0xFFFFFFFF


# --- PyOpenGL's text helper: OpenGL.GL and OpenGL.GLUT both export it, and programs written
# for PyOpenGL 3 use it to compare keyboard callback keys (bytes) with literals. ---------------
def as_8_bit(x, encoding="utf-8"):
    """x as bytes: text encoded, bytes as they are, anything else through str()."""
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


__all__ = sorted([n for n in dir() if n.startswith("gl") or (n.startswith("GL") and not n.startswith("GL_"))]
                 + ["as_8_bit"])
