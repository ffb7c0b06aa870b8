"""Per-vertex lighting: the GL 1.x lighting equation, vectorised over a batch.

Everything is in eye coordinates and plain arrays; the façade transforms positions and
normals and packs its light and material state. For one face (spec 2.13.1, GL 1.5 2.14.1):

    c = e_cm + a_cm * a_cs
        + sum over lights i of  att_i * spot_i * ( a_cm * a_cli
                                                  + (n . L_i)+ * d_cm * d_cli
                                                  + f_i * (n . h_i)+ ^ s_rm * s_cm * s_cli )
    alpha = alpha of d_cm; every component clamped to [0, 1].

L_i is the unit vector from the vertex to the light (the light's direction when its w is
0), att_i = 1 / (k0 + k1 d + k2 d^2) for a positional light at distance d (1 otherwise),
spot_i = (-L_i . s_i)^e when that is >= cos(cutoff) (0 when below, 1 with cutoff 180),
h_i = L_i + (0, 0, 1) for an infinite viewer or L_i + unit(-V) for a local one.
f_i is 1 where n . L_i > 0 (the spec writes != 0; Mesa and every implementation of the
time use OpenGL's LIT rule, > 0, so that a surface turned away from the light has no
highlight; we follow them). A back face is lit with its own material and the negated normal.
"""
import numpy as np

# Rows of a material array (5, 4); the shininess is row SHININESS, column 0.
EMISSION, AMBIENT, DIFFUSE, SPECULAR, SHININESS = range(5)


def unit_rows(v):
    """Rows of v scaled to unit length; zero rows stay zero."""
    n = np.sqrt((v * v).sum(axis=1, keepdims=True))
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def light_geometry(eye, position, spot_direction, spot_exponent, spot_cutoff, attenuation, local_viewer):
    """Per light, what does not depend on the normal: a list of (L, h, k) with L, h unit
    (n, 3) and k = att * spot (n,). eye: vertex positions (n, 3); one row per light of
    position (m, 4) and spot_direction (m, 3) in eye coordinates, spot_exponent (m,),
    spot_cutoff (m,) in degrees, attenuation (m, 3) constant, linear, quadratic."""
    out = []
    view = unit_rows(-eye) if local_viewer else np.array([0.0, 0.0, 1.0])
    for i in range(len(position)):
        p = position[i]
        if p[3] != 0.0:
            vp = p[:3] / p[3] - eye
            d = np.sqrt((vp * vp).sum(axis=1))
            L = unit_rows(vp)
            k0, k1, k2 = attenuation[i]
            with np.errstate(divide="ignore"):
                # All three factors 0 (or a light on the vertex with only k1, k2): the spec
                # leaves it undefined; the infinite factor saturates (see shade's clamp).
                k = 1.0 / (k0 + k1 * d + k2 * d * d)
        else:
            L = np.broadcast_to(unit_rows(p[None, :3]), eye.shape)
            k = np.ones(len(eye))
        if spot_cutoff[i] != 180.0:
            s = unit_rows(np.asarray(spot_direction[i], np.float64)[None, :])[0]
            cos_sv = -(L * s).sum(axis=1)
            inside = cos_sv >= np.cos(np.radians(spot_cutoff[i]))
            spot = np.where(inside, np.maximum(cos_sv, 0.0) ** spot_exponent[i], 0.0)
            k = k * spot
        h = unit_rows(L + view)
        out.append((L, h, k))
    return out


def shade(normals, sign, material, tracked, colors, geometry, light_ambient, light_diffuse, light_specular,
          model_ambient):
    """Colours (n, 4) of one face. normals (n, 3) unit or not as the program gave them,
    sign +1 (front) or -1 (back: the normal is negated), material (5, 4), tracked: rows of
    the material replaced by the per-vertex colors (n, 4) (colour material); geometry from
    light_geometry; one row per light of light_ambient, light_diffuse, light_specular (m, 4)."""
    n = len(normals)

    def prop(row):
        return colors if row in tracked else material[row]

    e_cm, a_cm, d_cm, s_cm = prop(EMISSION), prop(AMBIENT), prop(DIFFUSE), prop(SPECULAR)
    shininess = material[SHININESS, 0]
    c = np.zeros((n, 3)) + e_cm[..., :3] + a_cm[..., :3] * model_ambient[:3]
    nrm = normals * sign
    for i, (L, h, k) in enumerate(geometry):
        ndotl = (nrm * L).sum(axis=1)
        ndoth = (nrm * h).sum(axis=1)
        lit = ndotl > 0.0
        diff = np.where(lit, ndotl, 0.0)
        spec = np.where(lit, np.maximum(ndoth, 0.0) ** shininess, 0.0)
        with np.errstate(invalid="ignore"):
            term = k[:, None] * (a_cm[..., :3] * light_ambient[i, :3]
                                 + diff[:, None] * (d_cm[..., :3] * light_diffuse[i, :3])
                                 + spec[:, None] * (s_cm[..., :3] * light_specular[i, :3]))
        # inf * 0 where an infinite attenuation meets a zero term: no contribution.
        c += np.nan_to_num(term, nan=0.0)
    out = np.empty((n, 4))
    out[:, :3] = c
    out[:, 3] = d_cm[..., 3]
    return np.clip(out, 0.0, 1.0)
