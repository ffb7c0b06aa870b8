"""IDirectDrawSurface4: render targets, Z/stencil buffers, the primary surface and its
flipping chain, textures.

A colour surface holds core's RGBA8 plane (rows top first, D3D's order); a Z surface holds
core's packed depth/stencil plane, which is also its memory. Lock hands out a flat byte
array (`ddsd.lpSurface`, rows `lPitch` bytes apart): for a Z surface a view of the plane
itself, for a colour surface the plane packed into the surface's pixel format, written
back on Unlock.
"""
import ctypes

import numpy as np

from core.framebuffer import Framebuffer

from . import constants as K
from . import guids as G
from . import hresults as E
from . import pixelformats as PF
from . import present
from .com import Unknown
from .structs import DDBLTFX, DDSCAPS2, DDSURFACEDESC2, RECT
from .texture import Texture2


def _size_ok(struct, cls):
    return struct is not None and isinstance(struct, ctypes.Structure) and struct.dwSize == ctypes.sizeof(cls)


def _rect(r, width, height):
    """(x0, y0, x1, y1) of a RECT inside the surface, the whole surface for None, or None
    when it is inverted or reaches outside."""
    if r is None:
        return 0, 0, width, height
    x0, y0, x1, y1 = int(r.left), int(r.top), int(r.right), int(r.bottom)
    if x0 < 0 or y0 < 0 or x1 > width or y1 > height or x0 > x1 or y0 > y1:
        return None
    return x0, y0, x1, y1


class Surface(Unknown):
    """One DirectDraw surface (IDirectDrawSurface4)."""

    def __init__(self, ddraw, caps, width, height, *, rgb=None, z=None, caps2=0):
        super().__init__()
        self.ddraw = ddraw
        self.caps = caps
        self.caps2 = caps2
        self.width = width
        self.height = height
        self.rgb = rgb          # pixelformats.RGBFormat of a colour surface
        self.z = z              # pixelformats.ZFormat of a Z buffer
        if z is not None:
            self.plane = np.zeros((height, width), z.core.dtype)
        else:
            self.plane = np.zeros((height, width, 4), np.uint8)
            if rgb.alpha_bits == 0:
                self.plane[..., 3] = 255
        self.attached = []      # surfaces attached to this one (Z buffer, back buffer)
        self.attached_by_add = set()
        self.parent = None      # the surface this one is attached to
        self.locked = None      # (rect, memory, readonly) while locked
        self.texture = None     # its IDirect3DTexture2 face, made on demand
        self.cleared_depth = None   # a Z surface: the depth word part its last clear wrote

    # -- what the device reads ------------------------------------------------------------
    @property
    def alpha_bits(self):
        return self.rgb.alpha_bits if self.rgb else 0

    def z_buffer(self):
        """The attached Z buffer, or None."""
        for s in self.attached:
            if s.caps & K.DDSCAPS_ZBUFFER:
                return s
        return None

    def stencil_values(self):
        """A Z surface's stencil as integers (h, w); zeros without stencil bits."""
        f = self.z.core
        if not f.stencil_bits:
            return np.zeros(self.plane.shape, np.uint32)
        return ((self.plane >> f.stencil_shift) & f.stencil_max).astype(np.uint32)

    def framebuffer(self, color=None):
        """Core's view of this colour surface (or of `color`, a plane of its size) and its
        attached Z surface: (Framebuffer, Z surface or None)."""
        color = self.plane if color is None else color
        z = self.z_buffer()
        if z is None:
            return Framebuffer.over(color, None, None, alpha_bits=self.alpha_bits), None
        return Framebuffer.over(color, z.plane, z.z.core, alpha_bits=self.alpha_bits), z

    def _present(self, picture, drawn):
        """Capture a presented picture; `drawn` is the surface the device drew it into."""
        fb, z = drawn.framebuffer() if drawn is not None and drawn.rgb is not None else (None, None)
        present.capture(picture, fb, getattr(z, "cleared_depth", None))

    # -- IUnknown -------------------------------------------------------------------------
    def interfaces(self):
        table = {iid: (lambda: self) for iid in (G.IID_IUnknown, G.IID_IDirectDrawSurface,
                                                  G.IID_IDirectDrawSurface2, G.IID_IDirectDrawSurface3,
                                                  G.IID_IDirectDrawSurface4)}
        if self.caps & K.DDSCAPS_TEXTURE:
            table[G.IID_IDirect3DTexture2] = self.texture_interface
        return table

    def texture_interface(self):
        if self.texture is None:
            self.texture = Texture2(self)
        return self.texture

    # -- description ----------------------------------------------------------------------
    def _describe(self, ddsd):
        ctypes.memset(ctypes.addressof(ddsd), 0, ctypes.sizeof(DDSURFACEDESC2))
        ddsd.dwSize = ctypes.sizeof(DDSURFACEDESC2)
        ddsd.dwFlags = K.DDSD_CAPS | K.DDSD_WIDTH | K.DDSD_HEIGHT | K.DDSD_PITCH | K.DDSD_PIXELFORMAT
        ddsd.dwWidth = self.width
        ddsd.dwHeight = self.height
        ddsd.lPitch = self.width * self.bytes_per_pixel()
        ddsd.ddsCaps.dwCaps = self.caps
        ddsd.ddsCaps.dwCaps2 = self.caps2
        if self.z is not None:
            PF.fill_z_pixel_format(ddsd.ddpfPixelFormat, self.z)
        else:
            PF.fill_rgb_pixel_format(ddsd.ddpfPixelFormat, self.rgb)
        if self.caps & K.DDSCAPS_FLIP and self.caps & K.DDSCAPS_PRIMARYSURFACE:
            ddsd.dwFlags |= K.DDSD_BACKBUFFERCOUNT
            ddsd.dwBackBufferCount = len(self.chain()) - 1

    def bytes_per_pixel(self):
        return (self.z.bit_depth if self.z is not None else self.rgb.bits) // 8

    def GetSurfaceDesc(self, ddsd):
        if not _size_ok(ddsd, DDSURFACEDESC2):
            return E.DDERR_INVALIDPARAMS
        self._describe(ddsd)
        return E.DD_OK

    def GetPixelFormat(self, ddpf):
        if ddpf is None or ddpf.dwSize != 32:
            return E.DDERR_INVALIDPARAMS
        if self.z is not None:
            PF.fill_z_pixel_format(ddpf, self.z)
        else:
            PF.fill_rgb_pixel_format(ddpf, self.rgb)
        return E.DD_OK

    def GetCaps(self, ddscaps):
        if ddscaps is None:
            return E.DDERR_INVALIDPARAMS
        ddscaps.dwCaps = self.caps
        if isinstance(ddscaps, DDSCAPS2):
            ddscaps.dwCaps2 = self.caps2
        return E.DD_OK

    def IsLost(self):
        return E.DD_OK

    def Restore(self):
        return E.DD_OK

    def SetClipper(self, clipper):
        """A windowed program's clipper for the primary; there is no window to clip to.
        The surface holds a reference to it (None detaches)."""
        if clipper is not None:
            clipper.AddRef()
        if getattr(self, "clipper", None) is not None:
            self.clipper.Release()
        self.clipper = clipper
        return E.DD_OK

    def GetClipper(self):
        clipper = getattr(self, "clipper", None)
        if clipper is None:
            return E.DDERR_NOCLIPPERATTACHED, None
        clipper.AddRef()
        return E.DD_OK, clipper

    # -- attachment -----------------------------------------------------------------------
    def AddAttachedSurface(self, other):
        if not isinstance(other, Surface) or other is self:
            return E.DDERR_CANNOTATTACHSURFACE if other is self else E.DDERR_INVALIDPARAMS
        if other in self.attached:
            return E.DDERR_SURFACEALREADYATTACHED
        # Only a Z buffer attaches this way (Wine's tests: other attachments fail), to a
        # surface that can be a render target, of the same size, and one at a time.
        if not other.caps & K.DDSCAPS_ZBUFFER or self.caps & K.DDSCAPS_ZBUFFER:
            return E.DDERR_CANNOTATTACHSURFACE
        if not self.caps & (K.DDSCAPS_3DDEVICE | K.DDSCAPS_PRIMARYSURFACE | K.DDSCAPS_BACKBUFFER):
            return E.DDERR_CANNOTATTACHSURFACE
        if other.parent is not None:
            return E.DDERR_SURFACEALREADYATTACHED
        if self.z_buffer() is not None or (other.width, other.height) != (self.width, self.height):
            return E.DDERR_CANNOTATTACHSURFACE
        self.attached.append(other)
        self.attached_by_add.add(id(other))
        other.parent = self
        other.AddRef()
        return E.DD_OK

    def DeleteAttachedSurface(self, flags, other):
        if flags != 0:
            return E.DDERR_INVALIDPARAMS
        # Only what AddAttachedSurface attached detaches (Wine: a second detach, or a
        # surface of the flipping chain, is DDERR_CANNOTDETACHSURFACE).
        if other not in self.attached or id(other) not in self.attached_by_add:
            return E.DDERR_CANNOTDETACHSURFACE
        self.attached.remove(other)
        self.attached_by_add.discard(id(other))
        other.parent = None
        other.Release()
        return E.DD_OK

    def GetAttachedSurface(self, ddscaps):
        if ddscaps is None:
            return E.DDERR_INVALIDPARAMS, None
        want = ddscaps.dwCaps
        for s in self.attached:
            if s.caps & want == want:
                s.AddRef()
                return E.DD_OK, s
        return E.DDERR_NOTFOUND, None

    def EnumAttachedSurfaces(self, context, callback):
        if callback is None:
            return E.DDERR_INVALIDPARAMS
        for s in list(self.attached):
            ddsd = DDSURFACEDESC2()
            s._describe(ddsd)
            s.AddRef()
            if callback(s, ddsd, context) == E.DDENUMRET_CANCEL:
                break
        return E.DD_OK

    # -- memory ---------------------------------------------------------------------------
    def _pack(self):
        """The surface memory as words (h, w) of its format (a colour surface's packed copy)."""
        if self.z is not None:
            return self.plane
        return PF.rgb_pack(self.plane, self.rgb)

    def Lock(self, lpDestRect, ddsd, flags=0, event=None):
        if not _size_ok(ddsd, DDSURFACEDESC2):
            return E.DDERR_INVALIDPARAMS
        if self.locked is not None:
            return E.DDERR_SURFACEBUSY
        rect = _rect(lpDestRect, self.width, self.height)
        if rect is None:
            return E.DDERR_INVALIDPARAMS
        words = self._pack()
        flat = words.view(np.uint8).reshape(-1)
        pitch = self.width * self.bytes_per_pixel()
        start = rect[1] * pitch + rect[0] * self.bytes_per_pixel()
        self.locked = (rect, words, bool(flags & K.DDLOCK_READONLY))
        self._describe(ddsd)
        # Wine's description of a lock does not set DDSD_LPSURFACE; lpSurface is there all the same.
        ddsd.lpSurface = flat[start:]
        return E.DD_OK

    def Unlock(self, lpRect=None):
        if self.locked is None:
            return E.DDERR_NOTLOCKED
        _, words, readonly = self.locked
        self.locked = None
        if self.z is None and not readonly:
            PF.rgb_unpack(words, self.rgb, self.plane)
        elif not readonly and present.recording_steps():
            present.record_step("Unlock", "the Z surface written through Lock", self.stencil_values())
        return E.DD_OK

    # -- blits and presenting -------------------------------------------------------------
    def Blt(self, lpDestRect, src, lpSrcRect, flags, fx):
        if self.locked is not None or (src is not None and src.locked is not None):
            return E.DDERR_SURFACEBUSY
        if getattr(self, "clipper", None) is not None and lpDestRect is not None:
            lpDestRect, lpSrcRect = self._clip_to_surface(lpDestRect, src, lpSrcRect)
            if lpDestRect is None:
                return E.DD_OK      # clipped away whole
        dst = _rect(lpDestRect, self.width, self.height)
        if dst is None:
            return E.DDERR_INVALIDRECT
        x0, y0, x1, y1 = dst
        if flags & (K.DDBLT_COLORFILL | K.DDBLT_DEPTHFILL):
            if fx is None or fx.dwSize != ctypes.sizeof(DDBLTFX):
                return E.DDERR_INVALIDPARAMS
            if flags & K.DDBLT_DEPTHFILL:
                if self.z is None:
                    return E.DDERR_INVALIDPARAMS
                # dwFillDepth is the word's depth bits (the Z mask's part), stencil kept at 0.
                self.plane[y0:y1, x0:x1] = fx.dwFillDepth & self.z.z_mask
                if present.recording_steps():
                    present.record_step("Blt", "DDBLT_DEPTHFILL", self.stencil_values())
            else:
                if self.z is not None:
                    return E.DDERR_INVALIDPARAMS
                words = np.full((y1 - y0, x1 - x0), fx.dwFillColor, np.uint32).astype(self.rgb.dtype)
                PF.rgb_unpack(words, self.rgb, self.plane[y0:y1, x0:x1])
        elif src is not None:
            sr = _rect(lpSrcRect, src.width, src.height)
            if sr is None:
                return E.DDERR_INVALIDRECT
            if (src.z is None) != (self.z is None):
                return E.DDERR_INVALIDPARAMS
            sx0, sy0, sx1, sy1 = sr
            if x1 > x0 and y1 > y0 and sx1 > sx0 and sy1 > sy0:
                # Stretching samples the source pixel under each destination pixel's centre.
                cols = sx0 + ((np.arange(x1 - x0) * 2 + 1) * (sx1 - sx0)) // (2 * (x1 - x0))
                rows = sy0 + ((np.arange(y1 - y0) * 2 + 1) * (sy1 - sy0)) // (2 * (y1 - y0))
                block = src.plane[rows[:, None], cols[None, :]]
                if self.rgb is not None and src.rgb is not self.rgb:
                    PF.rgb_unpack(PF.rgb_pack(block, self.rgb), self.rgb, block)
                self.plane[y0:y1, x0:x1] = block
        else:
            return E.DDERR_INVALIDPARAMS
        if self.caps & K.DDSCAPS_PRIMARYSURFACE and x1 > x0 and y1 > y0:
            self._present(self.plane[y0:y1, x0:x1], src)
        return E.DD_OK

    def _clip_to_surface(self, dest, src, src_rect):
        """With a clipper attached, a destination reaching off the surface (a window partly
        off the screen) is cut to it, and the source rect in proportion. (None, None) when
        nothing is left."""
        x0, y0, x1, y1 = int(dest.left), int(dest.top), int(dest.right), int(dest.bottom)
        cx0, cy0, cx1, cy1 = max(x0, 0), max(y0, 0), min(x1, self.width), min(y1, self.height)
        if cx0 >= cx1 or cy0 >= cy1:
            return None, None
        if (cx0, cy0, cx1, cy1) == (x0, y0, x1, y1):
            return dest, src_rect
        if src is not None and x1 > x0 and y1 > y0:
            sr = _rect(src_rect, src.width, src.height) or (0, 0, src.width, src.height)
            sx = (sr[2] - sr[0]) / (x1 - x0)
            sy = (sr[3] - sr[1]) / (y1 - y0)
            src_rect = RECT(sr[0] + round((cx0 - x0) * sx), sr[1] + round((cy0 - y0) * sy),
                            sr[0] + round((cx1 - x0) * sx), sr[1] + round((cy1 - y0) * sy))
        return RECT(cx0, cy0, cx1, cy1), src_rect

    def BltFast(self, x, y, src, lpSrcRect, flags):
        if src is None:
            return E.DDERR_INVALIDPARAMS
        sr = _rect(lpSrcRect, src.width, src.height)
        if sr is None:
            return E.DDERR_INVALIDRECT
        dest = RECT(x, y, x + sr[2] - sr[0], y + sr[3] - sr[1])
        return self.Blt(dest, src, lpSrcRect, 0, None)

    def chain(self):
        """The flipping chain starting at this surface: front, back buffers..."""
        out = [self]
        s = self
        while True:
            nxt = next((a for a in s.attached if a.caps & K.DDSCAPS_FLIP and id(a) not in s.attached_by_add
                        and a is not self), None)
            if nxt is None or nxt in out:
                return out
            out.append(nxt)
            s = nxt

    def Flip(self, target=None, flags=0):
        if not self.caps & K.DDSCAPS_FLIP or not self.caps & K.DDSCAPS_FRONTBUFFER:
            return E.DDERR_NOTFLIPPABLE
        chain = self.chain()
        if len(chain) < 2:
            return E.DDERR_NOTFLIPPABLE
        if any(s.locked is not None for s in chain):
            return E.DDERR_SURFACEBUSY
        # The memory moves one step towards the front; the surface objects stay.
        planes = [s.plane for s in chain]
        for s, p in zip(chain, planes[1:] + planes[:1]):
            s.plane = p
        if self.caps & K.DDSCAPS_PRIMARYSURFACE:
            # The planes of the picture: those of the back buffer's Z surface, drawn with it.
            fb, z = chain[1].framebuffer(self.plane)
            present.capture(self.plane, fb, getattr(z, "cleared_depth", None))
        return E.DD_OK
