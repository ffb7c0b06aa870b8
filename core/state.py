"""Pipeline state handed to the kernels as two plain arrays (an int64 and a float64 vector).

Plain arrays keep Numba's cache effective and the kernel signatures stable; the slot
names below are the only vocabulary shared by the façades and the kernels. Each façade
fills a `PipelineState` from its own API state; the defaults here are neutral (every
test off, writes on), not any API's defaults.
"""
import numpy as np

from . import codes

_i = iter(range(1000))
# Raster rectangle: framebuffer & scissor & viewport, half-open [x0, x1) x [y0, y1) in storage pixels.
I_RECT_X0, I_RECT_Y0, I_RECT_X1, I_RECT_Y1 = next(_i), next(_i), next(_i), next(_i)
I_ALPHA_TEST, I_ALPHA_FUNC = next(_i), next(_i)
I_STENCIL_TEST = next(_i)
# Per-face stencil: slot + STENCIL_BACK for the back face.
I_STENCIL_FUNC, I_STENCIL_REF, I_STENCIL_VALUE_MASK = next(_i), next(_i), next(_i)
I_STENCIL_SFAIL, I_STENCIL_ZFAIL, I_STENCIL_ZPASS, I_STENCIL_WRITE_MASK = next(_i), next(_i), next(_i), next(_i)
STENCIL_BACK = 7
for _ in range(STENCIL_BACK):
    next(_i)
I_DEPTH_TEST, I_DEPTH_FUNC, I_DEPTH_WRITE = next(_i), next(_i), next(_i)
# Depth clamp (ARB_depth_clamp): no near/far clipping, fragment depth clamped to the
# depth range (clip.near_far_zmin).
I_DEPTH_CLAMP = next(_i)
I_BLEND, I_BLEND_SRC_RGB, I_BLEND_DST_RGB, I_BLEND_SRC_A, I_BLEND_DST_A = (next(_i) for _ in range(5))
I_COLOR_WRITE = next(_i)            # WRITE_R | WRITE_G | WRITE_B | WRITE_A
I_CULL = next(_i)                   # codes.CULL_*
I_FRONT_POSITIVE = next(_i)         # 1: positive area in storage coordinates is the front face
I_FLAT = next(_i)                   # 1: flat shading (attributes of the provoking vertex)
I_TWO_SIDED_COLOR = next(_i)        # 1: attribute columns 4..7 are the back faces' colour
I_SUBPIXEL_BITS = next(_i)
I_OFFSET_FILL, I_OFFSET_LINE, I_OFFSET_POINT = next(_i), next(_i), next(_i)
I_DEPTH_BITS, I_DEPTH_SHIFT, I_STENCIL_BITS, I_STENCIL_SHIFT = (next(_i) for _ in range(4))
# Texturing (core/texture.py codes): on/off, attribute column of s (t, q follow), base
# format, filters, wraps, environment mode, number of mip levels in the packed image.
I_TEXTURE, I_TEX_COL, I_TEX_BASE = next(_i), next(_i), next(_i)
I_TEX_MIN_FILTER, I_TEX_MAG_FILTER, I_TEX_WRAP_S, I_TEX_WRAP_T = (next(_i) for _ in range(4))
I_TEX_ENV_MODE, I_TEX_LEVELS = next(_i), next(_i)
# Fog: on/off, core/texture.py FOG_* mode, attribute column of the fog coordinate.
I_FOG, I_FOG_MODE, I_FOG_COL = next(_i), next(_i), next(_i)
# Attribute columns from this one on are interpolated even under flat shading (texture
# coordinates, fog coordinate); the colour columns before it are flat-shaded.
I_SMOOTH_FROM = next(_i)
I_CLIP_PLANES = next(_i)            # bit p: user clip plane p (F_CLIP_PLANE) enabled
MAX_USER_PLANES = 6
I_LOGIC_OP = next(_i)               # codes.LOGIC_OFF or a truth table (codes.py): replaces blending
# Line stipple (spec 3.4.2): on/off, repeat factor, 16-bit pattern (bit 0 first).
I_LINE_STIPPLE, I_LINE_STIPPLE_FACTOR, I_LINE_STIPPLE_PATTERN = next(_i), next(_i), next(_i)
# Polygon stipple: on/off, then 32 row masks; bit (x mod 32) of row (y mod 32) set where
# filled polygons produce fragments, x and y storage pixels.
I_POLY_STIPPLE = next(_i)
I_POLY_STIPPLE_ROWS = next(_i)
for _ in range(31):
    next(_i)
# Perspective weight: -1 takes 1/w of the clip position; a column number c takes the
# weight from attribute column c instead (D3D's rhw of pre-transformed vertices, whose
# positions arrive with w = 1).
I_RHW_COL = next(_i)
# Points outside the view volume's x/y are discarded (GL, 1); 0 leaves x/y to the raster
# rectangle (D3D's pre-transformed points, whose clip space is the screen itself).
I_POINT_CLIP_XY = next(_i)
# Where a point's centre or a thin line's minor position falls exactly between two pixel
# centres: 1 takes the higher pixel index (llvmpipe's GL rule, measured), 0 the lower
# (Wine's D3D on llvmpipe, measured: its storage rows run top first, so both pick the
# pixel above on the screen, and in x GL takes the right one, D3D the left).
I_TIE_HIGH = next(_i)
# Precision profile (core/profiles.py codes): EXACT 0, FAST 1.
I_PROFILE = next(_i)
N_ISTATE = next(_i)

_f = iter(range(1000))
# Viewport: x_win = VP_X + VP_W * (1 + x_ndc) / 2; y_win = VP_Y + VP_H * (1 + Y_SIGN * y_ndc) / 2
# (computed as scale * ndc + translate, clip.to_window).
F_VP_X, F_VP_Y, F_VP_W, F_VP_H, F_Y_SIGN = (next(_f) for _ in range(5))
# Depth: z01 = z_ndc * Z_SCALE + Z_BIAS (GL 0.5/0.5, D3D 1/0); z_win = NEAR + (FAR - NEAR) * z01.
F_Z_SCALE, F_Z_BIAS, F_DEPTH_NEAR, F_DEPTH_FAR = (next(_f) for _ in range(4))
F_Z_CLIP_MIN = next(_f)             # near clip plane z >= Z_CLIP_MIN * w (GL -1, D3D 0)
F_PIXEL_CENTER = next(_f)           # GL 0.5, D3D 0.0
F_ALPHA_REF = next(_f)
F_OFFSET_FACTOR, F_OFFSET_UNITS = next(_f), next(_f)
F_POINT_SIZE, F_LINE_WIDTH = next(_f), next(_f)
F_BLEND_COLOR = next(_f)            # four slots: r g b a
next(_f), next(_f), next(_f)
F_TEX_ENV_COLOR = next(_f)          # four slots
next(_f), next(_f), next(_f)
F_TEX_BORDER = next(_f)             # four slots
next(_f), next(_f), next(_f)
F_FOG_DENSITY, F_FOG_START, F_FOG_END = next(_f), next(_f), next(_f)
F_FOG_COLOR = next(_f)              # four slots
next(_f), next(_f), next(_f)
F_CLIP_PLANE = next(_f)             # MAX_USER_PLANES x (a b c d) in clip space
for _ in range(4 * MAX_USER_PLANES - 1):
    next(_f)
N_FSTATE = next(_f)


class PipelineState:
    """The two state vectors, with neutral defaults."""

    def __init__(self):
        self.i = np.zeros(N_ISTATE, np.int64)
        self.f = np.zeros(N_FSTATE, np.float64)
        i, f = self.i, self.f
        i[I_ALPHA_FUNC] = codes.ALWAYS
        for face in (0, STENCIL_BACK):
            i[I_STENCIL_FUNC + face] = codes.ALWAYS
            i[I_STENCIL_VALUE_MASK + face] = -1
            i[I_STENCIL_WRITE_MASK + face] = -1
        i[I_DEPTH_FUNC] = codes.LESS
        i[I_DEPTH_WRITE] = 1
        i[I_BLEND_SRC_RGB] = i[I_BLEND_SRC_A] = codes.BF_ONE
        i[I_BLEND_DST_RGB] = i[I_BLEND_DST_A] = codes.BF_ZERO
        i[I_COLOR_WRITE] = 15
        i[I_FRONT_POSITIVE] = 1
        i[I_SUBPIXEL_BITS] = 8
        i[I_LOGIC_OP] = codes.LOGIC_OFF
        i[I_RHW_COL] = -1
        i[I_POINT_CLIP_XY] = 1
        i[I_TIE_HIGH] = 1
        i[I_LINE_STIPPLE_FACTOR] = 1
        i[I_LINE_STIPPLE_PATTERN] = 0xFFFF
        i[I_POLY_STIPPLE_ROWS:I_POLY_STIPPLE_ROWS + 32] = 0xFFFFFFFF
        f[F_Y_SIGN] = 1.0
        f[F_Z_SCALE] = 0.5
        f[F_Z_BIAS] = 0.5
        f[F_DEPTH_FAR] = 1.0
        f[F_Z_CLIP_MIN] = -1.0
        f[F_PIXEL_CENTER] = 0.5
        f[F_POINT_SIZE] = 1.0
        f[F_LINE_WIDTH] = 1.0
        i[I_SMOOTH_FROM] = 1 << 30
        f[F_FOG_DENSITY] = 1.0
        f[F_FOG_END] = 1.0
        # The bound texture's packed mip levels (core/texture.py), empty when unused.
        self.tex = np.zeros(4, np.float32)
        self.tex_levels = np.zeros((1, 5), np.int64)
