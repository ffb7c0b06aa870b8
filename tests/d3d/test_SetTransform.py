"""IDirect3DDevice3::SetTransform, GetTransform and MultiplyTransform: row vectors, v' = v M."""
import numpy as np

from d3dhelpers import Setup
from xformhelp import array, lvertices, matrix, translation
from d3demu import *  # noqa: F401,F403


def test_get_returns_what_was_set_and_starts_as_identity():
    s = Setup()
    m = D3DMATRIX()
    for kind in (D3DTRANSFORMSTATE_WORLD, D3DTRANSFORMSTATE_VIEW, D3DTRANSFORMSTATE_PROJECTION):
        assert s.dev.GetTransform(kind, m) == D3D_OK
        assert np.array_equal(array(m), np.eye(4))
    a = np.arange(16.0).reshape(4, 4)
    assert s.dev.SetTransform(D3DTRANSFORMSTATE_VIEW, matrix(a)) == D3D_OK
    assert s.dev.GetTransform(D3DTRANSFORMSTATE_VIEW, m) == D3D_OK
    assert np.array_equal(array(m), a)
    assert s.dev.SetTransform(0, matrix(a)) == DDERR_INVALIDPARAMS
    assert s.dev.GetTransform(D3DTRANSFORMSTATE_VIEW, None) == DDERR_INVALIDPARAMS


def test_multiply_puts_the_new_matrix_first():
    """MultiplyTransform(M) makes the matrix M x current: M applies to a vertex first."""
    s = Setup()
    scale = np.diag([2.0, 2.0, 2.0, 1.0])
    s.dev.SetTransform(D3DTRANSFORMSTATE_WORLD, matrix(translation(1, 0, 0)))
    assert s.dev.MultiplyTransform(D3DTRANSFORMSTATE_WORLD, matrix(scale)) == D3D_OK
    m = D3DMATRIX()
    s.dev.GetTransform(D3DTRANSFORMSTATE_WORLD, m)
    assert np.allclose(array(m), scale @ translation(1, 0, 0))
    assert np.allclose(np.array([1.0, 0, 0, 1]) @ array(m), [3, 0, 0, 1])


def test_translation_in_row_41_moves_what_is_drawn():
    """With identity view and projection, clip space is the world: x -1..1 spans the viewport."""
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.state(CULLMODE=D3DCULL_NONE, STENCILENABLE=1, STENCILPASS=D3DSTENCILOP_INCR)
    s.dev.SetTransform(D3DTRANSFORMSTATE_WORLD, matrix(translation(0.5, 0, 0)))
    tri = lvertices([(-1, 1, 0.5), (0, 1, 0.5), (-1, -1, 0.5), (0, 1, 0.5), (0, -1, 0.5), (-1, -1, 0.5)])
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_LVERTEX, tri, 6, 0) == D3D_OK
    s.dev.EndScene()
    st = s.stencil()
    # x from -0.5 to 0.5 of a 16-pixel viewport: screen x 4..12, every pixel once.
    assert (st[:, 4:12] == 1).all() and not st[:, :4].any() and not st[:, 12:].any()
