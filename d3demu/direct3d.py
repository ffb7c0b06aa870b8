"""IDirect3D3: device enumeration, Z buffer formats, and creating devices, viewports,
materials and lights."""
import ctypes

from . import constants as K
from . import guids as G
from . import hresults as E
from . import pixelformats as PF
from .caps import DEVICES, fill_device_desc
from .com import Unknown
from .device import Device3
from .structs import D3DDEVICEDESC, DDPIXELFORMAT
from .surface import Surface
from .texture import Texture2
from .viewport import Light, Material3, Viewport3


class Direct3D3(Unknown):
    def __init__(self, ddraw):
        super().__init__()
        self.ddraw = ddraw
        self._handles = {}      # handle -> Material3 or Texture2
        self._next_handle = 1

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3D3: lambda: self}

    def register_handle(self, obj):
        """A new handle for a material or texture (GetHandle)."""
        handle = self._next_handle
        self._next_handle += 1
        self._handles[handle] = obj
        return handle

    def material_by_handle(self, handle):
        """The D3DMATERIAL behind a handle, or None."""
        m = self._handles.get(handle)
        return m.material if isinstance(m, Material3) else None

    def is_material_handle(self, handle):
        return isinstance(self._handles.get(handle), Material3)

    def texture_by_handle(self, handle):
        t = self._handles.get(handle)
        return t if isinstance(t, Texture2) else None

    def EnumDevices(self, callback, context=None):
        """callback(guid, description, name, hal_desc, hel_desc, context) per device;
        D3DENUMRET_CANCEL stops. The HAL-like device describes itself in both; the RGB
        (software) device only in the HEL description, its HAL one all zero."""
        if callback is None:
            return E.DDERR_INVALIDPARAMS
        for guid, description, name, hardware in DEVICES:
            hal, hel = D3DDEVICEDESC(), D3DDEVICEDESC()
            hal.dwSize = hel.dwSize = ctypes.sizeof(D3DDEVICEDESC)
            if hardware:
                fill_device_desc(hal, True)
            fill_device_desc(hel, True)
            if callback(guid, description, name, hal, hel, context) == E.D3DENUMRET_CANCEL:
                break
        return E.D3D_OK

    def EnumZBufferFormats(self, guid, callback, context=None):
        if callback is None:
            return E.DDERR_INVALIDPARAMS
        if not any(guid == d[0] for d in DEVICES):
            return E.DDERR_INVALIDPARAMS
        for zf in PF.Z_FORMATS:
            ddpf = DDPIXELFORMAT()
            PF.fill_z_pixel_format(ddpf, zf)
            if callback(ddpf, context) == E.D3DENUMRET_CANCEL:
                break
        return E.D3D_OK

    def CreateDevice(self, guid, surface, outer=None):
        if outer is not None:
            return E.CLASS_E_NOAGGREGATION, None
        if not any(guid == d[0] for d in DEVICES):
            return E.DDERR_INVALIDPARAMS, None
        if not isinstance(surface, Surface):
            return E.DDERR_INVALIDPARAMS, None
        if not surface.caps & K.DDSCAPS_3DDEVICE or surface.caps & K.DDSCAPS_ZBUFFER or surface.rgb is None:
            return E.DDERR_INVALIDCAPS, None
        if guid == G.IID_IDirect3DHALDevice and not surface.caps & K.DDSCAPS_VIDEOMEMORY:
            return E.D3DERR_SURFACENOTINVIDMEM, None
        return E.D3D_OK, Device3(self, guid, surface)

    def CreateViewport(self, outer=None):
        if outer is not None:
            return E.CLASS_E_NOAGGREGATION, None
        return E.D3D_OK, Viewport3(self)

    def CreateMaterial(self, outer=None):
        if outer is not None:
            return E.CLASS_E_NOAGGREGATION, None
        return E.D3D_OK, Material3(self)

    def CreateLight(self, outer=None):
        if outer is not None:
            return E.CLASS_E_NOAGGREGATION, None
        return E.D3D_OK, Light(self)

    def EvictManagedTextures(self):
        return E.D3D_OK
