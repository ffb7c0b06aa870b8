"""The GLU pieces the classic samples use, computed as Mesa's libGLU computes them."""
import math

import numpy as np

from . import enums as E
from .matrices import glMultMatrixd, glOrtho, glTranslated
from .tess import *  # noqa: F401,F403
from .tess import __all__ as _tess_all
from .quadrics import *  # noqa: F401,F403
from .quadrics import __all__ as _quadrics_all
from .glu_project import *  # noqa: F401,F403
from .glu_project import __all__ as _glu_project_all
from .pixels import _FORMAT_COMPONENTS, _INDEX_FORMATS, _TYPES, _state_now, _unpack
from .texture import MAX_TEXTURE_SIZE, _box_scale, _halve, _nearest_power, glTexImage1D
from .texture import gluBuild2DMipmaps  # noqa: F401

GLU_FALSE = 0
GLU_TRUE = 1

# The other constants of PyOpenGL's OpenGL.GLU, with its values (the NURBS ones name
# parameters of a NURBS renderer glemu does not have: see tests/gl/test_pyopengl_names.py).
GLU_AUTO_LOAD_MATRIX = 0x18768
GLU_CULLING = 0x18769
GLU_DISPLAY_MODE = 0x1876C
GLU_DOMAIN_DISTANCE = 0x18779
GLU_INCOMPATIBLE_GL_VERSION = 0x18A27
GLU_INVALID_OPERATION = 0x18A28
GLU_MAP1_TRIM_2 = 0x18772
GLU_MAP1_TRIM_3 = 0x18773
GLU_NURBS_BEGIN = 0x18744
GLU_NURBS_BEGIN_DATA = 0x1874A
GLU_NURBS_BEGIN_DATA_EXT = 0x1874A
GLU_NURBS_BEGIN_EXT = 0x18744
GLU_NURBS_COLOR = 0x18747
GLU_NURBS_COLOR_DATA = 0x1874D
GLU_NURBS_COLOR_DATA_EXT = 0x1874D
GLU_NURBS_COLOR_EXT = 0x18747
GLU_NURBS_END = 0x18749
GLU_NURBS_END_DATA = 0x1874F
GLU_NURBS_END_DATA_EXT = 0x1874F
GLU_NURBS_END_EXT = 0x18749
GLU_NURBS_ERROR = 0x18707
GLU_NURBS_ERROR1 = 0x1879B
GLU_NURBS_ERROR10 = 0x187A4
GLU_NURBS_ERROR11 = 0x187A5
GLU_NURBS_ERROR12 = 0x187A6
GLU_NURBS_ERROR13 = 0x187A7
GLU_NURBS_ERROR14 = 0x187A8
GLU_NURBS_ERROR15 = 0x187A9
GLU_NURBS_ERROR16 = 0x187AA
GLU_NURBS_ERROR17 = 0x187AB
GLU_NURBS_ERROR18 = 0x187AC
GLU_NURBS_ERROR19 = 0x187AD
GLU_NURBS_ERROR2 = 0x1879C
GLU_NURBS_ERROR20 = 0x187AE
GLU_NURBS_ERROR21 = 0x187AF
GLU_NURBS_ERROR22 = 0x187B0
GLU_NURBS_ERROR23 = 0x187B1
GLU_NURBS_ERROR24 = 0x187B2
GLU_NURBS_ERROR25 = 0x187B3
GLU_NURBS_ERROR26 = 0x187B4
GLU_NURBS_ERROR27 = 0x187B5
GLU_NURBS_ERROR28 = 0x187B6
GLU_NURBS_ERROR29 = 0x187B7
GLU_NURBS_ERROR3 = 0x1879D
GLU_NURBS_ERROR30 = 0x187B8
GLU_NURBS_ERROR31 = 0x187B9
GLU_NURBS_ERROR32 = 0x187BA
GLU_NURBS_ERROR33 = 0x187BB
GLU_NURBS_ERROR34 = 0x187BC
GLU_NURBS_ERROR35 = 0x187BD
GLU_NURBS_ERROR36 = 0x187BE
GLU_NURBS_ERROR37 = 0x187BF
GLU_NURBS_ERROR4 = 0x1879E
GLU_NURBS_ERROR5 = 0x1879F
GLU_NURBS_ERROR6 = 0x187A0
GLU_NURBS_ERROR7 = 0x187A1
GLU_NURBS_ERROR8 = 0x187A2
GLU_NURBS_ERROR9 = 0x187A3
GLU_NURBS_MODE = 0x18740
GLU_NURBS_MODE_EXT = 0x18740
GLU_NURBS_NORMAL = 0x18746
GLU_NURBS_NORMAL_DATA = 0x1874C
GLU_NURBS_NORMAL_DATA_EXT = 0x1874C
GLU_NURBS_NORMAL_EXT = 0x18746
GLU_NURBS_RENDERER = 0x18742
GLU_NURBS_RENDERER_EXT = 0x18742
GLU_NURBS_TESSELLATOR = 0x18741
GLU_NURBS_TESSELLATOR_EXT = 0x18741
GLU_NURBS_TEXTURE_COORD = 0x18748
GLU_NURBS_TEXTURE_COORD_DATA = 0x1874E
GLU_NURBS_TEX_COORD_DATA_EXT = 0x1874E
GLU_NURBS_TEX_COORD_EXT = 0x18748
GLU_NURBS_VERTEX = 0x18745
GLU_NURBS_VERTEX_DATA = 0x1874B
GLU_NURBS_VERTEX_DATA_EXT = 0x1874B
GLU_NURBS_VERTEX_EXT = 0x18745
GLU_OBJECT_PARAMETRIC_ERROR = 0x18770
GLU_OBJECT_PARAMETRIC_ERROR_EXT = 0x18770
GLU_OBJECT_PATH_LENGTH = 0x18771
GLU_OBJECT_PATH_LENGTH_EXT = 0x18771
GLU_OUTLINE_PATCH = 0x18791
GLU_OUTLINE_POLYGON = 0x18790
GLU_PARAMETRIC_ERROR = 0x18778
GLU_PARAMETRIC_TOLERANCE = 0x1876A
GLU_PATH_LENGTH = 0x18777
GLU_SAMPLING_METHOD = 0x1876D
GLU_SAMPLING_TOLERANCE = 0x1876B
GLU_U_STEP = 0x1876E
GLU_VERSION_1_1 = 0x0001
GLU_VERSION_1_2 = 0x0001
GLU_VERSION_1_3 = 0x0001
GLU_V_STEP = 0x1876F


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


# --- gluScaleImage, gluBuild1DMipmaps ---------------------------------------------------------
# libGLU (mipmap.c) works on 16-bit components: each type enters and leaves through these
# conversions (fill_image, empty_image; index formats keep their values).
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
_TO_USHORT = {E.GL_UNSIGNED_BYTE: lambda v: v * 257, E.GL_BYTE: lambda v: v * 516,
              E.GL_UNSIGNED_SHORT: lambda v: v, E.GL_SHORT: lambda v: v * 2,
              E.GL_UNSIGNED_INT: lambda v: v >> 16, E.GL_INT: lambda v: v >> 15,
              E.GL_FLOAT: lambda v: np.trunc(np.clip(v * 65535.0, 0, 65535))}
_FROM_USHORT = {E.GL_UNSIGNED_BYTE: lambda v: v >> 8, E.GL_BYTE: lambda v: v >> 9,
                E.GL_UNSIGNED_SHORT: lambda v: v, E.GL_SHORT: lambda v: v >> 1,
                E.GL_UNSIGNED_INT: lambda v: v * 65537, E.GL_INT: lambda v: (v * 65537) // 2,
                E.GL_FLOAT: lambda v: v / np.float32(65535.0)}


def _to_ushort(img, type, index):
    v = img.astype(np.float64 if type == E.GL_FLOAT else np.int64)
    if index:
        return np.clip(v, 0, 65535).astype(np.int64)
    return np.clip(_TO_USHORT[type](v), 0, 65535).astype(np.int64)


def _magnify_weights(n0, n):
    """libGLU's weights along an enlarged axis: a box one input pixel wide centred on the
    output pixel's centre, wrapping around the edges (its `% widthin`)."""
    low = (np.arange(n) + 0.5) * (n0 / n) - 0.5
    i0 = np.floor(low).astype(np.int64)
    frac = low - i0
    m = np.zeros((n, n0))
    np.add.at(m, (np.arange(n), i0 % n0), 1.0 - frac)
    np.add.at(m, (np.arange(n), (i0 + 1) % n0), frac)
    return m


def _scale_internal(img, w, h):
    """libGLU scale_internal on (h0, w0, c) 16-bit values: 2:1 in both directions halves
    ((a + b + c + d + 2) / 4); otherwise each output pixel is the area-weighted box filter
    of the input under it (as _box_scale) along shrinking axes, and a one-pixel box (a
    linear blend of two neighbours) along enlarging ones, stored as (sum + 0.5) / area,
    truncated."""
    h0, w0 = img.shape[:2]
    if w0 == 2 * w and h0 == 2 * h:
        return _halve(img, True)
    v = _box_scale(img.astype(np.float64), min(w, w0), min(h, h0))
    if w > w0:
        v = np.einsum("xi,yic->yxc", _magnify_weights(w0, w), v)
    if h > h0:
        v = np.einsum("yi,ixc->yxc", _magnify_weights(h0, h), v)
    area = max(h0 / h, 1.0) * max(w0 / w, 1.0)
    return np.floor(v + 0.5 / area).astype(np.int64)


def _pack_into(st, img, type, out):
    """Write the (h, w, c) image into the client buffer `out` as glReadPixels would pack it
    (alignment, row length, skips)."""
    h, w, c = img.shape
    dt = np.dtype(_TYPES[type])
    ps = st.pixel_store
    row_len = ps.get(E.GL_PACK_ROW_LENGTH, 0) or w
    align = ps.get(E.GL_PACK_ALIGNMENT, 4)
    stride = c * row_len * dt.itemsize
    if dt.itemsize < align:
        stride = -(-stride // align) * align
    offset = ps.get(E.GL_PACK_SKIP_ROWS, 0) * stride + ps.get(E.GL_PACK_SKIP_PIXELS, 0) * c * dt.itemsize
    dst = np.frombuffer(out, np.uint8) if not isinstance(out, np.ndarray) else out.reshape(-1).view(np.uint8)
    rows = img.astype(dt).reshape(h, w * c).view(np.uint8)
    for y in range(h):      # one slice per row: rows may be padded
        dst[offset + y * stride:offset + y * stride + rows.shape[1]] = rows[y]


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut):
    """Scale an image as libGLU does (see _scale_internal), reading dataIn with the unpack
    state and writing dataOut (a writable buffer: numpy array, bytearray, ctypes array)
    with the pack state. Returns 0, or a GLU error code. Packed pixel types are not
    supported (GLU_INVALID_ENUM)."""
    if 0 in (wIn, hIn, wOut, hOut):
        return 0
    if min(wIn, hIn, wOut, hOut) < 0:
        return GLU_INVALID_VALUE
    if format not in _FORMAT_COMPONENTS or format == E.GL_DEPTH_COMPONENT or \
            typeIn not in _TYPES or typeOut not in _TYPES:
        return GLU_INVALID_ENUM
    st = _state_now()
    index = format in _INDEX_FORMATS
    img = _to_ushort(_unpack(st, int(wIn), int(hIn), _FORMAT_COMPONENTS[format], typeIn, dataIn), typeIn, index)
    out = _scale_internal(img, int(wOut), int(hOut))
    _pack_into(st, out if index else _FROM_USHORT[typeOut](out), typeOut, dataOut)
    return 0


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """Every level of a 1D texture, as libGLU builds them: the row scaled to the nearest
    power of two, then each level scaled from the one before (2:1, (a + b + 0.5) / 2),
    all in 16-bit components, uploaded as GL_UNSIGNED_SHORT."""
    if width < 1:
        return GLU_INVALID_VALUE
    if format not in _FORMAT_COMPONENTS or format in _INDEX_FORMATS or format == E.GL_DEPTH_COMPONENT \
            or type not in _TYPES:
        return GLU_INVALID_ENUM
    st = _state_now()
    row = _to_ushort(_unpack(st, int(width), 1, _FORMAT_COMPONENTS[format], type, data), type, False)
    w = min(_nearest_power(int(width)), MAX_TEXTURE_SIZE)
    saved = dict(st.pixel_store)
    # libGLU uploads its own buffers with alignment 2 and no skips.
    for p, v in ((E.GL_UNPACK_ALIGNMENT, 2), (E.GL_UNPACK_ROW_LENGTH, 0), (E.GL_UNPACK_SKIP_ROWS, 0),
                 (E.GL_UNPACK_SKIP_PIXELS, 0), (E.GL_UNPACK_SWAP_BYTES, 0)):
        st.pixel_store[p] = v
    try:
        level = 0
        while True:
            if row.shape[1] != w:
                row = _scale_internal(row, w, 1)
            glTexImage1D(target, level, internalFormat, w, 0, format, E.GL_UNSIGNED_SHORT,
                         row.astype(np.uint16).tobytes())
            if w == 1:
                break
            w //= 2
            level += 1
    finally:
        st.pixel_store.clear()
        st.pixel_store.update(saved)
    return 0


# PyOpenGL's name of the quadric object's type.
GLUQuadric = GLUquadric  # noqa: F405

__all__ = sorted(set([n for n in dir() if n.startswith(("glu", "GLU_"))] + list(_quadrics_all) + list(_tess_all)
                     + list(_glu_project_all) + ["GLUQuadric"]))
