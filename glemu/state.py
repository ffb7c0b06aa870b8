"""GL state of one context, with the spec's initial values, and its translation to core.

The GL-named state lives here; `pipeline_state()` derives core's state vectors from it
(recomputed only after a change) with validated tables from GL enums to core codes.
Immediate-mode primitives drawn under unchanged state are merged into one pending batch,
flushed when state changes or a result is read.
"""
from itertools import accumulate, repeat
from operator import is_, itemgetter

import numpy as np

from core import codes as C
from core import pipeline, profiles
from core import state as S

from . import enums as E

COMPARE = {E.GL_NEVER: C.NEVER, E.GL_LESS: C.LESS, E.GL_EQUAL: C.EQUAL, E.GL_LEQUAL: C.LEQUAL,
           E.GL_GREATER: C.GREATER, E.GL_NOTEQUAL: C.NOTEQUAL, E.GL_GEQUAL: C.GEQUAL,
           E.GL_ALWAYS: C.ALWAYS}
STENCIL_OPS = {E.GL_KEEP: C.KEEP, E.GL_ZERO: C.ZERO, E.GL_REPLACE: C.REPLACE, E.GL_INCR: C.INCR_SAT,
               E.GL_DECR: C.DECR_SAT, E.GL_INVERT: C.INVERT, E.GL_INCR_WRAP: C.INCR_WRAP,
               E.GL_DECR_WRAP: C.DECR_WRAP}
# Blend factors. GL 1.1 allows SRC_COLOR-type factors only as dfactor and DST_COLOR-type
# only as sfactor; NV_blend_square (advertised) lifts that, as GL 1.4 does. SRC_ALPHA_SATURATE
# stays a source factor only (GL 1.x table 4.2; Mesa accepts it as dfactor too).
BLEND_FACTORS = {E.GL_ZERO: C.BF_ZERO, E.GL_ONE: C.BF_ONE, E.GL_SRC_COLOR: C.BF_SRC_COLOR,
                 E.GL_ONE_MINUS_SRC_COLOR: C.BF_ONE_MINUS_SRC_COLOR, E.GL_DST_COLOR: C.BF_DST_COLOR,
                 E.GL_ONE_MINUS_DST_COLOR: C.BF_ONE_MINUS_DST_COLOR, E.GL_SRC_ALPHA: C.BF_SRC_ALPHA,
                 E.GL_ONE_MINUS_SRC_ALPHA: C.BF_ONE_MINUS_SRC_ALPHA, E.GL_DST_ALPHA: C.BF_DST_ALPHA,
                 E.GL_ONE_MINUS_DST_ALPHA: C.BF_ONE_MINUS_DST_ALPHA,
                 E.GL_SRC_ALPHA_SATURATE: C.BF_SRC_ALPHA_SATURATE,
                 E.GL_CONSTANT_COLOR: C.BF_CONSTANT_COLOR,
                 E.GL_ONE_MINUS_CONSTANT_COLOR: C.BF_ONE_MINUS_CONSTANT_COLOR,
                 E.GL_CONSTANT_ALPHA: C.BF_CONSTANT_ALPHA,
                 E.GL_ONE_MINUS_CONSTANT_ALPHA: C.BF_ONE_MINUS_CONSTANT_ALPHA}

# Capabilities glEnable accepts; those the pipeline does not use yet are recorded only.
CAPABILITIES = (
    E.GL_ALPHA_TEST, E.GL_AUTO_NORMAL, E.GL_BLEND, E.GL_COLOR_LOGIC_OP, E.GL_COLOR_MATERIAL,
    E.GL_CULL_FACE, E.GL_DEPTH_TEST, E.GL_DITHER, E.GL_FOG, E.GL_INDEX_LOGIC_OP, E.GL_LIGHTING,
    E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE, E.GL_NORMALIZE, E.GL_POINT_SMOOTH, E.GL_POLYGON_OFFSET_FILL,
    E.GL_POLYGON_OFFSET_LINE, E.GL_POLYGON_OFFSET_POINT, E.GL_POLYGON_SMOOTH, E.GL_POLYGON_STIPPLE,
    E.GL_RESCALE_NORMAL, E.GL_SCISSOR_TEST, E.GL_STENCIL_TEST, E.GL_TEXTURE_1D, E.GL_TEXTURE_2D,
    E.GL_MULTISAMPLE, E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q,
    E.GL_STENCIL_TEST_TWO_SIDE_EXT, E.GL_DEPTH_CLAMP,
    *range(E.GL_MAP1_COLOR_4, E.GL_MAP1_VERTEX_4 + 1), *range(E.GL_MAP2_COLOR_4, E.GL_MAP2_VERTEX_4 + 1),
    *range(E.GL_LIGHT0, E.GL_LIGHT0 + 8), *range(E.GL_CLIP_PLANE0, E.GL_CLIP_PLANE0 + 6),
)

MAX_VIEWPORT_DIM = 16384
# A batch is drawn once this many vertices wait, so memory stays bounded between flushes.
MAX_PENDING_VERTICES = 1 << 16
# The most names one glGenTextures/glGenLists makes: a larger request is GL_OUT_OF_MEMORY,
# as it would be for a driver allocating an object per name.
MAX_NEW_NAMES = 1 << 22
MAX_STACK = {E.GL_MODELVIEW: 32, E.GL_PROJECTION: 32, E.GL_TEXTURE: 10}


# Stencil state slots, laid out as Mesa keeps them (main/stencil.c): the front face, the
# GL 2.0 back face (glStencil*Separate(GL_BACK), and glStencilFunc/Op/Mask while the
# front face is active), and EXT_stencil_two_side's back face (glStencilFunc/Op/Mask after
# glActiveStencilFaceEXT(GL_BACK)). Back-facing polygons use STENCIL_BACK_EXT while
# GL_STENCIL_TEST_TWO_SIDE_EXT is enabled, STENCIL_BACK otherwise; points, lines and
# bitmaps/pixels are front-facing. GL_STENCIL_BACK_* queries read STENCIL_BACK.
STENCIL_FRONT, STENCIL_BACK, STENCIL_BACK_EXT = 0, 1, 2


class StencilFace:
    """One face's stencil test and ops, with the spec's initial values."""

    def __init__(self):
        self.func = E.GL_ALWAYS
        self.ref = 0                    # as given (a GLint); clamped to [0, 2^bits - 1] at use
        self.value_mask = 0xFFFFFFFF
        self.fail = self.zfail = self.zpass = E.GL_KEEP
        self.write_mask = 0xFFFFFFFF


class GLState:
    def __init__(self, ctx):
        self.ctx = ctx
        fb = ctx.fb
        self.error = E.GL_NO_ERROR
        self.enabled = {cap: False for cap in CAPABILITIES}
        self.enabled[E.GL_DITHER] = True
        self.enabled[E.GL_MULTISAMPLE] = True
        # Stencil, per face (slots STENCIL_FRONT, STENCIL_BACK, STENCIL_BACK_EXT) and the
        # face glStencilFunc/Op/Mask address (STENCIL_FRONT or STENCIL_BACK_EXT).
        self.stencil_faces = [StencilFace() for _ in range(3)]
        self.stencil_active_face = STENCIL_FRONT
        self.clear_stencil = 0
        # Depth.
        self.depth_func = E.GL_LESS
        self.depth_write = True
        self.depth_range = (0.0, 1.0)
        self.clear_depth = 1.0
        # Colour.
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_accum = (0.0, 0.0, 0.0, 0.0)
        self.color_mask = (True, True, True, True)
        self.alpha_func = E.GL_ALWAYS
        self.alpha_ref = 0.0
        self.blend_src = E.GL_ONE
        self.blend_dst = E.GL_ZERO
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        # Rasterization.
        self.viewport = (0, 0, fb.width, fb.height)
        self.scissor = (0, 0, fb.width, fb.height)
        self.cull_face = E.GL_BACK
        self.front_face = E.GL_CCW
        self.shade_model = E.GL_SMOOTH
        # Set when the vertex colours carry a back-face colour in attribute columns 4..7.
        self.two_sided_color = False
        # Set by _build_pipeline_state: a complete texture is used / fog is on.
        self.texturing = False
        self.fogging = False
        # glLight, glLightModel, glMaterial, glColorMaterial (glemu/lighting.py).
        from .lighting import LightingState   # here: lighting.py imports _call, which imports us
        self.lighting = LightingState()
        self.point_size = 1.0
        self.line_width = 1.0
        self.polygon_offset = (0.0, 0.0)
        # glPolygonMode (front, back) and the current edge flag (glemu/polygon.py).
        self.polygon_mode = (E.GL_FILL, E.GL_FILL)
        self.edge_flag = True
        # glClipPlane: eye-space planes (glemu/clipping.py); the projection of pending batches.
        self.clip_planes = [np.zeros(4) for _ in range(S.MAX_USER_PLANES)]
        self._clip_projection = None
        self.hints = {}
        self.pixel_store = {}
        self.draw_buffer = E.GL_BACK if ctx.double else E.GL_FRONT
        self.read_buffer = self.draw_buffer
        # Raster position (window x, y, z and clip w), its validity, colour and eye distance;
        # pixel zoom, transfer modes and maps (glemu/pixels.py owns their meaning).
        self.raster_pos = (0.0, 0.0, 0.0, 1.0)
        self.raster_valid = True
        self.raster_color = (1.0, 1.0, 1.0, 1.0)
        self.raster_distance = 0.0
        self.pixel_zoom = (1.0, 1.0)
        self.pixel_transfer = {}
        self.pixel_maps = {}
        # Transform.
        self.matrix_mode = E.GL_MODELVIEW
        self.stacks = {m: [np.eye(4)] for m in MAX_STACK}
        # Current vertex attributes.
        self.color = (1.0, 1.0, 1.0, 1.0)
        self.normal = (0.0, 0.0, 1.0)
        self.texcoord = (0.0, 0.0, 0.0, 1.0)
        # glMaterial inside the open glBegin/glEnd, and the runs of the batch being lit
        # (glemu/immediate.py, glemu/lighting.py light_vertices).
        self.material_runs = None
        self.pending_material_runs = None
        # Display lists (glemu/lists.py).
        self.lists = {}
        self.reserved_lists = set()   # generated by glGenLists, not yet defined
        self.max_list = 0
        self.list_compiling = None   # (name, mode) while between glNewList and glEndList
        self.list_ops = None         # the calls recorded so far
        self.list_base = 0
        self.replaying = 0           # > 0 while a list runs: nothing is recorded then
        self.steps = None            # a core.steps.StepRecorder while GLEMU_STEPS records
        # glRenderMode; the feedback buffer (glemu/feedback.py owns it).
        self.render_mode = E.GL_RENDER
        self.feedback = None
        # glBegin/glEnd.
        self.begin_mode = None
        self.verts = []
        self.vcolors = []
        self.vnormals = []
        self.vtexcoords = []
        self.vedges = []
        self.vstart = 0
        # Pending batch: lists of (kind, clip, attrs, indices, provoking).
        self._pending = []
        self._pending_kind = None
        self._pipeline = None
        self._mvp_of = (None, None)
        self._mvp = None
        self._pending_vertices = 0
        self._pending_quads = False   # a pending batch has GL_QUADS (glemu/quads.py)
        self._texture_identity = (None, True)   # (texture matrix, whether it is the identity)
        self._submit_flags = (None,)            # (pipeline state, what submit reads of it)

    # --- derived core state -------------------------------------------------------------
    def changed(self):
        """Call before any change of rasterization or fragment state."""
        self.flush()
        self._pipeline = None

    def pipeline_state(self):
        if self._pipeline is None:
            self._pipeline = self._build_pipeline_state()
        return self._pipeline

    def _build_pipeline_state(self):
        fb = self.ctx.fb
        ps = S.PipelineState()
        i, f = ps.i, ps.f
        en = self.enabled
        vx, vy, vw, vh = self.viewport
        x0, y0, x1, y1 = max(0, vx), max(0, vy), min(fb.width, vx + vw), min(fb.height, vy + vh)
        if en[E.GL_SCISSOR_TEST]:
            sx, sy, sw, sh = self.scissor
            x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
        i[S.I_RECT_X0], i[S.I_RECT_Y0], i[S.I_RECT_X1], i[S.I_RECT_Y1] = x0, y0, x1, y1
        i[S.I_PROFILE] = profiles.code(self.ctx.profile)   # not GL state: no attribute group saves it
        f[S.F_VP_X], f[S.F_VP_Y], f[S.F_VP_W], f[S.F_VP_H] = vx, vy, vw, vh
        f[S.F_DEPTH_NEAR], f[S.F_DEPTH_FAR] = self.depth_range
        i[S.I_ALPHA_TEST] = en[E.GL_ALPHA_TEST]
        i[S.I_ALPHA_FUNC] = COMPARE[self.alpha_func]
        f[S.F_ALPHA_REF] = self.alpha_ref
        i[S.I_STENCIL_TEST] = en[E.GL_STENCIL_TEST]
        smax = (1 << fb.stencil_bits) - 1
        back = STENCIL_BACK_EXT if en[E.GL_STENCIL_TEST_TWO_SIDE_EXT] else STENCIL_BACK
        for face, sf in ((0, self.stencil_faces[STENCIL_FRONT]), (S.STENCIL_BACK, self.stencil_faces[back])):
            i[S.I_STENCIL_FUNC + face] = COMPARE[sf.func]
            # The reference is clamped to [0, 2^bits - 1] when used.
            i[S.I_STENCIL_REF + face] = min(max(sf.ref, 0), smax)
            i[S.I_STENCIL_VALUE_MASK + face] = sf.value_mask
            i[S.I_STENCIL_SFAIL + face] = STENCIL_OPS[sf.fail]
            i[S.I_STENCIL_ZFAIL + face] = STENCIL_OPS[sf.zfail]
            i[S.I_STENCIL_ZPASS + face] = STENCIL_OPS[sf.zpass]
            i[S.I_STENCIL_WRITE_MASK + face] = sf.write_mask
        i[S.I_DEPTH_TEST] = en[E.GL_DEPTH_TEST]
        i[S.I_DEPTH_FUNC] = COMPARE[self.depth_func]
        i[S.I_DEPTH_WRITE] = self.depth_write
        i[S.I_DEPTH_CLAMP] = en[E.GL_DEPTH_CLAMP]
        i[S.I_BLEND] = en[E.GL_BLEND]
        i[S.I_BLEND_SRC_RGB] = i[S.I_BLEND_SRC_A] = BLEND_FACTORS[self.blend_src]
        i[S.I_BLEND_DST_RGB] = i[S.I_BLEND_DST_A] = BLEND_FACTORS[self.blend_dst]
        f[S.F_BLEND_COLOR:S.F_BLEND_COLOR + 4] = self.blend_color
        cm = self.color_mask
        i[S.I_COLOR_WRITE] = (cm[0] * C.WRITE_R | cm[1] * C.WRITE_G | cm[2] * C.WRITE_B
                              | (cm[3] and fb.alpha_bits > 0) * C.WRITE_A)
        if self.draw_buffer == E.GL_NONE:
            i[S.I_COLOR_WRITE] = 0
        if en[E.GL_CULL_FACE]:
            i[S.I_CULL] = {E.GL_FRONT: C.CULL_FRONT, E.GL_BACK: C.CULL_BACK,
                           E.GL_FRONT_AND_BACK: C.CULL_ALL}[self.cull_face]
        # GL stores rows bottom-up, so counter-clockwise in the window is positive area.
        i[S.I_FRONT_POSITIVE] = self.front_face == E.GL_CCW
        i[S.I_FLAT] = self.shade_model == E.GL_FLAT
        # Two-sided lighting gives back faces their own colour (light_vertices makes it).
        self.two_sided_color = bool(en[E.GL_LIGHTING] and self.lighting.two_side)
        i[S.I_TWO_SIDED_COLOR] = self.two_sided_color
        i[S.I_OFFSET_FILL] = en[E.GL_POLYGON_OFFSET_FILL]
        # Line and point offsets apply to polygons drawn in line or point mode only, which
        # glemu/polygon.py offsets itself: core's plain points and lines are never offset.
        i[S.I_OFFSET_LINE] = 0
        i[S.I_OFFSET_POINT] = 0
        f[S.F_OFFSET_FACTOR], f[S.F_OFFSET_UNITS] = self.polygon_offset
        # User clip planes: the mask here; their clip-space equations are written at flush
        # (glemu/clipping.py), as they depend on the batch's projection.
        i[S.I_CLIP_PLANES] = sum(1 << p for p in range(S.MAX_USER_PLANES) if en[E.GL_CLIP_PLANE0 + p])
        f[S.F_POINT_SIZE] = self.point_size
        f[S.F_LINE_WIDTH] = self.line_width
        # GL conventions: pixel centres at +0.5, y up, clip z in [-w, w].
        f[S.F_PIXEL_CENTER] = 0.5
        f[S.F_Y_SIGN] = 1.0
        f[S.F_Z_SCALE] = 0.5
        f[S.F_Z_BIAS] = 0.5
        f[S.F_Z_CLIP_MIN] = -1.0
        # Logic op and the line and polygon stipples (glemu/logicop.py, glemu/stipple.py).
        from . import logicop, stipple
        logicop.apply_pipeline_state(self, ps)
        stipple.apply_pipeline_state(self, ps)
        # Texturing and fog (glemu/texture.py, glemu/fog.py); flush names their columns.
        from . import fog, texture
        self.texturing = texture.apply_pipeline_state(self, ps)
        self.fogging = bool(en[E.GL_FOG])
        if self.fogging:
            fog.apply_pipeline_state(self, ps, 0)
        return ps

    # --- buffers -------------------------------------------------------------------------
    def draw_color_buffers(self):
        """The colour planes glDrawBuffer names (GL_NONE: the front one; the colour write
        mask in the pipeline state is then zero)."""
        fb = self.ctx.fb
        if len(fb.colors) == 1:
            return [fb.colors[0]]
        if self.draw_buffer in (E.GL_BACK, E.GL_BACK_LEFT):
            return [fb.colors[1]]
        if self.draw_buffer in (E.GL_FRONT_AND_BACK, E.GL_LEFT):
            return [fb.colors[0], fb.colors[1]]
        return [fb.colors[0]]

    def each_draw_buffer(self, draw):
        """Run draw(colour plane) for every buffer glDrawBuffer names. With both front and
        back, each pass starts from the same depth/stencil contents, so each buffer gets
        exactly the fragments that pass, blended with its own colours."""
        targets = self.draw_color_buffers()
        if len(targets) == 1:
            draw(targets[0])
            return
        fb = self.ctx.fb
        before = fb.depth_stencil.copy()
        draw(targets[0])
        after = fb.depth_stencil
        fb.depth_stencil = before
        try:
            draw(targets[1])
        finally:
            fb.depth_stencil = after

    def read_color_buffer(self):
        fb = self.ctx.fb
        if self.read_buffer in (E.GL_BACK, E.GL_BACK_LEFT) and len(fb.colors) > 1:
            return fb.colors[1]
        return fb.colors[0]

    # --- matrices ------------------------------------------------------------------------
    def matrix(self, mode=None):
        return self.stacks[self.matrix_mode if mode is None else mode][-1]

    def set_matrix(self, m):
        self.stacks[self.matrix_mode][-1] = m

    def mvp(self):
        """Projection times modelview, recomputed only when either matrix changed."""
        p = self.stacks[E.GL_PROJECTION][-1]
        m = self.stacks[E.GL_MODELVIEW][-1]
        if self._mvp_of[0] is not p or self._mvp_of[1] is not m:
            self._mvp_of = (p, m)
            with np.errstate(invalid="ignore", over="ignore"):   # a non-finite matrix: see matrices.mult
                self._mvp = p @ m
        return self._mvp

    # --- batches -------------------------------------------------------------------------
    def submit(self, kind, verts, colors, normals, texcoords, indices, provoking, edges=None, quads=None,
               count=None, start=None):
        """Queue one primitive's vertices with the matrices they go through: arrays (display
        lists, vertex arrays, evaluators), or with `start`, rows start..start + count of
        immediate mode's lists (glemu/immediate.py: verts flat, x, y, z, w per vertex, the
        others of tuples), which consecutive primitives share. edges: for triangles, the
        per-triangle masks of polygon edges (glemu/polygon.py), None: all. quads: where
        GL_QUADS primitives lie among the triangles (glemu/quads.py).

        Consecutive primitives of one kind are drawn together at the next flush, which
        turns all their vertices into arrays and transforms them at once: per primitive,
        numpy's call overhead would cost more than drawing a small quad."""
        if count is None:
            count = len(verts)
        if self._pending_kind is not None and self._pending_kind != kind:
            self.flush()
        ps = self._pipeline
        if ps is None:
            ps = self.pipeline_state()
        if self._submit_flags[0] is not ps:
            # What follows depends on enables, read once per pipeline state (glEnable and
            # glDisable, like every state change, make a new one).
            en = self.enabled
            self._submit_flags = (ps, bool(ps.i[_I_CLIP_PLANES]),
                                  en[_GEN_S] or en[_GEN_T] or en[_GEN_R] or en[_GEN_Q],
                                  en[_TEXTURE_2D] or en[_TEXTURE_1D])
        _, clip_planes, texgen_on, texture_on = self._submit_flags
        if clip_planes:
            # User planes are mapped to clip space by one projection per flush.
            proj = self.stacks[E.GL_PROJECTION][-1]
            if self._pending and self._clip_projection is not proj:
                self.flush()
            self._clip_projection = proj
        self._pending_kind = kind
        if texgen_on:
            from . import texgen     # generated coordinates replace the current ones (2.10.4)
            tv, tn, tt = verts, normals, texcoords
            if start is not None:
                end = start + count
                tv, tn, tt = verts[4 * start:4 * end], normals[start:end], texcoords[start:end]
            with np.errstate(invalid="ignore", over="ignore"):     # non-finite vertices: see flush
                texcoords = texgen.generate(self, tv, tn, tt, self.stacks[E.GL_MODELVIEW][-1],
                                            texgen.generating(self))
        stacks = self.stacks
        if texture_on and self.render_mode == E.GL_RENDER:
            tm = stacks[E.GL_TEXTURE][-1]
            if self._texture_identity[0] is not tm:
                # Matrices are replaced, never changed in place (as mvp() relies on too).
                self._texture_identity = (tm, np.array_equal(tm, _IDENTITY))
            if not self._texture_identity[1]:
                # Texture coordinates go through the texture matrix of their vertex's time.
                if start is not None and isinstance(texcoords, list):
                    texcoords = texcoords[start:start + count]
                texcoords = transform(np.asarray(texcoords, np.float64).reshape(-1, 4), tm)
        p = stacks[_PROJECTION][-1]
        m = stacks[_MODELVIEW][-1]
        mvp = self._mvp if self._mvp_of[0] is p and self._mvp_of[1] is m else self.mvp()
        self._pending.append((verts, colors, normals, texcoords, mvp, m, indices, provoking, edges, quads,
                              count, start))
        if quads is not None:
            self._pending_quads = True
        self._pending_vertices += count
        if self._pending_vertices >= MAX_PENDING_VERTICES:
            self.flush()

    def stencil_description(self):
        """The stencil state in a few words, for the step log (GLEMU_STEPS)."""
        def name(v):
            return _ENUM_NAMES.get(v, hex(v))
        on = "on" if self.enabled[E.GL_STENCIL_TEST] else "off"
        def face(sf):
            return (f"func={name(sf.func)} ref={sf.ref} "
                    f"mask=0x{sf.value_mask & 0xFFFFFFFF:X} wmask=0x{sf.write_mask & 0xFFFFFFFF:X} "
                    f"ops={name(sf.fail)}/{name(sf.zfail)}/{name(sf.zpass)}")
        text = f"stencil {on} " + face(self.stencil_faces[STENCIL_FRONT])
        if self.enabled[E.GL_STENCIL_TEST_TWO_SIDE_EXT]:
            text += " back(EXT) " + face(self.stencil_faces[STENCIL_BACK_EXT])
        elif vars(self.stencil_faces[STENCIL_BACK]) != vars(self.stencil_faces[STENCIL_FRONT]):
            text += " back " + face(self.stencil_faces[STENCIL_BACK])
        return text

    def record_step(self, call):
        """After a call that can change the stencil: draw what is pending, then record."""
        self.flush()
        fb = self.ctx.fb
        self.steps.record(call, self.stencil_description(), fb.stencil_values()[::-1])

    def flush(self):
        if not self._pending:
            return
        # The geometry of a batch (transform, lighting, fog, polygon modes, feedback) runs in
        # numpy. NaN and infinite vertex data are the program's to give (inf * 0 is NaN, a
        # huge value can overflow): core drops the primitives they reach, so numpy's
        # RuntimeWarnings about them are kept from the user here.
        with np.errstate(invalid="ignore", over="ignore"):
            self._flush_pending()

    def _flush_pending(self):
        kind = self._pending_kind
        batches = self._pending
        self._pending = []
        self._pending_kind = None
        self._pending_vertices = 0
        has_quads = self._pending_quads
        self._pending_quads = False
        if self.begin_mode is None:
            # Only these batches use immediate mode's lists: the next primitive starts new ones.
            self.verts, self.vcolors, self.vnormals, self.vtexcoords = [], [], [], []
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
        if self.enabled[E.GL_LIGHTING]:
            from .lighting import light_vertices
            normals = _stack(batches, 2, 3)
            attrs = light_vertices(self, v, normals, colors, groups, self.pending_material_runs)
        if attrs is None:
            # Colours are clamped per vertex, before rasterization (GL 1.x colour clamping).
            attrs = np.clip(colors, 0.0, 1.0)
        if nb == 1:
            idx, prov = batches[0][6], batches[0][7]
        else:
            idx = _offset_concat(list(map(itemgetter(6), batches)), offsets)
            prov = _offset_concat(list(map(itemgetter(7), batches)), offsets)
        fb = self.ctx.fb
        ps = self.pipeline_state()
        if ps.i[S.I_CLIP_PLANES]:
            from .clipping import apply_clip_planes
            apply_clip_planes(self, ps, self._clip_projection)
        if self.render_mode == E.GL_FEEDBACK:
            from .feedback import feedback_batch   # here: feedback imports _call, which imports us
            tex = transform(_stack(batches, 3, 4), self.stacks[E.GL_TEXTURE][-1])
            edges = _edge_masks(batches) if kind == "triangles" else None
            feedback_batch(self, ps, kind, clip, attrs, idx, prov, tex, edges)
            return
        if self.render_mode == E.GL_SELECT:
            from .select import select_batch
            select_batch(self, ps, kind, clip, attrs, idx, prov)
            return
        attrs = self._texture_fog_columns(ps, attrs, batches, v, groups)
        if kind == "triangles" and self.polygon_mode != (E.GL_FILL, E.GL_FILL):
            from .polygon import draw_polygons
            edges = _edge_masks(batches)
            self.each_draw_buffer(lambda color: draw_polygons(self, fb, ps, color, clip, attrs, idx, prov, edges))
        elif kind == "triangles":
            if has_quads:
                from .quads import resplit
                idx = resplit(batches, 9, offsets, idx, clip)
            self.each_draw_buffer(lambda color: pipeline.draw_triangles(fb, ps, color, clip, attrs, idx, prov))
        elif kind == "lines":
            self.each_draw_buffer(lambda color: pipeline.draw_lines_batch(fb, ps, color, clip, attrs, idx, prov))
        else:
            self.each_draw_buffer(lambda color: pipeline.draw_points_batch(fb, ps, color, clip, attrs, idx))

    def _texture_fog_columns(self, ps, attrs, batches, v, groups):
        """Append the columns texturing and fog read after the colour columns (4, or 8 with
        two-sided lighting): s, t, q (already through the texture matrix), then the fog
        coordinate |z_eye|. Colour columns stay flat-shaded under GL_FLAT, these do not."""
        if not (self.texturing or self.fogging):
            return attrs
        ncol = attrs.shape[1]
        cols = [attrs]
        ps.i[S.I_SMOOTH_FROM] = ncol
        if self.texturing:
            tc = _stack(batches, 3, 4)
            ps.i[S.I_TEX_COL] = ncol
            cols.append(tc[:, [0, 1, 3]])
        if self.fogging:
            ps.i[S.I_FOG_COL] = ncol + (3 if self.texturing else 0)
            z = np.empty((len(v), 1))
            for a, b, _, mv in groups:
                z[a:b, 0] = np.abs(v[a:b] @ mv[2])
            cols.append(z)
        return np.ascontiguousarray(np.concatenate(cols, axis=1))


_IDENTITY = np.eye(4)
# The names submit() looks up for every primitive, bound once.
_I_CLIP_PLANES = S.I_CLIP_PLANES
_GEN_S, _GEN_T, _GEN_R, _GEN_Q = E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q
_TEXTURE_1D, _TEXTURE_2D = E.GL_TEXTURE_1D, E.GL_TEXTURE_2D
_PROJECTION, _MODELVIEW = E.GL_PROJECTION, E.GL_MODELVIEW


_ENUM_NAMES = {getattr(E, n): n[3:] for n in (
    "GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS",
    "GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP", "GL_DECR_WRAP")}


def _edge_masks(batches):
    """The per-triangle polygon edge masks of triangle batches (glemu/polygon.py)."""
    from .polygon import ALL_EDGES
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


def transform(v, m):
    """Rows of v (n, 4) through the 4x4 matrix m (column vectors): v @ m.T.

    Four broadcast multiply-adds rather than a matrix product: BLAS would start threads
    that keep spinning after the call and compete with the raster threads.

    NaN and infinite coordinates are the program's to give (inf * 0 is NaN, a huge value
    can overflow): core drops the primitives they reach, so numpy's warnings about them
    are silenced here instead of reaching the user."""
    with np.errstate(invalid="ignore", over="ignore"):
        return v[:, 0:1] * m[:, 0] + v[:, 1:2] * m[:, 1] + v[:, 2:3] * m[:, 2] + v[:, 3:4] * m[:, 3]
