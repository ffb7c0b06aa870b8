"""Texture objects, 1D and 2D texturing: glGenTextures, glBindTexture, glDeleteTextures,
glIsTexture, glTexImage1D/2D, glTexSubImage1D/2D, glCopyTexImage1D/2D,
glCopyTexSubImage1D/2D, glTexParameter*, glTexEnv*, glGetTexParameter*,
glGetTexLevelParameter*, gluBuild2DMipmaps.

Each level is stored as given, border texels included (GL 1.1 3.8: a border of 1 makes
an image of 2^n + 2 texels); a 1D level is one row. When both GL_TEXTURE_2D and
GL_TEXTURE_1D are enabled, 2D wins (3.8.15). llvmpipe strips borders at upload
(Mesa's StripTextureBorder: it drops the border texels and reports border 0); glemu
keeps them and filters with them as the spec says.

Images are unpacked with glemu/pixels.py's unpacking (the glPixelStore unpack state and
the pixel transfer operations), reduced to the internal format's base format and stored
as 8-bit values (as Mesa stores unsized and 8-bit formats), in float32 RGBA. The bound
texture reaches the kernels packed by `pack_texture` (core/texture.py describes the
layout); a texture that is not complete (GL 1.1 3.8.9) leaves texturing off.
"""
import numpy as np

from core import texture as T

from . import enums as E
from ._call import Fail, check_enum, gl_call, pad_vector
from .state import MAX_NEW_NAMES
from .pixels import (_FORMAT_COMPONENTS, _TYPES, _color_transfer, _compiled, _state_now, _to_rgba, _to_unit,
                     _unpack)

# Completes a shorter colour (see _call.pad_vector): the initial (0, 0, 0, 0), but alpha 1.
_OPAQUE_BLACK = (0.0, 0.0, 0.0, 1.0)

MAX_TEXTURE_SIZE = 2048
MAX_LEVEL = 11
# Internal formats -> base formats (GL 1.1 table 3.15); 1..4 are GL 1.0's component counts.
BASE_FORMATS = {
    1: T.BASE_LUMINANCE, 2: T.BASE_LUMINANCE_ALPHA, 3: T.BASE_RGB, 4: T.BASE_RGBA,
    E.GL_ALPHA: T.BASE_ALPHA, E.GL_ALPHA8: T.BASE_ALPHA, E.GL_LUMINANCE: T.BASE_LUMINANCE,
    E.GL_LUMINANCE8: T.BASE_LUMINANCE, E.GL_LUMINANCE_ALPHA: T.BASE_LUMINANCE_ALPHA,
    E.GL_LUMINANCE8_ALPHA8: T.BASE_LUMINANCE_ALPHA, E.GL_INTENSITY: T.BASE_INTENSITY,
    E.GL_INTENSITY8: T.BASE_INTENSITY, E.GL_RGB: T.BASE_RGB, E.GL_RGB8: T.BASE_RGB,
    E.GL_RGBA: T.BASE_RGBA, E.GL_RGBA8: T.BASE_RGBA}
# The other sized formats of GL 1.1 table 3.16: each is stored as its base format (8 bits a
# component), which the spec allows ("the GL may choose an internal representation").
BASE_FORMATS.update({f: T.BASE_ALPHA for f in (E.GL_ALPHA4, E.GL_ALPHA12, E.GL_ALPHA16)})
BASE_FORMATS.update({f: T.BASE_LUMINANCE for f in (E.GL_LUMINANCE4, E.GL_LUMINANCE12, E.GL_LUMINANCE16)})
BASE_FORMATS.update({f: T.BASE_LUMINANCE_ALPHA for f in (
    E.GL_LUMINANCE4_ALPHA4, E.GL_LUMINANCE6_ALPHA2, E.GL_LUMINANCE12_ALPHA4, E.GL_LUMINANCE12_ALPHA12,
    E.GL_LUMINANCE16_ALPHA16)})
BASE_FORMATS.update({f: T.BASE_INTENSITY for f in (E.GL_INTENSITY4, E.GL_INTENSITY12, E.GL_INTENSITY16)})
BASE_FORMATS.update({f: T.BASE_RGB for f in (E.GL_R3_G3_B2, E.GL_RGB4, E.GL_RGB5, E.GL_RGB10, E.GL_RGB12,
                                             E.GL_RGB16)})
BASE_FORMATS.update({f: T.BASE_RGBA for f in (E.GL_RGBA2, E.GL_RGBA4, E.GL_RGB5_A1, E.GL_RGB10_A2, E.GL_RGBA12,
                                              E.GL_RGBA16)})
_IMAGE_FORMATS = (E.GL_RGB, E.GL_RGBA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_ALPHA, E.GL_RED,
                  E.GL_GREEN, E.GL_BLUE, E.GL_BGR, E.GL_BGRA)
FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR,
           E.GL_NEAREST_MIPMAP_NEAREST: T.NEAREST_MIPMAP_NEAREST,
           E.GL_LINEAR_MIPMAP_NEAREST: T.LINEAR_MIPMAP_NEAREST,
           E.GL_NEAREST_MIPMAP_LINEAR: T.NEAREST_MIPMAP_LINEAR,
           E.GL_LINEAR_MIPMAP_LINEAR: T.LINEAR_MIPMAP_LINEAR}
MAG_FILTERS = {E.GL_NEAREST: T.NEAREST, E.GL_LINEAR: T.LINEAR}
WRAPS = {E.GL_REPEAT: T.REPEAT, E.GL_CLAMP: T.CLAMP, E.GL_CLAMP_TO_EDGE: T.CLAMP_TO_EDGE}
ENV_MODES = {E.GL_MODULATE: T.MODULATE, E.GL_DECAL: T.DECAL, E.GL_REPLACE: T.REPLACE, E.GL_BLEND: T.BLEND}


class TextureObject:
    def __init__(self, target=None):
        self.target = target      # GL_TEXTURE_1D or _2D once first bound
        self.levels = {}          # level -> (h, w, 4) float32, border texels included
        self.level_base = {}
        self.level_format = {}
        self.level_border = {}
        self.priority = 1.0
        self.internal_format = 1
        self.base = T.BASE_LUMINANCE
        self.min_filter = E.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = E.GL_LINEAR
        self.wrap_s = self.wrap_t = E.GL_REPEAT
        self.border_color = (0.0, 0.0, 0.0, 0.0)
        self._packed = None

    def touched(self):
        self._packed = None

    def one_d(self):
        return self.target == E.GL_TEXTURE_1D

    def inner_size(self, level):
        """(height, width) of a level without its border (height 1 for 1D)."""
        img = self.levels[level]
        b = self.level_border.get(level, 0)
        return (1 if self.one_d() else img.shape[0] - 2 * b), img.shape[1] - 2 * b

    def complete_levels(self):
        """The level numbers sampling uses, or None when the texture is not complete
        (GL 1.1 3.8.9: each level half the last, same border and base format)."""
        base = self.levels.get(0)
        if base is None or base.shape[0] == 0 or base.shape[1] == 0:
            return None
        if self.inner_size(0)[1] == 0 or self.inner_size(0)[0] == 0:
            return None
        if self.min_filter in (E.GL_NEAREST, E.GL_LINEAR):
            return [0]
        out = [0]
        h, w = self.inner_size(0)
        while h > 1 or w > 1:
            h, w = max(h // 2, 1), max(w // 2, 1)
            k = len(out)
            if (k not in self.levels or self.inner_size(k) != (h, w) or self.level_base.get(k) != self.base
                    or self.level_border.get(k) != self.level_border.get(0)):
                return None
            out.append(k)
        return out

    def pack(self):
        """(tex, levels) arrays for core/texture.py, or None when incomplete."""
        if self._packed is None:
            lv = self.complete_levels()
            if lv is None:
                self._packed = False
            else:
                imgs = [self.levels[k] for k in lv]
                sizes = [a.shape[0] * a.shape[1] for a in imgs]
                offs = np.cumsum([0] + sizes[:-1])
                table = np.array([(o, *self.inner_size(k)[::-1], self.level_border.get(k, 0), self.one_d())
                                  for o, k in zip(offs, lv)], np.int64)
                tex = np.concatenate([a.reshape(-1) for a in imgs]).astype(np.float32)
                self._packed = (tex, table)
        return self._packed or None


def texture_state(st):
    """The per-context texture state, created on first use."""
    ts = getattr(st, "_texture", None)
    if ts is None:
        ts = st._texture = TextureState()
    return ts


class TextureState:
    """Names 1, 2, ... are shared by both targets; name 0 is a default object per target."""

    def __init__(self):
        self.objects = {0: TextureObject(E.GL_TEXTURE_2D)}
        # Mesa hands out names above the largest ever used (generated or bound), never
        # reusing deleted ones (measured: gen 1..3, delete 1, 2, gen gives 4).
        self.max_name = 0
        self.default_1d = TextureObject(E.GL_TEXTURE_1D)
        self.bound = 0            # GL_TEXTURE_BINDING_2D
        self.bound_1d = 0         # GL_TEXTURE_BINDING_1D
        self.env_mode = E.GL_MODULATE
        self.env_color = (0.0, 0.0, 0.0, 0.0)

    def current(self, target=E.GL_TEXTURE_2D):
        if target == E.GL_TEXTURE_1D:
            return self.default_1d if self.bound_1d == 0 else self.objects[self.bound_1d]
        return self.objects[self.bound]


def apply_pipeline_state(st, ps):
    """Fill core's texture slots of ps from the GL state (called by _build_pipeline_state)."""
    from core import state as S
    ts = texture_state(st)
    i, f = ps.i, ps.f
    f[S.F_TEX_ENV_COLOR:S.F_TEX_ENV_COLOR + 4] = ts.env_color
    # 2D takes precedence over 1D; an incomplete texture leaves the next target (as Mesa).
    obj = packed = None
    for target in (E.GL_TEXTURE_2D, E.GL_TEXTURE_1D):
        if st.enabled[target]:
            obj = ts.current(target)
            packed = obj.pack()
            if packed is not None:
                break
    if packed is None:
        return False
    ps.tex, ps.tex_levels = packed
    i[S.I_TEXTURE] = 1
    i[S.I_TEX_BASE] = obj.base
    i[S.I_TEX_MIN_FILTER] = FILTERS[obj.min_filter]
    i[S.I_TEX_MAG_FILTER] = MAG_FILTERS[obj.mag_filter]
    i[S.I_TEX_WRAP_S] = WRAPS[obj.wrap_s]
    i[S.I_TEX_WRAP_T] = WRAPS[E.GL_REPEAT if obj.one_d() else obj.wrap_t]
    i[S.I_TEX_ENV_MODE] = ENV_MODES[ts.env_mode]
    i[S.I_TEX_LEVELS] = len(packed[1])
    f[S.F_TEX_BORDER:S.F_TEX_BORDER + 4] = obj.border_color
    return True


# --- texture objects ------------------------------------------------------------------------
@gl_call(immediate=True)
def glGenTextures(st, n):
    n = int(n)
    if n < 0:
        raise Fail(E.GL_INVALID_VALUE)
    ts = texture_state(st)
    if n > MAX_NEW_NAMES or ts.max_name + n > 0xFFFFFFFF:
        raise Fail(E.GL_OUT_OF_MEMORY)
    names = np.arange(ts.max_name + 1, ts.max_name + n + 1, dtype=np.uint32)
    ts.max_name += n
    if n == 1:
        return int(names[0])
    return names


@gl_call()
def glBindTexture(st, target, texture):
    check_enum(target, (E.GL_TEXTURE_2D, E.GL_TEXTURE_1D))
    ts = texture_state(st)
    texture = int(texture)
    if texture != 0:
        obj = ts.objects.get(texture)
        if obj is None:
            obj = ts.objects[texture] = TextureObject(target)
            ts.max_name = max(ts.max_name, texture)
        elif obj.target is None:
            obj.target = target
        elif obj.target != target:
            raise Fail(E.GL_INVALID_OPERATION)     # a name keeps the target it was first bound to
    if target == E.GL_TEXTURE_1D:
        ts.bound_1d = texture
    else:
        ts.bound = texture


@gl_call(immediate=True)
def glDeleteTextures(st, *args):
    textures = args[-1]
    if len(args) == 2:
        n = int(args[0])
        if n < 0:
            raise Fail(E.GL_INVALID_VALUE)
        textures = np.atleast_1d(textures)[:n]
    ts = texture_state(st)
    for t in np.atleast_1d(np.asarray(textures, np.int64)):
        t = int(t)
        if t == 0:
            continue
        ts.objects.pop(t, None)
        if ts.bound == t:
            ts.bound = 0     # deleting the bound texture binds 0 (3.8.12)
        if ts.bound_1d == t:
            ts.bound_1d = 0


@gl_call(kind="read", immediate=True)
def glIsTexture(st, texture):
    t = int(texture)
    return np.uint8(t != 0 and t in texture_state(st).objects)


# --- images --------------------------------------------------------------------------------
_TARGETS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D)


def _power_of_two(n):
    return n > 0 and n & (n - 1) == 0


def _image_rgba(st, width, height, format, type, pixels):
    """The client image as float64 RGBA after unpacking and pixel transfer, or None."""
    if format not in _IMAGE_FORMATS or type not in _TYPES or width <= 0 or height <= 0 or pixels is None:
        return None
    img = _unpack(st, int(width), int(height), _FORMAT_COMPONENTS[format], type, pixels)
    return _color_transfer(st, _to_rgba(_to_unit(img, type), format))


def _to_base(rgba, base):
    """RGBA reduced to the base format's components (table 3.15), stored as 8-bit values and
    expanded back to RGBA: luminance and intensity take R; missing alpha is 1."""
    q = np.rint(np.clip(rgba, 0.0, 1.0) * 255.0) / 255.0
    out = np.empty(q.shape, np.float32)
    if base == T.BASE_ALPHA:
        out[..., :3] = 0.0
        out[..., 3] = q[..., 3]
    elif base in (T.BASE_LUMINANCE, T.BASE_LUMINANCE_ALPHA, T.BASE_INTENSITY):
        out[..., :3] = q[..., :1]
        out[..., 3] = {T.BASE_LUMINANCE: 1.0, T.BASE_LUMINANCE_ALPHA: q[..., 3],
                       T.BASE_INTENSITY: q[..., 0]}[base]
    else:
        out[...] = q
        if base == T.BASE_RGB:
            out[..., 3] = 1.0
    return out


def _check_image(target, targets, level, internalformat, width, height, border, format, type):
    """GL 1.1 3.8.1 errors; width and height include the border (2^n + 2 * border)."""
    if target not in targets:
        raise Fail(E.GL_INVALID_ENUM)
    if format is not None:
        check_enum(format, _IMAGE_FORMATS)
        check_enum(type, _TYPES)
    if internalformat not in BASE_FORMATS:
        raise Fail(E.GL_INVALID_VALUE)
    if level < 0 or level > MAX_LEVEL or border not in (0, 1):
        raise Fail(E.GL_INVALID_VALUE)
    for n in (width, height):
        inner = n - 2 * border
        if not (inner == 0 or _power_of_two(inner)) or inner > MAX_TEXTURE_SIZE:
            raise Fail(E.GL_INVALID_VALUE)


def _store_level(obj, level, internalformat, border, rgba):
    base = BASE_FORMATS[internalformat]
    if level == 0:
        obj.internal_format = internalformat
        obj.base = base
    obj.levels[level] = _to_base(rgba, base)
    obj.level_base[level] = base
    obj.level_format[level] = internalformat
    obj.level_border[level] = int(border)
    obj.touched()


def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels):
    """The image is unpacked at the call (a display list keeps it as compiled, 5.4)."""
    st = _state_now()
    rgba = None
    if st is not None:
        rgba = _image_rgba(st, width, height, format, type, pixels)
    return _glTexImage2D(target, level, internalformat, width, height, border, format, type, rgba)


def _glTexImage2D(st, target, level, internalformat, width, height, border, format, type, rgba):
    _check_image(target, (E.GL_TEXTURE_2D,), level, internalformat, width, height, border, format, type)
    if rgba is None:
        rgba = np.zeros((int(height), int(width), 4))   # a NULL image: contents undefined
    _store_level(texture_state(st).current(target), level, internalformat, border, rgba)


_glTexImage2D = _compiled(_glTexImage2D, "state")


def glTexImage1D(target, level, internalformat, width, border, format, type, pixels):
    st = _state_now()
    rgba = None
    if st is not None:
        rgba = _image_rgba(st, width, 1, format, type, pixels)
    return _glTexImage1D(target, level, internalformat, width, border, format, type, rgba)


def _glTexImage1D(st, target, level, internalformat, width, border, format, type, rgba):
    # A 1D image has no border rows: its "height" is 1 + 2 * border for the size check only.
    _check_image(target, (E.GL_TEXTURE_1D,), level, internalformat, width, 1 + 2 * border, border, format, type)
    if rgba is None:
        rgba = np.zeros((1, int(width), 4))
    _store_level(texture_state(st).current(target), level, internalformat, border, rgba)


_glTexImage1D = _compiled(_glTexImage1D, "state")


def _sub_region(obj, level, xoffset, yoffset, width, height):
    """The stored slice a sub-image writes; offsets count from the image's inner corner, so
    a border texel is at -1 (GL 1.1 3.8.2: -b <= offset, offset + size <= size - b)."""
    img = obj.levels.get(level)
    if img is None:
        raise Fail(E.GL_INVALID_OPERATION)
    b = obj.level_border[level]
    bt = 0 if obj.one_d() else b
    h, w = img.shape[:2]
    if (width < 0 or height < 0 or xoffset < -b or yoffset < -bt or xoffset + width > w - b
            or yoffset + height > h - bt):
        raise Fail(E.GL_INVALID_VALUE)
    return slice(yoffset + bt, yoffset + bt + height), slice(xoffset + b, xoffset + b + width)


def _write_sub(obj, level, rows, cols, rgba):
    img = obj.levels[level].copy()
    img[rows, cols] = _to_base(rgba, obj.level_base[level])
    obj.levels[level] = img
    obj.touched()


def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    st = _state_now()
    rgba = None
    if st is not None:
        rgba = _image_rgba(st, width, height, format, type, pixels)
    return _glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, rgba)


def _glTexSubImage2D(st, target, level, xoffset, yoffset, width, height, format, type, rgba):
    check_enum(target, (E.GL_TEXTURE_2D,))
    check_enum(format, _IMAGE_FORMATS)
    check_enum(type, _TYPES)
    obj = texture_state(st).current(target)
    rows, cols = _sub_region(obj, level, int(xoffset), int(yoffset), int(width), int(height))
    if rgba is not None and width > 0 and height > 0:
        _write_sub(obj, level, rows, cols, rgba)


_glTexSubImage2D = _compiled(_glTexSubImage2D, "state")


def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    st = _state_now()
    rgba = None
    if st is not None:
        rgba = _image_rgba(st, width, 1, format, type, pixels)
    return _glTexSubImage1D(target, level, xoffset, width, format, type, rgba)


def _glTexSubImage1D(st, target, level, xoffset, width, format, type, rgba):
    check_enum(target, (E.GL_TEXTURE_1D,))
    check_enum(format, _IMAGE_FORMATS)
    check_enum(type, _TYPES)
    obj = texture_state(st).current(target)
    rows, cols = _sub_region(obj, level, int(xoffset), 0, int(width), 1)
    if rgba is not None and width > 0:
        _write_sub(obj, level, rows, cols, rgba)


_glTexSubImage1D = _compiled(_glTexSubImage1D, "state")


def _read_rgba(st, x, y, width, height):
    """A rectangle of the read buffer as float64 RGBA, as glCopyPixels reads it (pixel
    transfer applies); pixels outside the window are undefined (here black)."""
    buf = st.read_color_buffer()
    fb = st.ctx.fb
    x, y, width, height = int(x), int(y), int(width), int(height)
    rgba = np.zeros((height, width, 4))
    rgba[..., 3] = 1.0
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
    if x0 < x1 and y0 < y1:
        part = buf[y0:y1, x0:x1].astype(np.float64) / 255.0
        rgba[y0 - y:y1 - y, x0 - x:x1 - x, :part.shape[2]] = part
        if fb.alpha_bits == 0:
            rgba[..., 3] = 1.0
    st.changed()
    return _color_transfer(st, rgba)


@gl_call(kind="read")
def glCopyTexImage2D(st, target, level, internalformat, x, y, width, height, border):
    _check_image(target, (E.GL_TEXTURE_2D,), level, internalformat, width, height, border, None, None)
    rgba = _read_rgba(st, x, y, width, height)
    _store_level(texture_state(st).current(target), level, internalformat, border, rgba)


@gl_call(kind="read")
def glCopyTexImage1D(st, target, level, internalformat, x, y, width, border):
    _check_image(target, (E.GL_TEXTURE_1D,), level, internalformat, width, 1 + 2 * border, border, None, None)
    rgba = _read_rgba(st, x, y, width, 1)
    _store_level(texture_state(st).current(target), level, internalformat, border, rgba)


@gl_call(kind="read")
def glCopyTexSubImage2D(st, target, level, xoffset, yoffset, x, y, width, height):
    check_enum(target, (E.GL_TEXTURE_2D,))
    obj = texture_state(st).current(target)
    rows, cols = _sub_region(obj, level, int(xoffset), int(yoffset), int(width), int(height))
    if width > 0 and height > 0:
        _write_sub(obj, level, rows, cols, _read_rgba(st, x, y, width, height))


@gl_call(kind="read")
def glCopyTexSubImage1D(st, target, level, xoffset, x, y, width):
    check_enum(target, (E.GL_TEXTURE_1D,))
    obj = texture_state(st).current(target)
    rows, cols = _sub_region(obj, level, int(xoffset), 0, int(width), 1)
    if width > 0:
        _write_sub(obj, level, rows, cols, _read_rgba(st, x, y, width, 1))


# --- parameters ----------------------------------------------------------------------------
_PARAM_ATTRS = {E.GL_TEXTURE_MIN_FILTER: "min_filter", E.GL_TEXTURE_MAG_FILTER: "mag_filter",
                E.GL_TEXTURE_WRAP_S: "wrap_s", E.GL_TEXTURE_WRAP_T: "wrap_t"}


def _set_param(st, target, pname, values):
    check_enum(target, _TARGETS)
    obj = texture_state(st).current(target)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        obj.border_color = tuple(min(max(c, 0.0), 1.0) for c in pad_vector(values[:4], _OPAQUE_BLACK))
        obj.touched()
        return
    if pname == E.GL_TEXTURE_PRIORITY:
        obj.priority = min(max(float(values[0]), 0.0), 1.0)
        return
    table = {E.GL_TEXTURE_MIN_FILTER: FILTERS, E.GL_TEXTURE_MAG_FILTER: MAG_FILTERS,
             E.GL_TEXTURE_WRAP_S: WRAPS, E.GL_TEXTURE_WRAP_T: WRAPS}
    check_enum(pname, table)
    v = int(values[0])
    check_enum(v, table[pname])
    setattr(obj, _PARAM_ATTRS[pname], v)
    obj.touched()


@gl_call()
def glTexParameteri(st, target, pname, param):
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        raise Fail(E.GL_INVALID_ENUM)
    _set_param(st, target, pname, (param,))


glTexParameterf = glTexParameteri


@gl_call()
def glTexParameterfv(st, target, pname, params):
    _set_param(st, target, pname, np.atleast_1d(np.asarray(params, np.float64)))


@gl_call()
def glTexParameteriv(st, target, pname, params):
    v = np.atleast_1d(np.asarray(params, np.float64))
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        v = v / 2147483647.0       # integer colours map [-2^31, 2^31 - 1] to [-1, 1]
    elif pname == E.GL_TEXTURE_PRIORITY:
        v = v / 2147483647.0       # a priority is a colour-like value too (6.1.2)
    _set_param(st, target, pname, v)


@gl_call(kind="read", immediate=True)
def glGetTexParameteriv(st, target, pname):
    return _get_param(st, target, pname, True)


@gl_call(kind="read", immediate=True)
def glGetTexParameterfv(st, target, pname):
    return _get_param(st, target, pname, False)


def _get_param(st, target, pname, as_int):
    check_enum(target, _TARGETS)
    obj = texture_state(st).current(target)
    if pname == E.GL_TEXTURE_BORDER_COLOR:
        v = np.array(obj.border_color)
        return (np.rint(v * 2147483647.0).astype(np.int64) if as_int else v)
    if pname == E.GL_TEXTURE_PRIORITY:
        return int(np.rint(obj.priority * 2147483647.0)) if as_int else obj.priority
    if pname == E.GL_TEXTURE_RESIDENT:
        return 1 if as_int else 1.0      # every texture is resident
    check_enum(pname, _PARAM_ATTRS)
    v = getattr(obj, _PARAM_ATTRS[pname])
    return v if as_int else float(v)


# Component sizes per base format (stored as 8 bits): GL_TEXTURE_{RED..INTENSITY}_SIZE.
_SIZE_COMPONENTS = {
    E.GL_TEXTURE_RED_SIZE: (T.BASE_RGB, T.BASE_RGBA), E.GL_TEXTURE_GREEN_SIZE: (T.BASE_RGB, T.BASE_RGBA),
    E.GL_TEXTURE_BLUE_SIZE: (T.BASE_RGB, T.BASE_RGBA),
    E.GL_TEXTURE_ALPHA_SIZE: (T.BASE_ALPHA, T.BASE_LUMINANCE_ALPHA, T.BASE_RGBA),
    E.GL_TEXTURE_LUMINANCE_SIZE: (T.BASE_LUMINANCE, T.BASE_LUMINANCE_ALPHA),
    E.GL_TEXTURE_INTENSITY_SIZE: (T.BASE_INTENSITY,)}


def _level_param(st, target, level, pname):
    """Width, height (border included), internal format, border and component sizes of one
    level (0, and format 1, for a level never given)."""
    check_enum(target, _TARGETS)
    if level < 0 or level > MAX_LEVEL:
        raise Fail(E.GL_INVALID_VALUE)
    obj = texture_state(st).current(target)
    img = obj.levels.get(level)
    if pname == E.GL_TEXTURE_WIDTH:
        return 0 if img is None else img.shape[1]
    if pname == E.GL_TEXTURE_HEIGHT:
        return 0 if img is None else img.shape[0]
    if pname == E.GL_TEXTURE_INTERNAL_FORMAT:
        return obj.level_format.get(level, 1)
    if pname == E.GL_TEXTURE_BORDER:
        return obj.level_border.get(level, 0)
    if pname in _SIZE_COMPONENTS:
        return 8 if img is not None and obj.level_base[level] in _SIZE_COMPONENTS[pname] else 0
    raise Fail(E.GL_INVALID_ENUM)


@gl_call(kind="read", immediate=True)
def glGetTexLevelParameteriv(st, target, level, pname):
    return _level_param(st, target, level, pname)


@gl_call(kind="read", immediate=True)
def glGetTexLevelParameterfv(st, target, level, pname):
    return float(_level_param(st, target, level, pname))


@gl_call(kind="read", immediate=True)
def glGetTexImage(st, target, level, format, type, array=None):
    """A level's texels (border included) in a colour format and type, as glReadPixels
    packs pixels (but LUMINANCE is R), shaped as PyOpenGL shapes it: (width, height[,
    components]) over the rows in memory order, (width[, components]) for 1D. GL 1.1 6.1.4
    (table 6.1): a luminance or intensity texel reads as R with G = B = 0, missing alpha
    (intensity's too) as 1."""
    from .readback import _COLOR_FORMATS, _TYPES as READ_TYPES, color_pixels
    check_enum(target, (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D))
    if format not in _COLOR_FORMATS or type not in READ_TYPES:
        raise Fail(E.GL_INVALID_ENUM)
    level = int(level)
    if level < 0 or level > MAX_LEVEL:
        raise Fail(E.GL_INVALID_VALUE)
    obj = texture_state(st).current(target)
    img = obj.levels.get(level)
    if img is None:
        return None       # no image: GL writes nothing
    unit = img.astype(np.float64)
    base = obj.level_base.get(level)
    if base in (T.BASE_LUMINANCE, T.BASE_LUMINANCE_ALPHA, T.BASE_INTENSITY):
        unit[..., 1:3] = 0.0
    if base == T.BASE_INTENSITY:
        unit[..., 3] = 1.0
    data = np.ascontiguousarray(color_pixels(unit, format, type, luminance_is_red=True))
    comps = data.shape[-1]
    shape = (data.shape[1],) if target == E.GL_TEXTURE_1D else (data.shape[1], data.shape[0])
    return data.reshape(shape + ((comps,) if comps > 1 else ()))


@gl_call()
def glPrioritizeTextures(st, *args):
    """PyOpenGL: glPrioritizeTextures(textures, priorities) or (n, textures, priorities);
    priorities are clamped to [0, 1]; name 0 and unknown names are skipped."""
    textures, priorities = args[-2], args[-1]
    names = np.atleast_1d(np.asarray(textures, np.int64))
    prios = np.atleast_1d(np.asarray(priorities, np.float64))
    n = int(args[0]) if len(args) == 3 else len(names)
    if n < 0:
        raise Fail(E.GL_INVALID_VALUE)
    ts = texture_state(st)
    for t, p in zip(names[:n], prios[:n]):
        obj = ts.objects.get(int(t))
        if int(t) != 0 and obj is not None:
            obj.priority = min(max(float(p), 0.0), 1.0)


@gl_call(kind="read", immediate=True)
def glAreTexturesResident(st, *args):
    """Every texture is resident in a software renderer. PyOpenGL's forms: (textures),
    (n, textures), (textures, residences), (n, textures, residences); it returns the
    residences, all 1. Name 0 or a name that is not a texture is GL_INVALID_VALUE."""
    counted = len(args) == 3 or (len(args) == 2 and np.ndim(args[0]) == 0)
    names = np.atleast_1d(np.asarray(args[1] if counted else args[0], np.int64))
    if counted:
        names = names[:int(args[0])]
    ts = texture_state(st)
    if any(int(t) == 0 or int(t) not in ts.objects for t in names):
        raise Fail(E.GL_INVALID_VALUE)
    return np.ones(len(names), np.uint8)


# --- environment ---------------------------------------------------------------------------
def _set_env(st, target, pname, values):
    if target != E.GL_TEXTURE_ENV:
        raise Fail(E.GL_INVALID_ENUM)
    ts = texture_state(st)
    if pname == E.GL_TEXTURE_ENV_MODE:
        ts.env_mode = check_enum(int(values[0]), ENV_MODES)
    elif pname == E.GL_TEXTURE_ENV_COLOR:
        ts.env_color = tuple(min(max(c, 0.0), 1.0) for c in pad_vector(values[:4], _OPAQUE_BLACK))
    else:
        raise Fail(E.GL_INVALID_ENUM)


@gl_call()
def glTexEnvi(st, target, pname, param):
    if pname == E.GL_TEXTURE_ENV_COLOR:
        raise Fail(E.GL_INVALID_ENUM)
    _set_env(st, target, pname, (param,))


glTexEnvf = glTexEnvi


@gl_call()
def glTexEnvfv(st, target, pname, params):
    _set_env(st, target, pname, np.atleast_1d(np.asarray(params, np.float64)))


@gl_call()
def glTexEnviv(st, target, pname, params):
    v = np.atleast_1d(np.asarray(params, np.float64))
    if pname == E.GL_TEXTURE_ENV_COLOR:
        v = v / 2147483647.0
    _set_env(st, target, pname, v)


@gl_call(kind="read", immediate=True)
def glGetTexEnviv(st, target, pname):
    ts = texture_state(st)
    if target != E.GL_TEXTURE_ENV:
        raise Fail(E.GL_INVALID_ENUM)
    if pname == E.GL_TEXTURE_ENV_MODE:
        return ts.env_mode
    if pname == E.GL_TEXTURE_ENV_COLOR:
        return np.rint(np.array(ts.env_color) * 2147483647.0).astype(np.int64)
    raise Fail(E.GL_INVALID_ENUM)


@gl_call(kind="read", immediate=True)
def glGetTexEnvfv(st, target, pname):
    ts = texture_state(st)
    if target != E.GL_TEXTURE_ENV:
        raise Fail(E.GL_INVALID_ENUM)
    if pname == E.GL_TEXTURE_ENV_MODE:
        return float(ts.env_mode)
    if pname == E.GL_TEXTURE_ENV_COLOR:
        return np.array(ts.env_color)
    raise Fail(E.GL_INVALID_ENUM)


__all__ = [n for n in dir() if n.startswith("gl") and not n.startswith("glu")]


# --- gluBuild2DMipmaps ---------------------------------------------------------------------
def _nearest_power(value):
    """libGLU's nearestPower: halve until 1 or 3; 3 rounds up (6 -> 8, 5 -> 4)."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _box_scale(img, w, h):
    """Area-weighted box filter of img (h0, w0, c) float to (h, w, c) (each output pixel is
    the mean of the input area it covers), as gluScaleImage when shrinking."""
    h0, w0 = img.shape[:2]

    def weights(n0, n):
        m = np.zeros((n, n0))
        step = n0 / n
        for k in range(n):
            a, b = k * step, (k + 1) * step
            for i in range(int(np.floor(a)), min(int(np.ceil(b)), n0)):
                m[k, i] = min(b, i + 1) - max(a, i)
        return m / m.sum(axis=1, keepdims=True)
    return np.einsum("yi,ixc,zx->yzc", weights(h0, h), img, weights(w0, w))


def _halve(img, integer):
    """libGLU halveImage: 2x2 means ((a + b + c + d + 2) / 4 in integers); a 1-pixel-wide or
    -high image halves along its long side ((a + b) / 2, truncated)."""
    h, w = img.shape[:2]
    if h > 1 and w > 1:
        s = img[0::2, 0::2] + img[0::2, 1::2] + img[1::2, 0::2] + img[1::2, 1::2]
        return (s + 2) // 4 if integer else s / 4
    s = img[:, 0::2] + img[:, 1::2] if h == 1 else img[0::2] + img[1::2]
    return s // 2 if integer else s / 2


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """All levels down to 1x1 from the image scaled to power-of-two sizes (libGLU's
    closestFit without the proxy checks), each halved from the previous one."""
    st = _state_now()
    if width < 1 or height < 1:
        return 100901    # GLU_INVALID_VALUE
    if format not in _IMAGE_FORMATS or type not in _TYPES:
        return 100900    # GLU_INVALID_ENUM
    comps = _FORMAT_COMPONENTS[format]
    img = _unpack(st, int(width), int(height), comps, type, data)
    integer = type == E.GL_UNSIGNED_BYTE
    work = img.astype(np.int64 if integer else np.float64)
    w2 = min(_nearest_power(int(width)), MAX_TEXTURE_SIZE)
    h2 = min(_nearest_power(int(height)), MAX_TEXTURE_SIZE)
    if (w2, h2) != (width, height):
        scaled = _box_scale(work.astype(np.float64), w2, h2)
        work = np.floor(scaled + 0.5).astype(np.int64) if integer else scaled
    dtype = np.uint8 if integer else np.float32
    saved = dict(st.pixel_store)
    # libGLU uploads its own buffers with the default unpack state (alignment 1).
    for p, v in ((E.GL_UNPACK_ALIGNMENT, 1), (E.GL_UNPACK_ROW_LENGTH, 0), (E.GL_UNPACK_SKIP_ROWS, 0),
                 (E.GL_UNPACK_SKIP_PIXELS, 0), (E.GL_UNPACK_SWAP_BYTES, 0)):
        st.pixel_store[p] = v
    try:
        level = 0
        while True:
            h, w = work.shape[:2]
            glTexImage2D(target, level, internalFormat, w, h, 0, format,
                         E.GL_UNSIGNED_BYTE if integer else E.GL_FLOAT, work.astype(dtype).tobytes())
            if w == 1 and h == 1:
                break
            work = _halve(work, integer)
            level += 1
    finally:
        st.pixel_store.clear()
        st.pixel_store.update(saved)
    return 0
