"""core/texture.py against plain numpy references: filtering with each wrap, mip level
selection per filter, the environment table and the fog factor."""
import math

import numpy as np
import pytest

from core import texture as T


def _pack(levels):
    offs = np.cumsum([0] + [a.shape[0] * a.shape[1] for a in levels[:-1]])
    table = np.array([(o, a.shape[1], a.shape[0], 0, 0) for o, a in zip(offs, levels)], np.int64)
    return np.concatenate([a.reshape(-1) for a in levels]).astype(np.float32), table


def _ref_level(img, s, t, linear, ws, wt, border):
    h, w = img.shape[:2]

    def coord(c, n, wrap):
        return c if wrap == T.REPEAT else min(max(c, 0.0), 1.0)

    def idx(i, n, wrap):
        if wrap == T.REPEAT:
            return i % n
        if wrap == T.CLAMP_TO_EDGE:
            return min(max(i, 0), n - 1)
        return i if 0 <= i < n else None

    s, t = coord(s, w, ws), coord(t, h, wt)
    if not linear:
        i = math.floor(s * w)
        j = math.floor(t * h)
        i = i % w if ws == T.REPEAT else min(max(i, 0), w - 1)
        j = j % h if wt == T.REPEAT else min(max(j, 0), h - 1)
        return img[j, i]
    u, v = s * w - 0.5, t * h - 0.5
    i0, j0 = math.floor(u), math.floor(v)
    a, b = u - i0, v - j0
    out = np.zeros(4)
    for di, wa in ((0, 1 - a), (1, a)):
        for dj, wb in ((0, 1 - b), (1, b)):
            ii, jj = idx(i0 + di, w, ws), idx(j0 + dj, h, wt)
            texel = border if ii is None or jj is None else img[jj, ii]
            out += wa * wb * np.asarray(texel)
    return out


@pytest.mark.parametrize("wrap", [T.REPEAT, T.CLAMP, T.CLAMP_TO_EDGE])
@pytest.mark.parametrize("linear", [False, True])
def test_sample_level(wrap, linear):
    rng = np.random.default_rng(0)
    img = rng.random((4, 8, 4)).astype(np.float32)
    tex, lv = _pack([img])
    border = np.array([0.1, 0.2, 0.3, 0.4])
    out = np.zeros(4)
    for s, t in rng.uniform(-1.5, 2.5, (300, 2)):
        T.sample_level(tex, lv, 0, s, t, linear, wrap, wrap, border, out)
        assert np.allclose(out, _ref_level(img, s, t, linear, wrap, wrap, border), atol=1e-6), (s, t)


def test_mip_selection():
    levels = [np.full((8 >> k, 8 >> k, 4), k / 10, np.float32) for k in range(4)]
    tex, lv = _pack(levels)
    out, tmp = np.zeros(4), np.zeros(4)
    border = np.zeros(4)

    def at(lam, min_f, mag_f=T.LINEAR):
        T.sample(tex, lv, 4, 0.3, 0.3, lam, min_f, mag_f, T.REPEAT, T.REPEAT, border, out, tmp)
        return out[0] * 10
    assert at(-1, T.NEAREST_MIPMAP_NEAREST) == pytest.approx(0)
    # c = 0.5 with LINEAR magnification and NEAREST_MIPMAP_*: lam 0.4 is still magnified
    assert at(0.4, T.NEAREST_MIPMAP_NEAREST) == pytest.approx(0)
    assert at(1.4, T.NEAREST_MIPMAP_NEAREST) == pytest.approx(1)     # ceil(1.9) - 1
    assert at(1.6, T.NEAREST_MIPMAP_NEAREST) == pytest.approx(2)
    assert at(9, T.LINEAR_MIPMAP_NEAREST) == pytest.approx(3)        # clamped to the last level
    assert at(1.25, T.NEAREST_MIPMAP_LINEAR) == pytest.approx(1.25)
    assert at(2.5, T.LINEAR_MIPMAP_LINEAR) == pytest.approx(2.5)
    assert at(3.5, T.LINEAR_MIPMAP_LINEAR) == pytest.approx(3)
    assert at(5, T.LINEAR) == pytest.approx(0)                       # no mipmaps: level 0


def test_fog_factor():
    r, g, b = T.fog_blend(T.FOG_LINEAR, 3.0, 1.0, 1.0, 5.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0)
    assert (r, g, b) == pytest.approx((0.5, 0.5, 0.0))
    r, _, _ = T.fog_blend(T.FOG_EXP, 2.0, 0.5, 0, 1, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    assert r == pytest.approx(math.exp(-1.0))
    r, _, _ = T.fog_blend(T.FOG_EXP2, 2.0, 0.5, 0, 1, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    assert r == pytest.approx(math.exp(-1.0))
    r, _, _ = T.fog_blend(T.FOG_LINEAR, -3.0, 1.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0)
    assert r == pytest.approx(0.5)                                   # f clamped to 1


def test_env_intensity_blend():
    t = np.array([0.25, 0.25, 0.25, 0.25])
    env = np.array([1.0, 0.0, 0.0, 1.0])
    r, g, b, a = T.tex_env(T.BLEND, T.BASE_INTENSITY, 0.5, 0.5, 0.5, 0.5, t, env)
    assert (r, g, b, a) == pytest.approx((0.625, 0.375, 0.375, 0.625))


def _ref_bordered(stored, s, t, linear, wrap):
    """The reference for an image with a border of 1: the inner image as _ref_level sees
    it, except that CLAMP's LINEAR neighbours outside it are the border texels."""
    inner = stored[1:-1, 1:-1]
    if wrap != T.CLAMP or not linear:
        return _ref_level(inner, s, t, linear, wrap, wrap, None)
    h, w = inner.shape[:2]
    s, t = min(max(s, 0.0), 1.0), min(max(t, 0.0), 1.0)
    u, v = s * w - 0.5 + 1, t * h - 0.5 + 1        # stored coordinates
    i0, j0 = math.floor(u), math.floor(v)
    a, b = u - i0, v - j0
    return ((1 - a) * (1 - b) * stored[j0, i0] + a * (1 - b) * stored[j0, i0 + 1]
            + (1 - a) * b * stored[j0 + 1, i0] + a * b * stored[j0 + 1, i0 + 1])


@pytest.mark.parametrize("wrap", [T.REPEAT, T.CLAMP, T.CLAMP_TO_EDGE])
@pytest.mark.parametrize("linear", [False, True])
def test_sample_level_with_border(wrap, linear):
    rng = np.random.default_rng(2)
    stored = rng.random((6, 10, 4)).astype(np.float32)        # 4 x 8 inside a border of 1
    tex = stored.reshape(-1)
    lv = np.array([(0, 8, 4, 1, 0)], np.int64)
    border_color = np.array([9.0, 9.0, 9.0, 9.0])          # must never be read with a border
    out = np.zeros(4)
    for s, t in rng.uniform(-1.5, 2.5, (300, 2)):
        T.sample_level(tex, lv, 0, s, t, linear, wrap, wrap, border_color, out)
        assert np.allclose(out, _ref_bordered(stored, s, t, linear, wrap), atol=1e-6), (s, t)


@pytest.mark.parametrize("border", [0, 1])
@pytest.mark.parametrize("wrap", [T.REPEAT, T.CLAMP, T.CLAMP_TO_EDGE])
def test_one_d_ignores_t(border, wrap):
    """A 1D level (one row, border texels only at its ends): t and wrap_t never matter."""
    rng = np.random.default_rng(3)
    row = rng.random((1, 8 + 2 * border, 4)).astype(np.float32)
    lv = np.array([(0, 8, 1, border, 1)], np.int64)
    bc = np.array([0.5, 0.25, 0.75, 1.0])
    out, ref = np.zeros(4), np.zeros(4)
    for s in rng.uniform(-1.5, 2.5, 50):
        T.sample_level(row.reshape(-1), lv, 0, s, 0.5, True, wrap, T.REPEAT, bc, ref)
        for t in (-7.3, 0.0, 0.99, 1.0, 3.6):
            for wrap_t in (T.REPEAT, T.CLAMP, T.CLAMP_TO_EDGE):
                T.sample_level(row.reshape(-1), lv, 0, s, t, True, wrap, wrap_t, bc, out)
                assert np.allclose(out, ref), (s, t, wrap_t)
