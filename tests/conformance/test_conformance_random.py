"""Random scenes (hypothesis): clears, render states and pre-transformed lists, strips and
fans, drawn through both APIs and compared (conformance_twins.assert_twins_agree).

Vertices lie on the 1/256-pixel grid both rasterizers snap to, so both see exactly the
scene's positions, and a scene putting a pixel centre on an edge is rejected (`assume`):
there the fill rules differ on purpose (test_conformance_raster asserts how). Each draw
has one depth (a multiple of 1/16, exact in both APIs' arithmetic), so depth comparisons
between draws are exact ties or clear decisions, never a matter of rounding. Runs are
derandomized: the same examples every run.
"""
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from d3demu import *  # noqa: F401,F403

from conformance_twins import H, TL, W, Clear, assert_twins_agree, scene_ties, states

FUNCS = [D3DCMP_NEVER, D3DCMP_LESS, D3DCMP_EQUAL, D3DCMP_LESSEQUAL, D3DCMP_GREATER, D3DCMP_NOTEQUAL,
         D3DCMP_GREATEREQUAL, D3DCMP_ALWAYS]
OPS = [D3DSTENCILOP_KEEP, D3DSTENCILOP_ZERO, D3DSTENCILOP_REPLACE, D3DSTENCILOP_INCRSAT,
       D3DSTENCILOP_DECRSAT, D3DSTENCILOP_INVERT, D3DSTENCILOP_INCR, D3DSTENCILOP_DECR]
ZS = D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL

depths = st.integers(0, 16).map(lambda k: k / 16)
byte_values = st.one_of(st.sampled_from([0x00, 0x01, 0x7F, 0x80, 0xFE, 0xFF]), st.integers(0, 255))
masks = st.one_of(st.sampled_from([0xFFFFFFFF, 0xFF, 0x0F, 0xF0, 0x81, 0x01, 0x00]), st.integers(0, 0xFFFFFFFF))


def coordinate(limit):
    """A position on the 1/256 grid, a few pixels beyond the target on either side."""
    return st.integers(-4 * 256, (limit + 4) * 256).map(lambda v: v / 256)


@st.composite
def draws(draw):
    ptype = draw(st.sampled_from([D3DPT_TRIANGLELIST, D3DPT_TRIANGLESTRIP, D3DPT_TRIANGLEFAN]))
    n = 3 * draw(st.integers(1, 2)) if ptype == D3DPT_TRIANGLELIST else draw(st.integers(3, 7))
    z = draw(depths)
    return TL(ptype, tuple((draw(coordinate(W)), draw(coordinate(H)), z) for _ in range(n)))


# STENCILREF beyond 8 bits too: both sides clamp the same GLint.
refs = st.one_of(byte_values, st.sampled_from([0x100, 0x1FF, 0xFFFFFFFF, 0x80000000]))
STATE_VALUES = {
    "STENCILENABLE": st.sampled_from([1, 1, 1, 0]),
    "STENCILFUNC": st.sampled_from(FUNCS),
    "STENCILREF": refs,
    "STENCILMASK": masks,
    "STENCILWRITEMASK": masks,
    "STENCILFAIL": st.sampled_from(OPS),
    "STENCILZFAIL": st.sampled_from(OPS),
    "STENCILPASS": st.sampled_from(OPS),
    "ZENABLE": st.sampled_from([D3DZB_TRUE, D3DZB_TRUE, D3DZB_FALSE]),
    "ZFUNC": st.sampled_from(FUNCS),
    "ZWRITEENABLE": st.booleans().map(int),
    "CULLMODE": st.sampled_from([D3DCULL_NONE, D3DCULL_CW, D3DCULL_CCW]),
    "ZBIAS": st.integers(0, 3),
}
all_states = st.fixed_dictionaries(STATE_VALUES).map(lambda kw: states(**kw))
some_states = st.fixed_dictionaries({}, optional=STATE_VALUES).map(lambda kw: states(**kw))


@st.composite
def clears(draw):
    rects = draw(st.lists(st.tuples(st.integers(-4, W + 4), st.integers(-4, H + 4),
                                    st.integers(-4, W + 4), st.integers(-4, H + 4)), min_size=1, max_size=3))
    return Clear(draw(st.sampled_from([D3DCLEAR_ZBUFFER, D3DCLEAR_STENCIL, ZS])), z=draw(depths),
                 stencil=draw(byte_values), rects=tuple(rects))


@st.composite
def scenes(draw):
    """A full clear and a value for every state the twins translate, then draws, state
    changes and clears in any order."""
    first = [Clear(ZS, z=draw(depths), stencil=draw(byte_values)), draw(all_states)]
    steps = draw(st.lists(st.one_of(draws(), draws(), some_states, clears()), min_size=1, max_size=10))
    return first + steps


@settings(max_examples=200, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_random_scenes_agree(scene):
    assume(not scene_ties(scene))
    assert_twins_agree(scene)
