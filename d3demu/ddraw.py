"""DirectDrawCreate, IDirectDraw and IDirectDraw4: the display and surface creation.

There is no screen: the display is a mode (640x480 in X8R8G8B8 until SetDisplayMode),
and the primary surface is memory whose presented pictures present.py captures.
"""
import ctypes

from . import constants as K
from . import guids as G
from . import hresults as E
from . import pixelformats as PF
from .com import Unknown
from .direct3d import Direct3D3
from .structs import DDSURFACEDESC2
from .surface import Surface

# Larger surfaces get DDERR_OUTOFMEMORY instead of a MemoryError.
MAX_SURFACE_PIXELS = 1 << 26


class DirectDrawObject:
    """What every interface of one DirectDraw object shares."""

    def __init__(self):
        self.coop_flags = 0
        self.mode = (640, 480, PF.DISPLAY_FORMAT)
        self.primary = None
        self.direct3d = None


class DirectDraw(Unknown):
    """IDirectDraw: the interface DirectDrawCreate returns; programs ask it for IDirectDraw4."""

    def __init__(self, obj=None):
        super().__init__()
        self.obj = obj or DirectDrawObject()

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirectDraw: lambda: self,
                G.IID_IDirectDraw2: lambda: DirectDraw4(self.obj),
                G.IID_IDirectDraw4: lambda: DirectDraw4(self.obj),
                G.IID_IDirect3D3: self._direct3d, G.IID_IDirect3D2: self._direct3d}

    def _direct3d(self):
        if self.obj.direct3d is None:
            self.obj.direct3d = Direct3D3(self)
        return self.obj.direct3d

    def SetCooperativeLevel(self, hwnd, flags):
        exclusive = bool(flags & K.DDSCL_EXCLUSIVE)
        if exclusive != bool(flags & K.DDSCL_FULLSCREEN) or not flags & (K.DDSCL_NORMAL | K.DDSCL_EXCLUSIVE):
            return E.DDERR_INVALIDPARAMS
        self.obj.coop_flags = flags
        return E.DD_OK

    def SetDisplayMode(self, width, height, bpp, refresh=0, flags=0):
        fmt = {16: PF.RGB565, 32: PF.XRGB8888}.get(bpp)
        if fmt is None or width <= 0 or height <= 0:
            return E.DDERR_INVALIDMODE
        if not self.obj.coop_flags:
            return E.DDERR_NOCOOPERATIVELEVELSET
        self.obj.mode = (int(width), int(height), fmt)
        return E.DD_OK

    def RestoreDisplayMode(self):
        self.obj.mode = (640, 480, PF.DISPLAY_FORMAT)
        return E.DD_OK

    def WaitForVerticalBlank(self, flags, event=None):
        return E.DD_OK

    def CreateClipper(self, flags, outer=None):
        return E.DD_OK, Clipper()


class DirectDraw4(DirectDraw):
    """IDirectDraw4."""

    def interfaces(self):
        table = super().interfaces()
        table[G.IID_IDirectDraw4] = lambda: self
        return table

    def GetDisplayMode(self, ddsd):
        if ddsd is None or ddsd.dwSize != ctypes.sizeof(DDSURFACEDESC2):
            return E.DDERR_INVALIDPARAMS
        w, h, fmt = self.obj.mode
        ctypes.memset(ctypes.addressof(ddsd), 0, ctypes.sizeof(DDSURFACEDESC2))
        ddsd.dwSize = ctypes.sizeof(DDSURFACEDESC2)
        ddsd.dwFlags = K.DDSD_WIDTH | K.DDSD_HEIGHT | K.DDSD_PITCH | K.DDSD_PIXELFORMAT | K.DDSD_REFRESHRATE
        ddsd.dwWidth, ddsd.dwHeight = w, h
        ddsd.lPitch = w * fmt.bits // 8
        ddsd.dwRefreshRate = 60
        PF.fill_rgb_pixel_format(ddsd.ddpfPixelFormat, fmt)
        return E.DD_OK

    def CreateSurface(self, ddsd, outer=None):
        if ddsd is None or not isinstance(ddsd, DDSURFACEDESC2) or ddsd.dwSize != ctypes.sizeof(DDSURFACEDESC2):
            return E.DDERR_INVALIDPARAMS, None
        if outer is not None:
            return E.CLASS_E_NOAGGREGATION, None
        if not self.obj.coop_flags:
            return E.DDERR_NOCOOPERATIVELEVELSET, None
        flags = ddsd.dwFlags
        caps = ddsd.ddsCaps.dwCaps if flags & K.DDSD_CAPS else K.DDSCAPS_OFFSCREENPLAIN
        if caps & K.DDSCAPS_PRIMARYSURFACE:
            return self._create_primary(ddsd, caps)
        if not (flags & K.DDSD_WIDTH and flags & K.DDSD_HEIGHT) or ddsd.dwWidth == 0 or ddsd.dwHeight == 0:
            return E.DDERR_INVALIDPARAMS, None
        w, h = int(ddsd.dwWidth), int(ddsd.dwHeight)
        if w * h > MAX_SURFACE_PIXELS:
            return E.DDERR_OUTOFMEMORY, None
        memory = K.DDSCAPS_SYSTEMMEMORY if caps & K.DDSCAPS_SYSTEMMEMORY else K.DDSCAPS_VIDEOMEMORY | K.DDSCAPS_LOCALVIDMEM
        if caps & K.DDSCAPS_ZBUFFER:
            if flags & K.DDSD_PIXELFORMAT:
                zf = PF.match_z_format(ddsd.ddpfPixelFormat)
            elif flags & K.DDSD_ZBUFFERBITDEPTH:
                zf = PF.z_format_for_depth(ddsd.dwMipMapCount)
            else:
                return E.DDERR_INVALIDPARAMS, None
            if zf is None:
                return E.DDERR_INVALIDPIXELFORMAT, None
            return E.DD_OK, Surface(self.obj, caps | memory, w, h, z=zf)
        rf = self.obj.mode[2]
        if flags & K.DDSD_PIXELFORMAT:
            rf = PF.match_rgb_format(ddsd.ddpfPixelFormat)
            if rf is None:
                return E.DDERR_INVALIDPIXELFORMAT, None
        return E.DD_OK, Surface(self.obj, caps | memory, w, h, rgb=rf,
                                caps2=ddsd.ddsCaps.dwCaps2 if flags & K.DDSD_CAPS else 0)

    def _create_primary(self, ddsd, caps):
        flags = ddsd.dwFlags
        if flags & (K.DDSD_WIDTH | K.DDSD_HEIGHT):
            return E.DDERR_INVALIDPARAMS, None
        if self.obj.primary is not None and self.obj.primary._refs > 0:
            return E.DDERR_PRIMARYSURFACEALREADYEXISTS, None
        backs = ddsd.dwBackBufferCount if flags & K.DDSD_BACKBUFFERCOUNT else 0
        if caps & K.DDSCAPS_FLIP:
            if not caps & K.DDSCAPS_COMPLEX or backs < 1:
                return E.DDERR_INVALIDCAPS, None
            if not self.obj.coop_flags & K.DDSCL_EXCLUSIVE:
                return E.DDERR_NOEXCLUSIVEMODE, None
        elif backs:
            return E.DDERR_INVALIDCAPS, None
        w, h, rf = self.obj.mode
        memory = K.DDSCAPS_VIDEOMEMORY | K.DDSCAPS_LOCALVIDMEM | K.DDSCAPS_VISIBLE
        front_caps = caps | memory | (K.DDSCAPS_FRONTBUFFER if caps & K.DDSCAPS_FLIP else 0)
        primary = Surface(self.obj, front_caps, w, h, rgb=rf)
        prev = primary
        for n in range(backs):
            bcaps = (caps & ~(K.DDSCAPS_PRIMARYSURFACE | K.DDSCAPS_VISIBLE)) | memory & ~K.DDSCAPS_VISIBLE
            bcaps |= K.DDSCAPS_BACKBUFFER if n == 0 else 0
            back = Surface(self.obj, bcaps, w, h, rgb=rf)
            prev.attached.append(back)
            back.parent = prev
            prev = back
        self.obj.primary = primary
        return E.DD_OK, primary


class Clipper(Unknown):
    """IDirectDrawClipper: windowed programs attach one to the primary; nothing to clip here."""

    def SetHWnd(self, flags, hwnd):
        self.hwnd = hwnd
        return E.DD_OK


def DirectDrawCreate(guid=None, outer=None):
    """(hr, IDirectDraw). The GUID names a display driver; every one is this emulator."""
    if outer is not None:
        return E.CLASS_E_NOAGGREGATION, None
    return E.DD_OK, DirectDraw()
