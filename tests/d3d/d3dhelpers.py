"""Setting up DX6 objects in tests, the way a DX6 program does it."""
import ctypes

import numpy as np

from d3demu import *  # noqa: F401,F403
from d3demu import present


def z_formats(d3d, guid=None):
    """Every DDPIXELFORMAT EnumZBufferFormats reports, in order."""
    found = []

    def cb(ddpf, context):
        context.append(DDPIXELFORMAT.from_buffer_copy(ddpf))
        return D3DENUMRET_OK

    hr = d3d.EnumZBufferFormats(guid or IID_IDirect3DHALDevice, cb, found)
    assert hr == D3D_OK
    return found


def z_format(d3d, depth_bits, stencil_bits):
    for pf in z_formats(d3d):
        stencil = pf.dwStencilBitDepth if pf.dwFlags & DDPF_STENCILBUFFER else 0
        if stencil == stencil_bits and pf.dwZBufferBitDepth - stencil >= depth_bits and \
                bin(pf.dwZBitMask).count("1") == depth_bits:
            return pf
    raise LookupError((depth_bits, stencil_bits))


def rgb_format(bits=32):
    pf = DDPIXELFORMAT()
    pf.dwSize = sizeof(DDPIXELFORMAT)
    pf.dwFlags = DDPF_RGB
    pf.dwRGBBitCount = bits
    if bits == 32:
        pf.dwRBitMask, pf.dwGBitMask, pf.dwBBitMask = 0xFF0000, 0xFF00, 0xFF
    else:
        pf.dwRBitMask, pf.dwGBitMask, pf.dwBBitMask = 0xF800, 0x07E0, 0x001F
    return pf


class Setup:
    """DirectDraw 4, Direct3D 3, a render target with an attached Z surface, a device and
    a current viewport covering the target."""

    def __init__(self, width=64, height=48, depth_bits=24, stencil_bits=8, bits=32, guid=None, z=True):
        present.reset()
        present.configure_headless(output=None, quiet=True)
        hr, dd = DirectDrawCreate(None, None)
        assert hr == DD_OK
        hr, self.dd4 = dd.QueryInterface(IID_IDirectDraw4)
        assert hr == DD_OK
        assert self.dd4.SetCooperativeLevel(None, DDSCL_NORMAL) == DD_OK
        hr, self.d3d = self.dd4.QueryInterface(IID_IDirect3D3)
        assert hr == DD_OK
        self.width, self.height = width, height
        ddsd = DDSURFACEDESC2()
        ddsd.dwSize = sizeof(ddsd)
        ddsd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT
        ddsd.ddsCaps.dwCaps = DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE
        ddsd.dwWidth, ddsd.dwHeight = width, height
        ddsd.ddpfPixelFormat = rgb_format(bits)
        hr, self.target = self.dd4.CreateSurface(ddsd, None)
        assert hr == DD_OK
        self.z = None
        if z:
            zd = DDSURFACEDESC2()
            zd.dwSize = sizeof(zd)
            zd.dwFlags = DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT
            zd.ddsCaps.dwCaps = DDSCAPS_ZBUFFER
            zd.dwWidth, zd.dwHeight = width, height
            zd.ddpfPixelFormat = z_format(self.d3d, depth_bits, stencil_bits)
            hr, self.z = self.dd4.CreateSurface(zd, None)
            assert hr == DD_OK
            assert self.target.AddAttachedSurface(self.z) == DD_OK
        hr, self.dev = self.d3d.CreateDevice(guid or IID_IDirect3DHALDevice, self.target, None)
        assert hr == D3D_OK
        hr, self.vp = self.d3d.CreateViewport(None)
        assert hr == D3D_OK
        assert self.dev.AddViewport(self.vp) == D3D_OK
        self.set_viewport(0, 0, width, height)
        assert self.dev.SetCurrentViewport(self.vp) == D3D_OK

    def set_viewport(self, x, y, w, h, min_z=0.0, max_z=1.0):
        v = D3DVIEWPORT2()
        v.dwSize = sizeof(v)
        v.dwX, v.dwY, v.dwWidth, v.dwHeight = x, y, w, h
        v.dvClipX, v.dvClipY, v.dvClipWidth, v.dvClipHeight = -1.0, 1.0, 2.0, 2.0
        v.dvMinZ, v.dvMaxZ = min_z, max_z
        assert self.vp.SetViewport2(v) == D3D_OK

    def clear(self, flags=D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, color=0, z=1.0, stencil=0,
              rect=None):
        x1, y1, x2, y2 = rect or (0, 0, self.width, self.height)
        r = D3DRECT(x1=x1, y1=y1, x2=x2, y2=y2)
        assert self.vp.Clear2(1, r, flags, color, z, stencil) == D3D_OK

    def state(self, **states):
        for name, value in states.items():
            assert self.dev.SetRenderState(globals()["D3DRENDERSTATE_" + name], value) == D3D_OK

    def draw_tl(self, ptype, points, color=0xFFFFFFFF):
        """Pre-transformed vertices from (sx, sy[, sz[, rhw]]) tuples, inside a scene."""
        verts = tl_vertices(points, color)
        assert self.dev.BeginScene() == D3D_OK
        hr = self.dev.DrawPrimitive(ptype, D3DFVF_TLVERTEX, verts, len(points), 0)
        assert self.dev.EndScene() == D3D_OK
        return hr

    def stencil(self):
        return read_z_words(self.z) >> 24 if self.z.z.core.name == "D24S8" else None

    def depth(self):
        return read_z_words(self.z) & 0xFFFFFF

    def color(self):
        """The target's words (h, w), read through Lock: 0x00RRGGBB for a 32-bit target,
        the 16-bit words of a 16-bit one."""
        ddsd = DDSURFACEDESC2()
        ddsd.dwSize = sizeof(ddsd)
        assert self.target.Lock(None, ddsd, DDLOCK_WAIT | DDLOCK_READONLY, None) == DD_OK
        bits = ddsd.ddpfPixelFormat.dwRGBBitCount
        words = locked_words(ddsd, np.uint32 if bits == 32 else np.uint16)
        assert self.target.Unlock(None) == DD_OK
        return words & 0xFFFFFF if bits == 32 else words


def tl_vertices(points, color=0xFFFFFFFF):
    verts = (D3DTLVERTEX * len(points))()
    for v, p in zip(verts, points):
        p = tuple(p) + (0.5, 1.0)[len(p) - 2:] if len(p) < 4 else tuple(p)
        v.sx, v.sy, v.sz, v.rhw = p[:4]
        v.color = color
        v.specular = 0xFF000000
    return verts


def locked_words(ddsd, dtype):
    """The locked memory as (height, width) words, honouring lPitch."""
    mem = ddsd.lpSurface
    item = np.dtype(dtype).itemsize
    rows = np.stack([mem[y * ddsd.lPitch: y * ddsd.lPitch + ddsd.dwWidth * item].view(dtype)
                     for y in range(ddsd.dwHeight)])
    return rows.copy()


def read_z_words(zsurf):
    ddsd = DDSURFACEDESC2()
    ddsd.dwSize = sizeof(ddsd)
    assert zsurf.Lock(None, ddsd, DDLOCK_WAIT, None) == DD_OK
    dtype = np.uint32 if ddsd.ddpfPixelFormat.dwZBufferBitDepth == 32 else np.uint16
    words = locked_words(ddsd, dtype)
    assert zsurf.Unlock(None) == DD_OK
    return words.astype(np.uint32)
