"""Raster position, pixel rectangles and buffer selection: glRasterPos*, glWindowPos*,
glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelMap*, glPixelTransfer*,
glDrawBuffer, glReadBuffer.

Unpacking follows GL 1.5 section 3.6 (row length, skips, alignment, byte swapping, LSB
first for bitmaps); the pixel transfer operations (scale and bias, index shift and offset,
the pixel maps) run over the whole image in numpy; core/pixels.py then maps the image onto
the window with the zoom and runs the fragments. Rendering is in RGBA mode, so colour
indices always go through the I_TO_R/G/B/A maps (3.6.5).
"""
import numpy as np

from core import pixels as P

from . import context
from . import enums as E
from ._call import Fail, check_enum, gl_call
from .feedback import feedback_pixels
from .select import raster_hit
from .lighting import light_vertices
from .state import transform

MAX_PIXEL_MAP_TABLE = 256

# Components per group of each format accepted by glDrawPixels (colour ones map to RGBA below).
_FORMAT_COMPONENTS = {
    E.GL_RGBA: 4, E.GL_RGB: 3, E.GL_BGRA: 4, E.GL_BGR: 3, E.GL_RED: 1, E.GL_GREEN: 1, E.GL_BLUE: 1,
    E.GL_ALPHA: 1, E.GL_LUMINANCE: 1, E.GL_LUMINANCE_ALPHA: 2, E.GL_COLOR_INDEX: 1,
    E.GL_STENCIL_INDEX: 1, E.GL_DEPTH_COMPONENT: 1}
_TYPES = {E.GL_UNSIGNED_BYTE: np.uint8, E.GL_BYTE: np.int8, E.GL_UNSIGNED_SHORT: np.uint16,
          E.GL_SHORT: np.int16, E.GL_UNSIGNED_INT: np.uint32, E.GL_INT: np.int32, E.GL_FLOAT: np.float32}
_INDEX_FORMATS = (E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX)

_COLOR_MAPS = (E.GL_PIXEL_MAP_I_TO_R, E.GL_PIXEL_MAP_I_TO_G, E.GL_PIXEL_MAP_I_TO_B, E.GL_PIXEL_MAP_I_TO_A,
               E.GL_PIXEL_MAP_R_TO_R, E.GL_PIXEL_MAP_G_TO_G, E.GL_PIXEL_MAP_B_TO_B, E.GL_PIXEL_MAP_A_TO_A)
_INDEX_MAPS = (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S)
PIXEL_MAPS = _COLOR_MAPS + _INDEX_MAPS
# Size query of each map (GL_PIXEL_MAP_x_SIZE = map + 0x40).
MAP_SIZE_QUERIES = {m + 0x40: m for m in PIXEL_MAPS}

# glPixelTransfer parameters and their initial values.
TRANSFER_DEFAULTS = {
    E.GL_MAP_COLOR: 0, E.GL_MAP_STENCIL: 0, E.GL_INDEX_SHIFT: 0, E.GL_INDEX_OFFSET: 0,
    E.GL_RED_SCALE: 1.0, E.GL_GREEN_SCALE: 1.0, E.GL_BLUE_SCALE: 1.0, E.GL_ALPHA_SCALE: 1.0,
    E.GL_DEPTH_SCALE: 1.0, E.GL_RED_BIAS: 0.0, E.GL_GREEN_BIAS: 0.0, E.GL_BLUE_BIAS: 0.0,
    E.GL_ALPHA_BIAS: 0.0, E.GL_DEPTH_BIAS: 0.0}
_SCALES = (E.GL_RED_SCALE, E.GL_GREEN_SCALE, E.GL_BLUE_SCALE, E.GL_ALPHA_SCALE)
_BIASES = (E.GL_RED_BIAS, E.GL_GREEN_BIAS, E.GL_BLUE_BIAS, E.GL_ALPHA_BIAS)


def transfer(st, pname):
    return st.pixel_transfer.get(pname, TRANSFER_DEFAULTS[pname])


def pixel_map(st, m):
    """The map's values as float64 (initially one entry, 0)."""
    return st.pixel_maps.get(m, np.zeros(1))


# --- raster position -----------------------------------------------------------------------
def _set_raster(st, x, y, z, w):
    """glRasterPos: the point goes through the vertex transform and the clip test
    (GL 1.5 2.13); outside the view volume the raster position becomes invalid and the
    other raster state keeps its values."""
    obj = np.array([[float(x), float(y), float(z), float(w)]])
    modelview = st.stacks[E.GL_MODELVIEW][-1]
    mvp = st.mvp()
    clip = transform(obj, mvp)[0]
    cw = clip[3]
    if not (np.all(np.abs(clip[:3]) <= cw) and cw > 0):
        st.raster_valid = False
        return
    ndc = clip[:3] / cw
    vx, vy, vw, vh = st.viewport
    near, far = st.depth_range
    st.raster_pos = (vx + vw * (1.0 + ndc[0]) / 2.0, vy + vh * (1.0 + ndc[1]) / 2.0,
                     near + (far - near) * (ndc[2] * 0.5 + 0.5), float(cw))
    st.raster_valid = True
    eye = transform(obj, modelview)[0]
    st.raster_distance = float(np.sqrt(eye[0] ** 2 + eye[1] ** 2 + eye[2] ** 2))
    color = np.array([st.color], np.float64)
    lit = None
    if st.enabled[E.GL_LIGHTING]:
        lit = light_vertices(st, obj, np.array([st.normal], np.float64), color, [(0, 1, mvp, modelview)])
    st.raster_color = tuple(float(c) for c in np.clip(color[0] if lit is None else lit[0, :4], 0.0, 1.0))
    raster_hit(st)


def _set_window_pos(st, x, y, z=0.0):
    """glWindowPos (GL 1.4, ARB_window_pos): window x and y directly, z mapped by the depth
    range; always valid; colour the current colour, distance 0."""
    near, far = st.depth_range
    zc = min(max(float(z), 0.0), 1.0)
    st.raster_pos = (float(x), float(y), near + (far - near) * zc, 1.0)
    st.raster_valid = True
    st.raster_distance = 0.0
    st.raster_color = tuple(min(max(float(c), 0.0), 1.0) for c in st.color)
    raster_hit(st)


def _make_raster_pos(n, suffix):
    if suffix.endswith("v"):
        def fn(st, v):
            v = [float(c) for c in np.asarray(v).ravel()[:n]]
            _set_raster(st, *(v + [0.0, 1.0][len(v) - 2:]))
    elif n == 2:
        def fn(st, x, y):
            _set_raster(st, x, y, 0.0, 1.0)
    elif n == 3:
        def fn(st, x, y, z):
            _set_raster(st, x, y, z, 1.0)
    else:
        def fn(st, x, y, z, w):
            _set_raster(st, x, y, z, w)
    fn.__name__ = f"glRasterPos{n}{suffix}"
    return gl_call(kind="transform")(fn)


def _make_window_pos(n, suffix):
    if suffix.endswith("v"):
        def fn(st, v):
            _set_window_pos(st, *[float(c) for c in np.asarray(v).ravel()[:n]])
    elif n == 2:
        def fn(st, x, y):
            _set_window_pos(st, x, y)
    else:
        def fn(st, x, y, z):
            _set_window_pos(st, x, y, z)
    fn.__name__ = f"glWindowPos{n}{suffix}"
    return gl_call(kind="transform")(fn)


for _t in ("f", "d", "i", "s"):
    for _v in ("", "v"):
        for _n in (2, 3, 4):
            globals()[f"glRasterPos{_n}{_t}{_v}"] = _make_raster_pos(_n, _t + _v)
        for _n in (2, 3):
            _f = _make_window_pos(_n, _t + _v)
            globals()[f"glWindowPos{_n}{_t}{_v}"] = _f
            globals()[f"glWindowPos{_n}{_t}{_v}ARB"] = _f


def glRasterPos(*v):
    """PyOpenGL's convenience form: glRasterPos(x, y[, z[, w]]) or glRasterPos(sequence)."""
    if len(v) == 1:
        v = tuple(v[0])
    return globals()[f"glRasterPos{len(v)}d"](*v)


def glWindowPos(*v):
    return globals()[f"glWindowPos{len(v)}d"](*v)


# --- unpacking ---------------------------------------------------------------------------------
def _unpack(st, width, height, comps, type_, pixels):
    """The (height, width, comps) image in the type's dtype, rows bottom-up, read from the
    client memory as GL reads it (GL 1.5 3.6.4: row length, skips, alignment, swap bytes)."""
    dt = np.dtype(_TYPES[type_])
    ps = st.pixel_store
    size = dt.itemsize
    row_len = ps.get(E.GL_UNPACK_ROW_LENGTH, 0) or width
    align = ps.get(E.GL_UNPACK_ALIGNMENT, 4)
    stride = comps * row_len * size
    if size < align:
        stride = -(-stride // align) * align
    offset = ps.get(E.GL_UNPACK_SKIP_ROWS, 0) * stride + ps.get(E.GL_UNPACK_SKIP_PIXELS, 0) * comps * size
    raw = _client_bytes(pixels, dt)
    need = offset + (height - 1) * stride + width * comps * size
    if len(raw) < need:
        raise ValueError(f"pixel data too short: {len(raw)} bytes, the unpack state reads {need}")
    rows = np.lib.stride_tricks.as_strided(np.frombuffer(raw, np.uint8, offset=offset),
                                           shape=(height, width * comps * size), strides=(stride, 1))
    img = np.ascontiguousarray(rows).view(dt).reshape(height, width, comps)
    if ps.get(E.GL_UNPACK_SWAP_BYTES, 0) and size > 1:
        img = img.byteswap()
    return img


def _client_bytes(pixels, dt):
    """The bytes C would read: PyOpenGL converts a non-bytes argument to the call's type."""
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        return bytes(pixels)
    return np.ascontiguousarray(np.asarray(pixels), dt).tobytes()


def _unpack_bitmap(st, width, height, bitmap):
    """Bitmap bits as (height, width) uint8 0/1: rows of ceil(row_length / 8) bytes
    (aligned), most significant bit first unless GL_UNPACK_LSB_FIRST."""
    ps = st.pixel_store
    row_len = ps.get(E.GL_UNPACK_ROW_LENGTH, 0) or width
    align = ps.get(E.GL_UNPACK_ALIGNMENT, 4)
    stride = -(-(-(-row_len // 8)) // align) * align
    skip_px = ps.get(E.GL_UNPACK_SKIP_PIXELS, 0)
    raw = np.frombuffer(_client_bytes(bitmap, np.dtype(np.uint8)), np.uint8)
    start = ps.get(E.GL_UNPACK_SKIP_ROWS, 0) * stride
    need = start + (height - 1) * stride + -(-(skip_px + width) // 8)
    if len(raw) < need:
        raise ValueError(f"bitmap data too short: {len(raw)} bytes, the unpack state reads {need}")
    raw = np.concatenate([raw, np.zeros(max(0, start + height * stride - len(raw)), np.uint8)])
    rows = raw[start:start + height * stride].reshape(height, stride)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if ps.get(E.GL_UNPACK_LSB_FIRST, 0) else "big")
    return bits[:, skip_px:skip_px + width]


def _to_unit(img, type_):
    """Components to floats (GL 1.5 table 2.9): unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1)."""
    if type_ == E.GL_FLOAT:
        return img.astype(np.float64)
    info = np.iinfo(img.dtype)
    if info.min == 0:
        return img.astype(np.float64) / float(info.max)
    return (2.0 * img.astype(np.float64) + 1.0) / (2.0 ** info.bits - 1.0)


def _to_rgba(unit, format_):
    """A colour format's components as RGBA (missing colour components 0, alpha 1)."""
    h, w = unit.shape[:2]
    out = np.zeros((h, w, 4))
    out[..., 3] = 1.0
    if format_ in (E.GL_RGBA, E.GL_RGB):
        out[..., :unit.shape[2]] = unit
    elif format_ in (E.GL_BGRA, E.GL_BGR):
        out[..., 2::-1] = unit[..., :3]
        if format_ == E.GL_BGRA:
            out[..., 3] = unit[..., 3]
    elif format_ in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA):
        out[..., :3] = unit[..., :1]
        if format_ == E.GL_LUMINANCE_ALPHA:
            out[..., 3] = unit[..., 1]
    else:
        out[..., {E.GL_RED: 0, E.GL_GREEN: 1, E.GL_BLUE: 2, E.GL_ALPHA: 3}[format_]] = unit[..., 0]
    return out


def _color_transfer(st, rgba):
    """Scale and bias, then the R_TO_R.. maps when GL_MAP_COLOR is on, then the clamp
    (3.6.5). rgba is a fresh float64 array of the caller's, changed in place."""
    scale = np.array([transfer(st, p) for p in _SCALES])
    bias = np.array([transfer(st, p) for p in _BIASES])
    if (scale != 1.0).any() or (bias != 0.0).any():
        rgba *= scale
        rgba += bias
    if transfer(st, E.GL_MAP_COLOR):
        for c, m in enumerate((E.GL_PIXEL_MAP_R_TO_R, E.GL_PIXEL_MAP_G_TO_G, E.GL_PIXEL_MAP_B_TO_B,
                               E.GL_PIXEL_MAP_A_TO_A)):
            table = pixel_map(st, m)
            idx = np.rint(np.clip(rgba[..., c], 0.0, 1.0) * (len(table) - 1)).astype(np.int64)
            rgba[..., c] = table[idx]
    return np.clip(rgba, 0.0, 1.0, out=rgba)


def _index_shift(st, idx):
    """Index shift and offset (3.6.5); idx int64."""
    shift = int(transfer(st, E.GL_INDEX_SHIFT))
    idx = idx << shift if shift >= 0 else idx >> -shift
    return idx + int(transfer(st, E.GL_INDEX_OFFSET))


def _index_to_rgba(st, idx):
    """Colour indices in RGBA mode: through the I_TO_R/G/B/A maps (index masked to each size)."""
    out = np.empty(idx.shape + (4,))
    for c, m in enumerate(_COLOR_MAPS[:4]):
        table = pixel_map(st, m)
        out[..., c] = table[idx & (len(table) - 1)]
    return np.clip(out, 0.0, 1.0)


def _stencil_transfer(st, idx):
    idx = _index_shift(st, idx)
    if transfer(st, E.GL_MAP_STENCIL):
        table = pixel_map(st, E.GL_PIXEL_MAP_S_TO_S)
        idx = table.astype(np.int64)[idx & (len(table) - 1)]
    return idx


def _indices(img, type_):
    if type_ == E.GL_FLOAT:
        return np.trunc(img[..., 0]).astype(np.int64)
    return img[..., 0].astype(np.int64)


# --- drawing -------------------------------------------------------------------------------------
def _pixel_rect(st):
    """Window and scissor box (pixel rectangles ignore the viewport)."""
    fb = st.ctx.fb
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if st.enabled[E.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    return x0, y0, x1, y1


def _raster_color(st):
    return np.array(st.raster_color, np.float64).reshape(1, 1, 4)


def _draw_image(st, kind, values, origin=None):
    """kind 'color' (values (h, w, 4)), 'depth' (values (h, w)) or 'stencil' (values (h, w) int64),
    the image's lower left corner at origin (the raster position unless told)."""
    fb = st.ctx.fb
    ps = st.pipeline_state()
    if origin is None:
        origin = st.raster_pos[:2]
    if kind == "stencil":
        P.draw_stencil(fb, ps, _pixel_rect(st), origin, st.pixel_zoom, values)
    elif kind == "depth":
        h, w = values.shape
        rgba = np.broadcast_to(_raster_color(st), (h, w, 4))
        st.each_draw_buffer(lambda color: P.draw_fragments(
            fb, ps, color, _pixel_rect(st), origin, st.pixel_zoom, rgba=rgba, depth=values))
    else:
        st.each_draw_buffer(lambda color: P.draw_fragments(
            fb, ps, color, _pixel_rect(st), origin, st.pixel_zoom, rgba=values, z=st.raster_pos[2]))


def _compiled(fn, kind):
    """The gl_call of fn under the GL name fn's own name without its leading underscore."""
    fn.__name__ = fn.__name__.lstrip("_")
    return gl_call(kind=kind)(fn)


def _state_now():
    ctx = context.current()
    return None if ctx is None else ctx.state


def glDrawPixels(width, height, format, type, pixels):
    """The client's image is unpacked at the call, with the unpack state of the moment, so
    a display list keeps it as it was when compiled (GL 1.5 5.4); then it is drawn."""
    st = _state_now()
    img = None
    if st is not None and format in _FORMAT_COMPONENTS and type in _TYPES and width > 0 and height > 0:
        img = _unpack(st, int(width), int(height), _FORMAT_COMPONENTS[format], type, pixels)
    elif st is not None and format in _INDEX_FORMATS and type == E.GL_BITMAP and width > 0 and height > 0:
        # One bit per index (0 or 1), unpacked as glBitmap's data is.
        img = _unpack_bitmap(st, int(width), int(height), pixels)[..., None]
    return _glDrawPixels(width, height, format, type, img)


def _glDrawPixels(st, width, height, format, type, img):
    if format not in _FORMAT_COMPONENTS:
        raise Fail(E.GL_INVALID_ENUM)
    if type == E.GL_BITMAP and format not in _INDEX_FORMATS:
        raise Fail(E.GL_INVALID_ENUM)
    if type not in _TYPES and type != E.GL_BITMAP:
        raise Fail(E.GL_INVALID_ENUM)
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    fb = st.ctx.fb
    if (format == E.GL_STENCIL_INDEX and not fb.stencil_bits) or \
            (format == E.GL_DEPTH_COMPONENT and not fb.depth_bits):
        raise Fail(E.GL_INVALID_OPERATION)
    if st.render_mode == E.GL_FEEDBACK:
        return feedback_pixels(st, E.GL_DRAW_PIXEL_TOKEN)
    if st.render_mode == E.GL_SELECT:
        return          # no fragments and, as Mesa, no hit (spec 5.2 leaves pixels out)
    if not st.raster_valid or width == 0 or height == 0:
        return
    if format == E.GL_STENCIL_INDEX:
        _draw_image(st, "stencil", _stencil_transfer(st, _indices(img, type)))
    elif format == E.GL_COLOR_INDEX:
        _draw_image(st, "color", _index_to_rgba(st, _index_shift(st, _indices(img, type))))
    elif format == E.GL_DEPTH_COMPONENT:
        d = _to_unit(img, type)[..., 0] * transfer(st, E.GL_DEPTH_SCALE) + transfer(st, E.GL_DEPTH_BIAS)
        _draw_image(st, "depth", np.clip(d, 0.0, 1.0))
    else:
        _draw_image(st, "color", _color_transfer(st, _to_rgba(_to_unit(img, type), format)))


_glDrawPixels = _compiled(_glDrawPixels, "read")


@gl_call(kind="read")
def glCopyPixels(st, x, y, width, height, type):
    check_enum(type, (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL))
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    fb = st.ctx.fb
    if (type == E.GL_STENCIL and not fb.stencil_bits) or (type == E.GL_DEPTH and not fb.depth_bits):
        raise Fail(E.GL_INVALID_OPERATION)
    if st.render_mode == E.GL_FEEDBACK:
        return feedback_pixels(st, E.GL_COPY_PIXEL_TOKEN)
    if st.render_mode == E.GL_SELECT:
        return
    if not st.raster_valid or width == 0 or height == 0:
        return
    x, y, width, height = int(x), int(y), int(width), int(height)
    # Source pixels outside the window are undefined; they produce no fragments here: the
    # part inside is drawn where it would land in the whole rectangle.
    sx0, sy0, sx1, sy1 = max(x, 0), max(y, 0), min(x + width, fb.width), min(y + height, fb.height)
    if sx0 >= sx1 or sy0 >= sy1:
        return
    zx, zy = st.pixel_zoom
    origin = (st.raster_pos[0] + zx * (sx0 - x), st.raster_pos[1] + zy * (sy0 - y))
    src = (slice(sy0, sy1), slice(sx0, sx1))
    if type == E.GL_COLOR:
        rgba = st.read_color_buffer()[src] / 255.0
        _draw_image(st, "color", _color_transfer(st, rgba), origin=origin)
    elif type == E.GL_DEPTH:
        d = fb.depth_values()[src] / float(fb.ds_format.depth_max)
        d = d * transfer(st, E.GL_DEPTH_SCALE) + transfer(st, E.GL_DEPTH_BIAS)
        _draw_image(st, "depth", np.clip(d, 0.0, 1.0), origin=origin)
    else:
        _draw_image(st, "stencil", _stencil_transfer(st, fb.stencil_values()[src].astype(np.int64)),
                    origin=origin)


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    """Fragments where the bitmap has 1 bits, at floor(raster - orig), with the raster
    colour and depth (no zoom); then the raster position moves by (xmove, ymove). The
    bits are unpacked at the call (kept so by a display list)."""
    st = _state_now()
    bits = None
    if st is not None and width > 0 and height > 0 and bitmap is not None:
        bits = _unpack_bitmap(st, int(width), int(height), bitmap)
    return _glBitmap(width, height, xorig, yorig, xmove, ymove, bits)


def _glBitmap(st, width, height, xorig, yorig, xmove, ymove, bits):
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    if not st.raster_valid:
        return
    width, height = int(width), int(height)
    xr, yr, zr, wr = st.raster_pos
    if st.render_mode == E.GL_FEEDBACK:
        feedback_pixels(st, E.GL_BITMAP_TOKEN)
    elif bits is not None and st.render_mode == E.GL_RENDER:
        rgba = np.broadcast_to(_raster_color(st), (height, width, 4))
        fb = st.ctx.fb
        origin = (float(np.floor(xr - float(xorig))), float(np.floor(yr - float(yorig))))
        st.each_draw_buffer(lambda color: P.draw_fragments(
            fb, st.pipeline_state(), color, _pixel_rect(st), origin, (1.0, 1.0),
            rgba=rgba, present=bits, z=zr))
    st.raster_pos = (xr + float(xmove), yr + float(ymove), zr, wr)


_glBitmap = _compiled(_glBitmap, "read")


@gl_call(kind="transform")
def glPixelZoom(st, xfactor, yfactor):
    st.pixel_zoom = (float(xfactor), float(yfactor))


# --- pixel maps and transfer -----------------------------------------------------------------
def _set_map(st, m, mapsize, values, unit):
    """unit: the integer type's maximum for colour maps of glPixelMapuiv/usv (0 for floats)."""
    check_enum(m, PIXEL_MAPS)
    mapsize = int(mapsize)
    if mapsize < 1 or mapsize > MAX_PIXEL_MAP_TABLE:
        raise Fail(E.GL_INVALID_VALUE)
    if m in _INDEX_MAPS or m in _COLOR_MAPS[:4]:
        if mapsize & (mapsize - 1):
            raise Fail(E.GL_INVALID_VALUE)
    v = np.asarray(values, np.float64).ravel()[:mapsize]
    if len(v) < mapsize:
        raise ValueError(f"pixel map needs {mapsize} values, got {len(v)}")
    if m in _COLOR_MAPS:
        # Colour maps hold values in [0, 1]; unsigned integers are normalised to it.
        v = np.clip(v / unit if unit else v, 0.0, 1.0)
    elif not unit:
        v = np.rint(v)
    st.pixel_maps[m] = v.copy()


def _glPixelMap(st, map, mapsize, values, unit):
    _set_map(st, map, mapsize, values, unit)


_glPixelMap = _compiled(_glPixelMap, "transform")


# The values are copied at the call (a display list keeps them as they were).
def glPixelMapfv(map, mapsize, values):
    _glPixelMap(map, mapsize, np.array(values, np.float64).ravel(), 0)


def glPixelMapuiv(map, mapsize, values):
    _glPixelMap(map, mapsize, np.array(values, np.float64).ravel(), 2.0 ** 32 - 1)


def glPixelMapusv(map, mapsize, values):
    _glPixelMap(map, mapsize, np.array(values, np.float64).ravel(), 65535.0)


def _get_map(st, m, scale, dtype):
    """A map's values as glGetPixelMap returns them: colour maps scaled to the integer
    type's maximum (scale; 0: floats), index maps as they are."""
    check_enum(m, PIXEL_MAPS)
    v = pixel_map(st, m)
    if scale and m in _COLOR_MAPS:
        v = np.rint(v * scale)
    info = np.iinfo(dtype) if np.issubdtype(dtype, np.integer) else None
    return (np.clip(v, info.min, info.max) if info else v).astype(dtype)


@gl_call(kind="read", immediate=True)
def glGetPixelMapfv(st, map):
    return _get_map(st, map, 0, np.float32)


@gl_call(kind="read", immediate=True)
def glGetPixelMapuiv(st, map):
    return _get_map(st, map, 2.0 ** 32 - 1, np.uint32)


@gl_call(kind="read", immediate=True)
def glGetPixelMapusv(st, map):
    return _get_map(st, map, 65535.0, np.uint16)


@gl_call(kind="transform")
def glPixelTransferf(st, pname, param):
    check_enum(pname, TRANSFER_DEFAULTS)
    if pname in (E.GL_MAP_COLOR, E.GL_MAP_STENCIL):
        st.pixel_transfer[pname] = int(bool(param))
    elif pname in (E.GL_INDEX_SHIFT, E.GL_INDEX_OFFSET):
        st.pixel_transfer[pname] = int(round(float(param)))
    else:
        st.pixel_transfer[pname] = float(param)


glPixelTransferi = glPixelTransferf


# --- colour buffer selection ---------------------------------------------------------------
def _buffer_exists(st, mode, for_read):
    """Which of the context's colour buffers `mode` names, or raise the spec's error:
    INVALID_ENUM for a name that is no buffer, INVALID_OPERATION for one the context lacks
    (no stereo, no auxiliary buffers, no back buffer when single-buffered)."""
    names = (E.GL_FRONT, E.GL_BACK, E.GL_LEFT, E.GL_RIGHT, E.GL_FRONT_LEFT, E.GL_FRONT_RIGHT,
             E.GL_BACK_LEFT, E.GL_BACK_RIGHT, E.GL_FRONT_AND_BACK, E.GL_AUX0, E.GL_AUX1, E.GL_AUX2,
             E.GL_AUX3) + (() if for_read else (E.GL_NONE,))
    if for_read and mode == E.GL_FRONT_AND_BACK:
        raise Fail(E.GL_INVALID_ENUM)
    check_enum(mode, names)
    double = st.ctx.double
    if mode in (E.GL_RIGHT, E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT, E.GL_AUX0, E.GL_AUX1, E.GL_AUX2, E.GL_AUX3):
        raise Fail(E.GL_INVALID_OPERATION)
    if mode in (E.GL_BACK, E.GL_BACK_LEFT) and not double:
        raise Fail(E.GL_INVALID_OPERATION)


@gl_call()
def glDrawBuffer(st, mode):
    _buffer_exists(st, mode, False)
    st.draw_buffer = mode


@gl_call(kind="read")
def glReadBuffer(st, mode):
    _buffer_exists(st, mode, True)
    st.read_buffer = mode


__all__ = [n for n in dir() if n.startswith("gl")]
