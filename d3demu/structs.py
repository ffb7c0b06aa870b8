"""ctypes structures of DirectDraw 4 / Direct3D 3 (DirectX 6) with their 32-bit C layout.

Layouts follow Wine's include/ddraw.h, include/d3dtypes.h and include/d3dcaps.h as a
32-bit Windows compiler lays them out: DWORD, LONG, BOOL, D3DVALUE (float) and enums are
4 bytes, WORD 2, and every pointer or handle is 4 bytes (stored here as c_uint32; DX6
programs were 32-bit). No member is wider than 4 bytes, so natural alignment gives the
32-bit layout on any host. C's anonymous unions are ctypes unions listed in _anonymous_,
so every union member name works directly (ddsd.lPitch, ddpf.dwZBitMask, v.sx and v.dvSX).

Nothing sets dwSize automatically: a program fills dwSize as it would in C.

Pointer members that must carry Python objects:
  * DDSURFACEDESC.lpSurface / DDSURFACEDESC2.lpSurface: the 4-byte C member is named
    _lpSurface; the property lpSurface reads and writes an ordinary Python attribute (the
    surface module stores the locked numpy array there).
  * D3DDP_PTRSTRIDE.lpvData: same scheme (_lpvData in the C layout, lpvData a property).

Self-contained: imports only ctypes and numpy.
"""

import ctypes
from ctypes import sizeof  # re-exported: sizeof(DDSURFACEDESC2) == 124, as in C

import numpy as np

BYTE = ctypes.c_uint8
WORD = ctypes.c_uint16
DWORD = ctypes.c_uint32
LONG = ctypes.c_int32
BOOL = ctypes.c_int32
ENUM = ctypes.c_int32           # a C enum (D3DLIGHTTYPE ...) is an int
D3DVALUE = ctypes.c_float
D3DCOLOR = ctypes.c_uint32      # 0xAARRGGBB
POINTER32 = ctypes.c_uint32     # a 32-bit pointer or handle, never dereferenced


def _union(name, ctype, *members):
    """A C union whose members all have the same type (aliases of one value)."""
    return type(name, (ctypes.Union,), {"_fields_": [(m, ctype) for m in members]})


def _python_attribute(store_key, doc):
    def get(self):
        return self.__dict__.get(store_key)

    def set_(self, value):
        self.__dict__[store_key] = value

    return property(get, set_, doc=doc)


class _CStruct(ctypes.Structure):
    """Base of the structures here: positional arguments fill the C members in order,
    as a C initializer does, with a union's first member standing for the union
    (D3DTLVERTEX(0.0, 0.0, 0.5, 1.0, 0xFFFF0000, 0, 0.0, 0.0)). Keywords may name any
    member, union aliases included."""

    def __init__(self, *args, **kwargs):
        if args:
            names = type(self)._positional_names()
            if len(args) > len(names):
                raise TypeError("%s takes at most %d positional arguments"
                                % (type(self).__name__, len(names)))
            for name, value in zip(names, args):
                setattr(self, name, value)
        super().__init__(**kwargs)

    @classmethod
    def _positional_names(cls):
        names = cls.__dict__.get("_positional_cache")
        if names is None:
            anonymous = set(getattr(cls, "_anonymous_", ()))
            names = tuple(ctype._fields_[0][0] if name in anonymous else name
                          for name, ctype, *_ in cls._fields_)
            cls._positional_cache = names
        return names


# ---------------------------------------------------------------- Windows basics

class RECT(_CStruct):
    _fields_ = [("left", LONG), ("top", LONG), ("right", LONG), ("bottom", LONG)]


class POINT(_CStruct):
    _fields_ = [("x", LONG), ("y", LONG)]


# ---------------------------------------------------------------- ddraw.h

class DDCOLORKEY(_CStruct):
    _fields_ = [("dwColorSpaceLowValue", DWORD), ("dwColorSpaceHighValue", DWORD)]


class DDSCAPS(_CStruct):
    _fields_ = [("dwCaps", DWORD)]


class DDSCAPS2(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1",)
    _fields_ = [
        ("dwCaps", DWORD),
        ("dwCaps2", DWORD),
        ("dwCaps3", DWORD),
        ("DUMMYUNIONNAME1", _union("_DDSCAPS2_U1", DWORD, "dwCaps4", "dwVolumeDepth")),
    ]


class _DDPF_MultiSampleCaps(_CStruct):
    _fields_ = [("wFlipMSTypes", WORD), ("wBltMSTypes", WORD)]


class _DDPF_U3(ctypes.Union):
    _fields_ = [
        ("dwGBitMask", DWORD),
        ("dwUBitMask", DWORD),
        ("dwZBitMask", DWORD),
        ("dwBumpDvBitMask", DWORD),
        ("MultiSampleCaps", _DDPF_MultiSampleCaps),
    ]


class DDPIXELFORMAT(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2", "DUMMYUNIONNAME3",
                   "DUMMYUNIONNAME4", "DUMMYUNIONNAME5")
    _fields_ = [
        ("dwSize", DWORD),
        ("dwFlags", DWORD),
        ("dwFourCC", DWORD),
        ("DUMMYUNIONNAME1", _union("_DDPF_U1", DWORD, "dwRGBBitCount", "dwYUVBitCount",
                                   "dwZBufferBitDepth", "dwAlphaBitDepth",
                                   "dwLuminanceBitCount", "dwBumpBitCount",
                                   "dwPrivateFormatBitCount")),
        ("DUMMYUNIONNAME2", _union("_DDPF_U2", DWORD, "dwRBitMask", "dwYBitMask",
                                   "dwStencilBitDepth", "dwLuminanceBitMask",
                                   "dwBumpDuBitMask", "dwOperations")),
        ("DUMMYUNIONNAME3", _DDPF_U3),
        ("DUMMYUNIONNAME4", _union("_DDPF_U4", DWORD, "dwBBitMask", "dwVBitMask",
                                   "dwStencilBitMask", "dwBumpLuminanceBitMask")),
        ("DUMMYUNIONNAME5", _union("_DDPF_U5", DWORD, "dwRGBAlphaBitMask",
                                   "dwYUVAlphaBitMask", "dwLuminanceAlphaBitMask",
                                   "dwRGBZBitMask", "dwYUVZBitMask")),
    ]


class DDSURFACEDESC(_CStruct):
    """The DirectDraw 1-3 surface description (108 bytes).

    lpSurface is a Python attribute (see the module docstring); the C member at offset
    0x24 is _lpSurface.
    """

    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2")
    _fields_ = [
        ("dwSize", DWORD),
        ("dwFlags", DWORD),
        ("dwHeight", DWORD),
        ("dwWidth", DWORD),
        ("DUMMYUNIONNAME1", type("_DDSD_U1", (ctypes.Union,),
                                 {"_fields_": [("lPitch", LONG), ("dwLinearSize", DWORD)]})),
        ("dwBackBufferCount", DWORD),
        ("DUMMYUNIONNAME2", _union("_DDSD_U2", DWORD, "dwMipMapCount", "dwZBufferBitDepth",
                                   "dwRefreshRate")),
        ("dwAlphaBitDepth", DWORD),
        ("dwReserved", DWORD),
        ("_lpSurface", POINTER32),
        ("ddckCKDestOverlay", DDCOLORKEY),
        ("ddckCKDestBlt", DDCOLORKEY),
        ("ddckCKSrcOverlay", DDCOLORKEY),
        ("ddckCKSrcBlt", DDCOLORKEY),
        ("ddpfPixelFormat", DDPIXELFORMAT),
        ("ddsCaps", DDSCAPS),
    ]

    lpSurface = _python_attribute("_surface_memory", "The surface memory (a Python object).")


class _DDSD2_U3(ctypes.Union):
    _fields_ = [("ddckCKDestOverlay", DDCOLORKEY), ("dwEmptyFaceColor", DWORD)]


class _DDSD2_U4(ctypes.Union):
    _fields_ = [("ddpfPixelFormat", DDPIXELFORMAT), ("dwFVF", DWORD)]


class DDSURFACEDESC2(_CStruct):
    """The DirectDraw 4/7 surface description (124 bytes).

    lpSurface is a Python attribute (see the module docstring); the C member at offset
    0x24 is _lpSurface.
    """

    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME5", "DUMMYUNIONNAME2",
                   "DUMMYUNIONNAME3", "DUMMYUNIONNAME4")
    _fields_ = [
        ("dwSize", DWORD),
        ("dwFlags", DWORD),
        ("dwHeight", DWORD),
        ("dwWidth", DWORD),
        ("DUMMYUNIONNAME1", type("_DDSD2_U1", (ctypes.Union,),
                                 {"_fields_": [("lPitch", LONG), ("dwLinearSize", DWORD)]})),
        ("DUMMYUNIONNAME5", _union("_DDSD2_U5", DWORD, "dwBackBufferCount", "dwDepth")),
        ("DUMMYUNIONNAME2", _union("_DDSD2_U2", DWORD, "dwMipMapCount", "dwRefreshRate",
                                   "dwSrcVBHandle")),
        ("dwAlphaBitDepth", DWORD),
        ("dwReserved", DWORD),
        ("_lpSurface", POINTER32),
        ("DUMMYUNIONNAME3", _DDSD2_U3),
        ("ddckCKDestBlt", DDCOLORKEY),
        ("ddckCKSrcOverlay", DDCOLORKEY),
        ("ddckCKSrcBlt", DDCOLORKEY),
        ("DUMMYUNIONNAME4", _DDSD2_U4),
        ("ddsCaps", DDSCAPS2),
        ("dwTextureStage", DWORD),
    ]

    lpSurface = _python_attribute("_surface_memory", "The surface memory (a Python object).")


class DDBLTFX(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2", "DUMMYUNIONNAME3",
                   "DUMMYUNIONNAME4", "DUMMYUNIONNAME5")
    _fields_ = [
        ("dwSize", DWORD),
        ("dwDDFX", DWORD),
        ("dwROP", DWORD),
        ("dwDDROP", DWORD),
        ("dwRotationAngle", DWORD),
        ("dwZBufferOpCode", DWORD),
        ("dwZBufferLow", DWORD),
        ("dwZBufferHigh", DWORD),
        ("dwZBufferBaseDest", DWORD),
        ("dwZDestConstBitDepth", DWORD),
        ("DUMMYUNIONNAME1", _union("_DDBLTFX_U1", DWORD, "dwZDestConst", "lpDDSZBufferDest")),
        ("dwZSrcConstBitDepth", DWORD),
        ("DUMMYUNIONNAME2", _union("_DDBLTFX_U2", DWORD, "dwZSrcConst", "lpDDSZBufferSrc")),
        ("dwAlphaEdgeBlendBitDepth", DWORD),
        ("dwAlphaEdgeBlend", DWORD),
        ("dwReserved", DWORD),
        ("dwAlphaDestConstBitDepth", DWORD),
        ("DUMMYUNIONNAME3", _union("_DDBLTFX_U3", DWORD, "dwAlphaDestConst", "lpDDSAlphaDest")),
        ("dwAlphaSrcConstBitDepth", DWORD),
        ("DUMMYUNIONNAME4", _union("_DDBLTFX_U4", DWORD, "dwAlphaSrcConst", "lpDDSAlphaSrc")),
        ("DUMMYUNIONNAME5", _union("_DDBLTFX_U5", DWORD, "dwFillColor", "dwFillDepth",
                                   "dwFillPixel", "lpDDSPattern")),
        ("ddckDestColorkey", DDCOLORKEY),
        ("ddckSrcColorkey", DDCOLORKEY),
    ]


DD_ROP_SPACE = 256 // 32


class DDCAPS_DX6(_CStruct):
    """DDCAPS as a program built with DIRECTDRAW_VERSION 0x0600 sees it (380 bytes)."""

    _fields_ = [
        ("dwSize", DWORD),
        ("dwCaps", DWORD),
        ("dwCaps2", DWORD),
        ("dwCKeyCaps", DWORD),
        ("dwFXCaps", DWORD),
        ("dwFXAlphaCaps", DWORD),
        ("dwPalCaps", DWORD),
        ("dwSVCaps", DWORD),
        ("dwAlphaBltConstBitDepths", DWORD),
        ("dwAlphaBltPixelBitDepths", DWORD),
        ("dwAlphaBltSurfaceBitDepths", DWORD),
        ("dwAlphaOverlayConstBitDepths", DWORD),
        ("dwAlphaOverlayPixelBitDepths", DWORD),
        ("dwAlphaOverlaySurfaceBitDepths", DWORD),
        ("dwZBufferBitDepths", DWORD),
        ("dwVidMemTotal", DWORD),
        ("dwVidMemFree", DWORD),
        ("dwMaxVisibleOverlays", DWORD),
        ("dwCurrVisibleOverlays", DWORD),
        ("dwNumFourCCCodes", DWORD),
        ("dwAlignBoundarySrc", DWORD),
        ("dwAlignSizeSrc", DWORD),
        ("dwAlignBoundaryDest", DWORD),
        ("dwAlignSizeDest", DWORD),
        ("dwAlignStrideAlign", DWORD),
        ("dwRops", DWORD * DD_ROP_SPACE),
        ("ddsOldCaps", DDSCAPS),
        ("dwMinOverlayStretch", DWORD),
        ("dwMaxOverlayStretch", DWORD),
        ("dwMinLiveVideoStretch", DWORD),
        ("dwMaxLiveVideoStretch", DWORD),
        ("dwMinHwCodecStretch", DWORD),
        ("dwMaxHwCodecStretch", DWORD),
        ("dwReserved1", DWORD),
        ("dwReserved2", DWORD),
        ("dwReserved3", DWORD),
        ("dwSVBCaps", DWORD),
        ("dwSVBCKeyCaps", DWORD),
        ("dwSVBFXCaps", DWORD),
        ("dwSVBRops", DWORD * DD_ROP_SPACE),
        ("dwVSBCaps", DWORD),
        ("dwVSBCKeyCaps", DWORD),
        ("dwVSBFXCaps", DWORD),
        ("dwVSBRops", DWORD * DD_ROP_SPACE),
        ("dwSSBCaps", DWORD),
        ("dwSSBCKeyCaps", DWORD),
        ("dwSSBFXCaps", DWORD),
        ("dwSSBRops", DWORD * DD_ROP_SPACE),
        ("dwMaxVideoPorts", DWORD),
        ("dwCurrVideoPorts", DWORD),
        ("dwSVBCaps2", DWORD),
        ("dwNLVBCaps", DWORD),
        ("dwNLVBCaps2", DWORD),
        ("dwNLVBCKeyCaps", DWORD),
        ("dwNLVBFXCaps", DWORD),
        ("dwNLVBRops", DWORD * DD_ROP_SPACE),
        ("ddsCaps", DDSCAPS2),
    ]


DDCAPS = DDCAPS_DX6


# ---------------------------------------------------------------- d3dtypes.h

class D3DCOLORVALUE(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2", "DUMMYUNIONNAME3", "DUMMYUNIONNAME4")
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DCV_R", D3DVALUE, "r", "dvR")),
        ("DUMMYUNIONNAME2", _union("_D3DCV_G", D3DVALUE, "g", "dvG")),
        ("DUMMYUNIONNAME3", _union("_D3DCV_B", D3DVALUE, "b", "dvB")),
        ("DUMMYUNIONNAME4", _union("_D3DCV_A", D3DVALUE, "a", "dvA")),
    ]


class D3DVECTOR(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2", "DUMMYUNIONNAME3")
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DV_X", D3DVALUE, "x", "dvX")),
        ("DUMMYUNIONNAME2", _union("_D3DV_Y", D3DVALUE, "y", "dvY")),
        ("DUMMYUNIONNAME3", _union("_D3DV_Z", D3DVALUE, "z", "dvZ")),
    ]


class D3DRECT(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME1", "DUMMYUNIONNAME2", "DUMMYUNIONNAME3", "DUMMYUNIONNAME4")
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DR_X1", LONG, "x1", "lX1")),
        ("DUMMYUNIONNAME2", _union("_D3DR_Y1", LONG, "y1", "lY1")),
        ("DUMMYUNIONNAME3", _union("_D3DR_X2", LONG, "x2", "lX2")),
        ("DUMMYUNIONNAME4", _union("_D3DR_Y2", LONG, "y2", "lY2")),
    ]


class D3DTLVERTEX(_CStruct):
    _anonymous_ = tuple("DUMMYUNIONNAME%d" % i for i in range(1, 9))
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DTLV_SX", D3DVALUE, "sx", "dvSX")),
        ("DUMMYUNIONNAME2", _union("_D3DTLV_SY", D3DVALUE, "sy", "dvSY")),
        ("DUMMYUNIONNAME3", _union("_D3DTLV_SZ", D3DVALUE, "sz", "dvSZ")),
        ("DUMMYUNIONNAME4", _union("_D3DTLV_RHW", D3DVALUE, "rhw", "dvRHW")),
        ("DUMMYUNIONNAME5", _union("_D3DTLV_COLOR", D3DCOLOR, "color", "dcColor")),
        ("DUMMYUNIONNAME6", _union("_D3DTLV_SPEC", D3DCOLOR, "specular", "dcSpecular")),
        ("DUMMYUNIONNAME7", _union("_D3DTLV_TU", D3DVALUE, "tu", "dvTU")),
        ("DUMMYUNIONNAME8", _union("_D3DTLV_TV", D3DVALUE, "tv", "dvTV")),
    ]


class D3DLVERTEX(_CStruct):
    _anonymous_ = tuple("DUMMYUNIONNAME%d" % i for i in range(1, 8))
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DLV_X", D3DVALUE, "x", "dvX")),
        ("DUMMYUNIONNAME2", _union("_D3DLV_Y", D3DVALUE, "y", "dvY")),
        ("DUMMYUNIONNAME3", _union("_D3DLV_Z", D3DVALUE, "z", "dvZ")),
        ("dwReserved", DWORD),
        ("DUMMYUNIONNAME4", _union("_D3DLV_COLOR", D3DCOLOR, "color", "dcColor")),
        ("DUMMYUNIONNAME5", _union("_D3DLV_SPEC", D3DCOLOR, "specular", "dcSpecular")),
        ("DUMMYUNIONNAME6", _union("_D3DLV_TU", D3DVALUE, "tu", "dvTU")),
        ("DUMMYUNIONNAME7", _union("_D3DLV_TV", D3DVALUE, "tv", "dvTV")),
    ]


class D3DVERTEX(_CStruct):
    _anonymous_ = tuple("DUMMYUNIONNAME%d" % i for i in range(1, 9))
    _fields_ = [
        ("DUMMYUNIONNAME1", _union("_D3DVX_X", D3DVALUE, "x", "dvX")),
        ("DUMMYUNIONNAME2", _union("_D3DVX_Y", D3DVALUE, "y", "dvY")),
        ("DUMMYUNIONNAME3", _union("_D3DVX_Z", D3DVALUE, "z", "dvZ")),
        ("DUMMYUNIONNAME4", _union("_D3DVX_NX", D3DVALUE, "nx", "dvNX")),
        ("DUMMYUNIONNAME5", _union("_D3DVX_NY", D3DVALUE, "ny", "dvNY")),
        ("DUMMYUNIONNAME6", _union("_D3DVX_NZ", D3DVALUE, "nz", "dvNZ")),
        ("DUMMYUNIONNAME7", _union("_D3DVX_TU", D3DVALUE, "tu", "dvTU")),
        ("DUMMYUNIONNAME8", _union("_D3DVX_TV", D3DVALUE, "tv", "dvTV")),
    ]


class D3DMATRIX(_CStruct):
    """Row-major 4x4: _11.._14 is the first row (a row vector v transforms as v * M)."""

    _fields_ = [("_%d%d" % (r, c), D3DVALUE) for r in range(1, 5) for c in range(1, 5)]


class D3DVIEWPORT(_CStruct):
    _fields_ = [
        ("dwSize", DWORD),
        ("dwX", DWORD),
        ("dwY", DWORD),
        ("dwWidth", DWORD),
        ("dwHeight", DWORD),
        ("dvScaleX", D3DVALUE),
        ("dvScaleY", D3DVALUE),
        ("dvMaxX", D3DVALUE),
        ("dvMaxY", D3DVALUE),
        ("dvMinZ", D3DVALUE),
        ("dvMaxZ", D3DVALUE),
    ]


class D3DVIEWPORT2(_CStruct):
    _fields_ = [
        ("dwSize", DWORD),
        ("dwX", DWORD),
        ("dwY", DWORD),
        ("dwWidth", DWORD),
        ("dwHeight", DWORD),
        ("dvClipX", D3DVALUE),
        ("dvClipY", D3DVALUE),
        ("dvClipWidth", D3DVALUE),
        ("dvClipHeight", D3DVALUE),
        ("dvMinZ", D3DVALUE),
        ("dvMaxZ", D3DVALUE),
    ]


class D3DMATERIAL(_CStruct):
    _anonymous_ = ("DUMMYUNIONNAME", "DUMMYUNIONNAME1", "DUMMYUNIONNAME2",
                   "DUMMYUNIONNAME3", "DUMMYUNIONNAME4")
    _fields_ = [
        ("dwSize", DWORD),
        ("DUMMYUNIONNAME", _union("_D3DMAT_DIFF", D3DCOLORVALUE, "diffuse", "dcvDiffuse")),
        ("DUMMYUNIONNAME1", _union("_D3DMAT_AMB", D3DCOLORVALUE, "ambient", "dcvAmbient")),
        ("DUMMYUNIONNAME2", _union("_D3DMAT_SPEC", D3DCOLORVALUE, "specular", "dcvSpecular")),
        ("DUMMYUNIONNAME3", _union("_D3DMAT_EMIS", D3DCOLORVALUE, "emissive", "dcvEmissive")),
        ("DUMMYUNIONNAME4", _union("_D3DMAT_POW", D3DVALUE, "power", "dvPower")),
        ("hTexture", DWORD),
        ("dwRampSize", DWORD),
    ]


_D3DLIGHT_FIELDS = [
    ("dwSize", DWORD),
    ("dltType", ENUM),
    ("dcvColor", D3DCOLORVALUE),
    ("dvPosition", D3DVECTOR),
    ("dvDirection", D3DVECTOR),
    ("dvRange", D3DVALUE),
    ("dvFalloff", D3DVALUE),
    ("dvAttenuation0", D3DVALUE),
    ("dvAttenuation1", D3DVALUE),
    ("dvAttenuation2", D3DVALUE),
    ("dvTheta", D3DVALUE),
    ("dvPhi", D3DVALUE),
]


class D3DLIGHT(_CStruct):
    _fields_ = list(_D3DLIGHT_FIELDS)


class D3DLIGHT2(_CStruct):
    _fields_ = list(_D3DLIGHT_FIELDS) + [("dwFlags", DWORD)]


class D3DCLIPSTATUS(_CStruct):
    _fields_ = [
        ("dwFlags", DWORD),
        ("dwStatus", DWORD),
        ("minx", ctypes.c_float),
        ("maxx", ctypes.c_float),
        ("miny", ctypes.c_float),
        ("maxy", ctypes.c_float),
        ("minz", ctypes.c_float),
        ("maxz", ctypes.c_float),
    ]


class D3DDP_PTRSTRIDE(_CStruct):
    """One stream of DrawPrimitiveStrided: lpvData (vertex data) and dwStride.

    In C lpvData is a pointer. Here the 4-byte C member is _lpvData (unused, kept for the
    8-byte layout) and lpvData is a plain Python attribute holding the data object (a
    numpy array, bytes, a ctypes array ...); D3DDP_PTRSTRIDE(lpvData=arr, dwStride=32)
    works.
    """

    _fields_ = [("_lpvData", POINTER32), ("dwStride", DWORD)]

    lpvData = _python_attribute("_vertex_data", "The stream's vertex data (a Python object).")


D3DDP_MAXTEXCOORD = 8


def _stride_member(offset, name):
    def get(self):
        views = self.__dict__.setdefault("_stream_views", {})
        view = views.get(name)
        if view is None:
            view = views[name] = D3DDP_PTRSTRIDE.from_buffer(self, offset)
        return view

    def set_(self, value):
        view = get(self)
        view.dwStride = value.dwStride
        view.lpvData = value.lpvData

    return property(get, set_)


class D3DDRAWPRIMITIVESTRIDEDDATA(_CStruct):
    """The streams of DrawPrimitiveStrided: position, normal, diffuse, specular, textureCoords[8].

    Each member is a D3DDP_PTRSTRIDE whose lpvData is a plain Python attribute (see
    D3DDP_PTRSTRIDE). The C layout is kept (96 bytes: _position, _normal, _diffuse,
    _specular, _textureCoords); the names without the underscore are properties that
    always return the same D3DDP_PTRSTRIDE view of that member, so
    sd.position.lpvData = arr and sd.textureCoords[0].dwStride = 8 persist as in C.
    """

    _fields_ = [
        ("_position", D3DDP_PTRSTRIDE),
        ("_normal", D3DDP_PTRSTRIDE),
        ("_diffuse", D3DDP_PTRSTRIDE),
        ("_specular", D3DDP_PTRSTRIDE),
        ("_textureCoords", D3DDP_PTRSTRIDE * D3DDP_MAXTEXCOORD),
    ]

    @property
    def textureCoords(self):
        views = self.__dict__.get("_texcoord_views")
        if views is None:
            base = type(self)._textureCoords.offset
            step = sizeof(D3DDP_PTRSTRIDE)
            views = tuple(D3DDP_PTRSTRIDE.from_buffer(self, base + i * step)
                          for i in range(D3DDP_MAXTEXCOORD))
            self.__dict__["_texcoord_views"] = views
        return views


for _name in ("position", "normal", "diffuse", "specular"):
    setattr(D3DDRAWPRIMITIVESTRIDEDDATA, _name,
            _stride_member(getattr(D3DDRAWPRIMITIVESTRIDEDDATA, "_" + _name).offset, _name))
del _name


# ---------------------------------------------------------------- d3dcaps.h

class D3DTRANSFORMCAPS(_CStruct):
    _fields_ = [("dwSize", DWORD), ("dwCaps", DWORD)]


class D3DLIGHTINGCAPS(_CStruct):
    _fields_ = [("dwSize", DWORD), ("dwCaps", DWORD), ("dwLightingModel", DWORD),
                ("dwNumLights", DWORD)]


class D3DPRIMCAPS(_CStruct):
    _fields_ = [
        ("dwSize", DWORD),
        ("dwMiscCaps", DWORD),
        ("dwRasterCaps", DWORD),
        ("dwZCmpCaps", DWORD),
        ("dwSrcBlendCaps", DWORD),
        ("dwDestBlendCaps", DWORD),
        ("dwAlphaCmpCaps", DWORD),
        ("dwShadeCaps", DWORD),
        ("dwTextureCaps", DWORD),
        ("dwTextureFilterCaps", DWORD),
        ("dwTextureBlendCaps", DWORD),
        ("dwTextureAddressCaps", DWORD),
        ("dwStippleWidth", DWORD),
        ("dwStippleHeight", DWORD),
    ]


class D3DDEVICEDESC(_CStruct):
    """The DX6 device description (252 bytes), as EnumDevices and GetCaps fill it."""

    _fields_ = [
        ("dwSize", DWORD),
        ("dwFlags", DWORD),
        ("dcmColorModel", DWORD),
        ("dwDevCaps", DWORD),
        ("dtcTransformCaps", D3DTRANSFORMCAPS),
        ("bClipping", BOOL),
        ("dlcLightingCaps", D3DLIGHTINGCAPS),
        ("dpcLineCaps", D3DPRIMCAPS),
        ("dpcTriCaps", D3DPRIMCAPS),
        ("dwDeviceRenderBitDepth", DWORD),
        ("dwDeviceZBufferBitDepth", DWORD),
        ("dwMaxBufferSize", DWORD),
        ("dwMaxVertexCount", DWORD),
        ("dwMinTextureWidth", DWORD),
        ("dwMinTextureHeight", DWORD),
        ("dwMaxTextureWidth", DWORD),
        ("dwMaxTextureHeight", DWORD),
        ("dwMinStippleWidth", DWORD),
        ("dwMaxStippleWidth", DWORD),
        ("dwMinStippleHeight", DWORD),
        ("dwMaxStippleHeight", DWORD),
        ("dwMaxTextureRepeat", DWORD),
        ("dwMaxTextureAspectRatio", DWORD),
        ("dwMaxAnisotropy", DWORD),
        ("dvGuardBandLeft", D3DVALUE),
        ("dvGuardBandTop", D3DVALUE),
        ("dvGuardBandRight", D3DVALUE),
        ("dvGuardBandBottom", D3DVALUE),
        ("dvExtentsAdjust", D3DVALUE),
        ("dwStencilCaps", DWORD),
        ("dwFVFCaps", DWORD),
        ("dwTextureOpCaps", DWORD),
        ("wMaxTextureBlendStages", WORD),
        ("wMaxSimultaneousTextures", WORD),
    ]


D3DDEVICEDESCSIZE = 252


# ---------------------------------------------------------------- numpy vertex layouts

def _vertex_dtype(fields):
    return np.dtype({
        "names": [f[0] for f in fields],
        "titles": [f[1] for f in fields],
        "formats": [f[2] for f in fields],
        "offsets": [4 * i for i in range(len(fields))],
        "itemsize": 32,
    })


# (name, alias or None, format): the alias is a numpy field title (arr['dvSX'] works too).
D3DTLVERTEX_DTYPE = _vertex_dtype([
    ("sx", "dvSX", np.float32), ("sy", "dvSY", np.float32), ("sz", "dvSZ", np.float32),
    ("rhw", "dvRHW", np.float32), ("color", "dcColor", np.uint32),
    ("specular", "dcSpecular", np.uint32), ("tu", "dvTU", np.float32), ("tv", "dvTV", np.float32),
])
D3DLVERTEX_DTYPE = _vertex_dtype([
    ("x", "dvX", np.float32), ("y", "dvY", np.float32), ("z", "dvZ", np.float32),
    ("dwReserved", None, np.uint32), ("color", "dcColor", np.uint32),
    ("specular", "dcSpecular", np.uint32), ("tu", "dvTU", np.float32), ("tv", "dvTV", np.float32),
])
D3DVERTEX_DTYPE = _vertex_dtype([
    ("x", "dvX", np.float32), ("y", "dvY", np.float32), ("z", "dvZ", np.float32),
    ("nx", "dvNX", np.float32), ("ny", "dvNY", np.float32), ("nz", "dvNZ", np.float32),
    ("tu", "dvTU", np.float32), ("tv", "dvTV", np.float32),
])


# ---------------------------------------------------------------- d3dtypes.h / ddraw.h macros

def D3DVAL(val):
    """(float)(val): the value rounded to single precision."""
    return ctypes.c_float(val).value


def D3DVALP(val, prec):
    return ctypes.c_float(val).value


def D3DDivide(a, b):
    return ctypes.c_float(float(a) / float(b)).value


def D3DMultiply(a, b):
    return a * b


def _long(x):
    # C's (LONG) cast of a float: truncation toward zero.
    return int(x)


def D3DRGB(r, g, b):
    """0xFF000000 | r*255 << 16 | g*255 << 8 | b*255, each product truncated as (LONG)."""
    return (0xFF000000 | _long(r * 255) << 16 | _long(g * 255) << 8 | _long(b * 255)) & 0xFFFFFFFF


def D3DRGBA(r, g, b, a):
    """a*255 << 24 | r*255 << 16 | g*255 << 8 | b*255, each product truncated as (LONG)."""
    return (_long(a * 255) << 24 | _long(r * 255) << 16 | _long(g * 255) << 8
            | _long(b * 255)) & 0xFFFFFFFF


def RGBA_MAKE(r, g, b, a):
    return (a << 24 | r << 16 | g << 8 | b) & 0xFFFFFFFF


def RGB_MAKE(r, g, b):
    return (r << 16 | g << 8 | b) & 0xFFFFFFFF


def RGBA_GETALPHA(rgb):
    return (rgb & 0xFFFFFFFF) >> 24


def RGBA_GETRED(rgb):
    return (rgb >> 16) & 0xFF


def RGBA_GETGREEN(rgb):
    return (rgb >> 8) & 0xFF


def RGBA_GETBLUE(rgb):
    return rgb & 0xFF


RGB_GETRED = RGBA_GETRED
RGB_GETGREEN = RGBA_GETGREEN
RGB_GETBLUE = RGBA_GETBLUE


def RGBA_SETALPHA(rgba, x):
    return (x << 24 | (rgba & 0x00FFFFFF)) & 0xFFFFFFFF


def RGBA_TORGB(rgba):
    return rgba & 0x00FFFFFF


def RGB_TORGBA(rgb):
    return (rgb | 0xFF000000) & 0xFFFFFFFF


def CI_GETALPHA(ci):
    return (ci & 0xFFFFFFFF) >> 24


def CI_GETINDEX(ci):
    return (ci >> 8) & 0xFFFF


def CI_GETFRACTION(ci):
    return ci & 0xFF


def CI_ROUNDINDEX(ci):
    return CI_GETINDEX(ci + 0x80)


def CI_MASKALPHA(ci):
    return ci & 0xFFFFFF


def CI_MAKE(a, i, f):
    return (a << 24 | i << 8 | f) & 0xFFFFFFFF


def MAKEFOURCC(ch0, ch1, ch2, ch3):
    """ddraw.h: the four bytes little-endian in a DWORD; characters or ints."""
    def byte(c):
        return (ord(c) if isinstance(c, str) else int(c)) & 0xFF
    return byte(ch0) | byte(ch1) << 8 | byte(ch2) << 16 | byte(ch3) << 24


# ---------------------------------------------------------------- layout checks

_SIZES = {
    RECT: 16, POINT: 8,
    DDCOLORKEY: 8, DDSCAPS: 4, DDSCAPS2: 16, DDPIXELFORMAT: 32,
    DDSURFACEDESC: 108, DDSURFACEDESC2: 124, DDBLTFX: 100, DDCAPS_DX6: 380,
    D3DCOLORVALUE: 16, D3DVECTOR: 12, D3DRECT: 16, D3DMATRIX: 64,
    D3DTLVERTEX: 32, D3DLVERTEX: 32, D3DVERTEX: 32,
    D3DVIEWPORT: 44, D3DVIEWPORT2: 44, D3DMATERIAL: 80, D3DLIGHT: 76, D3DLIGHT2: 80,
    D3DCLIPSTATUS: 32, D3DDP_PTRSTRIDE: 8, D3DDRAWPRIMITIVESTRIDEDDATA: 96,
    D3DTRANSFORMCAPS: 8, D3DLIGHTINGCAPS: 16, D3DPRIMCAPS: 56, D3DDEVICEDESC: 252,
}
for _struct, _size in _SIZES.items():
    assert sizeof(_struct) == _size, (_struct.__name__, sizeof(_struct), _size)
del _struct, _size

# Offsets the headers state in their comments (ddraw.h) and a few others worth pinning.
assert DDPIXELFORMAT.DUMMYUNIONNAME1.offset == 0x0C
assert DDPIXELFORMAT.DUMMYUNIONNAME5.offset == 0x1C
assert DDSURFACEDESC._lpSurface.offset == 0x24
assert DDSURFACEDESC.ddpfPixelFormat.offset == 0x48
assert DDSURFACEDESC.ddsCaps.offset == 0x68
assert DDSURFACEDESC2._lpSurface.offset == 0x24
assert DDSURFACEDESC2.DUMMYUNIONNAME4.offset == 0x48
assert DDSURFACEDESC2.ddsCaps.offset == 0x68
assert DDSURFACEDESC2.dwTextureStage.offset == 0x78
assert DDBLTFX.DUMMYUNIONNAME5.offset == 80
assert D3DDEVICEDESC.dwStencilCaps.offset == 236
assert D3DDEVICEDESC.wMaxSimultaneousTextures.offset == 250
for _dtype, _struct in ((D3DTLVERTEX_DTYPE, D3DTLVERTEX), (D3DLVERTEX_DTYPE, D3DLVERTEX),
                        (D3DVERTEX_DTYPE, D3DVERTEX)):
    assert _dtype.itemsize == sizeof(_struct) == 32
del _dtype, _struct
