"""GL state of one context, with the spec's initial values, and its pending batches.

The GL-named state lives here, with the validated tables from GL enums to core codes.
`pipeline_state()` gives core's state vectors for it (recomputed only after a change).
Immediate-mode primitives drawn under unchanged state are merged into one pending batch,
flushed when state changes or a result is read. Building the pipeline state and drawing
the pending batches need the feature modules (lighting, texturing, fog, feedback, ...),
which import this one: glemu/render.py does both and reaches this record through HOOKS.
"""
import numpy as np

from core import codes as C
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


class Hooks:
    """What the state record needs from the modules above it, filled in by glemu/render.py
    when glemu is imported, so that glemu's modules import downward only (the layers
    contract in pyproject.toml), as Mesa's core reaches its drivers through ctx->Driver."""
    new_lighting_state = None      # () -> the lighting record (glemu/lighting.py)
    build_pipeline_state = None    # (GLState) -> core.state.PipelineState
    flush_pending = None           # (GLState) -> None: draws, or feeds back, the pending batches
    generate_texcoords = None      # (GLState, verts, normals, texcoords) -> glTexGen's coordinates


HOOKS = Hooks()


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
        self.lighting = HOOKS.new_lighting_state()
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
            self._pipeline = HOOKS.build_pipeline_state(self)
        return self._pipeline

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
            # Generated coordinates replace the current ones (2.10.4).
            tv, tn, tt = verts, normals, texcoords
            if start is not None:
                end = start + count
                tv, tn, tt = verts[4 * start:4 * end], normals[start:end], texcoords[start:end]
            texcoords = HOOKS.generate_texcoords(self, tv, tn, tt)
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
            HOOKS.flush_pending(self)

_IDENTITY = np.eye(4)
# The names submit() looks up for every primitive, bound once.
_I_CLIP_PLANES = S.I_CLIP_PLANES
_GEN_S, _GEN_T, _GEN_R, _GEN_Q = E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q
_TEXTURE_1D, _TEXTURE_2D = E.GL_TEXTURE_1D, E.GL_TEXTURE_2D
_PROJECTION, _MODELVIEW = E.GL_PROJECTION, E.GL_MODELVIEW


_ENUM_NAMES = {getattr(E, n): n[3:] for n in (
    "GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS",
    "GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP", "GL_DECR_WRAP")}


def transform(v, m):
    """Rows of v (n, 4) through the 4x4 matrix m (column vectors): v @ m.T.

    Four broadcast multiply-adds rather than a matrix product: BLAS would start threads
    that keep spinning after the call and compete with the raster threads.

    NaN and infinite coordinates are the program's to give (inf * 0 is NaN, a huge value
    can overflow): core drops the primitives they reach, so numpy's warnings about them
    are silenced here instead of reaching the user."""
    with np.errstate(invalid="ignore", over="ignore"):
        return v[:, 0:1] * m[:, 0] + v[:, 1:2] * m[:, 1] + v[:, 2:3] * m[:, 2] + v[:, 3:4] * m[:, 3]
