"""DDPIXELFORMAT descriptions of the surfaces d3demu can create, and their core planes.

Z buffers map one to one onto core's packed depth/stencil formats: the surface memory
*is* core's plane, laid out as the masks say (D24S8: depth in the low 24 bits, stencil in
the top byte). Wine's Lock returns GL's order (stencil in the low byte) while reporting
these masks; we follow the masks, which describe the memory on Windows.

Colour surfaces keep core's RGBA8 plane and pack it into the surface's own format when
locked (rgb_pack / rgb_unpack).
"""
import ctypes
from dataclasses import dataclass

import numpy as np

from core import formats as core_formats

from . import constants as K
from .structs import DDPIXELFORMAT


@dataclass(frozen=True)
class ZFormat:
    core: core_formats.DepthStencilFormat
    bit_depth: int       # dwZBufferBitDepth: every bit of the word, stencil included
    z_mask: int
    stencil_mask: int

    @property
    def stencil_bits(self):
        return self.core.stencil_bits


# EnumZBufferFormats order. Wine (wined3d on GL) lists D16, D24X8, D24S8 and a 24-bit Z;
# the formats it lacks go where their word size puts them. The 24-bit packed Z is left out:
# core has no three-byte plane.
Z_FORMATS = (
    ZFormat(core_formats.D15S1, 16, 0x7FFF, 0x8000),
    ZFormat(core_formats.D16, 16, 0xFFFF, 0),
    ZFormat(core_formats.D24X8, 32, 0x00FFFFFF, 0),
    ZFormat(core_formats.D24X4S4, 32, 0x00FFFFFF, 0x0F000000),
    ZFormat(core_formats.D24S8, 32, 0x00FFFFFF, 0xFF000000),
    ZFormat(core_formats.D32, 32, 0xFFFFFFFF, 0),
)


def fill_z_pixel_format(ddpf, zf):
    """Describe zf in a DDPIXELFORMAT (every field written, as Wine does)."""
    ctypes_zero(ddpf, DDPIXELFORMAT)
    ddpf.dwSize = 32
    ddpf.dwFlags = K.DDPF_ZBUFFER | (K.DDPF_STENCILBUFFER if zf.stencil_mask else 0)
    ddpf.dwZBufferBitDepth = zf.bit_depth
    ddpf.dwStencilBitDepth = zf.core.stencil_bits
    ddpf.dwZBitMask = zf.z_mask
    ddpf.dwStencilBitMask = zf.stencil_mask


def match_z_format(ddpf):
    """The Z format a CreateSurface pixel format asks for, or None.

    Depth and stencil bit counts must match; masks, when given (nonzero), must match too.
    """
    if not ddpf.dwFlags & K.DDPF_ZBUFFER:
        return None
    for zf in Z_FORMATS:
        if ddpf.dwZBufferBitDepth != zf.bit_depth:
            continue
        stencil = ddpf.dwStencilBitDepth if ddpf.dwFlags & K.DDPF_STENCILBUFFER else 0
        if stencil != zf.core.stencil_bits:
            continue
        if ddpf.dwZBitMask and ddpf.dwZBitMask != zf.z_mask:
            continue
        if stencil and ddpf.dwStencilBitMask and ddpf.dwStencilBitMask != zf.stencil_mask:
            continue
        return zf
    return None


def z_format_for_depth(bits):
    """The Z format of an old-style request by bit depth alone (DDSD_ZBUFFERBITDEPTH)."""
    return {16: Z_FORMATS[1], 24: Z_FORMATS[2], 32: Z_FORMATS[2]}.get(int(bits))


@dataclass(frozen=True)
class RGBFormat:
    name: str
    bits: int
    r_mask: int
    g_mask: int
    b_mask: int
    a_mask: int

    @property
    def alpha_bits(self):
        return bin(self.a_mask).count("1")

    @property
    def dtype(self):
        return np.uint32 if self.bits == 32 else np.uint16


XRGB8888 = RGBFormat("X8R8G8B8", 32, 0xFF0000, 0xFF00, 0xFF, 0)
ARGB8888 = RGBFormat("A8R8G8B8", 32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)
RGB565 = RGBFormat("R5G6B5", 16, 0xF800, 0x07E0, 0x001F, 0)
XRGB1555 = RGBFormat("X1R5G5B5", 16, 0x7C00, 0x03E0, 0x001F, 0)
RGB_FORMATS = (XRGB8888, ARGB8888, RGB565, XRGB1555)
DISPLAY_FORMAT = XRGB8888


def fill_rgb_pixel_format(ddpf, rf):
    ctypes_zero(ddpf, DDPIXELFORMAT)
    ddpf.dwSize = 32
    ddpf.dwFlags = K.DDPF_RGB | (K.DDPF_ALPHAPIXELS if rf.a_mask else 0)
    ddpf.dwRGBBitCount = rf.bits
    ddpf.dwRBitMask = rf.r_mask
    ddpf.dwGBitMask = rf.g_mask
    ddpf.dwBBitMask = rf.b_mask
    ddpf.dwRGBAlphaBitMask = rf.a_mask


def match_rgb_format(ddpf):
    if not ddpf.dwFlags & K.DDPF_RGB:
        return None
    alpha = ddpf.dwRGBAlphaBitMask if ddpf.dwFlags & K.DDPF_ALPHAPIXELS else 0
    for rf in RGB_FORMATS:
        if (ddpf.dwRGBBitCount, ddpf.dwRBitMask, ddpf.dwGBitMask, ddpf.dwBBitMask, alpha) == \
                (rf.bits, rf.r_mask, rf.g_mask, rf.b_mask, rf.a_mask):
            return rf
    return None


def _channel(mask):
    """(shift, bits) of a contiguous channel mask."""
    if mask == 0:
        return 0, 0
    shift = (mask & -mask).bit_length() - 1
    return shift, bin(mask).count("1")


def rgb_pack(rgba, rf):
    """Core's RGBA8 plane (h, w, 4) as words of format rf (h, w); channels rounded to their bits."""
    out = np.zeros(rgba.shape[:2], np.uint32)
    for c, mask in enumerate((rf.r_mask, rf.g_mask, rf.b_mask, rf.a_mask)):
        shift, bits = _channel(mask)
        if bits:
            v = rgba[..., c].astype(np.uint32)
            if bits < 8:
                v = (v * ((1 << bits) - 1) + 127) // 255
            out |= v << shift
    return out.astype(rf.dtype)


def rgb_unpack(words, rf, rgba):
    """Words of format rf into core's RGBA8 plane (in place); no alpha channel reads as 255."""
    w = words.astype(np.uint32)
    for c, mask in enumerate((rf.r_mask, rf.g_mask, rf.b_mask, rf.a_mask)):
        shift, bits = _channel(mask)
        if not bits:
            rgba[..., c] = 255
            continue
        v = (w >> shift) & ((1 << bits) - 1)
        if bits < 8:
            v = (v * 255 + ((1 << bits) - 1) // 2) // ((1 << bits) - 1)
        rgba[..., c] = v


def color_from_d3dcolor(argb, rf):
    """A D3DCOLOR (0xAARRGGBB) as the surface word of format rf (Blt's dwFillColor is in the
    surface's own format; Clear2 takes a D3DCOLOR)."""
    rgba = np.array([[[(argb >> 16) & 255, (argb >> 8) & 255, argb & 255, (argb >> 24) & 255]]], np.uint8)
    return int(rgb_pack(rgba, rf)[0, 0])


def ctypes_zero(obj, cls):
    ctypes.memset(ctypes.addressof(obj), 0, ctypes.sizeof(cls))
