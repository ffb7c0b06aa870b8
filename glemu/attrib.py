"""glPushAttrib / glPopAttrib (GL 1.5, 6.1.14, table 6.x "attribute" column).

Each group names the GLState fields and glEnable capabilities it saves; a push stores a
deep copy of those named by the mask, a pop restores exactly what its push saved. The
stack holds MAX_ATTRIB_STACK_DEPTH entries (GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW beyond).
Groups without state in glemu (evaluators) save nothing more than their enables.
Texture, texgen and fog state live in glemu/texture.py, glemu/texgen.py and glemu/fog.py:
their records are saved when they exist. GL_TEXTURE_BIT (table 6.15/6.16) saves the 1D
and 2D bindings, the parameters of the objects bound then (filters, wraps, border
colour, priority: not their images), the environment and the texgen modes and planes; a
pop rebinds the saved names and restores those objects' parameters, skipping
an object deleted since (as Mesa).
"""
import copy

from . import enums as E
from ._call import Fail, gl_call

MAX_ATTRIB_STACK_DEPTH = 16

_LIGHTS = tuple(range(E.GL_LIGHT0, E.GL_LIGHT0 + 8))
_CLIP_PLANES = tuple(range(E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE0 + 6))
_TEXGEN = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)

# bit: (GLState fields, capabilities)
GROUPS = {
    E.GL_CURRENT_BIT: (("color", "normal", "texcoord", "edge_flag", "raster_pos", "raster_valid",
                        "raster_color", "raster_distance"), ()),
    E.GL_POINT_BIT: (("point_size",), (E.GL_POINT_SMOOTH,)),
    E.GL_LINE_BIT: (("line_width", "line_stipple"), (E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE)),
    E.GL_POLYGON_BIT: (("cull_face", "front_face", "polygon_mode", "polygon_offset"),
                       (E.GL_CULL_FACE, E.GL_POLYGON_SMOOTH, E.GL_POLYGON_STIPPLE, E.GL_POLYGON_OFFSET_FILL,
                        E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT)),
    E.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    E.GL_PIXEL_MODE_BIT: (("read_buffer", "pixel_zoom", "pixel_transfer", "pixel_maps"), ()),
    E.GL_LIGHTING_BIT: (("lighting", "shade_model"), (E.GL_LIGHTING, E.GL_COLOR_MATERIAL) + _LIGHTS),
    E.GL_FOG_BIT: (("_fog",), (E.GL_FOG,)),
    E.GL_DEPTH_BUFFER_BIT: (("depth_func", "depth_write", "clear_depth"), (E.GL_DEPTH_TEST,)),
    E.GL_ACCUM_BUFFER_BIT: (("clear_accum",), ()),
    # Every face's state (Mesa restores the EXT back face from the GL 2.0 one; the spec
    # saves it all), the active face and GL_STENCIL_TEST_TWO_SIDE_EXT (EXT_stencil_two_side).
    E.GL_STENCIL_BUFFER_BIT: (("stencil_faces", "stencil_active_face", "clear_stencil"),
                              (E.GL_STENCIL_TEST, E.GL_STENCIL_TEST_TWO_SIDE_EXT)),
    E.GL_VIEWPORT_BIT: (("viewport", "depth_range"), ()),
    E.GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes"),
                         (E.GL_NORMALIZE, E.GL_RESCALE_NORMAL, E.GL_DEPTH_CLAMP) + _CLIP_PLANES),
    E.GL_ENABLE_BIT: (("enabled",), ()),
    E.GL_COLOR_BUFFER_BIT: (("clear_color", "color_mask", "alpha_func", "alpha_ref", "blend_src",
                             "blend_dst", "blend_color", "draw_buffer", "logic_op"),
                            (E.GL_ALPHA_TEST, E.GL_BLEND, E.GL_DITHER, E.GL_COLOR_LOGIC_OP,
                             E.GL_INDEX_LOGIC_OP)),
    E.GL_HINT_BIT: (("hints",), ()),
    E.GL_EVAL_BIT: (("_eval_grid",), (E.GL_AUTO_NORMAL,) + tuple(range(E.GL_MAP1_COLOR_4, E.GL_MAP1_VERTEX_4 + 1))
                    + tuple(range(E.GL_MAP2_COLOR_4, E.GL_MAP2_VERTEX_4 + 1))),
    E.GL_LIST_BIT: (("list_base",), ()),
    E.GL_TEXTURE_BIT: (("_texture", "_texgen"), (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D) + _TEXGEN),
    E.GL_SCISSOR_BIT: (("scissor",), (E.GL_SCISSOR_TEST,)),
}
_TEXTURE_FIELDS = ("env_mode", "env_color")
_OBJECT_FIELDS = ("min_filter", "mag_filter", "wrap_s", "wrap_t", "border_color", "priority")


def _save_texture(ts):
    saved = {f: copy.deepcopy(getattr(ts, f)) for f in _TEXTURE_FIELDS}
    for target, bound in ((E.GL_TEXTURE_2D, "bound"), (E.GL_TEXTURE_1D, "bound_1d")):
        obj = ts.current(target)
        saved[target] = (getattr(ts, bound), {f: getattr(obj, f) for f in _OBJECT_FIELDS})
    return saved


def _restore_texture(ts, saved):
    for f in _TEXTURE_FIELDS:
        setattr(ts, f, saved[f])
    for target, bound in ((E.GL_TEXTURE_2D, "bound"), (E.GL_TEXTURE_1D, "bound_1d")):
        name, params = saved[target]
        if name != 0 and name not in ts.objects:
            continue
        setattr(ts, bound, name)
        obj = ts.current(target)
        for f, v in params.items():
            setattr(obj, f, v)
        obj.touched()


def _save_field(st, name):
    if name == "_texture":
        from .texture import texture_state
        return _save_texture(texture_state(st))
    if name == "_texgen":
        from .texgen import texgen_state
        return copy.deepcopy(texgen_state(st))
    if name in _LAZY:
        # Made by their own modules on first use: a push before then saves the default.
        return getattr(st, name) if hasattr(st, name) else _lazy_default(name)
    if name == "_eval_grid":
        from .evaluators import grid_state
        return grid_state(st)
    if not hasattr(st, name):
        return _MISSING
    return copy.deepcopy(getattr(st, name))


def _restore_field(st, name, value):
    if value is _MISSING:
        return
    if name == "_texture":
        _restore_texture(st._texture, value)
        return
    if name == "enabled":
        st.enabled.update(value)
        return
    setattr(st, name, value)


_MISSING = object()


def _lazy_default(name):
    """The initial value of a field its module makes on first use (imported here: those
    modules register with glemu/queries.py, which imports this one)."""
    from . import logicop, stipple
    return {"line_stipple": stipple.DEFAULT_LINE_STIPPLE, "polygon_stipple": stipple.DEFAULT_POLYGON_STIPPLE,
            "logic_op": logicop.DEFAULT_LOGIC_OP}[name]


_LAZY = ("line_stipple", "polygon_stipple", "logic_op")


@gl_call()
def glPushAttrib(st, mask):
    stack = _stack(st)
    if len(stack) >= MAX_ATTRIB_STACK_DEPTH:
        raise Fail(E.GL_STACK_OVERFLOW)
    fields, caps = {}, {}
    for bit, (names, cs) in GROUPS.items():
        if mask & bit:
            for n in names:
                fields[n] = _save_field(st, n)
            for c in cs:
                caps[c] = st.enabled[c]
    stack.append((fields, caps))


@gl_call()
def glPopAttrib(st):
    stack = _stack(st)
    if not stack:
        raise Fail(E.GL_STACK_UNDERFLOW)
    fields, caps = stack.pop()
    for n, v in fields.items():
        _restore_field(st, n, v)
    st.enabled.update(caps)


def _stack(st):
    s = getattr(st, "attrib_stack", None)
    if s is None:
        s = st.attrib_stack = []
    return s


def attrib_stack_depth(st):
    return len(_stack(st))


__all__ = ["glPushAttrib", "glPopAttrib"]
