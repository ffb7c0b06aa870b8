"""IDirect3DViewport3 (with D3DVIEWPORT2 data and Clear2), IDirect3DMaterial3, IDirect3DLight."""
import ctypes
from dataclasses import dataclass

from . import constants as K
from . import guids as G
from . import hresults as E
from .com import Unknown
from .structs import D3DLIGHT, D3DLIGHT2, D3DMATERIAL, D3DRECT, D3DVIEWPORT, D3DVIEWPORT2


@dataclass
class ViewportData:
    x: int
    y: int
    width: int
    height: int
    clip_x: float
    clip_y: float
    clip_w: float
    clip_h: float
    min_z: float
    max_z: float


class Viewport3(Unknown):
    def __init__(self, direct3d):
        super().__init__()
        self.direct3d = direct3d
        self.device = None
        self.data = None
        self.desc = None            # the last D3DVIEWPORT2 given, returned by GetViewport2
        self._lights = []
        self.background = 0

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3DViewport: lambda: self,
                G.IID_IDirect3DViewport2: lambda: self, G.IID_IDirect3DViewport3: lambda: self}

    def lights(self):
        return [lt.light for lt in self._lights if lt.light is not None]

    def SetViewport2(self, vp):
        if not isinstance(vp, D3DVIEWPORT2) or vp.dwSize != ctypes.sizeof(D3DVIEWPORT2):
            return E.DDERR_INVALIDPARAMS
        if self.device is None:
            return E.D3DERR_VIEWPORTHASNODEVICE
        self.desc = D3DVIEWPORT2.from_buffer_copy(vp)
        self.data = ViewportData(int(vp.dwX), int(vp.dwY), int(vp.dwWidth), int(vp.dwHeight),
                                 float(vp.dvClipX), float(vp.dvClipY), float(vp.dvClipWidth),
                                 float(vp.dvClipHeight), float(vp.dvMinZ), float(vp.dvMaxZ))
        return E.D3D_OK

    def GetViewport2(self, vp):
        if not isinstance(vp, D3DVIEWPORT2) or vp.dwSize != ctypes.sizeof(D3DVIEWPORT2):
            return E.DDERR_INVALIDPARAMS
        if self.desc is None:
            return E.D3DERR_VIEWPORTDATANOTSET
        ctypes.memmove(ctypes.addressof(vp), ctypes.addressof(self.desc), ctypes.sizeof(D3DVIEWPORT2))
        return E.D3D_OK

    def SetViewport(self, vp):
        """The DX5 form: dvScaleX/Y map -1..1 about the centre; stored as a clip volume."""
        if not isinstance(vp, D3DVIEWPORT) or vp.dwSize != ctypes.sizeof(D3DVIEWPORT):
            return E.DDERR_INVALIDPARAMS
        if self.device is None:
            return E.D3DERR_VIEWPORTHASNODEVICE
        w, h = int(vp.dwWidth), int(vp.dwHeight)
        sx = float(vp.dvScaleX) or 1.0
        sy = float(vp.dvScaleY) or 1.0
        cw, ch = w / sx, h / sy
        self.data = ViewportData(int(vp.dwX), int(vp.dwY), w, h, -cw / 2, ch / 2, cw, ch,
                                 float(vp.dvMinZ), float(vp.dvMaxZ))
        return E.D3D_OK

    def SetBackground(self, handle):
        self.background = handle
        return E.D3D_OK

    def AddLight(self, light):
        if not isinstance(light, Light) or light.viewport is not None:
            return E.D3DERR_LIGHTHASVIEWPORT if isinstance(light, Light) else E.DDERR_INVALIDPARAMS
        light.viewport = self
        light.AddRef()
        self._lights.append(light)
        return E.D3D_OK

    def DeleteLight(self, light):
        if light not in self._lights:
            return E.D3DERR_LIGHTNOTINTHISVIEWPORT
        self._lights.remove(light)
        light.viewport = None
        light.Release()
        return E.D3D_OK

    def Clear2(self, count, rects, flags, color, z, stencil):
        if self.device is None:
            return E.D3DERR_VIEWPORTHASNODEVICE
        if self.data is None:
            return E.D3DERR_VIEWPORTDATANOTSET
        if flags & ~(K.D3DCLEAR_TARGET | K.D3DCLEAR_ZBUFFER | K.D3DCLEAR_STENCIL):
            return E.DDERR_INVALIDPARAMS
        if not count or rects is None:
            return E.D3D_OK
        fb, zs = self.device.framebuffer()
        # Without a Z surface, clearing Z or stencil fails (DX6's code; Wine's wined3d
        # leaks its own INVALIDCALL there). A Z surface without stencil bits takes a
        # stencil clear and ignores it, as Wine does.
        if flags & (K.D3DCLEAR_ZBUFFER | K.D3DCLEAR_STENCIL) and zs is None:
            return E.D3DERR_ZBUFFER_NOTPRESENT
        if isinstance(rects, D3DRECT):
            rects = [rects]
        if count > len(rects):
            return E.DDERR_INVALIDPARAMS
        d = self.data
        clipped = []
        for n in range(int(count)):
            r = rects[n]
            # Rects are render-target coordinates, clipped to the viewport; inverted ones
            # clear nothing.
            x0, y0 = max(int(r.x1), d.x), max(int(r.y1), d.y)
            x1, y1 = min(int(r.x2), d.x + d.width), min(int(r.y2), d.y + d.height)
            if x0 < x1 and y0 < y1:
                clipped.append((x0, y0, x1, y1))
        self.device.clear(clipped, flags, int(color) & 0xFFFFFFFF, z, stencil)
        return E.D3D_OK

    def Clear(self, count, rects, flags):
        """The DX5 clear: the target to the background material's diffuse colour, Z to 1."""
        colour = 0
        material = self.direct3d.material_by_handle(self.background)
        if material is not None:
            c = material.diffuse
            colour = (int(round(min(max(c.a, 0), 1) * 255)) << 24 | int(round(min(max(c.r, 0), 1) * 255)) << 16
                      | int(round(min(max(c.g, 0), 1) * 255)) << 8 | int(round(min(max(c.b, 0), 1) * 255)))
        return self.Clear2(count, rects, flags & (K.D3DCLEAR_TARGET | K.D3DCLEAR_ZBUFFER), colour, 1.0, 0)


class Material3(Unknown):
    def __init__(self, direct3d):
        super().__init__()
        self.direct3d = direct3d
        self.material = None
        self.handle = None

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3DMaterial3: lambda: self}

    def SetMaterial(self, m):
        if not isinstance(m, D3DMATERIAL) or m.dwSize != ctypes.sizeof(D3DMATERIAL):
            return E.DDERR_INVALIDPARAMS
        self.material = D3DMATERIAL.from_buffer_copy(m)
        return E.D3D_OK

    def GetMaterial(self, m):
        if not isinstance(m, D3DMATERIAL) or m.dwSize != ctypes.sizeof(D3DMATERIAL):
            return E.DDERR_INVALIDPARAMS
        if self.material is not None:
            ctypes.memmove(ctypes.addressof(m), ctypes.addressof(self.material), ctypes.sizeof(D3DMATERIAL))
        return E.D3D_OK

    def GetHandle(self, device):
        if device is None:
            return E.DDERR_INVALIDPARAMS, None
        if self.handle is None:
            self.handle = self.direct3d.register_handle(self)
        return E.D3D_OK, self.handle


class Light(Unknown):
    def __init__(self, direct3d):
        super().__init__()
        self.direct3d = direct3d
        self.light = None
        self.viewport = None

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3DLight: lambda: self}

    def SetLight(self, lt):
        """A D3DLIGHT2 (or the DX5 D3DLIGHT, which is always active)."""
        if isinstance(lt, D3DLIGHT2) and lt.dwSize == ctypes.sizeof(D3DLIGHT2):
            if lt.dltType not in (K.D3DLIGHT_POINT, K.D3DLIGHT_SPOT, K.D3DLIGHT_DIRECTIONAL,
                                  K.D3DLIGHT_PARALLELPOINT, K.D3DLIGHT_GLSPOT):
                return E.DDERR_INVALIDPARAMS
            self.light = D3DLIGHT2.from_buffer_copy(lt)
            return E.D3D_OK
        if isinstance(lt, D3DLIGHT) and lt.dwSize == ctypes.sizeof(D3DLIGHT):
            l2 = D3DLIGHT2()
            ctypes.memmove(ctypes.addressof(l2), ctypes.addressof(lt), ctypes.sizeof(D3DLIGHT))
            l2.dwSize = ctypes.sizeof(D3DLIGHT2)
            l2.dwFlags = K.D3DLIGHT_ACTIVE
            self.light = l2
            return E.D3D_OK
        return E.DDERR_INVALIDPARAMS

    def GetLight(self, lt):
        if self.light is None or not isinstance(lt, (D3DLIGHT, D3DLIGHT2)):
            return E.DDERR_INVALIDPARAMS
        n = min(ctypes.sizeof(lt), ctypes.sizeof(D3DLIGHT2))
        size = lt.dwSize
        ctypes.memmove(ctypes.addressof(lt), ctypes.addressof(self.light), n)
        lt.dwSize = size
        return E.D3D_OK
