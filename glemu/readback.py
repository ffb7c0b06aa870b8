"""glReadPixels, and the packing of colour pixels into a format and type that
glGetTexImage shares (GL 1.x 4.3.2)."""
import numpy as np

from . import enums as E
from ._call import Fail, gl_call

_COLOR_FORMATS = {E.GL_RGBA: [0, 1, 2, 3], E.GL_RGB: [0, 1, 2], E.GL_RED: [0], E.GL_GREEN: [1],
                  E.GL_BLUE: [2], E.GL_ALPHA: [3], E.GL_BGR: [2, 1, 0], E.GL_BGRA: [2, 1, 0, 3],
                  E.GL_LUMINANCE: None, E.GL_LUMINANCE_ALPHA: None}
_TYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
          E.GL_SHORT: np.int16, E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32, E.GL_FLOAT: np.float32}


def _from_unit(values, type_):
    """Floats in [0, 1] to the pixel type (GL 1.x table 2.9 inverse)."""
    dt = _TYPES[type_]
    if type_ == E.GL_FLOAT:
        return values.astype(np.float32)
    info = np.iinfo(dt)
    if info.min == 0:
        return np.rint(values * float(info.max)).astype(dt)
    return np.rint((values * (2.0 ** info.bits - 1) - 1) / 2).clip(info.min, info.max).astype(dt)


def color_pixels(unit, format, type_, luminance_is_red=False):
    """RGBA in [0, 1] (..., 4) as pixels of a colour format and type, as glReadPixels
    packs them (GL 1.x 4.3.2: LUMINANCE is R + G + B, clamped; glGetTexImage takes R, as
    Mesa does and later specs say)."""
    if format in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        lum = unit[..., 0] if luminance_is_red else np.minimum(unit[..., :3].sum(axis=-1), 1.0)
        unit = lum[..., None] if format == E.GL_LUMINANCE else np.stack([lum, unit[..., 3]], axis=-1)
    else:
        unit = unit[..., _COLOR_FORMATS[format]]
    return _from_unit(unit, type_)


def _window_region(fb_h, fb_w, x, y, w, h, plane, channels):
    """Copy of the (h, w[, c]) region with pixels outside the window set to zero."""
    shape = (h, w) + ((channels,) if channels else ())
    out = np.zeros(shape, plane.dtype)
    x0, y0, x1, y1 = max(x, 0), max(y, 0), min(x + w, fb_w), min(y + h, fb_h)
    if x0 < x1 and y0 < y1:
        out[y0 - y:y1 - y, x0 - x:x1 - x] = plane[y0:y1, x0:x1]
    return out


@gl_call(kind="read", immediate=True)
def glReadPixels(st, x, y, width, height, format, type, array=None):
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if type not in _TYPES:
        raise Fail(E.GL_INVALID_ENUM)
    fb = st.ctx.fb
    x, y, width, height = int(x), int(y), int(width), int(height)
    if format in _COLOR_FORMATS:
        rgba = _window_region(fb.height, fb.width, x, y, width, height, st.read_color_buffer(), 4)
        if type == E.GL_UNSIGNED_BYTE and _COLOR_FORMATS[format]:
            data = rgba[..., _COLOR_FORMATS[format]]
        else:
            data = color_pixels(rgba.astype(np.float64) / 255.0, format, type)
        comps = data.shape[-1]
    elif format == E.GL_DEPTH_COMPONENT:
        if fb.depth_bits == 0:
            raise Fail(E.GL_INVALID_OPERATION)
        d = _window_region(fb.height, fb.width, x, y, width, height, fb.depth_values(), 0)
        dmax = fb.ds_format.depth_max
        if type == E.GL_FLOAT:
            data = (d.astype(np.float64) / dmax).astype(np.float32)
        elif type in (E.GL_UNSIGNED_INT, E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_BYTE):
            # Exact integer rescale of depth_bits onto the type's range, rounded.
            tmax = np.iinfo(_TYPES[type]).max
            data = ((d.astype(np.uint64) * np.uint64(tmax) + np.uint64(dmax // 2)) // np.uint64(dmax)).astype(_TYPES[type])
        else:
            data = _from_unit(d.astype(np.float64) / dmax, type)
        comps = 1
    elif format == E.GL_STENCIL_INDEX:
        if fb.stencil_bits == 0:
            raise Fail(E.GL_INVALID_OPERATION)
        s = _window_region(fb.height, fb.width, x, y, width, height, fb.stencil_values(), 0)
        if type == E.GL_FLOAT:
            data = s.astype(np.float32)
        else:
            info = np.iinfo(_TYPES[type])
            data = (s.astype(np.int64) & info.max).astype(_TYPES[type]) if info.min == 0 else \
                s.clip(0, info.max).astype(_TYPES[type])
        comps = 1
    else:
        raise Fail(E.GL_INVALID_ENUM)
    # PyOpenGL's shape: (width, height[, components]) over the bottom-up rows in memory order.
    data = np.ascontiguousarray(data)
    return data.reshape((width, height) + ((comps,) if comps > 1 else ()))


__all__ = ["glReadPixels"]
