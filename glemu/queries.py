"""State queries and glReadPixels, returning numpy values shaped as PyOpenGL shapes them.

Each queryable name maps to a getter and a kind that decides the spec's conversions
(GL 1.5 section 6.1.2): 'b' boolean, 'i' integer or enum, 'f' float (rounded for integer
queries), 'n' normalised float (colours, depth range and clear value, alpha reference,
normals: mapped linearly onto the integer range), 'm' a matrix (column-major).
"""
import numpy as np

from . import enums as E
from . import fog as _fog
from . import pixels as _pixels
from . import attrib as _attrib
from . import arrays as _arrays
from . import evaluators as _evaluators
from . import select as _select
from . import logicop as _logicop
from . import stipple as _stipple
from . import texture as _texture
from ._call import Fail, check_enum, gl_call
from .conversions import _to_int
from .state import MAX_STACK, MAX_VIEWPORT_DIM, STENCIL_BACK, STENCIL_BACK_EXT

VENDOR = b"stencilemu"
RENDERER = b"glemu software rasterizer"
VERSION = b"1.1 glemu 0.1"
# Only what is really implemented.
EXTENSIONS = (b"GL_EXT_stencil_wrap GL_EXT_blend_color GL_NV_blend_square GL_EXT_stencil_two_side"
              b" GL_ARB_depth_clamp GL_NV_depth_clamp")


def _fb(st):
    return st.ctx.fb


def _stencil_max(st):
    return (1 << _fb(st).stencil_bits) - 1


def _active_face(st):
    return st.stencil_faces[st.stencil_active_face]


def _back_face(st):
    return st.stencil_faces[STENCIL_BACK]


def _stencil_ref(st, sf):
    return min(max(sf.ref, 0), _stencil_max(st))


def _uint_as_int(v):
    # Mesa converts unsigned state beyond INT_MAX by clamping, not by wrapping.
    return min(int(v), 0x7FFFFFFF)


_GETTERS = {
    E.GL_CURRENT_COLOR: ("n", lambda st: st.color),
    E.GL_CURRENT_NORMAL: ("n", lambda st: st.normal),
    E.GL_CURRENT_TEXTURE_COORDS: ("f", lambda st: st.texcoord),
    E.GL_POINT_SIZE: ("f", lambda st: (st.point_size,)),
    E.GL_LINE_WIDTH: ("f", lambda st: (st.line_width,)),
    E.GL_POINT_SIZE_RANGE: ("f", lambda st: (1.0, 255.0)),
    E.GL_ALIASED_POINT_SIZE_RANGE: ("f", lambda st: (1.0, 255.0)),
    E.GL_POINT_SIZE_GRANULARITY: ("f", lambda st: (1.0,)),
    E.GL_LINE_WIDTH_RANGE: ("f", lambda st: (1.0, 255.0)),
    E.GL_ALIASED_LINE_WIDTH_RANGE: ("f", lambda st: (1.0, 255.0)),
    E.GL_LINE_WIDTH_GRANULARITY: ("f", lambda st: (1.0,)),
    E.GL_CULL_FACE_MODE: ("i", lambda st: (st.cull_face,)),
    E.GL_FRONT_FACE: ("i", lambda st: (st.front_face,)),
    E.GL_SHADE_MODEL: ("i", lambda st: (st.shade_model,)),
    E.GL_DEPTH_RANGE: ("n", lambda st: st.depth_range),
    E.GL_DEPTH_WRITEMASK: ("b", lambda st: (st.depth_write,)),
    E.GL_DEPTH_CLEAR_VALUE: ("n", lambda st: (st.clear_depth,)),
    E.GL_DEPTH_FUNC: ("i", lambda st: (st.depth_func,)),
    E.GL_STENCIL_CLEAR_VALUE: ("i", lambda st: (st.clear_stencil & _stencil_max(st),)),
    # GL_STENCIL_* read the face glActiveStencilFaceEXT chose, GL_STENCIL_BACK_* the GL 2.0
    # back face (as Mesa, main/get.c); the reference is reported clamped to the stencil range.
    E.GL_STENCIL_FUNC: ("i", lambda st: (_active_face(st).func,)),
    E.GL_STENCIL_VALUE_MASK: ("i", lambda st: (_uint_as_int(_active_face(st).value_mask),)),
    E.GL_STENCIL_FAIL: ("i", lambda st: (_active_face(st).fail,)),
    E.GL_STENCIL_PASS_DEPTH_FAIL: ("i", lambda st: (_active_face(st).zfail,)),
    E.GL_STENCIL_PASS_DEPTH_PASS: ("i", lambda st: (_active_face(st).zpass,)),
    E.GL_STENCIL_REF: ("i", lambda st: (_stencil_ref(st, _active_face(st)),)),
    E.GL_STENCIL_WRITEMASK: ("i", lambda st: (_active_face(st).write_mask & _stencil_max(st),)),
    E.GL_STENCIL_BACK_FUNC: ("i", lambda st: (_back_face(st).func,)),
    E.GL_STENCIL_BACK_VALUE_MASK: ("i", lambda st: (_uint_as_int(_back_face(st).value_mask),)),
    E.GL_STENCIL_BACK_FAIL: ("i", lambda st: (_back_face(st).fail,)),
    E.GL_STENCIL_BACK_PASS_DEPTH_FAIL: ("i", lambda st: (_back_face(st).zfail,)),
    E.GL_STENCIL_BACK_PASS_DEPTH_PASS: ("i", lambda st: (_back_face(st).zpass,)),
    E.GL_STENCIL_BACK_REF: ("i", lambda st: (_stencil_ref(st, _back_face(st)),)),
    E.GL_STENCIL_BACK_WRITEMASK: ("i", lambda st: (_back_face(st).write_mask & _stencil_max(st),)),
    E.GL_ACTIVE_STENCIL_FACE_EXT: ("i", lambda st: (E.GL_BACK if st.stencil_active_face == STENCIL_BACK_EXT
                                                    else E.GL_FRONT,)),
    E.GL_MATRIX_MODE: ("i", lambda st: (st.matrix_mode,)),
    E.GL_VIEWPORT: ("i", lambda st: st.viewport),
    E.GL_MODELVIEW_STACK_DEPTH: ("i", lambda st: (len(st.stacks[E.GL_MODELVIEW]),)),
    E.GL_PROJECTION_STACK_DEPTH: ("i", lambda st: (len(st.stacks[E.GL_PROJECTION]),)),
    E.GL_TEXTURE_STACK_DEPTH: ("i", lambda st: (len(st.stacks[E.GL_TEXTURE]),)),
    E.GL_MODELVIEW_MATRIX: ("m", lambda st: st.matrix(E.GL_MODELVIEW)),
    E.GL_PROJECTION_MATRIX: ("m", lambda st: st.matrix(E.GL_PROJECTION)),
    E.GL_TEXTURE_MATRIX: ("m", lambda st: st.matrix(E.GL_TEXTURE)),
    E.GL_ALPHA_TEST_FUNC: ("i", lambda st: (st.alpha_func,)),
    E.GL_ALPHA_TEST_REF: ("n", lambda st: (st.alpha_ref,)),
    E.GL_BLEND_SRC: ("i", lambda st: (st.blend_src,)),
    E.GL_BLEND_DST: ("i", lambda st: (st.blend_dst,)),
    E.GL_BLEND_COLOR: ("n", lambda st: st.blend_color),
    E.GL_SCISSOR_BOX: ("i", lambda st: st.scissor),
    E.GL_COLOR_CLEAR_VALUE: ("n", lambda st: st.clear_color),
    E.GL_COLOR_WRITEMASK: ("b", lambda st: st.color_mask),
    E.GL_ACCUM_CLEAR_VALUE: ("n", lambda st: st.clear_accum),
    E.GL_DOUBLEBUFFER: ("b", lambda st: (st.ctx.double,)),
    E.GL_STEREO: ("b", lambda st: (False,)),
    E.GL_RGBA_MODE: ("b", lambda st: (True,)),
    E.GL_INDEX_MODE: ("b", lambda st: (False,)),
    E.GL_MAX_MODELVIEW_STACK_DEPTH: ("i", lambda st: (MAX_STACK[E.GL_MODELVIEW],)),
    E.GL_MAX_PROJECTION_STACK_DEPTH: ("i", lambda st: (MAX_STACK[E.GL_PROJECTION],)),
    E.GL_MAX_TEXTURE_STACK_DEPTH: ("i", lambda st: (MAX_STACK[E.GL_TEXTURE],)),
    E.GL_MAX_VIEWPORT_DIMS: ("i", lambda st: (MAX_VIEWPORT_DIM, MAX_VIEWPORT_DIM)),
    E.GL_SUBPIXEL_BITS: ("i", lambda st: (8,)),
    E.GL_RED_BITS: ("i", lambda st: (8,)),
    E.GL_GREEN_BITS: ("i", lambda st: (8,)),
    E.GL_BLUE_BITS: ("i", lambda st: (8,)),
    E.GL_ALPHA_BITS: ("i", lambda st: (_fb(st).alpha_bits,)),
    E.GL_DEPTH_BITS: ("i", lambda st: (_fb(st).depth_bits,)),
    E.GL_STENCIL_BITS: ("i", lambda st: (_fb(st).stencil_bits,)),
    E.GL_ACCUM_RED_BITS: ("i", lambda st: (_fb(st).accum_bits,)),
    E.GL_ACCUM_GREEN_BITS: ("i", lambda st: (_fb(st).accum_bits,)),
    E.GL_ACCUM_BLUE_BITS: ("i", lambda st: (_fb(st).accum_bits,)),
    E.GL_ACCUM_ALPHA_BITS: ("i", lambda st: (_fb(st).accum_bits,)),
    E.GL_INDEX_BITS: ("i", lambda st: (0,)),
    E.GL_AUX_BUFFERS: ("i", lambda st: (0,)),
    E.GL_DRAW_BUFFER: ("i", lambda st: (st.draw_buffer,)),
    E.GL_READ_BUFFER: ("i", lambda st: (st.read_buffer,)),
    E.GL_POLYGON_OFFSET_FACTOR: ("f", lambda st: (st.polygon_offset[0],)),
    E.GL_POLYGON_OFFSET_UNITS: ("f", lambda st: (st.polygon_offset[1],)),
    E.GL_RENDER_MODE: ("i", lambda st: (st.render_mode,)),
    E.GL_FEEDBACK_BUFFER_SIZE: ("i", lambda st: (st.feedback.size if st.feedback else 0,)),
    E.GL_FEEDBACK_BUFFER_TYPE: ("i", lambda st: (st.feedback.type if st.feedback else E.GL_2D,)),
    E.GL_PACK_ALIGNMENT: ("i", lambda st: (st.pixel_store.get(E.GL_PACK_ALIGNMENT, 4),)),
    E.GL_UNPACK_ALIGNMENT: ("i", lambda st: (st.pixel_store.get(E.GL_UNPACK_ALIGNMENT, 4),)),
    E.GL_LIST_BASE: ("i", lambda st: (st.list_base,)),
    E.GL_LIST_INDEX: ("i", lambda st: (st.list_compiling[0] if st.list_compiling else 0,)),
    E.GL_LIST_MODE: ("i", lambda st: (st.list_compiling[1] if st.list_compiling else 0,)),
    E.GL_MAX_LIST_NESTING: ("i", lambda st: (64,)),
    E.GL_LIGHT_MODEL_AMBIENT: ("n", lambda st: st.lighting.model_ambient),
    E.GL_LIGHT_MODEL_LOCAL_VIEWER: ("b", lambda st: (st.lighting.local_viewer,)),
    E.GL_LIGHT_MODEL_TWO_SIDE: ("b", lambda st: (st.lighting.two_side,)),
    E.GL_COLOR_MATERIAL_FACE: ("i", lambda st: (st.lighting.color_material_face,)),
    E.GL_COLOR_MATERIAL_PARAMETER: ("i", lambda st: (st.lighting.color_material_mode,)),
    E.GL_MAX_LIGHTS: ("i", lambda st: (8,)),
    E.GL_PERSPECTIVE_CORRECTION_HINT: ("i", lambda st: (st.hints.get(E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_DONT_CARE),)),
}
_GETTERS.update({
    E.GL_CURRENT_RASTER_POSITION: ("f", lambda st: st.raster_pos),
    E.GL_CURRENT_RASTER_POSITION_VALID: ("b", lambda st: (st.raster_valid,)),
    E.GL_CURRENT_RASTER_COLOR: ("n", lambda st: st.raster_color),
    E.GL_CURRENT_RASTER_DISTANCE: ("f", lambda st: (st.raster_distance,)),
    E.GL_CURRENT_RASTER_TEXTURE_COORDS: ("f", lambda st: (0.0, 0.0, 0.0, 1.0)),
    E.GL_ZOOM_X: ("f", lambda st: (st.pixel_zoom[0],)),
    E.GL_ZOOM_Y: ("f", lambda st: (st.pixel_zoom[1],)),
    E.GL_MAX_PIXEL_MAP_TABLE: ("i", lambda st: (_pixels.MAX_PIXEL_MAP_TABLE,)),
})
for _q, _m in _pixels.MAP_SIZE_QUERIES.items():
    _GETTERS[_q] = ("i", (lambda m: lambda st: (len(_pixels.pixel_map(st, m)),))(_m))
for _p in _pixels.TRANSFER_DEFAULTS:
    _GETTERS[_p] = ("b" if _p in (E.GL_MAP_COLOR, E.GL_MAP_STENCIL) else
                    "i" if _p in (E.GL_INDEX_SHIFT, E.GL_INDEX_OFFSET) else "f",
                    (lambda p: lambda st: (_pixels.transfer(st, p),))(_p))
# Texturing and fog (glemu/texture.py, glemu/fog.py).
_GETTERS.update({
    E.GL_TEXTURE_BINDING_2D: ("i", lambda st: (_texture.texture_state(st).bound,)),
    E.GL_TEXTURE_BINDING_1D: ("i", lambda st: (_texture.texture_state(st).bound_1d,)),
    E.GL_MAX_TEXTURE_SIZE: ("i", lambda st: (_texture.MAX_TEXTURE_SIZE,)),
    E.GL_FOG_MODE: ("i", lambda st: (_fog.fog_state(st).mode,)),
    E.GL_FOG_DENSITY: ("f", lambda st: (_fog.fog_state(st).density,)),
    E.GL_FOG_START: ("f", lambda st: (_fog.fog_state(st).start,)),
    E.GL_FOG_END: ("f", lambda st: (_fog.fog_state(st).end,)),
    E.GL_FOG_INDEX: ("f", lambda st: (_fog.fog_state(st).index,)),
    E.GL_FOG_COLOR: ("n", lambda st: _fog.fog_state(st).color),
})
# glPolygonMode, glEdgeFlag (glemu/polygon.py).
_GETTERS.update({
    E.GL_POLYGON_MODE: ("i", lambda st: st.polygon_mode),
    E.GL_EDGE_FLAG: ("b", lambda st: (st.edge_flag,)),
    E.GL_MAX_CLIP_PLANES: ("i", lambda st: (6,)),
    E.GL_ATTRIB_STACK_DEPTH: ("i", lambda st: (_attrib.attrib_stack_depth(st),)),
    E.GL_MAX_ATTRIB_STACK_DEPTH: ("i", lambda st: (_attrib.MAX_ATTRIB_STACK_DEPTH,)),
})
# Vertex arrays and the client attribute stack (glemu/arrays.py).
_GETTERS.update(_arrays.GETTERS)
# Evaluator grids and limits (glemu/evaluators.py).
_GETTERS.update(_evaluators.GETTERS)
_GETTERS.update(_select.GETTERS)
_GETTERS.update(_logicop.GETTERS)
_GETTERS.update(_stipple.GETTERS)
for _cap in list(__import__("glemu.state", fromlist=["CAPABILITIES"]).CAPABILITIES):
    _GETTERS.setdefault(_cap, ("b", (lambda c: lambda st: (st.enabled[c],))(_cap)))

def _query(st, pname, out):
    if pname not in _GETTERS:
        raise Fail(E.GL_INVALID_ENUM)
    kind, getter = _GETTERS[pname]
    v = getter(st)
    if kind == "m":
        # GL returns column-major: PyOpenGL's (4, 4) array has one column per row.
        values = np.asarray(v, np.float64).T.reshape(-1)
    else:
        values = [float(x) if kind in ("f", "n") else int(x) for x in v]
    if out == "b":
        arr = np.array([1 if x != 0 else 0 for x in values], np.uint8)
    elif out == "i":
        arr = np.array(_to_int(kind, values), np.int32)
    elif out == "f":
        arr = np.array(values, np.float32)
    else:
        arr = np.array(values, np.float64)
    if kind == "m":
        return arr.reshape(4, 4)
    return arr[0] if arr.size == 1 else arr


@gl_call(kind="read", immediate=True)
def glGetIntegerv(st, pname):
    return _query(st, pname, "i")


@gl_call(kind="read", immediate=True)
def glGetFloatv(st, pname):
    return _query(st, pname, "f")


@gl_call(kind="read", immediate=True)
def glGetDoublev(st, pname):
    return _query(st, pname, "d")


@gl_call(kind="read", immediate=True)
def glGetBooleanv(st, pname):
    return _query(st, pname, "b")


glGetInteger = glGetIntegerv
glGetFloat = glGetFloatv
glGetDouble = glGetDoublev
glGetBoolean = glGetBooleanv


@gl_call(kind="read", immediate=True)
def glIsEnabled(st, cap):
    if cap in _arrays.CLIENT_CAPS:
        return np.uint8(_arrays.client_enabled(st, cap))
    if cap not in st.enabled:
        raise Fail(E.GL_INVALID_ENUM)
    return np.uint8(st.enabled[cap])


@gl_call(kind="read", immediate=True)
def glGetError(st):
    err, st.error = st.error, E.GL_NO_ERROR
    return err


@gl_call(kind="read", immediate=True)
def glGetString(st, name):
    strings = {E.GL_VENDOR: VENDOR, E.GL_RENDERER: RENDERER, E.GL_VERSION: VERSION,
               E.GL_EXTENSIONS: EXTENSIONS}
    if name not in strings:
        raise Fail(E.GL_INVALID_ENUM)
    return strings[name]


_PIXEL_STORE = (E.GL_PACK_ALIGNMENT, E.GL_UNPACK_ALIGNMENT, E.GL_PACK_ROW_LENGTH, E.GL_PACK_SKIP_ROWS,
                E.GL_PACK_SKIP_PIXELS, E.GL_UNPACK_ROW_LENGTH, E.GL_UNPACK_SKIP_ROWS,
                E.GL_UNPACK_SKIP_PIXELS, E.GL_PACK_SWAP_BYTES, E.GL_PACK_LSB_FIRST,
                E.GL_UNPACK_SWAP_BYTES, E.GL_UNPACK_LSB_FIRST)
# The pixel store queries (GL 1.1 tables 6.17, 6.18); a value never set has its initial one.
for _p in _PIXEL_STORE:
    _GETTERS[_p] = ("i", (lambda p, initial: lambda st: (st.pixel_store.get(p, initial),))(
        _p, 4 if _p in (E.GL_PACK_ALIGNMENT, E.GL_UNPACK_ALIGNMENT) else 0))


@gl_call(immediate=True)
def glPixelStorei(st, pname, param):
    check_enum(pname, _PIXEL_STORE)
    if pname in (E.GL_PACK_ALIGNMENT, E.GL_UNPACK_ALIGNMENT) and param not in (1, 2, 4, 8):
        raise Fail(E.GL_INVALID_VALUE)
    if param < 0:
        raise Fail(E.GL_INVALID_VALUE)
    st.pixel_store[pname] = int(param)


glPixelStoref = glPixelStorei

__all__ = [n for n in dir() if n.startswith("gl")]
