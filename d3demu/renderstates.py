"""Render states of IDirect3DDevice3: defaults, and their translation into core's state.

Each enumerated state translates through a table; a value outside its table is stored
(GetRenderState returns it, as Wine does) but changes nothing, as Wine's GL backend
leaves GL's state alone when it cannot translate an enum.
"""
from core import codes as C
from core import state as S

from . import constants as K

MAX_RENDER_STATE = 256   # Device3 refuses 256 and above (Wine: DDERR_INVALIDPARAMS)
# States Wine answers with E_NOTIMPL, both ways: the border colour and the stipple pattern.
NOT_IMPLEMENTED = frozenset([K.D3DRENDERSTATE_BORDERCOLOR] + [K.D3DRENDERSTATE_STIPPLEPATTERN00 + n for n in range(32)])

CMP = {K.D3DCMP_NEVER: C.NEVER, K.D3DCMP_LESS: C.LESS, K.D3DCMP_EQUAL: C.EQUAL,
       K.D3DCMP_LESSEQUAL: C.LEQUAL, K.D3DCMP_GREATER: C.GREATER, K.D3DCMP_NOTEQUAL: C.NOTEQUAL,
       K.D3DCMP_GREATEREQUAL: C.GEQUAL, K.D3DCMP_ALWAYS: C.ALWAYS}

# D3D's stencil ops are not in GL's order: INCRSAT/DECRSAT clamp, INCR/DECR wrap.
STENCIL_OP = {K.D3DSTENCILOP_KEEP: C.KEEP, K.D3DSTENCILOP_ZERO: C.ZERO,
              K.D3DSTENCILOP_REPLACE: C.REPLACE, K.D3DSTENCILOP_INCRSAT: C.INCR_SAT,
              K.D3DSTENCILOP_DECRSAT: C.DECR_SAT, K.D3DSTENCILOP_INVERT: C.INVERT,
              K.D3DSTENCILOP_INCR: C.INCR_WRAP, K.D3DSTENCILOP_DECR: C.DECR_WRAP}

BLEND = {K.D3DBLEND_ZERO: C.BF_ZERO, K.D3DBLEND_ONE: C.BF_ONE,
         K.D3DBLEND_SRCCOLOR: C.BF_SRC_COLOR, K.D3DBLEND_INVSRCCOLOR: C.BF_ONE_MINUS_SRC_COLOR,
         K.D3DBLEND_SRCALPHA: C.BF_SRC_ALPHA, K.D3DBLEND_INVSRCALPHA: C.BF_ONE_MINUS_SRC_ALPHA,
         K.D3DBLEND_DESTALPHA: C.BF_DST_ALPHA, K.D3DBLEND_INVDESTALPHA: C.BF_ONE_MINUS_DST_ALPHA,
         K.D3DBLEND_DESTCOLOR: C.BF_DST_COLOR, K.D3DBLEND_INVDESTCOLOR: C.BF_ONE_MINUS_DST_COLOR,
         K.D3DBLEND_SRCALPHASAT: C.BF_SRC_ALPHA_SATURATE,
         K.D3DBLEND_BOTHSRCALPHA: C.BF_SRC_ALPHA, K.D3DBLEND_BOTHINVSRCALPHA: C.BF_ONE_MINUS_SRC_ALPHA}

# A clockwise triangle on the screen (y down) has positive area in D3D's storage rows,
# and D3D calls clockwise the front: CULLMODE CCW (the default) culls the back.
CULL = {K.D3DCULL_NONE: C.CULL_NONE, K.D3DCULL_CW: C.CULL_FRONT, K.D3DCULL_CCW: C.CULL_BACK}

ZENABLE = {K.D3DZB_FALSE: 0, K.D3DZB_TRUE: 1, K.D3DZB_USEW: 1}
SHADE = {K.D3DSHADE_FLAT: 1, K.D3DSHADE_GOURAUD: 0, K.D3DSHADE_PHONG: 0}
FILL = {K.D3DFILL_POINT: K.D3DFILL_POINT, K.D3DFILL_WIREFRAME: K.D3DFILL_WIREFRAME,
        K.D3DFILL_SOLID: K.D3DFILL_SOLID}
FOG_MODE = {K.D3DFOG_NONE: None, K.D3DFOG_EXP: 1, K.D3DFOG_EXP2: 2, K.D3DFOG_LINEAR: 0}
BOOL = {0: 0, 1: 1}

# The enumerated states and their tables; other states take any value.
TABLES = {
    K.D3DRENDERSTATE_ZENABLE: ZENABLE, K.D3DRENDERSTATE_ZFUNC: CMP,
    K.D3DRENDERSTATE_ALPHAFUNC: CMP, K.D3DRENDERSTATE_STENCILFUNC: CMP,
    K.D3DRENDERSTATE_STENCILFAIL: STENCIL_OP, K.D3DRENDERSTATE_STENCILZFAIL: STENCIL_OP,
    K.D3DRENDERSTATE_STENCILPASS: STENCIL_OP,
    K.D3DRENDERSTATE_SRCBLEND: BLEND, K.D3DRENDERSTATE_DESTBLEND: BLEND,
    K.D3DRENDERSTATE_CULLMODE: CULL, K.D3DRENDERSTATE_SHADEMODE: SHADE,
    K.D3DRENDERSTATE_FILLMODE: FILL, K.D3DRENDERSTATE_FOGTABLEMODE: FOG_MODE,
}


def _f32(value):
    """A DWORD render state that carries a float (fog start/end/density) read as one."""
    import struct
    return struct.unpack("<f", struct.pack("<I", value & 0xFFFFFFFF))[0]


def defaults(z_attached):
    """The render states of a new device (DX6 SDK defaults, as Wine sets them)."""
    return {
        K.D3DRENDERSTATE_TEXTUREHANDLE: 0,
        K.D3DRENDERSTATE_ANTIALIAS: K.D3DANTIALIAS_NONE,
        K.D3DRENDERSTATE_TEXTUREADDRESS: K.D3DTADDRESS_WRAP,
        K.D3DRENDERSTATE_TEXTUREPERSPECTIVE: 0,  # read back as 0 under Wine; always perspective
        K.D3DRENDERSTATE_WRAPU: 0, K.D3DRENDERSTATE_WRAPV: 0,
        K.D3DRENDERSTATE_ZENABLE: K.D3DZB_TRUE if z_attached else K.D3DZB_FALSE,
        K.D3DRENDERSTATE_FILLMODE: K.D3DFILL_SOLID,
        K.D3DRENDERSTATE_SHADEMODE: K.D3DSHADE_GOURAUD,
        K.D3DRENDERSTATE_LINEPATTERN: 0,
        K.D3DRENDERSTATE_MONOENABLE: 0,
        # R2_COPYPEN and ~0, the DX6 SDK's defaults; Wine 8 reads 0 for both (wined3d leaves
        # these unsupported states uninitialised).
        K.D3DRENDERSTATE_ROP2: 13,
        K.D3DRENDERSTATE_PLANEMASK: 0xFFFFFFFF,
        K.D3DRENDERSTATE_ZWRITEENABLE: 1,
        K.D3DRENDERSTATE_ALPHATESTENABLE: 0,
        K.D3DRENDERSTATE_LASTPIXEL: 1,
        K.D3DRENDERSTATE_TEXTUREMAG: K.D3DFILTER_NEAREST,
        K.D3DRENDERSTATE_TEXTUREMIN: K.D3DFILTER_NEAREST,
        K.D3DRENDERSTATE_SRCBLEND: K.D3DBLEND_ONE,
        K.D3DRENDERSTATE_DESTBLEND: K.D3DBLEND_ZERO,
        K.D3DRENDERSTATE_TEXTUREMAPBLEND: K.D3DTBLEND_MODULATE,
        K.D3DRENDERSTATE_CULLMODE: K.D3DCULL_CCW,
        K.D3DRENDERSTATE_ZFUNC: K.D3DCMP_LESSEQUAL,
        K.D3DRENDERSTATE_ALPHAREF: 0,
        K.D3DRENDERSTATE_ALPHAFUNC: K.D3DCMP_ALWAYS,
        K.D3DRENDERSTATE_DITHERENABLE: 0,
        K.D3DRENDERSTATE_ALPHABLENDENABLE: 0,
        K.D3DRENDERSTATE_FOGENABLE: 0,
        K.D3DRENDERSTATE_SPECULARENABLE: 0,      # TRUE only on a Device2 (Wine)
        K.D3DRENDERSTATE_ZVISIBLE: 0,
        K.D3DRENDERSTATE_STIPPLEDALPHA: 0,
        K.D3DRENDERSTATE_FOGCOLOR: 0,
        K.D3DRENDERSTATE_FOGTABLEMODE: K.D3DFOG_NONE,
        K.D3DRENDERSTATE_FOGTABLESTART: 0,
        K.D3DRENDERSTATE_FOGTABLEEND: 0x3F800000,      # 1.0f
        K.D3DRENDERSTATE_FOGTABLEDENSITY: 0x3F800000,  # 1.0f
        K.D3DRENDERSTATE_EDGEANTIALIAS: 0,
        K.D3DRENDERSTATE_COLORKEYENABLE: 0,
        K.D3DRENDERSTATE_BORDERCOLOR: 0,
        K.D3DRENDERSTATE_TEXTUREADDRESSU: K.D3DTADDRESS_WRAP,
        K.D3DRENDERSTATE_TEXTUREADDRESSV: K.D3DTADDRESS_WRAP,
        K.D3DRENDERSTATE_MIPMAPLODBIAS: 0,
        K.D3DRENDERSTATE_ZBIAS: 0,
        K.D3DRENDERSTATE_RANGEFOGENABLE: 0,
        K.D3DRENDERSTATE_ANISOTROPY: 0,
        K.D3DRENDERSTATE_STENCILENABLE: 0,
        K.D3DRENDERSTATE_STENCILFAIL: K.D3DSTENCILOP_KEEP,
        K.D3DRENDERSTATE_STENCILZFAIL: K.D3DSTENCILOP_KEEP,
        K.D3DRENDERSTATE_STENCILPASS: K.D3DSTENCILOP_KEEP,
        K.D3DRENDERSTATE_STENCILFUNC: K.D3DCMP_ALWAYS,
        K.D3DRENDERSTATE_STENCILREF: 0,
        K.D3DRENDERSTATE_STENCILMASK: 0xFFFFFFFF,
        K.D3DRENDERSTATE_STENCILWRITEMASK: 0xFFFFFFFF,
        K.D3DRENDERSTATE_TEXTUREFACTOR: 0xFFFFFFFF,
    }


class RenderStates:
    """The values a program set (returned by GetRenderState) and the last value of each
    enumerated state that translated (what drawing uses)."""

    def __init__(self, z_attached):
        self.raw = defaults(z_attached)
        self.valid = dict(self.raw)

    def set(self, state, value):
        value = int(value) & 0xFFFFFFFF
        self.raw[state] = value
        table = TABLES.get(state)
        if table is None or value in table:
            self.valid[state] = value

    def get(self, state):
        return self.raw.get(state, 0)

    def __getitem__(self, state):
        return self.valid.get(state, 0)


_CMP_NAMES = {v: k[7:] for k, v in vars(K).items() if k.startswith("D3DCMP_") and isinstance(v, int)}
_OP_NAMES = {v: k[13:] for k, v in vars(K).items() if k.startswith("D3DSTENCILOP_") and isinstance(v, int)}


def describe_stencil(rs):
    """The stencil render states in a few words, for the step log (GLEMU_STEPS)."""
    on = "on" if rs[K.D3DRENDERSTATE_STENCILENABLE] else "off"
    ops = "/".join(_OP_NAMES.get(rs[s], str(rs[s])) for s in (
        K.D3DRENDERSTATE_STENCILFAIL, K.D3DRENDERSTATE_STENCILZFAIL, K.D3DRENDERSTATE_STENCILPASS))
    return (f"stencil {on} func={_CMP_NAMES.get(rs[K.D3DRENDERSTATE_STENCILFUNC], '?')} "
            f"ref={rs[K.D3DRENDERSTATE_STENCILREF]} mask=0x{rs[K.D3DRENDERSTATE_STENCILMASK]:X} "
            f"wmask=0x{rs[K.D3DRENDERSTATE_STENCILWRITEMASK]:X} ops={ops}")


def _signed(v):
    return v - (1 << 32) if v & 0x80000000 else v


def apply(rs, ps, stencil_bits):
    """Translate the render states into core's PipelineState `ps` (its i and f vectors)."""
    i, f = ps.i, ps.f
    i[S.I_DEPTH_TEST] = ZENABLE[rs[K.D3DRENDERSTATE_ZENABLE]]
    i[S.I_DEPTH_FUNC] = CMP[rs[K.D3DRENDERSTATE_ZFUNC]]
    i[S.I_DEPTH_WRITE] = rs[K.D3DRENDERSTATE_ZWRITEENABLE] != 0
    i[S.I_STENCIL_TEST] = rs[K.D3DRENDERSTATE_STENCILENABLE] != 0
    smax = (1 << stencil_bits) - 1
    # Wine hands STENCILREF to GL's glStencilFunc as a signed int, which GL clamps to the
    # stencil range: 0x1FF gives 255 on an 8-bit buffer, 0xFFFFFFFF (-1) gives 0.
    ref = min(max(_signed(rs[K.D3DRENDERSTATE_STENCILREF]), 0), smax)
    for face in (0, S.STENCIL_BACK):
        i[S.I_STENCIL_FUNC + face] = CMP[rs[K.D3DRENDERSTATE_STENCILFUNC]]
        i[S.I_STENCIL_REF + face] = ref
        i[S.I_STENCIL_VALUE_MASK + face] = rs[K.D3DRENDERSTATE_STENCILMASK]
        i[S.I_STENCIL_WRITE_MASK + face] = rs[K.D3DRENDERSTATE_STENCILWRITEMASK]
        i[S.I_STENCIL_SFAIL + face] = STENCIL_OP[rs[K.D3DRENDERSTATE_STENCILFAIL]]
        i[S.I_STENCIL_ZFAIL + face] = STENCIL_OP[rs[K.D3DRENDERSTATE_STENCILZFAIL]]
        i[S.I_STENCIL_ZPASS + face] = STENCIL_OP[rs[K.D3DRENDERSTATE_STENCILPASS]]
    i[S.I_ALPHA_TEST] = rs[K.D3DRENDERSTATE_ALPHATESTENABLE] != 0
    i[S.I_ALPHA_FUNC] = CMP[rs[K.D3DRENDERSTATE_ALPHAFUNC]]
    # ALPHAREF: the low 8 bits are the reference (DX6 SDK), as Wine reads it.
    f[S.F_ALPHA_REF] = (rs[K.D3DRENDERSTATE_ALPHAREF] & 0xFF) / 255.0
    i[S.I_BLEND] = rs[K.D3DRENDERSTATE_ALPHABLENDENABLE] != 0
    src, dst = rs[K.D3DRENDERSTATE_SRCBLEND], rs[K.D3DRENDERSTATE_DESTBLEND]
    s_f, d_f = BLEND[src], BLEND[dst]
    # BOTHSRCALPHA / BOTHINVSRCALPHA as the source set both factors (the destination's is ignored).
    if src == K.D3DBLEND_BOTHSRCALPHA:
        s_f, d_f = C.BF_SRC_ALPHA, C.BF_ONE_MINUS_SRC_ALPHA
    elif src == K.D3DBLEND_BOTHINVSRCALPHA:
        s_f, d_f = C.BF_ONE_MINUS_SRC_ALPHA, C.BF_SRC_ALPHA
    i[S.I_BLEND_SRC_RGB] = i[S.I_BLEND_SRC_A] = s_f
    i[S.I_BLEND_DST_RGB] = i[S.I_BLEND_DST_A] = d_f
    i[S.I_CULL] = CULL[rs[K.D3DRENDERSTATE_CULLMODE]]
    i[S.I_FRONT_POSITIVE] = 1
    i[S.I_FLAT] = SHADE[rs[K.D3DRENDERSTATE_SHADEMODE]]
    # ZBIAS as Wine's GL backend applies it: polygon offset with factor = units = -ZBIAS,
    # on filled polygons only. With core's r of two depth units (Mesa's), a flat polygon
    # moves by -2 ZBIAS units of the Z buffer: measured under Wine on llvmpipe
    # (tests/d3d/wine, scene zbias_offsets).
    zbias = rs[K.D3DRENDERSTATE_ZBIAS]
    i[S.I_OFFSET_FILL] = zbias != 0
    i[S.I_OFFSET_LINE] = i[S.I_OFFSET_POINT] = 0
    f[S.F_OFFSET_FACTOR] = f[S.F_OFFSET_UNITS] = -float(zbias)
