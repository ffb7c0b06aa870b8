"""Texture sampling, texture environment and fog for one fragment (GL 1.1 3.8, 3.9, 3.10).

The bound texture reaches the kernels as two plain arrays: `tex`, float32 RGBA texels
of every mip level one after another (row-major, rows bottom-up as GL's t), and `levels`,
int64 rows (offset in texels, width, height, border, one_d) per level. Width and height
are the image's without its border; a level with border 1 stores (width + 2) texels per
row and (height + 2) rows (one row for a 1D texture), border texels included. Texels
already hold the base internal format's components expanded to RGBA (luminance in r, g,
b; missing alpha 1). The sampler state (filters, wraps, environment, fog) is read from
core/state.py slots. A 1D texture (one_d = 1) is a 2D texture of height 1 whose t is
ignored: sampling and the level of detail use s alone (GL 1.1 3.8).

Coordinates: u = s * width (texel units), texel i covers [i, i + 1). NEAREST takes
floor(u); LINEAR blends the texels around u - 1/2. Wraps: REPEAT takes indices modulo
the size; CLAMP_TO_EDGE clamps indices; CLAMP (GL 1.x) clamps s to [0, 1] and lets
LINEAR reach texels -1 and width: the border texels when the image has a border, else
the border colour (as llvmpipe, which blends with the border colour there).
"""
import math

import numpy as np
from numba import njit

from . import state as S

# Filters (GL_TEXTURE_MIN_FILTER / MAG_FILTER).
NEAREST, LINEAR = 0, 1
NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST = 2, 3
NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR = 4, 5
# Wraps.
REPEAT, CLAMP, CLAMP_TO_EDGE = 0, 1, 2
# Texture environment modes.
MODULATE, DECAL, REPLACE, BLEND = 0, 1, 2, 3
# Base internal formats (GL 1.1 table 3.15).
BASE_ALPHA, BASE_LUMINANCE, BASE_LUMINANCE_ALPHA, BASE_INTENSITY, BASE_RGB, BASE_RGBA = range(6)
# Fog modes.
FOG_LINEAR, FOG_EXP, FOG_EXP2 = 0, 1, 2


def empty_texture():
    """The arrays passed when no texture is used (keeps the kernel signatures fixed)."""
    return np.zeros(4, np.float32), np.zeros((1, 5), np.int64)


@njit(cache=True, inline='always')
def _wrap_index(i, n, wrap):
    """The texel index for LINEAR's neighbour i: CLAMP keeps -1 and n (border texels)."""
    if wrap == REPEAT:
        return i % n
    if wrap == CLAMP:
        return min(max(i, -1), n)
    return min(max(i, 0), n - 1)


@njit(cache=True)
def _texel(tex, off, w, h, b, bt, i, j, c, border):
    """Component c of texel (i, j), -1 <= i <= w, -1 <= j <= h; with no border there (b, bt
    = 0) a texel outside the image is the border colour."""
    if (b == 0 and (i < 0 or i >= w)) or (bt == 0 and (j < 0 or j >= h)):
        return border[c]
    return tex[4 * (off + (j + bt) * (w + 2 * b) + i + b) + c]


@njit(cache=True)
def sample_level(tex, levels, lev, s, t, linear, wrap_s, wrap_t, border, out):
    """Sample one mip level at (s, t) with NEAREST or LINEAR into out[0:4]."""
    off = levels[lev, 0]
    w = levels[lev, 1]
    h = levels[lev, 2]
    b = levels[lev, 3]
    bt = b
    if levels[lev, 4] != 0:
        # 1D: one row, no border rows; t must not matter.
        t = 0.5
        wrap_t = REPEAT
        bt = 0
    if wrap_s != REPEAT:
        s = min(max(s, 0.0), 1.0)
    if wrap_t != REPEAT:
        t = min(max(t, 0.0), 1.0)
    u = s * w
    v = t * h
    if not linear:
        i = np.int64(math.floor(u))
        j = np.int64(math.floor(v))
        # NEAREST never reads the border: s = 1 under CLAMP is the last texel.
        i = i % w if wrap_s == REPEAT else min(max(i, 0), w - 1)
        j = j % h if wrap_t == REPEAT else min(max(j, 0), h - 1)
        for c in range(4):
            out[c] = tex[4 * (off + (j + bt) * (w + 2 * b) + i + b) + c]
        return
    u -= 0.5
    v -= 0.5
    fi = math.floor(u)
    fj = math.floor(v)
    a = u - fi
    bb = v - fj
    i0 = _wrap_index(np.int64(fi), w, wrap_s)
    i1 = _wrap_index(np.int64(fi) + 1, w, wrap_s)
    j0 = _wrap_index(np.int64(fj), h, wrap_t)
    j1 = _wrap_index(np.int64(fj) + 1, h, wrap_t)
    for c in range(4):
        t00 = _texel(tex, off, w, h, b, bt, i0, j0, c, border)
        t10 = _texel(tex, off, w, h, b, bt, i1, j0, c, border)
        t01 = _texel(tex, off, w, h, b, bt, i0, j1, c, border)
        t11 = _texel(tex, off, w, h, b, bt, i1, j1, c, border)
        out[c] = (1 - a) * (1 - bb) * t00 + a * (1 - bb) * t10 + (1 - a) * bb * t01 + a * bb * t11


@njit(cache=True)
def sample(tex, levels, nlev, s, t, lam, min_f, mag_f, wrap_s, wrap_t, border, out, tmp):
    """The texture value at (s, t) for level-of-detail lam (log2 of texels per pixel)."""
    # Magnification when lam <= c (GL 1.1 3.8.6): c = 0.5 for mag LINEAR with a
    # NEAREST_MIPMAP_* minification filter, else 0.
    c = 0.5 if (mag_f == LINEAR and (min_f == NEAREST_MIPMAP_NEAREST or min_f == NEAREST_MIPMAP_LINEAR)) else 0.0
    if lam <= c:
        sample_level(tex, levels, 0, s, t, mag_f == LINEAR, wrap_s, wrap_t, border, out)
        return
    if min_f == NEAREST or min_f == LINEAR:
        sample_level(tex, levels, 0, s, t, min_f == LINEAR, wrap_s, wrap_t, border, out)
        return
    q = nlev - 1
    lin = min_f == LINEAR_MIPMAP_NEAREST or min_f == LINEAR_MIPMAP_LINEAR
    if min_f == NEAREST_MIPMAP_NEAREST or min_f == LINEAR_MIPMAP_NEAREST:
        # d = ceil(lam + 1/2) - 1, clamped to the last level.
        d = min(max(np.int64(math.ceil(lam + 0.5)) - 1, 0), q)
        sample_level(tex, levels, d, s, t, lin, wrap_s, wrap_t, border, out)
        return
    d1 = np.int64(math.floor(lam))
    if d1 >= q:
        sample_level(tex, levels, q, s, t, lin, wrap_s, wrap_t, border, out)
        return
    f = lam - d1
    sample_level(tex, levels, d1, s, t, lin, wrap_s, wrap_t, border, out)
    sample_level(tex, levels, d1 + 1, s, t, lin, wrap_s, wrap_t, border, tmp)
    for k in range(4):
        out[k] = (1 - f) * out[k] + f * tmp[k]


@njit(cache=True)
def tex_env(mode, base, r, g, b, a, t, env):
    """GL 1.1 table 3.18/3.19: the fragment colour (r, g, b, a) combined with the texture
    value t[0:4] of a texture of base format `base`, under environment colour env[0:4]."""
    has_rgb = base != BASE_ALPHA
    has_a = base == BASE_ALPHA or base == BASE_LUMINANCE_ALPHA or base == BASE_INTENSITY or base == BASE_RGBA
    tr, tg, tb, ta = t[0], t[1], t[2], t[3]
    if mode == REPLACE:
        if has_rgb:
            r, g, b = tr, tg, tb
        if has_a:
            a = ta
    elif mode == MODULATE:
        if has_rgb:
            r, g, b = r * tr, g * tg, b * tb
        if has_a:
            a = a * ta
    elif mode == DECAL:
        # Defined for RGB and RGBA only (others undefined: left unchanged, as Mesa).
        if base == BASE_RGB:
            r, g, b = tr, tg, tb
        elif base == BASE_RGBA:
            r = r * (1 - ta) + tr * ta
            g = g * (1 - ta) + tg * ta
            b = b * (1 - ta) + tb * ta
    else:   # BLEND
        if has_rgb:
            r = r * (1 - tr) + env[0] * tr
            g = g * (1 - tg) + env[1] * tg
            b = b * (1 - tb) + env[2] * tb
        if base == BASE_INTENSITY:
            a = a * (1 - ta) + env[3] * ta
        elif has_a:
            a = a * ta
    return r, g, b, a


@njit(cache=True)
def fog_blend(mode, z, density, start, end, fr, fg, fb, r, g, b):
    """GL 1.1 3.10: C = f * C_r + (1 - f) * C_f, f from the fog coordinate z, clamped to [0, 1]."""
    if mode == FOG_LINEAR:
        f = (end - z) / (end - start) if end != start else 1.0
    elif mode == FOG_EXP:
        f = math.exp(-density * z)
    else:
        dz = density * z
        f = math.exp(-dz * dz)
    f = min(max(f, 0.0), 1.0)
    return f * r + (1 - f) * fr, f * g + (1 - f) * fg, f * b + (1 - f) * fb


@njit(cache=True)
def texture_fog_fragment(i, j, tri_f, t, attr, r, g, b, a, ist, fst, tex, levels, out, tmp):
    """Texturing then fog for the fragment at pixel (i, j) of triangle record t, whose
    interpolated attributes are attr. Plane columns of attribute a start at 6 + 3a."""
    if ist[S.I_TEXTURE] != 0:
        tc = ist[S.I_TEX_COL]
        bs = 6 + 3 * tc
        bt = bs + 3
        bq = bt + 3
        # s = S/Q with S, Q the planes of s/w and q/w: 1/w cancels.
        ns = tri_f[t, bs] + tri_f[t, bs + 1] * i + tri_f[t, bs + 2] * j
        nt = tri_f[t, bt] + tri_f[t, bt + 1] * i + tri_f[t, bt + 2] * j
        nq = tri_f[t, bq] + tri_f[t, bq + 1] * i + tri_f[t, bq + 2] * j
        # q = 0 (a direction, not a point) has no texel: the spec leaves it open; taking
        # s = t = 0 keeps Numba's float division from raising ZeroDivisionError.
        inv_q = 1.0 / nq if nq != 0.0 else 0.0
        s = ns * inv_q
        tt = nt * inv_q
        w0 = levels[0, 1]
        h0 = levels[0, 2]
        # Level of detail from the exact derivatives of s and t in x and y.
        dsdx = (tri_f[t, bs + 1] - s * tri_f[t, bq + 1]) * inv_q * w0
        dsdy = (tri_f[t, bs + 2] - s * tri_f[t, bq + 2]) * inv_q * w0
        dtdx = (tri_f[t, bt + 1] - tt * tri_f[t, bq + 1]) * inv_q * h0
        dtdy = (tri_f[t, bt + 2] - tt * tri_f[t, bq + 2]) * inv_q * h0
        if levels[0, 4] != 0:
            dtdx = dtdy = 0.0      # 1D: rho from s alone
        rho2 = max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy)
        lam = 0.5 * math.log2(rho2) if rho2 > 0 else -1e30
        border = fst[S.F_TEX_BORDER:S.F_TEX_BORDER + 4]
        sample(tex, levels, ist[S.I_TEX_LEVELS], s, tt, lam, ist[S.I_TEX_MIN_FILTER], ist[S.I_TEX_MAG_FILTER],
               ist[S.I_TEX_WRAP_S], ist[S.I_TEX_WRAP_T], border, out, tmp)
        r, g, b, a = tex_env(ist[S.I_TEX_ENV_MODE], ist[S.I_TEX_BASE], r, g, b, a, out,
                             fst[S.F_TEX_ENV_COLOR:S.F_TEX_ENV_COLOR + 4])
    if ist[S.I_FOG] != 0:
        z = attr[ist[S.I_FOG_COL]]
        r, g, b = fog_blend(ist[S.I_FOG_MODE], z, fst[S.F_FOG_DENSITY], fst[S.F_FOG_START], fst[S.F_FOG_END],
                            fst[S.F_FOG_COLOR], fst[S.F_FOG_COLOR + 1], fst[S.F_FOG_COLOR + 2], r, g, b)
    return r, g, b, a
