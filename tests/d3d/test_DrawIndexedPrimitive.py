"""IDirect3DDevice3::DrawIndexedPrimitive: WORD indices into the vertices."""
import ctypes

import numpy as np

from d3dhelpers import Setup, tl_vertices
from d3demu import *  # noqa: F401,F403


def test_indexed_quad_covers_each_pixel_once():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    verts = tl_vertices([(0, 0), (16, 0), (16, 8), (0, 8)])
    idx = (ctypes.c_uint16 * 6)(0, 1, 3, 1, 2, 3)
    s.dev.BeginScene()
    assert s.dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, verts, 4, idx, 6, 0) == D3D_OK
    # numpy indices work as well: the strip 0 1 3 2 is the same quad.
    assert s.dev.DrawIndexedPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_TLVERTEX, verts, 4,
                                      np.array([0, 1, 3, 2], np.uint16), 4, 0) == D3D_OK
    s.dev.EndScene()
    assert (s.stencil() == 2).all()


def test_short_index_memory_is_invalid():
    s = Setup(16, 8)
    verts = tl_vertices([(0, 0), (16, 0), (16, 8)])
    s.dev.BeginScene()
    assert s.dev.DrawIndexedPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, verts, 3,
                                      (ctypes.c_uint16 * 2)(0, 1), 3, 0) == DDERR_INVALIDPARAMS
    s.dev.EndScene()
