"""Mesa (llvmpipe or softpipe, through OSMesa and PyOpenGL) as the reference OpenGL.

A scene is a function of one argument, a namespace holding the GL and GLU names; it is
run once on Mesa and once on glemu, and the buffers are compared.
"""
import os
import types

import numpy as np
import pytest

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")


def mesa_available():
    # PyOpenGL's function objects are falsy, so only creating a context tells.
    try:
        from OpenGL import GL, osmesa
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 0, 0, 0, None)
        if not ctx:
            return False
        osmesa.OSMesaDestroyContext(ctx)
        return GL is not None
    except Exception:
        return False


_MESA = mesa_available()
requires_mesa = pytest.mark.skipif(not _MESA,
                                   reason="Mesa OSMesa (libosmesa6) and PyOpenGL are needed for reference runs")


def _mesa_namespace():
    from OpenGL import GL, GLU
    from OpenGL.GL.EXT import stencil_two_side
    from OpenGL.GL.NV import depth_clamp
    ns = types.SimpleNamespace()
    # Extensions glemu implements whose names PyOpenGL keeps out of OpenGL.GL.
    for mod in (GL, GLU, stencil_two_side, depth_clamp):
        for k in dir(mod):
            if k.startswith(("gl", "GL", "glu", "GLU")):
                setattr(ns, k, getattr(mod, k))
    return ns


class Buffers:
    """colour (h, w, 4) uint8, depth (h, w) uint32 as 24-bit values, stencil (h, w) uint32; rows bottom-up."""

    def __init__(self, color, depth, stencil):
        self.color, self.depth, self.stencil = color, depth, stencil


def run_mesa(scene, width=64, height=48, depth_bits=24, stencil_bits=8, accum_bits=0):
    from OpenGL import GL, osmesa, arrays
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, depth_bits, stencil_bits, accum_bits, None)
    buf = arrays.GLubyteArray.zeros((height, width, 4))
    assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height)
    try:
        scene(_mesa_namespace())
        GL.glFinish()
        color = np.frombuffer(GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                              np.uint8).reshape(height, width, 4).copy()
        depth = np.zeros((height, width), np.uint32)
        stencil = np.zeros((height, width), np.uint32)
        if depth_bits:
            d = np.asarray(GL.glReadPixels(0, 0, width, height, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT))
            depth = (d.reshape(height, width) >> (32 - depth_bits)).astype(np.uint32)
        if stencil_bits:
            s = np.asarray(GL.glReadPixels(0, 0, width, height, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_INT))
            stencil = s.reshape(height, width).astype(np.uint32)
        return Buffers(color, depth, stencil)
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def run_glemu(scene, width=64, height=48, depth_bits=24, stencil_bits=8, accum_bits=0):
    import glemu
    from glemu import context
    c = context.create_context(width, height, alpha_bits=8, depth_bits=depth_bits,
                               stencil_bits=stencil_bits, accum_bits=accum_bits)
    context.make_current(c)
    try:
        scene(glemu)
        glemu.glFinish()
        fb = c.fb
        draw = fb.colors[-1]
        return Buffers(draw.copy(), fb.depth_values().astype(np.uint32), fb.stencil_values())
    finally:
        context.make_current(None)


def run_both(scene, **kwargs):
    return run_mesa(scene, **kwargs), run_glemu(scene, **kwargs)


def assert_buffers_match(mesa, ours, *, color_tol=1, depth_tol=1, stencil=True, color=True, depth=True):
    """Stencil bit-identical, depth within depth_tol units, colour within color_tol steps per channel."""
    if stencil:
        diff = np.argwhere(mesa.stencil != ours.stencil)
        assert diff.size == 0, (f"stencil differs at {len(diff)} pixels, first (row, col) {tuple(diff[0])}: "
                                f"mesa {mesa.stencil[tuple(diff[0])]} glemu {ours.stencil[tuple(diff[0])]}")
    if depth:
        dd = np.abs(mesa.depth.astype(np.int64) - ours.depth.astype(np.int64))
        assert dd.max() <= depth_tol, f"depth differs by up to {dd.max()} units at {np.argwhere(dd > depth_tol)[0]}"
    if color:
        cd = np.abs(mesa.color.astype(np.int16) - ours.color.astype(np.int16))
        assert cd.max() <= color_tol, (f"colour differs by up to {cd.max()} at {np.argwhere(cd > color_tol)[0]} "
                                       f"({int((cd > color_tol).any(axis=2).sum())} pixels)")
