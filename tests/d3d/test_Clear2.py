"""IDirect3DViewport3::Clear2: target, Z and stencil, rects in target coordinates clipped to
the viewport. Every stencil bit is cleared whatever STENCILWRITEMASK says: Wine does that
(measured, tests/d3d/wine scene clear_writemask_after_draw), unlike GL's glClear."""
import numpy as np

from d3dhelpers import Setup
from d3demu import *  # noqa: F401,F403


def test_clears_each_plane_named():
    s = Setup(8, 4)
    s.clear(color=0x00112233, z=0.5, stencil=0x42)
    assert (s.color() == 0x112233).all()
    assert (s.depth() == 0x800000).all()                 # nearest of 0.5 * 0xFFFFFF
    assert (s.stencil() == 0x42).all()
    s.clear(flags=D3DCLEAR_STENCIL, stencil=7)
    assert (s.depth() == 0x800000).all() and (s.stencil() == 7).all() and (s.color() == 0x112233).all()


def test_rects_are_clipped_to_the_viewport_and_inverted_ones_skipped():
    s = Setup(16, 8)
    s.clear(stencil=0)
    s.set_viewport(2, 1, 10, 5)
    rects = (D3DRECT * 3)(D3DRECT(3, 2, 5, 4), D3DRECT(10, 4, 20, 20), D3DRECT(8, 1, 6, 3))
    assert s.vp.Clear2(3, rects, D3DCLEAR_STENCIL, 0, 1.0, 9) == D3D_OK
    expect = np.zeros((8, 16), np.uint32)
    expect[2:4, 3:5] = 9
    expect[4:6, 10:12] = 9
    assert np.array_equal(s.stencil(), expect)


def test_the_stencil_write_mask_does_not_limit_a_clear():
    s = Setup(8, 4)
    s.clear(stencil=0xFF)
    s.state(STENCILWRITEMASK=0x0F)
    s.clear(flags=D3DCLEAR_STENCIL, stencil=0xAA)
    assert (s.stencil() == 0xAA).all()


def test_count_zero_and_missing_planes():
    s = Setup(8, 4)
    s.clear(stencil=3)
    assert s.vp.Clear2(0, None, D3DCLEAR_STENCIL, 0, 1.0, 9) == D3D_OK
    assert (s.stencil() == 3).all()
    assert s.vp.Clear2(1, D3DRECT(0, 0, 8, 4), 0x10, 0, 1.0, 9) == DDERR_INVALIDPARAMS
    no_z = Setup(8, 4, z=False)
    assert no_z.vp.Clear2(1, D3DRECT(0, 0, 8, 4), D3DCLEAR_ZBUFFER, 0, 1.0, 0) == D3DERR_ZBUFFER_NOTPRESENT
    # A Z buffer without stencil takes a stencil clear and ignores it (Wine).
    d16 = Setup(8, 4, depth_bits=16, stencil_bits=0)
    assert d16.vp.Clear2(1, D3DRECT(0, 0, 8, 4), D3DCLEAR_STENCIL | D3DCLEAR_ZBUFFER, 0, 0.5, 1) == D3D_OK
    from d3dhelpers import read_z_words
    assert (read_z_words(d16.z) == 0x8000).all()


def test_z_and_colour_values():
    s = Setup(8, 4, bits=16)
    s.clear(color=0xFFFF0000, z=0.0, stencil=0)
    assert (s.color() == 0xF800).all() and (s.depth() == 0).all()
    s.clear(z=2.0)                                       # clamped to 1
    assert (s.depth() == 0xFFFFFF).all()
