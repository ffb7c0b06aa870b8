"""OpenGL 1.x entry points with PyOpenGL's calling conventions.

Each function validates, then stores state or hands a batch to core; the state record lives
in state.py, its translation to core and the flush of pending batches in render.py, geometry
in immediate.py and matrices.py, queries in queries.py. glemu's modules import downward
only (the layers contract in pyproject.toml); this one sits above the features.
"""
import sys

from core import accum, pipeline
from core import state as S

from . import enums as E
from . import render  # noqa: F401  (fills the state record's hooks)
from ._call import Fail, check_enum, gl_call
from .enums import *  # noqa: F401,F403
from .immediate import *  # noqa: F401,F403
from .immediate import __all__ as _immediate_all
from .lists import *  # noqa: F401,F403
from .lists import __all__ as _lists_all
from .lighting import *  # noqa: F401,F403
from .lighting import __all__ as _lighting_all
from .matrices import *  # noqa: F401,F403
from .matrices import __all__ as _matrices_all
from .queries import *  # noqa: F401,F403
from .queries import __all__ as _queries_all
from .readback import *  # noqa: F401,F403
from .render_mode import *  # noqa: F401,F403
from .pixels import *  # noqa: F401,F403
from .pixels import __all__ as _pixels_all
from .texture import *  # noqa: F401,F403
from .texture import __all__ as _texture_all
from .texgen import *  # noqa: F401,F403
from .texgen import __all__ as _texgen_all
from .fog import *  # noqa: F401,F403
from .fog import __all__ as _fog_all
from .feedback import *  # noqa: F401,F403
from .feedback import __all__ as _feedback_all
from .select import *  # noqa: F401,F403
from .select import __all__ as _select_all
from .polygon import *  # noqa: F401,F403
from .polygon import __all__ as _polygon_all
from .clipping import *  # noqa: F401,F403
from .clipping import __all__ as _clipping_all
from .attrib import *  # noqa: F401,F403
from .attrib import __all__ as _attrib_all
from .arrays import *  # noqa: F401,F403
from .arrays import __all__ as _arrays_all
from .evaluators import *  # noqa: F401,F403
from .evaluators import __all__ as _evaluators_all
from .logicop import *  # noqa: F401,F403
from .logicop import __all__ as _logicop_all
from .stipple import *  # noqa: F401,F403
from .stipple import __all__ as _stipple_all
from .pyopengl_names import *  # noqa: F401,F403
from .pyopengl_names import __all__ as _pyopengl_names_all
from .state import (BLEND_FACTORS, COMPARE, MAX_VIEWPORT_DIM, STENCIL_BACK, STENCIL_BACK_EXT, STENCIL_FRONT,
                    STENCIL_OPS)


def _clamp01(v):
    return min(max(float(v), 0.0), 1.0)


# --- enables -----------------------------------------------------------------------------
# Enabling a test whose buffer the context lacks is legal (the test then always passes, spec
# 4.1.5/4.1.6); GLUT's fewest-bits rule gives no depth buffer without GLUT_DEPTH, which a
# program ported from a system that gave one anyway may not expect: say so once per context.
_MISSING_BUFFER = {E.GL_DEPTH_TEST: ("depth_bits", "depth", "GLUT_DEPTH"),
                   E.GL_STENCIL_TEST: ("stencil_bits", "stencil", "GLUT_STENCIL")}


def _warn_missing_buffer(st, cap):
    attr, what, flag = _MISSING_BUFFER[cap]
    ctx = st.ctx
    warned = ctx.__dict__.setdefault("_missing_buffer_warned", set())
    if getattr(ctx.fb.ds_format, attr) or cap in warned:
        return
    warned.add(cap)
    name = "GL_DEPTH_TEST" if cap == E.GL_DEPTH_TEST else "GL_STENCIL_TEST"
    print(f"glemu: warning: {name} enabled on a context without a {what} buffer (the test always passes;"
          f" ask for one with {flag} in glutInitDisplayMode)", file=sys.stderr)


@gl_call()
def glEnable(st, cap):
    st.enabled[check_enum(cap, st.enabled)] = True
    if cap in _MISSING_BUFFER:
        _warn_missing_buffer(st, cap)


@gl_call()
def glDisable(st, cap):
    st.enabled[check_enum(cap, st.enabled)] = False


# --- stencil -----------------------------------------------------------------------------
# Which slots (glemu/state.py STENCIL_*) a face argument of glStencil*Separate names.
_SEPARATE_FACES = {E.GL_FRONT: (STENCIL_FRONT,), E.GL_BACK: (STENCIL_BACK,),
                   E.GL_FRONT_AND_BACK: (STENCIL_FRONT, STENCIL_BACK)}


def _unseparated_faces(st):
    """The slots glStencilFunc/Op/Mask set: the EXT back face after
    glActiveStencilFaceEXT(GL_BACK) (whether or not two-side testing is enabled, as Mesa),
    otherwise the front and the GL 2.0 back face (GL 2.0, 4.1.4)."""
    if st.stencil_active_face == STENCIL_BACK_EXT:
        return (STENCIL_BACK_EXT,)
    return (STENCIL_FRONT, STENCIL_BACK)


def _stencil_func(st, faces, func, ref, mask):
    check_enum(func, COMPARE)
    for f in faces:
        sf = st.stencil_faces[f]
        sf.func = func
        # ref is a GLint: 0xFFFFFFFF arrives as -1 (and then clamps to 0 at use), as through ctypes.
        sf.ref = (int(ref) + 2 ** 31) % 2 ** 32 - 2 ** 31
        sf.value_mask = int(mask) & 0xFFFFFFFF


def _stencil_op(st, faces, sfail, zfail, zpass):
    for op in (sfail, zfail, zpass):
        check_enum(op, STENCIL_OPS)
    for f in faces:
        sf = st.stencil_faces[f]
        sf.fail, sf.zfail, sf.zpass = sfail, zfail, zpass


def _stencil_mask(st, faces, mask):
    for f in faces:
        st.stencil_faces[f].write_mask = int(mask) & 0xFFFFFFFF


@gl_call()
def glStencilFunc(st, func, ref, mask):
    _stencil_func(st, _unseparated_faces(st), func, ref, mask)


@gl_call()
def glStencilOp(st, sfail, zfail, zpass):
    _stencil_op(st, _unseparated_faces(st), sfail, zfail, zpass)


@gl_call()
def glStencilMask(st, mask):
    _stencil_mask(st, _unseparated_faces(st), mask)


@gl_call()
def glStencilFuncSeparate(st, face, func, ref, mask):
    _stencil_func(st, _SEPARATE_FACES[check_enum(face, _SEPARATE_FACES)], func, ref, mask)


@gl_call()
def glStencilOpSeparate(st, face, sfail, zfail, zpass):
    _stencil_op(st, _SEPARATE_FACES[check_enum(face, _SEPARATE_FACES)], sfail, zfail, zpass)


@gl_call()
def glStencilMaskSeparate(st, face, mask):
    _stencil_mask(st, _SEPARATE_FACES[check_enum(face, _SEPARATE_FACES)], mask)


@gl_call()
def glActiveStencilFaceEXT(st, face):
    """EXT_stencil_two_side: GL_FRONT or GL_BACK, the face glStencilFunc/Op/Mask set."""
    st.stencil_active_face = {E.GL_FRONT: STENCIL_FRONT,
                              E.GL_BACK: STENCIL_BACK_EXT}[check_enum(face, (E.GL_FRONT, E.GL_BACK))]


@gl_call()
def glClearStencil(st, s):
    st.clear_stencil = int(s)


# --- depth -------------------------------------------------------------------------------
@gl_call()
def glDepthFunc(st, func):
    st.depth_func = check_enum(func, COMPARE)


@gl_call()
def glDepthMask(st, flag):
    st.depth_write = bool(flag)


@gl_call()
def glDepthRange(st, near, far):
    st.depth_range = (_clamp01(near), _clamp01(far))


@gl_call()
def glClearDepth(st, depth):
    st.clear_depth = _clamp01(depth)


glClearDepthf = glClearDepth
glDepthRangef = glDepthRange


# --- colour ------------------------------------------------------------------------------
@gl_call()
def glClearColor(st, r, g, b, a):
    st.clear_color = tuple(_clamp01(c) for c in (r, g, b, a))


@gl_call()
def glColorMask(st, r, g, b, a):
    st.color_mask = (bool(r), bool(g), bool(b), bool(a))


@gl_call()
def glAlphaFunc(st, func, ref):
    st.alpha_func = check_enum(func, COMPARE)
    st.alpha_ref = _clamp01(ref)


@gl_call()
def glBlendFunc(st, sfactor, dfactor):
    check_enum(sfactor, BLEND_FACTORS)
    check_enum(dfactor, BLEND_FACTORS)
    if dfactor == E.GL_SRC_ALPHA_SATURATE:
        raise Fail(E.GL_INVALID_ENUM)
    st.blend_src, st.blend_dst = sfactor, dfactor


@gl_call()
def glBlendColor(st, r, g, b, a):
    st.blend_color = tuple(_clamp01(c) for c in (r, g, b, a))


glBlendColorEXT = glBlendColor


# --- rasterization -----------------------------------------------------------------------
@gl_call()
def glViewport(st, x, y, width, height):
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    st.viewport = (int(x), int(y), min(int(width), MAX_VIEWPORT_DIM), min(int(height), MAX_VIEWPORT_DIM))


@gl_call()
def glScissor(st, x, y, width, height):
    if width < 0 or height < 0:
        raise Fail(E.GL_INVALID_VALUE)
    st.scissor = (int(x), int(y), int(width), int(height))


@gl_call()
def glCullFace(st, mode):
    st.cull_face = check_enum(mode, (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK))


@gl_call()
def glFrontFace(st, mode):
    st.front_face = check_enum(mode, (E.GL_CW, E.GL_CCW))


@gl_call()
def glShadeModel(st, mode):
    st.shade_model = check_enum(mode, (E.GL_FLAT, E.GL_SMOOTH))


@gl_call()
def glPointSize(st, size):
    if not size > 0:
        raise Fail(E.GL_INVALID_VALUE)
    st.point_size = float(size)


@gl_call()
def glLineWidth(st, width):
    if not width > 0:
        raise Fail(E.GL_INVALID_VALUE)
    st.line_width = float(width)


@gl_call()
def glPolygonOffset(st, factor, units):
    st.polygon_offset = (float(factor), float(units))


_HINT_TARGETS = (E.GL_PERSPECTIVE_CORRECTION_HINT, E.GL_POINT_SMOOTH_HINT, E.GL_LINE_SMOOTH_HINT,
                 E.GL_POLYGON_SMOOTH_HINT, E.GL_FOG_HINT)


@gl_call(kind="transform")
def glHint(st, target, mode):
    check_enum(target, _HINT_TARGETS)
    st.hints[target] = check_enum(mode, (E.GL_DONT_CARE, E.GL_FASTEST, E.GL_NICEST))


# --- clears and synchronisation ------------------------------------------------------------
_CLEAR_BITS = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT


@gl_call(kind="read")
def glClear(st, mask):
    if mask & ~_CLEAR_BITS:
        raise Fail(E.GL_INVALID_VALUE)
    if st.render_mode != E.GL_RENDER:
        return      # feedback and selection produce no pixels, cleared ones neither (as Mesa)
    fb = st.ctx.fb
    # glClear honours the scissor box (not the viewport) and every write mask.
    rect = (0, 0, fb.width, fb.height)
    if st.enabled[E.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        rect = (sx, sy, sx + sw, sy + sh)
    ps = st.pipeline_state()
    color_write = int(ps.i[S.I_COLOR_WRITE])
    for color in st.draw_color_buffers():
        pipeline.clear(
            fb, color, rect,
            rgba=st.clear_color if mask & E.GL_COLOR_BUFFER_BIT else None, color_write=color_write,
            depth=st.clear_depth if mask & E.GL_DEPTH_BUFFER_BIT and st.depth_write else None,
            stencil=st.clear_stencil if mask & E.GL_STENCIL_BUFFER_BIT else None,
            stencil_write_mask=st.stencil_faces[STENCIL_FRONT].write_mask)
    if mask & E.GL_ACCUM_BUFFER_BIT:
        accum.clear_accum(fb, rect, st.clear_accum)


# --- accumulation buffer -------------------------------------------------------------------
_ACCUM_OPS = {E.GL_ACCUM: accum.ACCUM, E.GL_LOAD: accum.LOAD, E.GL_RETURN: accum.RETURN,
              E.GL_MULT: accum.MULT, E.GL_ADD: accum.ADD}


@gl_call()
def glClearAccum(st, r, g, b, a):
    st.clear_accum = tuple(min(max(float(c), -1.0), 1.0) for c in (r, g, b, a))


@gl_call(kind="read")
def glAccum(st, op, value):
    check_enum(op, _ACCUM_OPS)
    fb = st.ctx.fb
    if fb.accum is None:
        raise Fail(E.GL_INVALID_OPERATION)
    if st.render_mode != E.GL_RENDER:
        return      # as glClear: no pixels change in feedback or selection (as Mesa)
    # Like glClear, the accumulation operations are limited by the scissor box only.
    rect = (0, 0, fb.width, fb.height)
    if st.enabled[E.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        rect = (sx, sy, sx + sw, sy + sh)
    # RETURN writes every draw buffer; the other operations touch the accumulation plane once.
    targets = st.draw_color_buffers() if op == E.GL_RETURN else st.draw_color_buffers()[:1]
    for color in targets:
        accum.accumulate(fb, _ACCUM_OPS[op], value, rect, st.read_color_buffer(), color,
                         int(st.pipeline_state().i[S.I_COLOR_WRITE]))
    if st.ctx.on_accum is not None and op in (E.GL_ACCUM, E.GL_LOAD):
        st.ctx.on_accum()


@gl_call(kind="read", immediate=True)
def glFinish(st):
    if st.ctx.on_flush is not None:
        st.ctx.on_flush()


@gl_call(kind="read", immediate=True)
def glFlush(st):
    if st.ctx.on_flush is not None:
        st.ctx.on_flush()


__all__ = sorted(
    [n for n in dir(E) if n.startswith("GL_")]
    + [n for n, v in dict(globals()).items() if n.startswith("gl") and callable(v)]
    + list(_immediate_all) + list(_lists_all) + list(_lighting_all) + list(_matrices_all) + list(_queries_all)
    + list(_pixels_all) + list(_feedback_all) + list(_texture_all) + list(_texgen_all) + list(_fog_all)
    + list(_polygon_all) + list(_clipping_all) + list(_attrib_all) + list(_arrays_all)
    + list(_logicop_all) + list(_stipple_all) + list(_pyopengl_names_all) + list(_select_all) + list(_evaluators_all))
