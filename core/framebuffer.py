"""The planes a program asked for, and nothing else.

Rows are stored in the façade's own window order: core never flips. GL stores row 0 at
the bottom (so its window coordinates index storage directly); D3D stores row 0 at the
top. With that choice both APIs' tie rules become the same rule in storage coordinates
(low-x and low-row edges inclusive), and only the pixel-centre offset differs.
"""
import numpy as np

from . import formats as _formats


class Framebuffer:
    """Colour buffers (RGBA8 each), one packed depth/stencil plane, an optional accumulation plane.

    alpha_bits == 0 means no destination alpha: the alpha channel reads as fully opaque
    and writes to it are dropped (the kernels get a colour mask without alpha).
    """

    def __init__(self, width, height, *, color_buffers=1, alpha_bits=8,
                 ds_format=_formats.D24S8, accum_bits=0):
        if width <= 0 or height <= 0:
            raise ValueError("framebuffer size must be positive")
        self.width = int(width)
        self.height = int(height)
        self.alpha_bits = int(alpha_bits)
        self.ds_format = ds_format
        self.colors = [np.zeros((self.height, self.width, 4), np.uint8) for _ in range(color_buffers)]
        if self.alpha_bits == 0:
            for c in self.colors:
                c[..., 3] = 255
        if ds_format.depth_bits or ds_format.stencil_bits:
            self.depth_stencil = np.zeros((self.height, self.width), ds_format.dtype)
        else:
            # A 1x1 dummy keeps kernel signatures uniform; zero bits means it is never touched.
            self.depth_stencil = np.zeros((1, 1), np.uint8)
        self.accum_bits = int(accum_bits)
        self.accum = np.zeros((self.height, self.width, 4), np.float32) if accum_bits else None

    @classmethod
    def over(cls, color, depth_stencil, ds_format, *, alpha_bits=8):
        """A framebuffer over planes someone else owns (D3D surfaces): one colour plane
        (h, w, 4) uint8 and a depth/stencil plane (h, w) of ds_format's dtype, or None."""
        fb = cls.__new__(cls)
        fb.height, fb.width = color.shape[:2]
        fb.alpha_bits = int(alpha_bits)
        fb.colors = [color]
        if depth_stencil is None or not (ds_format.depth_bits or ds_format.stencil_bits):
            ds_format = _formats.NONE
            depth_stencil = np.zeros((1, 1), np.uint8)
        elif depth_stencil.shape != color.shape[:2] or depth_stencil.dtype != ds_format.dtype:
            raise ValueError("depth/stencil plane does not match the colour plane")
        fb.ds_format = ds_format
        fb.depth_stencil = depth_stencil
        fb.accum_bits = 0
        fb.accum = None
        return fb

    @property
    def depth_bits(self):
        return self.ds_format.depth_bits

    @property
    def stencil_bits(self):
        return self.ds_format.stencil_bits

    def depth_values(self):
        """Depth as integers of depth_bits (a copy), shape (height, width)."""
        f = self.ds_format
        return (self.depth_stencil.astype(np.uint64) >> f.depth_shift) & f.depth_max

    def stencil_values(self):
        """Stencil as integers of stencil_bits (a copy), shape (height, width)."""
        f = self.ds_format
        if not f.stencil_bits:
            return np.zeros((self.height, self.width), np.uint32)
        return ((self.depth_stencil >> f.stencil_shift) & f.stencil_max).astype(np.uint32)
