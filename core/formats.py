"""Depth/stencil plane formats, packed one word per pixel as hardware of the time did.

A format names where depth and stencil live inside one machine word. The 24-bit depth
formats keep depth in the low 24 bits and stencil (if any) in the top byte, which is the
layout a DirectX 6 Lock of a D24S8 surface exposes (depth = w & 0xFFFFFF, stencil = w >> 24).
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DepthStencilFormat:
    name: str
    dtype: type
    depth_bits: int
    depth_shift: int
    stencil_bits: int
    stencil_shift: int

    @property
    def word_bits(self):
        return np.dtype(self.dtype).itemsize * 8

    @property
    def depth_mask(self):
        """Depth bits in place within the word."""
        return ((1 << self.depth_bits) - 1) << self.depth_shift

    @property
    def stencil_mask(self):
        """Stencil bits in place within the word."""
        return ((1 << self.stencil_bits) - 1) << self.stencil_shift

    @property
    def depth_max(self):
        return (1 << self.depth_bits) - 1

    @property
    def stencil_max(self):
        return (1 << self.stencil_bits) - 1


NONE = DepthStencilFormat("NONE", np.uint8, 0, 0, 0, 0)
S8 = DepthStencilFormat("S8", np.uint8, 0, 0, 8, 0)
D16 = DepthStencilFormat("D16", np.uint16, 16, 0, 0, 0)
D15S1 = DepthStencilFormat("D15S1", np.uint16, 15, 0, 1, 15)
D24X8 = DepthStencilFormat("D24X8", np.uint32, 24, 0, 0, 0)
D24X4S4 = DepthStencilFormat("D24X4S4", np.uint32, 24, 0, 4, 24)
D24S8 = DepthStencilFormat("D24S8", np.uint32, 24, 0, 8, 24)
D32 = DepthStencilFormat("D32", np.uint32, 32, 0, 0, 0)

FORMATS = {f.name: f for f in (NONE, S8, D16, D15S1, D24X8, D24X4S4, D24S8, D32)}


def choose_format(depth_bits, stencil_bits):
    """The smallest named format with at least the asked-for depth and stencil bits.

    Zero asked means zero given: a program that asks for no stencil gets a plane with
    no stencil bits, and the stencil test then behaves as for a missing buffer.
    Returns None when no format satisfies the request.
    """
    candidates = [f for f in FORMATS.values()
                  if f.depth_bits >= depth_bits and f.stencil_bits >= stencil_bits
                  and (depth_bits > 0 or f.depth_bits == 0)
                  and (stencil_bits > 0 or f.stencil_bits == 0)]
    if not candidates:
        return None
    return min(candidates, key=lambda f: (f.word_bits, f.depth_bits + f.stencil_bits))
