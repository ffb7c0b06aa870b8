"""The devices d3demu offers and their D3DDEVICEDESC: only what core really does.

Both devices are core; the HAL-like one says so in its hardware description, as a DX6
driver would, so programs that look for a HAL device find one.
"""
import ctypes

from . import constants as K
from . import guids as G
from .structs import D3DDEVICEDESC, D3DPRIMCAPS

# (guid, description, name, has a hardware description), in Wine's order.
DEVICES = (
    (G.IID_IDirect3DRGBDevice, "RGB Direct3D emulation (d3demu, on core)", "Direct3D HEL", False),
    (G.IID_IDirect3DHALDevice, "d3demu HAL-like device on core", "Direct3D HAL", True),
)

ALL_CMP = (K.D3DPCMPCAPS_NEVER | K.D3DPCMPCAPS_LESS | K.D3DPCMPCAPS_EQUAL | K.D3DPCMPCAPS_LESSEQUAL
           | K.D3DPCMPCAPS_GREATER | K.D3DPCMPCAPS_NOTEQUAL | K.D3DPCMPCAPS_GREATEREQUAL
           | K.D3DPCMPCAPS_ALWAYS)
ALL_BLEND = (K.D3DPBLENDCAPS_ZERO | K.D3DPBLENDCAPS_ONE | K.D3DPBLENDCAPS_SRCCOLOR
             | K.D3DPBLENDCAPS_INVSRCCOLOR | K.D3DPBLENDCAPS_SRCALPHA | K.D3DPBLENDCAPS_INVSRCALPHA
             | K.D3DPBLENDCAPS_DESTALPHA | K.D3DPBLENDCAPS_INVDESTALPHA | K.D3DPBLENDCAPS_DESTCOLOR
             | K.D3DPBLENDCAPS_INVDESTCOLOR | K.D3DPBLENDCAPS_SRCALPHASAT
             | K.D3DPBLENDCAPS_BOTHSRCALPHA | K.D3DPBLENDCAPS_BOTHINVSRCALPHA)
ALL_STENCIL = (K.D3DSTENCILCAPS_KEEP | K.D3DSTENCILCAPS_ZERO | K.D3DSTENCILCAPS_REPLACE
               | K.D3DSTENCILCAPS_INCRSAT | K.D3DSTENCILCAPS_DECRSAT | K.D3DSTENCILCAPS_INVERT
               | K.D3DSTENCILCAPS_INCR | K.D3DSTENCILCAPS_DECR)
# No W buffer, dithering, antialiasing or stippling: core has none of them.
RASTER = (K.D3DPRASTERCAPS_ZTEST | K.D3DPRASTERCAPS_ZBIAS | K.D3DPRASTERCAPS_SUBPIXEL
          | K.D3DPRASTERCAPS_FOGVERTEX | K.D3DPRASTERCAPS_FOGTABLE)
MISC = K.D3DPMISCCAPS_MASKZ | K.D3DPMISCCAPS_CULLNONE | K.D3DPMISCCAPS_CULLCW | K.D3DPMISCCAPS_CULLCCW
SHADE = (K.D3DPSHADECAPS_COLORFLATRGB | K.D3DPSHADECAPS_COLORGOURAUDRGB
         | K.D3DPSHADECAPS_ALPHAFLATBLEND | K.D3DPSHADECAPS_ALPHAGOURAUDBLEND
         | K.D3DPSHADECAPS_SPECULARFLATRGB | K.D3DPSHADECAPS_SPECULARGOURAUDRGB)
TEXTURE = K.D3DPTEXTURECAPS_PERSPECTIVE | K.D3DPTEXTURECAPS_ALPHA | K.D3DPTEXTURECAPS_POW2
FILTER = K.D3DPTFILTERCAPS_NEAREST | K.D3DPTFILTERCAPS_LINEAR
TEXBLEND = K.D3DPTBLENDCAPS_MODULATE | K.D3DPTBLENDCAPS_MODULATEALPHA | K.D3DPTBLENDCAPS_DECAL
ADDRESS = K.D3DPTADDRESSCAPS_WRAP | K.D3DPTADDRESSCAPS_CLAMP


def _prim_caps(pc):
    pc.dwSize = ctypes.sizeof(D3DPRIMCAPS)
    pc.dwMiscCaps = MISC
    pc.dwRasterCaps = RASTER
    pc.dwZCmpCaps = ALL_CMP
    pc.dwSrcBlendCaps = ALL_BLEND
    pc.dwDestBlendCaps = ALL_BLEND
    pc.dwAlphaCmpCaps = ALL_CMP
    pc.dwShadeCaps = SHADE
    pc.dwTextureCaps = TEXTURE
    pc.dwTextureFilterCaps = FILTER
    pc.dwTextureBlendCaps = TEXBLEND
    pc.dwTextureAddressCaps = ADDRESS


def fill_device_desc(desc, hardware):
    """Fill a D3DDEVICEDESC (its dwSize kept); `hardware` False leaves it all zero."""
    size = desc.dwSize
    ctypes.memset(ctypes.addressof(desc), 0, ctypes.sizeof(D3DDEVICEDESC))
    desc.dwSize = size
    if not hardware:
        return
    desc.dwFlags = (K.D3DDD_COLORMODEL | K.D3DDD_DEVCAPS | K.D3DDD_TRANSFORMCAPS | K.D3DDD_BCLIPPING
                    | K.D3DDD_LIGHTINGCAPS | K.D3DDD_LINECAPS | K.D3DDD_TRICAPS
                    | K.D3DDD_DEVICERENDERBITDEPTH | K.D3DDD_DEVICEZBUFFERBITDEPTH
                    | K.D3DDD_MAXBUFFERSIZE | K.D3DDD_MAXVERTEXCOUNT)
    desc.dcmColorModel = K.D3DCOLOR_RGB
    desc.dwDevCaps = (K.D3DDEVCAPS_FLOATTLVERTEX | K.D3DDEVCAPS_EXECUTESYSTEMMEMORY
                      | K.D3DDEVCAPS_TLVERTEXSYSTEMMEMORY | K.D3DDEVCAPS_TEXTURESYSTEMMEMORY
                      | K.D3DDEVCAPS_DRAWPRIMTLVERTEX | K.D3DDEVCAPS_CANRENDERAFTERFLIP
                      | K.D3DDEVCAPS_DRAWPRIMITIVES2)
    desc.dtcTransformCaps.dwSize = 8
    desc.dtcTransformCaps.dwCaps = K.D3DTRANSFORMCAPS_CLIP
    desc.bClipping = 1
    desc.dlcLightingCaps.dwSize = 16
    desc.dlcLightingCaps.dwCaps = (K.D3DLIGHTCAPS_POINT | K.D3DLIGHTCAPS_SPOT | K.D3DLIGHTCAPS_DIRECTIONAL
                                   | K.D3DLIGHTCAPS_PARALLELPOINT)
    desc.dlcLightingCaps.dwLightingModel = K.D3DLIGHTINGMODEL_RGB
    desc.dlcLightingCaps.dwNumLights = 0   # no limit
    _prim_caps(desc.dpcLineCaps)
    _prim_caps(desc.dpcTriCaps)
    desc.dwDeviceRenderBitDepth = K.DDBD_16 | K.DDBD_32
    desc.dwDeviceZBufferBitDepth = K.DDBD_16 | K.DDBD_24 | K.DDBD_32
    desc.dwMaxBufferSize = 0
    desc.dwMaxVertexCount = 65535
    desc.dwMinTextureWidth = desc.dwMinTextureHeight = 1
    desc.dwMaxTextureWidth = desc.dwMaxTextureHeight = 2048
    desc.dwMaxTextureRepeat = 2048
    desc.dwMaxTextureAspectRatio = 2048
    # The guard band: core clips x and y at 2^20 pixels.
    desc.dvGuardBandLeft = desc.dvGuardBandTop = -1048576.0
    desc.dvGuardBandRight = desc.dvGuardBandBottom = 1048576.0
    desc.dwStencilCaps = ALL_STENCIL
    desc.dwFVFCaps = 1                     # one texture coordinate set
    desc.dwTextureOpCaps = K.D3DTEXOPCAPS_MODULATE | K.D3DTEXOPCAPS_SELECTARG1 | K.D3DTEXOPCAPS_SELECTARG2
    desc.wMaxTextureBlendStages = 1
    desc.wMaxSimultaneousTextures = 1
