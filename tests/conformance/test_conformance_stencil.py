"""Stencil functions, ops and masks: one DX6 scene drawn through d3demu and its GL twin
through glemu, buffers compared (conformance_twins), and both checked against a numpy
model of the stencil rules, so that two renderers wrong in the same way still fail.

The scene: eight vertical bands of stencil values set by Clear2 rects, the lower half of
the depth buffer cleared nearer (0.25) than the upper half (1.0), then one quad over the
whole target at sz 0.5 with ZFUNC LESS. So each band meets each outcome: stencil fail,
depth fail (lower half), depth pass (upper half). The quad's edges lie between pixel
centres (no fill-rule ties).
"""
import numpy as np
import pytest

from d3demu import *  # noqa: F401,F403

from conformance_twins import CLEAR_ALL, H, TL, W, Clear, assert_twins_agree, states

BANDS = [0x00, 0x01, 0x7F, 0x80, 0xFE, 0xFF, 0x5A, 0xA5]
BAND_W = W // len(BANDS)
NEAR_ROW = H // 2           # rows from here down have depth 0.25 (the quad fails LESS there)

FUNCS = [D3DCMP_NEVER, D3DCMP_LESS, D3DCMP_EQUAL, D3DCMP_LESSEQUAL, D3DCMP_GREATER, D3DCMP_NOTEQUAL,
         D3DCMP_GREATEREQUAL, D3DCMP_ALWAYS]
OPS = [D3DSTENCILOP_KEEP, D3DSTENCILOP_ZERO, D3DSTENCILOP_REPLACE, D3DSTENCILOP_INCRSAT,
       D3DSTENCILOP_DECRSAT, D3DSTENCILOP_INVERT, D3DSTENCILOP_INCR, D3DSTENCILOP_DECR]
OP_NAMES = {v: k for k, v in globals().items() if k.startswith("D3DSTENCILOP_")}
FUNC_NAMES = {v: k for k, v in globals().items() if k.startswith("D3DCMP_")}


def full_quad(z=0.5):
    """The whole target, corners on pixel edges (-0.5 .. W - 0.5 in D3D's integer-centred screen)."""
    x0, y0, x1, y1 = -0.5, -0.5, W - 0.5, H - 0.5
    return TL(D3DPT_TRIANGLELIST, ((x0, y0, z), (x1, y0, z), (x0, y1, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)))


def band_setup():
    steps = [CLEAR_ALL]
    for k, v in enumerate(BANDS):
        steps.append(Clear(D3DCLEAR_STENCIL, stencil=v, rects=((k * BAND_W, 0, (k + 1) * BAND_W, H),)))
    steps.append(Clear(D3DCLEAR_ZBUFFER, z=0.25, rects=((0, NEAR_ROW, W, H),)))
    return steps


def band_pattern():
    s = np.repeat(np.array(BANDS, np.int64), BAND_W)[None, :].repeat(H, axis=0)
    depth_pass = np.zeros((H, W), bool)
    depth_pass[:NEAR_ROW] = True
    return s, depth_pass


# ---------------------------------------------------------------- the model (DX6 SDK's words)

CMP = {D3DCMP_NEVER: lambda r, s: np.zeros_like(s, bool), D3DCMP_LESS: lambda r, s: r < s,
       D3DCMP_EQUAL: lambda r, s: r == s, D3DCMP_LESSEQUAL: lambda r, s: r <= s,
       D3DCMP_GREATER: lambda r, s: r > s, D3DCMP_NOTEQUAL: lambda r, s: r != s,
       D3DCMP_GREATEREQUAL: lambda r, s: r >= s, D3DCMP_ALWAYS: lambda r, s: np.ones_like(s, bool)}


def clamped_ref(ref, bits=8):
    """STENCILREF as Wine hands it to GL (a GLint, clamped to the stencil range)."""
    ref = ref - (1 << 32) if ref & 0x80000000 else ref
    return min(max(ref, 0), (1 << bits) - 1)


def op_model(op, s, ref):
    return {D3DSTENCILOP_KEEP: s, D3DSTENCILOP_ZERO: np.zeros_like(s),
            D3DSTENCILOP_REPLACE: np.full_like(s, clamped_ref(ref)),
            D3DSTENCILOP_INCRSAT: np.minimum(s + 1, 255), D3DSTENCILOP_DECRSAT: np.maximum(s - 1, 0),
            D3DSTENCILOP_INVERT: ~s & 255, D3DSTENCILOP_INCR: (s + 1) & 255,
            D3DSTENCILOP_DECR: (s - 1) & 255}[op]


def stencil_model(s, depth_pass, func, ref, mask, wmask, sfail, zfail, zpass):
    """The stencil after one fragment per pixel: test (ref & mask) FUNC (stored & mask),
    then the op of the outcome, written through the write mask."""
    passed = CMP[func](clamped_ref(ref) & mask, s & mask)
    new = np.where(~passed, op_model(sfail, s, ref),
                   np.where(depth_pass, op_model(zpass, s, ref), op_model(zfail, s, ref)))
    wmask &= 255
    return (s & ~wmask & 255) | (new & wmask)


def run(func, ref, mask, wmask, sfail, zfail, zpass):
    scene = band_setup() + [
        states(STENCILENABLE=1, STENCILFUNC=func, STENCILREF=ref, STENCILMASK=mask, STENCILWRITEMASK=wmask,
               STENCILFAIL=sfail, STENCILZFAIL=zfail, STENCILPASS=zpass, ZFUNC=D3DCMP_LESS,
               CULLMODE=D3DCULL_NONE),
        full_quad()]
    got, _ = assert_twins_agree(scene)
    s, depth_pass = band_pattern()
    expected = stencil_model(s, depth_pass, func, ref, mask, wmask, sfail, zfail, zpass)
    assert np.array_equal(got, expected), f"both APIs agree, but not with the model: {np.argwhere(got != expected)[:5]}"
    return got


def test_band_setup_loads_what_the_model_assumes():
    """The pattern through Clear2 rects and its glScissor twin (nothing drawn)."""
    got, depth = assert_twins_agree(band_setup())
    s, depth_pass = band_pattern()
    assert np.array_equal(got, s)
    assert (depth[depth_pass] == 0xFFFFFF).all() and (depth[~depth_pass] == round(0.25 * 0xFFFFFF)).all()


@pytest.mark.parametrize("func", FUNCS, ids=lambda f: FUNC_NAMES[f])
@pytest.mark.parametrize("ref", [0x00, 0x7F, 0x80, 0xFF])
@pytest.mark.parametrize("mask", [0xFFFFFFFF, 0x0F, 0xF0, 0x81])
def test_every_stencil_func(func, ref, mask):
    """INVERT on stencil fail, DECR (wrap) on depth fail, INCR (wrap) on pass: every
    outcome leaves a different value, for every band, reference and value mask."""
    run(func, ref, mask, 0xFFFFFFFF, D3DSTENCILOP_INVERT, D3DSTENCILOP_DECR, D3DSTENCILOP_INCR)


@pytest.mark.parametrize("slot", ["fail", "zfail", "pass"])
@pytest.mark.parametrize("op", OPS, ids=lambda o: OP_NAMES[o])
def test_every_stencil_op_in_every_slot(slot, op):
    """Each op in each outcome slot, the other two slots holding other ops (so an op
    applied in the wrong slot shows). STENCILFUNC LESS with REF 0x80 fails on the bands
    0x00..0x80 and 0x5A and passes on 0xFE, 0xFF, 0xA5: saturation and wrap at both ends."""
    i = OPS.index(op)
    others = [OPS[(i + 3) % 8], OPS[(i + 5) % 8]]
    ops = {"fail": [op] + others, "zfail": [others[0], op, others[1]], "pass": others + [op]}[slot]
    run(D3DCMP_LESS, 0x80, 0xFFFFFFFF, 0xFFFFFFFF, *ops)


@pytest.mark.parametrize("op", OPS[1:], ids=lambda o: OP_NAMES[o])
@pytest.mark.parametrize("wmask", [0x00, 0x01, 0x0F, 0xF0, 0x81, 0xFFFFFF00, 0xFFFFFFFF])
def test_stencil_write_mask(op, wmask):
    """STENCILWRITEMASK = glStencilMask: only the mask's bits change, whatever the op."""
    run(D3DCMP_ALWAYS, 0x3C, 0xFFFFFFFF, wmask, op, op, op)


@pytest.mark.parametrize("ref", [0x1FF, 0xFFFFFFFF, 0x80000000, 0x100])
def test_reference_out_of_range(ref):
    """A STENCILREF beyond 8 bits: both sides see the same GLint (0xFFFFFFFF is -1) and
    clamp it to 0..255, for the comparison and for REPLACE."""
    run(D3DCMP_EQUAL, ref, 0xFFFFFFFF, 0xFFFFFFFF, D3DSTENCILOP_REPLACE, D3DSTENCILOP_KEEP, D3DSTENCILOP_INVERT)
    run(D3DCMP_GREATEREQUAL, ref, 0xFFFFFFFF, 0xFFFFFFFF, D3DSTENCILOP_INCR, D3DSTENCILOP_REPLACE, D3DSTENCILOP_REPLACE)


def test_stencil_disabled_changes_nothing():
    """STENCILENABLE FALSE: ops set but no stencil writes in either API."""
    scene = band_setup() + [
        states(STENCILENABLE=0, STENCILFAIL=D3DSTENCILOP_ZERO, STENCILZFAIL=D3DSTENCILOP_ZERO,
               STENCILPASS=D3DSTENCILOP_ZERO, ZFUNC=D3DCMP_LESS, CULLMODE=D3DCULL_NONE),
        full_quad()]
    got, _ = assert_twins_agree(scene)
    assert np.array_equal(got, band_pattern()[0])


def test_sequences_of_draws_accumulate():
    """Several draws under changing states: counting (INCR), then an EQUAL-masked
    INVERT, then DECRSAT below the reference: each result feeds the next draw's test."""
    scene = band_setup() + [
        states(STENCILENABLE=1, STENCILFUNC=D3DCMP_ALWAYS, STENCILPASS=D3DSTENCILOP_INCR,
               STENCILZFAIL=D3DSTENCILOP_INCRSAT, ZFUNC=D3DCMP_LESS, CULLMODE=D3DCULL_NONE),
        full_quad(), full_quad(0.1),
        states(STENCILFUNC=D3DCMP_EQUAL, STENCILREF=0x01, STENCILMASK=0x03, STENCILPASS=D3DSTENCILOP_INVERT,
               STENCILZFAIL=D3DSTENCILOP_INVERT, STENCILFAIL=D3DSTENCILOP_KEEP, ZFUNC=D3DCMP_ALWAYS),
        full_quad(),
        states(STENCILFUNC=D3DCMP_GREATER, STENCILREF=0x80, STENCILMASK=0xFF, STENCILPASS=D3DSTENCILOP_DECRSAT,
               STENCILWRITEMASK=0x7F),
        full_quad(), full_quad()]
    got, _ = assert_twins_agree(scene)
    s, depth_pass = band_pattern()
    # First quad at 0.5: LESS passes only in the upper half; the second at 0.1 everywhere.
    s = stencil_model(s, depth_pass, D3DCMP_ALWAYS, 0, 0xFF, 0xFF, D3DSTENCILOP_KEEP, D3DSTENCILOP_INCRSAT,
                      D3DSTENCILOP_INCR)
    s = stencil_model(s, np.ones_like(depth_pass), D3DCMP_ALWAYS, 0, 0xFF, 0xFF, D3DSTENCILOP_KEEP,
                      D3DSTENCILOP_INCRSAT, D3DSTENCILOP_INCR)
    everywhere = np.ones_like(depth_pass)
    s = stencil_model(s, everywhere, D3DCMP_EQUAL, 0x01, 0x03, 0xFF, D3DSTENCILOP_KEEP, D3DSTENCILOP_INVERT,
                      D3DSTENCILOP_INVERT)
    for _ in range(2):
        s = stencil_model(s, everywhere, D3DCMP_GREATER, 0x80, 0xFF, 0x7F, D3DSTENCILOP_KEEP, D3DSTENCILOP_INVERT,
                          D3DSTENCILOP_DECRSAT)
    assert np.array_equal(got, s)
