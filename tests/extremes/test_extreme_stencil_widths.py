"""Stencil widths 1, 4 and 8 bits (the formats core has: D15S1, D24X4S4, S8, D24S8; there is
no 16- or 32-bit stencil format in core/formats.py, nor in DX6's EnumZBufferFormats), every
stencil op at both ends of its range, and references beyond the range (clamped to
[0, 2^bits - 1], GL 1.x 4.1.5; DX6 through Wine's glStencilFunc the same).

Each case clears the stencil to a start value, draws one quad over the middle of the window
with the op on one path (stencil fail, depth fail or pass) and reads the stencil back:
inside the quad the op's result, outside the start value.
"""
import numpy as np
import pytest

import glemu as gl
from core import formats
from xhelp import H, W, gl_context, ortho_window, stencil

GL_FORMATS = ["D15S1", "D24X4S4", "S8", "D24S8"]
OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
       "GL_DECR_WRAP"]
QUAD = (8, 6, 56, 42)            # x0, y0, x1, y1 in pixels


def expected(op, v, ref, smax):
    ref = min(max(ref, 0), smax)
    return {"KEEP": v, "ZERO": 0, "REPLACE": ref, "INCR": min(v + 1, smax), "DECR": max(v - 1, 0),
            "INVERT": ~v & smax, "INCR_WRAP": (v + 1) & smax, "DECR_WRAP": (v - 1) & smax,
            "INCRSAT": min(v + 1, smax), "DECRSAT": max(v - 1, 0)}[op]


def starts(smax):
    return sorted({0, 1, smax - 1, smax} & set(range(smax + 1)))


def refs(smax):
    return [0, smax, smax + 1, -1, 2 ** 31 - 1, -2 ** 31]


def quad_mask():
    m = np.zeros((H, W), bool)
    x0, y0, x1, y1 = QUAD
    m[y0:y1, x0:x1] = True
    return m


def gl_quad():
    x0, y0, x1, y1 = QUAD
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("op", OPS)
@pytest.mark.parametrize("fmt", GL_FORMATS)
def test_gl_op_at_both_ends(profile, fmt, op):
    f = formats.FORMATS[fmt]
    smax = f.stencil_max
    c = gl_context(profile, ds_format=fmt)
    assert gl.glGetIntegerv(gl.GL_STENCIL_BITS) == f.stencil_bits
    ortho_window(gl)
    inside = quad_mask()
    paths = ["sfail", "pass"] + (["zfail"] if f.depth_bits else [])
    keep = gl.GL_KEEP
    for path in paths:
        for v in starts(smax):
            for ref in refs(smax) if op == "GL_REPLACE" else [smax // 2 + 1]:
                gl.glClearStencil(v)
                gl.glClearDepth(0.5)
                gl.glClear(gl.GL_STENCIL_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
                gl.glEnable(gl.GL_STENCIL_TEST)
                gl.glStencilMask(0xFFFFFFFF)
                gl.glStencilFunc(gl.GL_NEVER if path == "sfail" else gl.GL_ALWAYS, ref, 0xFFFFFFFF)
                o = getattr(gl, op)
                gl.glStencilOp(o if path == "sfail" else keep, o if path == "zfail" else keep,
                               o if path == "pass" else keep)
                if f.depth_bits:
                    gl.glEnable(gl.GL_DEPTH_TEST)
                    gl.glDepthFunc(gl.GL_NEVER if path == "zfail" else gl.GL_ALWAYS)
                gl_quad()
                s = stencil(c)
                want = expected(op[3:], v, ref, smax)
                assert (s[inside] == want).all(), (
                    f"{fmt} {op} on {path}, start {v}, ref {ref}: got {np.unique(s[inside])}, want {want}")
                assert (s[~inside] == v).all()


@pytest.mark.parametrize("func", ["GL_EQUAL", "GL_LESS", "GL_GEQUAL"])
@pytest.mark.parametrize("fmt", GL_FORMATS)
def test_gl_reference_beyond_the_range_is_clamped(profile, fmt, func):
    """glStencilFunc's ref outside [0, 2^bits - 1] compares as the clamped value; the value
    mask keeps only the buffer's bits (bits beyond them are ignored)."""
    f = formats.FORMATS[fmt]
    smax = f.stencil_max
    c = gl_context(profile, ds_format=fmt)
    ortho_window(gl)
    inside = quad_mask()
    test = {"GL_EQUAL": lambda r, v: r == v, "GL_LESS": lambda r, v: r < v,
            "GL_GEQUAL": lambda r, v: r >= v}[func]
    for v in starts(smax):
        for ref in refs(smax):
            for mask in (0xFFFFFFFF, ~0xFF & 0xFFFFFFFF | smax):
                gl.glClearStencil(v)
                gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
                gl.glEnable(gl.GL_STENCIL_TEST)
                gl.glStencilFunc(getattr(gl, func), ref, mask)
                gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INVERT)
                gl_quad()
                s = stencil(c)
                r = min(max(ref, 0), smax)
                want = (~v & smax) if test(r, v) else v
                assert (s[inside] == want).all(), (
                    f"{fmt} {func} ref {ref} (clamped {r}) mask {mask:#x} on {v}: got {np.unique(s[inside])}")
                assert (s[~inside] == v).all()


def test_gl_stencil_write_mask_beyond_the_range(profile):
    """A write mask wider than the buffer writes only the buffer's bits; INVERT under a
    mask 0b1010...: only those bits flip, for every width."""
    for fmt in GL_FORMATS:
        f = formats.FORMATS[fmt]
        c = gl_context(profile, ds_format=fmt)
        ortho_window(gl)
        for wmask in (0xFFFFFFFF, 0xAAAAAAAA, 0x100):
            gl.glStencilMask(0xFFFFFFFF)
            gl.glClearStencil(f.stencil_max)
            gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
            gl.glEnable(gl.GL_STENCIL_TEST)
            gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFFFFFFFF)
            gl.glStencilOp(gl.GL_INVERT, gl.GL_INVERT, gl.GL_INVERT)
            gl.glStencilMask(wmask)
            gl_quad()
            s = stencil(c)
            assert (s[quad_mask()] == (f.stencil_max & ~wmask)).all(), (fmt, wmask, np.unique(s))
            assert (s[~quad_mask()] == f.stencil_max).all()


# ---- Direct3D twin --------------------------------------------------------------------

D3D_FORMATS = {"D15S1": (15, 1), "D24X4S4": (24, 4), "D24S8": (24, 8)}
D3D_OPS = ["KEEP", "ZERO", "REPLACE", "INCRSAT", "DECRSAT", "INVERT", "INCR", "DECR"]
D3D_WRAP = {"INCR": "INCR_WRAP", "DECR": "DECR_WRAP"}     # DX6's INCR/DECR wrap


def d3d_stencil(setup):
    """Stencil values (h, w) of the Z surface, read through Lock and the format's mask."""
    import d3dhelpers
    words = d3dhelpers.read_z_words(setup.z).astype(np.int64)
    core = setup.z.z.core
    return (words >> core.stencil_shift) & core.stencil_max


@pytest.mark.parametrize("op", D3D_OPS)
@pytest.mark.parametrize("fmt", D3D_FORMATS)
def test_d3d_op_at_both_ends(profile, fmt, op):
    import d3demu as D
    from d3dhelpers import Setup
    s = Setup(64, 48, *D3D_FORMATS[fmt])
    assert D.get_profile(s.dev) == profile
    smax = (1 << D3D_FORMATS[fmt][1]) - 1
    x0, y0, x1, y1 = QUAD
    inside = np.zeros((48, 64), bool)
    inside[y0:y1, x0:x1] = True            # D3D rows top first: the same rectangle of rows
    quad = [(x0, y0, 0.5), (x1, y0, 0.5), (x0, y1, 0.5), (x1, y1, 0.5)]
    code = getattr(D, "D3DSTENCILOP_" + op)
    keep = D.D3DSTENCILOP_KEEP
    for path in ("sfail", "zfail", "pass"):
        for v in starts(smax):
            for ref in (refs(smax) if op == "REPLACE" else [smax // 2 + 1]):
                s.clear(D.D3DCLEAR_ZBUFFER | D.D3DCLEAR_STENCIL, z=0.5, stencil=v)
                s.state(STENCILENABLE=1, STENCILREF=ref & 0xFFFFFFFF, STENCILMASK=0xFFFFFFFF,
                        STENCILWRITEMASK=0xFFFFFFFF,
                        STENCILFUNC=D.D3DCMP_NEVER if path == "sfail" else D.D3DCMP_ALWAYS,
                        STENCILFAIL=code if path == "sfail" else keep,
                        STENCILZFAIL=code if path == "zfail" else keep,
                        STENCILPASS=code if path == "pass" else keep,
                        ZENABLE=D.D3DZB_TRUE,
                        ZFUNC=D.D3DCMP_NEVER if path == "zfail" else D.D3DCMP_ALWAYS)
                assert s.draw_tl(D.D3DPT_TRIANGLESTRIP, quad) == D.D3D_OK
                got = d3d_stencil(s)
                want = expected(D3D_WRAP.get(op, op), v, ref, smax)
                assert (got[inside] == want).all(), (
                    f"{fmt} {op} on {path}, start {v}, ref {ref}: got {np.unique(got[inside])}, want {want}")
                assert (got[~inside] == v).all()
