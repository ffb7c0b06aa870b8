"""IDirect3DTexture2 and texture stage 0: one texture, modulated or selected, as the DX6
samples of the seed use it. Texture coordinates (u, v) address rows top first, as
D3D's v does; core samples texel i over [i, i + 1) in u * width, the same texel centres.
"""
import numpy as np

from core import state as S
from core import texture as T

from . import constants as K
from . import hresults as E
from .com import Unknown

_STAGE_DEFAULTS = {K.D3DTSS_COLOROP: K.D3DTOP_MODULATE, K.D3DTSS_COLORARG1: K.D3DTA_TEXTURE,
                   K.D3DTSS_COLORARG2: K.D3DTA_CURRENT, K.D3DTSS_ALPHAOP: K.D3DTOP_SELECTARG1,
                   K.D3DTSS_ALPHAARG1: K.D3DTA_TEXTURE, K.D3DTSS_ALPHAARG2: K.D3DTA_CURRENT,
                   K.D3DTSS_ADDRESS: K.D3DTADDRESS_WRAP, K.D3DTSS_ADDRESSU: K.D3DTADDRESS_WRAP,
                   K.D3DTSS_ADDRESSV: K.D3DTADDRESS_WRAP, K.D3DTSS_MAGFILTER: K.D3DTFG_POINT,
                   K.D3DTSS_MINFILTER: K.D3DTFN_POINT, K.D3DTSS_MIPFILTER: K.D3DTFP_NONE,
                   K.D3DTSS_TEXCOORDINDEX: 0}


def stage_default(stage, state):
    """A texture stage state's default: stage 0 modulates, the others are disabled."""
    if stage > 0 and state in (K.D3DTSS_COLOROP, K.D3DTSS_ALPHAOP):
        return K.D3DTOP_DISABLE
    if state == K.D3DTSS_TEXCOORDINDEX:
        return stage
    return _STAGE_DEFAULTS.get(state, 0)


class Texture2(Unknown):
    """The IDirect3DTexture2 face of a texture surface."""

    def __init__(self, surface):
        super().__init__()
        self.surface = surface
        self.handle = None

    def QueryInterface(self, riid):
        return self.surface.QueryInterface(riid)

    def GetHandle(self, device):
        if device is None:
            return E.DDERR_INVALIDPARAMS, None
        if self.handle is None:
            self.handle = device.direct3d.register_handle(self)
        return E.D3D_OK, self.handle

    def Load(self, source):
        if not isinstance(source, Texture2) or source.surface.plane.shape != self.surface.plane.shape:
            return E.DDERR_INVALIDPARAMS
        self.surface.plane[...] = source.surface.plane
        return E.D3D_OK

    def PaletteChanged(self, start, count):
        return E.D3D_OK


_WRAP = {K.D3DTADDRESS_WRAP: T.REPEAT, K.D3DTADDRESS_CLAMP: T.CLAMP_TO_EDGE, K.D3DTADDRESS_MIRROR: T.REPEAT}
_MAG = {K.D3DTFG_POINT: T.NEAREST, K.D3DTFG_LINEAR: T.LINEAR}
_MIN = {K.D3DTFN_POINT: T.NEAREST, K.D3DTFN_LINEAR: T.LINEAR}


def bind_texture(device, ps, verts):
    """Set core's texture slots for stage 0; the (n, 2) texture coordinates to interpolate,
    or None when nothing is textured (no texture, no coordinates, or COLOROP DISABLE)."""
    ps.i[S.I_TEXTURE] = 0
    tex = device.textures[0]
    if tex is None or verts.tex is None:
        return None

    def stage(state):
        return device.stage_states[0].get(state, stage_default(0, state))

    op = stage(K.D3DTSS_COLOROP)
    if op == K.D3DTOP_MODULATE:
        mode = T.MODULATE
    elif op == K.D3DTOP_SELECTARG1 and stage(K.D3DTSS_COLORARG1) == K.D3DTA_TEXTURE:
        mode = T.REPLACE
    elif op in (K.D3DTOP_SELECTARG1, K.D3DTOP_SELECTARG2):
        return None     # the diffuse colour alone
    else:
        return None
    plane = tex.surface.plane
    h, w = plane.shape[:2]
    ps.tex = (plane.reshape(-1).astype(np.float32) / np.float32(255.0)).astype(np.float32)
    ps.tex_levels = np.array([[0, w, h, 0, 0]], np.int64)
    i = ps.i
    i[S.I_TEXTURE] = 1
    i[S.I_TEX_BASE] = T.BASE_RGBA if tex.surface.alpha_bits else T.BASE_RGB
    i[S.I_TEX_MAG_FILTER] = _MAG.get(stage(K.D3DTSS_MAGFILTER), T.NEAREST)
    i[S.I_TEX_MIN_FILTER] = _MIN.get(stage(K.D3DTSS_MINFILTER), T.NEAREST)
    i[S.I_TEX_WRAP_S] = _WRAP.get(stage(K.D3DTSS_ADDRESSU), T.REPEAT)
    i[S.I_TEX_WRAP_T] = _WRAP.get(stage(K.D3DTSS_ADDRESSV), T.REPEAT)
    i[S.I_TEX_ENV_MODE] = mode
    i[S.I_TEX_LEVELS] = 1
    return verts.tex
