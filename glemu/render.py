"""The state record's translation to core: its pipeline state, and the flush that draws its
pending batches (or hands them to feedback or selection).

These need every feature module (lighting, texturing and glTexGen, fog, user clip planes,
polygon modes, logic op and stipple, feedback and selection), and those import
glemu/state.py; so this module, above them, fills state.HOOKS, through which the state
record calls it. glemu imports it with glemu.gl, before any context exists.
"""
from itertools import accumulate, repeat
from operator import is_, itemgetter

import numpy as np

from core import codes as C
from core import pipeline, profiles
from core import state as S

from . import enums as E
from . import fog, logicop, stipple, texgen, texture
from .clipping import apply_clip_planes
from .feedback import feedback_batch
from .lighting import LightingState, light_vertices
from .polygon import ALL_EDGES, draw_polygons
from .quads import resplit
from .select import select_batch
from .state import BLEND_FACTORS, COMPARE, HOOKS, STENCIL_BACK, STENCIL_BACK_EXT, STENCIL_FRONT, \
    STENCIL_OPS, transform


def build_pipeline_state(st):
    """core's state vectors for the GL state now (GLState.pipeline_state caches them)."""
    fb = st.ctx.fb
    ps = S.PipelineState()
    i, f = ps.i, ps.f
    en = st.enabled
    vx, vy, vw, vh = st.viewport
    x0, y0, x1, y1 = max(0, vx), max(0, vy), min(fb.width, vx + vw), min(fb.height, vy + vh)
    if en[E.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = st.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    i[S.I_RECT_X0], i[S.I_RECT_Y0], i[S.I_RECT_X1], i[S.I_RECT_Y1] = x0, y0, x1, y1
    i[S.I_PROFILE] = profiles.code(st.ctx.profile)   # not GL state: no attribute group saves it
    f[S.F_VP_X], f[S.F_VP_Y], f[S.F_VP_W], f[S.F_VP_H] = vx, vy, vw, vh
    f[S.F_DEPTH_NEAR], f[S.F_DEPTH_FAR] = st.depth_range
    i[S.I_ALPHA_TEST] = en[E.GL_ALPHA_TEST]
    i[S.I_ALPHA_FUNC] = COMPARE[st.alpha_func]
    f[S.F_ALPHA_REF] = st.alpha_ref
    i[S.I_STENCIL_TEST] = en[E.GL_STENCIL_TEST]
    smax = (1 << fb.stencil_bits) - 1
    back = STENCIL_BACK_EXT if en[E.GL_STENCIL_TEST_TWO_SIDE_EXT] else STENCIL_BACK
    for face, sf in ((0, st.stencil_faces[STENCIL_FRONT]), (S.STENCIL_BACK, st.stencil_faces[back])):
        i[S.I_STENCIL_FUNC + face] = COMPARE[sf.func]
        # The reference is clamped to [0, 2^bits - 1] when used.
        i[S.I_STENCIL_REF + face] = min(max(sf.ref, 0), smax)
        i[S.I_STENCIL_VALUE_MASK + face] = sf.value_mask
        i[S.I_STENCIL_SFAIL + face] = STENCIL_OPS[sf.fail]
        i[S.I_STENCIL_ZFAIL + face] = STENCIL_OPS[sf.zfail]
        i[S.I_STENCIL_ZPASS + face] = STENCIL_OPS[sf.zpass]
        i[S.I_STENCIL_WRITE_MASK + face] = sf.write_mask
    i[S.I_DEPTH_TEST] = en[E.GL_DEPTH_TEST]
    i[S.I_DEPTH_FUNC] = COMPARE[st.depth_func]
    i[S.I_DEPTH_WRITE] = st.depth_write
    i[S.I_DEPTH_CLAMP] = en[E.GL_DEPTH_CLAMP]
    i[S.I_BLEND] = en[E.GL_BLEND]
    i[S.I_BLEND_SRC_RGB] = i[S.I_BLEND_SRC_A] = BLEND_FACTORS[st.blend_src]
    i[S.I_BLEND_DST_RGB] = i[S.I_BLEND_DST_A] = BLEND_FACTORS[st.blend_dst]
    f[S.F_BLEND_COLOR:S.F_BLEND_COLOR + 4] = st.blend_color
    cm = st.color_mask
    i[S.I_COLOR_WRITE] = (cm[0] * C.WRITE_R | cm[1] * C.WRITE_G | cm[2] * C.WRITE_B
                          | (cm[3] and fb.alpha_bits > 0) * C.WRITE_A)
    if st.draw_buffer == E.GL_NONE:
        i[S.I_COLOR_WRITE] = 0
    if en[E.GL_CULL_FACE]:
        i[S.I_CULL] = {E.GL_FRONT: C.CULL_FRONT, E.GL_BACK: C.CULL_BACK,
                       E.GL_FRONT_AND_BACK: C.CULL_ALL}[st.cull_face]
    # GL stores rows bottom-up, so counter-clockwise in the window is positive area.
    i[S.I_FRONT_POSITIVE] = st.front_face == E.GL_CCW
    i[S.I_FLAT] = st.shade_model == E.GL_FLAT
    # Two-sided lighting gives back faces their own colour (light_vertices makes it).
    st.two_sided_color = bool(en[E.GL_LIGHTING] and st.lighting.two_side)
    i[S.I_TWO_SIDED_COLOR] = st.two_sided_color
    i[S.I_OFFSET_FILL] = en[E.GL_POLYGON_OFFSET_FILL]
    # Line and point offsets apply to polygons drawn in line or point mode only, which
    # glemu/polygon.py offsets itself: core's plain points and lines are never offset.
    i[S.I_OFFSET_LINE] = 0
    i[S.I_OFFSET_POINT] = 0
    f[S.F_OFFSET_FACTOR], f[S.F_OFFSET_UNITS] = st.polygon_offset
    # User clip planes: the mask here; their clip-space equations are written at flush
    # (glemu/clipping.py), as they depend on the batch's projection.
    i[S.I_CLIP_PLANES] = sum(1 << p for p in range(S.MAX_USER_PLANES) if en[E.GL_CLIP_PLANE0 + p])
    f[S.F_POINT_SIZE] = st.point_size
    f[S.F_LINE_WIDTH] = st.line_width
    # GL conventions: pixel centres at +0.5, y up, clip z in [-w, w].
    f[S.F_PIXEL_CENTER] = 0.5
    f[S.F_Y_SIGN] = 1.0
    f[S.F_Z_SCALE] = 0.5
    f[S.F_Z_BIAS] = 0.5
    f[S.F_Z_CLIP_MIN] = -1.0
    # Logic op and the line and polygon stipples (glemu/logicop.py, glemu/stipple.py).
    logicop.apply_pipeline_state(st, ps)
    stipple.apply_pipeline_state(st, ps)
    # Texturing and fog (glemu/texture.py, glemu/fog.py); flush names their columns.
    st.texturing = texture.apply_pipeline_state(st, ps)
    st.fogging = bool(en[E.GL_FOG])
    if st.fogging:
        fog.apply_pipeline_state(st, ps, 0)
    return ps


def flush_pending(st):
    """Draw the pending batches, or hand them to feedback or selection (GLState.flush)."""
    kind = st._pending_kind
    batches = st._pending
    st._pending = []
    st._pending_kind = None
    st._pending_vertices = 0
    has_quads = st._pending_quads
    st._pending_quads = False
    if st.begin_mode is None:
        # Only these batches use immediate mode's lists: the next primitive starts new ones.
        st.verts, st.vcolors, st.vnormals, st.vtexcoords = [], [], [], []
    v = _stack(batches, 0, 4)
    colors = _stack(batches, 1, 4)
    nb = len(batches)
    offsets = [0, *accumulate(map(itemgetter(10), batches))]
    # Runs of batches under one matrix pair are transformed together.
    mvps = list(map(itemgetter(4), batches))
    if all(map(is_, mvps, repeat(mvps[0]))):
        groups = [(0, offsets[-1], mvps[0], batches[0][5])]
    else:
        groups = []
        start = 0
        for k in range(1, nb + 1):
            if k == nb or mvps[k] is not mvps[start]:
                groups.append((offsets[start], offsets[k], mvps[start], batches[start][5]))
                start = k
    if len(groups) == 1:
        clip = transform(v, groups[0][2])
    else:
        clip = np.empty_like(v)
        for a, b, mvp, _ in groups:
            clip[a:b] = transform(v[a:b], mvp)
    attrs = None
    if st.enabled[E.GL_LIGHTING]:
        normals = _stack(batches, 2, 3)
        attrs = light_vertices(st, v, normals, colors, groups, st.pending_material_runs)
    if attrs is None:
        # Colours are clamped per vertex, before rasterization (GL 1.x colour clamping).
        attrs = np.clip(colors, 0.0, 1.0)
    if nb == 1:
        idx, prov = batches[0][6], batches[0][7]
    else:
        idx = _offset_concat(list(map(itemgetter(6), batches)), offsets)
        prov = _offset_concat(list(map(itemgetter(7), batches)), offsets)
    fb = st.ctx.fb
    ps = st.pipeline_state()
    if ps.i[S.I_CLIP_PLANES]:
        apply_clip_planes(st, ps, st._clip_projection)
    if st.render_mode == E.GL_FEEDBACK:
        tex = transform(_stack(batches, 3, 4), st.stacks[E.GL_TEXTURE][-1])
        edges = _edge_masks(batches) if kind == "triangles" else None
        feedback_batch(st, ps, kind, clip, attrs, idx, prov, tex, edges)
        return
    if st.render_mode == E.GL_SELECT:
        select_batch(st, ps, kind, clip, attrs, idx, prov)
        return
    attrs = _texture_fog_columns(st, ps, attrs, batches, v, groups)
    if kind == "triangles" and st.polygon_mode != (E.GL_FILL, E.GL_FILL):
        edges = _edge_masks(batches)
        st.each_draw_buffer(lambda color: draw_polygons(st, fb, ps, color, clip, attrs, idx, prov, edges))
    elif kind == "triangles":
        if has_quads:
            idx = resplit(batches, 9, offsets, idx, clip)
        st.each_draw_buffer(lambda color: pipeline.draw_triangles(fb, ps, color, clip, attrs, idx, prov))
    elif kind == "lines":
        st.each_draw_buffer(lambda color: pipeline.draw_lines_batch(fb, ps, color, clip, attrs, idx, prov))
    else:
        st.each_draw_buffer(lambda color: pipeline.draw_points_batch(fb, ps, color, clip, attrs, idx))


def _texture_fog_columns(st, ps, attrs, batches, v, groups):
    """Append the columns texturing and fog read after the colour columns (4, or 8 with
    two-sided lighting): s, t, q (already through the texture matrix), then the fog
    coordinate |z_eye|. Colour columns stay flat-shaded under GL_FLAT, these do not."""
    if not (st.texturing or st.fogging):
        return attrs
    ncol = attrs.shape[1]
    cols = [attrs]
    ps.i[S.I_SMOOTH_FROM] = ncol
    if st.texturing:
        tc = _stack(batches, 3, 4)
        ps.i[S.I_TEX_COL] = ncol
        cols.append(tc[:, [0, 1, 3]])
    if st.fogging:
        ps.i[S.I_FOG_COL] = ncol + (3 if st.texturing else 0)
        z = np.empty((len(v), 1))
        for a, b, _, mv in groups:
            z[a:b, 0] = np.abs(v[a:b] @ mv[2])
        cols.append(z)
    return np.ascontiguousarray(np.concatenate(cols, axis=1))


def _edge_masks(batches):
    """The per-triangle polygon edge masks of triangle batches (glemu/polygon.py)."""
    return np.concatenate([np.full(len(b[6]), ALL_EDGES, np.uint8) if b[8] is None else b[8]
                           for b in batches])


def _stack(batches, field, width):
    """One (n, width) array of a per-vertex field over all batches. A field is an array,
    or in immediate mode's batches (start not None) a list whose rows start..start + count
    are the batch's (positions flat, the others tuples); consecutive primitives share the
    lists, so a flush usually converts one list at once."""
    k = 4 if field == 0 else 1
    first = batches[0]
    f0 = first[field]
    if isinstance(f0, list) and first[11] is not None:
        if all(map(is_, map(itemgetter(field), batches), repeat(f0))):
            s = first[11]
            e = batches[-1][11] + batches[-1][10]
            if e - s == sum(map(itemgetter(10), batches)):     # the rows follow on: one run
                return _rows(f0 if s == 0 and len(f0) == e * k else f0[s * k:e * k], width)
    parts = []
    run = None      # [list, first row, end row] of consecutive immediate-mode batches
    for b in batches:
        f = b[field]
        if isinstance(f, list) and b[11] is not None:
            s, e = b[11], b[11] + b[10]
            if run is not None and run[0] is f and run[2] == s:
                run[2] = e
                continue
            if run is not None:
                parts.append(_rows(run[0][run[1] * k:run[2] * k], width))
            run = [f, s, e]
            continue
        if run is not None:
            parts.append(_rows(run[0][run[1] * k:run[2] * k], width))
            run = None
        parts.append(np.asarray(f, np.float64).reshape(-1, width))
    if run is not None:
        parts.append(_rows(run[0][run[1] * k:run[2] * k], width))
    return np.concatenate(parts)


def _rows(items, width):
    """(n, width) float64 rows of an immediate-mode list: flat numbers, or tuples."""
    first = items[0] if items else None
    if type(first) is tuple and len(first) == width and items.count(first) == len(items) and \
            (0.0 not in first or all(map(is_, items, repeat(first)))):
        # One value for all (the usual colour, normal, texture coordinates): every item
        # equals it, and where it has a zero, is it (so no -0.0 hides among 0.0).
        out = np.empty((len(items), width))
        out[:] = first
        return out
    return np.array(items, np.float64).reshape(-1, width)


def _offset_concat(arrays, offsets):
    """np.concatenate([a + o for a, o in zip(arrays, np.int64 offsets)]) in a few numpy
    calls: the per-batch index arrays of a flush, made flush-global."""
    a0 = arrays[0]
    starts = np.array(offsets[:-1], np.int64)
    if all(map(is_, arrays, repeat(a0))):
        # One primitive repeated (a run of triangles, of quads): one broadcast sum.
        starts = starts.reshape((-1,) + (1,) * a0.ndim)
        return (a0 + starts).reshape((-1,) + a0.shape[1:])
    out = np.concatenate(arrays)
    out = out.astype(np.result_type(out.dtype, np.int64), copy=False)
    out += np.repeat(starts, list(map(len, arrays))).reshape((-1,) + (1,) * (out.ndim - 1))
    return out


def _generate_texcoords(st, verts, normals, texcoords):
    with np.errstate(invalid="ignore", over="ignore"):     # non-finite vertices: see GLState.flush
        return texgen.generate(st, verts, normals, texcoords, st.stacks[E.GL_MODELVIEW][-1],
                               texgen.generating(st))


HOOKS.new_lighting_state = LightingState
HOOKS.build_pipeline_state = build_pipeline_state
HOOKS.flush_pending = flush_pending
HOOKS.generate_texcoords = _generate_texcoords
