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
from .viewport import Light, Material3, Viewport3


class Direct3D3(Unknown):
    def __init__(self, ddraw):
        super().__init__()
        self.ddraw = ddraw
        self._materials = {}    # handle -> Material3
        self._next_handle = 1

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3D3: lambda: self}

    def register_material(self, material):
        handle = self._next_handle
        self._next_handle += 1
        self._materials[handle] = material
        return handle

    def material_by_handle(self, handle):
        m = self._materials.get(handle)
        return m.material if m is not None else None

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
        from .surface import Surface
        if not isinstance(surface, Surface):
            return E.DDERR_INVALIDPARAMS, None
        if not surface.caps & K.DDSCAPS_3DDEVICE or surface.rgb is None:
            return E.DDERR_INVALIDCAPS, None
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
