"""DX6 fog: table (pixel) fog on the device depth, or vertex fog through the specular alpha.

- FOGTABLEMODE LINEAR/EXP/EXP2: the fog coordinate is the window depth z (0..1), with
  FOGTABLESTART/END/DENSITY in that range (the DX6 SDK's device-space table fog). Core
  interpolates it with the vertex attributes, perspective-correct, where a table lookup of
  the per-pixel z would interpolate it linearly in the screen; the two agree where the
  depth varies little across a triangle.
- FOGTABLEMODE NONE: vertex fog. A pre-transformed or unlit vertex brings its fog factor
  in the specular colour's alpha (1: no fog); for untransformed vertices, D3DLIGHTSTATE_FOGMODE
  computes it from the eye-space z with the same start, end and density.
Either way the colour becomes f C + (1 - f) FOGCOLOR.
"""
import numpy as np

from core import state as S
from core import texture as T

from . import constants as K
from .renderstates import _f32

_MODES = {K.D3DFOG_LINEAR: T.FOG_LINEAR, K.D3DFOG_EXP: T.FOG_EXP, K.D3DFOG_EXP2: T.FOG_EXP2}


def _factor(mode, z, start, end, density):
    if mode == K.D3DFOG_LINEAR:
        f = (end - z) / (end - start) if end != start else np.ones_like(z)
    elif mode == K.D3DFOG_EXP:
        f = np.exp(-density * z)
    else:
        f = np.exp(-(density * z) ** 2)
    return np.clip(f, 0.0, 1.0)


def fog_coordinates(device, ps, verts, clip, specular, eye_z):
    """Set core's fog slots; the per-vertex fog coordinate column, or None without fog.
    eye_z: eye-space z of untransformed vertices (None for pre-transformed ones)."""
    rs = device.rs
    ps.i[S.I_FOG] = 0
    if not rs[K.D3DRENDERSTATE_FOGENABLE]:
        return None
    colour = rs[K.D3DRENDERSTATE_FOGCOLOR]
    f = ps.f
    f[S.F_FOG_COLOR:S.F_FOG_COLOR + 4] = (((colour >> 16) & 255) / 255.0, ((colour >> 8) & 255) / 255.0,
                                          (colour & 255) / 255.0, 1.0)
    start = _f32(rs[K.D3DRENDERSTATE_FOGTABLESTART])
    end = _f32(rs[K.D3DRENDERSTATE_FOGTABLEEND])
    density = _f32(rs[K.D3DRENDERSTATE_FOGTABLEDENSITY])
    table = rs[K.D3DRENDERSTATE_FOGTABLEMODE]
    if table in _MODES:
        if verts.transformed:
            coord = verts.position[:, 2].copy()
        else:
            w = np.where(clip[:, 3] == 0, 1.0, clip[:, 3])
            vp = device.viewport.data
            coord = vp.min_z + (vp.max_z - vp.min_z) * (clip[:, 2] / w)
        mode = _MODES[table]
        f[S.F_FOG_START], f[S.F_FOG_END], f[S.F_FOG_DENSITY] = start, end, density
    else:
        vertex_mode = device.light_states[K.D3DLIGHTSTATE_FOGMODE]
        if eye_z is not None and vertex_mode in _MODES:
            factor = _factor(vertex_mode, eye_z, start, end, density)
        else:
            factor = specular[:, 3]
        # Core's linear fog over 0..1 of the coordinate 1 - f gives back f.
        coord = 1.0 - factor
        mode = T.FOG_LINEAR
        f[S.F_FOG_START], f[S.F_FOG_END], f[S.F_FOG_DENSITY] = 0.0, 1.0, 1.0
    ps.i[S.I_FOG] = 1
    ps.i[S.I_FOG_MODE] = mode
    return coord
