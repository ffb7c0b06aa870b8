"""The vectorised colour span (core/color_span.py) against the one-fragment-at-a-time
colour path it replaces, byte for byte: random perspective triangles with smooth and flat
colours, with and without the depth test deciding survivors, with and without alpha
writes, blended or not. The logic op COPY writes the same bytes through
fragment.color_update, so it is the twin without blending; with blending, a polygon
stipple of all ones sends every fragment through fragment.shade_fragment instead."""
import numpy as np
import pytest

from core import codes as C
from core import pipeline, profiles
from core import state as S
from core.framebuffer import Framebuffer

W, H = 97, 61


def _scene(seed):
    """Clip-space triangles that overlap, cross the edges and carry colours beyond [0, 1]."""
    rng = np.random.default_rng(seed)
    n = 60
    w = rng.uniform(0.3, 4.0, (3 * n, 1))
    clip = np.hstack([rng.uniform(-1.3, 1.3, (3 * n, 2)) * w, rng.uniform(-0.9, 0.9, (3 * n, 1)) * w, w])
    attrs = rng.uniform(-0.2, 1.2, (3 * n, 4))
    tris = np.arange(3 * n, dtype=np.int32).reshape(n, 3)
    return clip, attrs, tris, tris[:, 2].copy()


def _draw(seed, logic, cmask, depth, flat, profile, blend=None, stipple=False):
    fb = Framebuffer(W, H, alpha_bits=8)
    fb.colors[0][...] = 77
    if blend is not None:
        fb.colors[0][...] = np.random.default_rng(seed + 100).integers(0, 256, fb.colors[0].shape)
    st = S.PipelineState()
    i = st.i
    if blend is not None:
        i[S.I_BLEND] = 1
        i[S.I_BLEND_SRC_RGB], i[S.I_BLEND_DST_RGB], i[S.I_BLEND_SRC_A], i[S.I_BLEND_DST_A] = blend
        st.f[S.F_BLEND_COLOR:S.F_BLEND_COLOR + 4] = (0.2, 0.55, 0.9, 0.35)
    i[S.I_POLY_STIPPLE] = int(stipple)
    i[S.I_RECT_X1], i[S.I_RECT_Y1] = W, H
    st.f[S.F_VP_W], st.f[S.F_VP_H] = W, H
    i[S.I_LOGIC_OP] = logic
    i[S.I_COLOR_WRITE] = cmask
    i[S.I_DEPTH_TEST] = depth
    i[S.I_FLAT] = flat
    i[S.I_PROFILE] = profile
    pipeline.clear(fb, fb.colors[0], (0, 0, W, H), depth=1.0, stencil=0)
    clip, attrs, tris, prov = _scene(seed)
    pipeline.draw_triangles(fb, st, fb.colors[0], clip, attrs, tris, prov)
    return fb.colors[0]


@pytest.mark.parametrize("profile", list(profiles.CODES.values()))
@pytest.mark.parametrize("cmask", [C.WRITE_R | C.WRITE_G | C.WRITE_B, 15])
@pytest.mark.parametrize("depth", [0, 1])
@pytest.mark.parametrize("flat", [0, 1])
def test_color_span_writes_the_bytes_of_the_fragment_path(profile, cmask, depth, flat):
    for seed in range(3):
        span = _draw(seed, C.LOGIC_OFF, cmask, depth, flat, profile)
        twin = _draw(seed, C.LOGIC_COPY, cmask, depth, flat, profile)
        assert (span != 77).any(axis=2).mean() > 0.3          # the scene covers the window
        diff = np.argwhere((span != twin).any(axis=2))
        assert len(diff) == 0, f"seed {seed}: {len(diff)} pixels differ, first {diff[:3].tolist()}"
        if cmask != 15:
            assert (span[..., 3] == 77).all()


BLENDS = [(C.BF_SRC_ALPHA, C.BF_ONE_MINUS_SRC_ALPHA) * 2, (C.BF_ONE, C.BF_ONE) * 2,
          (C.BF_ZERO, C.BF_SRC_COLOR, C.BF_ONE, C.BF_ZERO), (C.BF_DST_COLOR, C.BF_ZERO) * 2,
          (C.BF_ONE_MINUS_DST_ALPHA, C.BF_DST_ALPHA, C.BF_SRC_ALPHA, C.BF_ONE_MINUS_DST_COLOR),
          (C.BF_CONSTANT_COLOR, C.BF_ONE_MINUS_CONSTANT_ALPHA, C.BF_CONSTANT_ALPHA, C.BF_ONE_MINUS_CONSTANT_COLOR),
          (C.BF_ONE_MINUS_SRC_COLOR, C.BF_ONE_MINUS_DST_COLOR) * 2]


@pytest.mark.parametrize("blend", BLENDS, ids=lambda b: "-".join(map(str, b)))
@pytest.mark.parametrize("cmask, depth, profile", [(15, 1, profiles.EXACT), (7, 0, profiles.EXACT),
                                                   (15, 0, profiles.FAST)])
def test_blended_color_span_writes_the_bytes_of_the_fragment_path(blend, cmask, depth, profile):
    """(The fast profile's depth differs from the fragment path's by design: compared
    without the depth test.)"""
    for seed in range(2):
        span = _draw(seed, C.LOGIC_OFF, cmask, depth, 0, profile, blend=blend)
        twin = _draw(seed, C.LOGIC_OFF, cmask, depth, 0, profile, blend=blend, stipple=True)
        diff = np.argwhere((span != twin).any(axis=2))
        assert len(diff) == 0, f"seed {seed}: {len(diff)} pixels differ, first {diff[:3].tolist()}"
