"""Clears: IDirect3DViewport3::Clear2 against glClear (with glScissor for rects).

Two documented differences are applied in the GL twin (conformance_twins, rule 7), and
asserted here on their own, each API against its own rule:
- Clear2 writes every stencil bit whatever STENCILWRITEMASK is (d3demu's choice, as
  Wine's wined3d), and the depth whatever ZWRITEENABLE is; glClear honours glStencilMask
  and glDepthMask.
- Clear2's rects are in render-target pixels with y down, clipped to the viewport, and an
  inverted rect clears nothing; glScissor's box is bottom-up.
"""
import numpy as np
import pytest

import glemu
from d3demu import *  # noqa: F401,F403
from glemu import *  # noqa: F401,F403

from conformance_twins import (CLEAR_ALL, COUNTING, DEPTH_MAX, H, W, Clear, assert_twins_agree, quad,
                               render_d3d, states)
from contexts import make_ctx

ZS = D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL


def unit(z):
    return int(np.rint(z * DEPTH_MAX))


@pytest.mark.parametrize("flags", [D3DCLEAR_ZBUFFER, D3DCLEAR_STENCIL, ZS, ZS | D3DCLEAR_TARGET])
@pytest.mark.parametrize("z, stencil", [(0.0, 0xFF), (0.25, 0x5A), (0.5, 0x01), (1.0, 0x1FF), (0.7, 0x80)])
def test_full_clear(flags, z, stencil):
    """A full clear over a first one: only the named planes change; a stencil value beyond
    8 bits keeps its low 8 (glClearStencil masks it the same way)."""
    scene = [Clear(ZS, z=0.375, stencil=0x33), Clear(flags, z=z, stencil=stencil)]
    s, d = assert_twins_agree(scene)
    assert (s == ((stencil & 0xFF) if flags & D3DCLEAR_STENCIL else 0x33)).all()
    assert (d == unit(z if flags & D3DCLEAR_ZBUFFER else 0.375)).all()


RECT_SETS = {
    "one": ((5, 7, 20, 30),),
    "several": ((0, 0, 10, 10), (30, 5, 40, 45), (50, 40, 64, 48)),
    "overlapping": ((5, 5, 30, 30), (20, 20, 50, 40)),
    "partly outside": ((-10, -5, 8, 12), (56, 40, 100, 90)),
    "inverted and empty": ((30, 30, 10, 10), (10, 10, 10, 20), (40, 40, 50, 45)),
    "single pixels": ((0, 0, 1, 1), (63, 47, 64, 48), (63, 0, 64, 1), (0, 47, 1, 48)),
}


@pytest.mark.parametrize("rects", RECT_SETS.values(), ids=RECT_SETS.keys())
@pytest.mark.parametrize("flags", [D3DCLEAR_ZBUFFER, D3DCLEAR_STENCIL, ZS])
def test_rect_clears(rects, flags):
    """One Clear2 call with several rects; the twin clears each, clipped, under glScissor."""
    scene = [CLEAR_ALL, Clear(flags, z=0.25, stencil=0xC3, rects=rects)]
    s, d = assert_twins_agree(scene)
    inside = np.zeros((H, W), bool)
    for x1, y1, x2, y2 in rects:
        inside[max(y1, 0):max(y2, 0), max(x1, 0):max(x2, 0)] = True
    assert np.array_equal(s, np.where(inside, 0xC3, 0) if flags & D3DCLEAR_STENCIL else np.zeros((H, W)))
    assert np.array_equal(d, np.where(inside, unit(0.25), DEPTH_MAX) if flags & D3DCLEAR_ZBUFFER
                          else np.full((H, W), DEPTH_MAX))


@pytest.mark.parametrize("wmask", [0x00, 0x0F, 0xF0])
def test_clear2_after_masked_draws(wmask):
    """Draws under STENCILWRITEMASK and ZWRITEENABLE FALSE, then Clear2 rects: the clear
    writes every stencil bit and the depth (the twin opens glStencilMask and glDepthMask
    for its glClear), and the draws after it use the masks again."""
    scene = [Clear(ZS, z=0.75, stencil=0xFF),
             states(STENCILENABLE=1, STENCILFUNC=D3DCMP_ALWAYS, STENCILPASS=D3DSTENCILOP_ZERO,
                    STENCILWRITEMASK=wmask, ZWRITEENABLE=0, ZFUNC=D3DCMP_ALWAYS, CULLMODE=D3DCULL_NONE),
             quad(3.25, 3.5, 40.5, 30.5, 0.25),
             Clear(ZS, z=0.5, stencil=0x0A, rects=((10, 10, 30, 20),)),
             quad(20.5, 15.5, 50.5, 40.5, 0.25)]
    s, d = assert_twins_agree(scene)
    assert s[12, 12] == 0x0A and d[12, 12] == unit(0.5)        # cleared, nothing drawn after
    assert s[17, 25] == 0x0A & ~wmask                          # cleared, then ZERO through the mask
    assert s[5, 5] == 0xFF & ~wmask and d[5, 5] == unit(0.75)  # drawn, no depth write


# ---------------------------------------------------------------- the difference itself

def test_clear2_ignores_stencil_write_mask_but_glClear_honours_it():
    """The same clear of stencil 0x00 over 0xFF with the write mask at 0x0F: Clear2 gives
    0x00 (every bit), glClear under glStencilMask(0x0F) gives 0xF0 (GL 1.x spec 4.2.3: the
    clear honours the stencil write mask). Likewise the depth with ZWRITEENABLE FALSE /
    glDepthMask(GL_FALSE): Clear2 writes it, glClear does not."""
    scene = [Clear(ZS, z=1.0, stencil=0xFF), states(STENCILWRITEMASK=0x0F, ZWRITEENABLE=0),
             Clear(ZS, z=0.25, stencil=0x00)]
    s, d = render_d3d(scene)
    assert (s == 0x00).all() and (d == unit(0.25)).all()

    ctx = make_ctx(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    glemu.set_raise_errors(True)
    glClearStencil(0xFF)
    glClearDepth(1.0)
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glStencilMask(0x0F)
    glDepthMask(GL_FALSE)
    glClearStencil(0x00)
    glClearDepth(0.25)
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gs = np.asarray(glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_INT)).reshape(H, W)
    assert (gs == 0xF0).all() and (ctx.fb.depth_values() == DEPTH_MAX).all()


def test_rect_is_y_down_in_d3d_and_scissor_is_y_up_in_gl():
    """Clear2 rect (2, 3, 6, 5) covers rows 3 and 4 from the top; its twin glScissor(2,
    H - 5, 4, 2) covers GL rows H - 5 and H - 4 from the bottom: the same pixels."""
    s, _ = assert_twins_agree([CLEAR_ALL, Clear(D3DCLEAR_STENCIL, stencil=1, rects=((2, 3, 6, 5),))])
    assert [tuple(p) for p in np.argwhere(s)] == [(r, c) for r in (3, 4) for c in range(2, 6)]


def test_counting_after_rect_clears():
    """Counting over a stencil loaded by rect clears: clears and draws interleave."""
    scene = [CLEAR_ALL, Clear(D3DCLEAR_STENCIL, stencil=0xFE, rects=((0, 0, 32, 24),)),
             states(**COUNTING), quad(10.5, 10.5, 50.5, 40.5), quad(20.5, 5.5, 30.5, 45.5),
             Clear(D3DCLEAR_STENCIL, stencil=7, rects=((25, 0, 64, 12), (0, 44, 5, 48))),
             quad(0.25, 0.25, 62.75, 46.75)]
    s, _ = assert_twins_agree(scene)
    # 0xFE, two quads (wrapping to 0) and the last: 1; cleared to 7, then the last: 8;
    # 0xFE, one quad and the last: wraps to 0.
    assert s[15, 25] == 1 and s[1, 30] == 8 and s[20, 15] == 0
