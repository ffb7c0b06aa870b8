"""Direct3D's lighting model for untransformed vertices with normals, vectorised over a batch.

In world space, with D3DLIGHT2 lights and one D3DMATERIAL (as Wine's ddraw hands them to
wined3d, whose fixed-function model is D3D7's):

    diffuse  = emissive + ambient_m * AMBIENT
               + sum over active lights of att * spot * diffuse_m * colour * max(N.L, 0)
    specular = sum over active lights (not D3DLIGHT_NO_SPECULAR) of
               att * spot * specular_m * colour * max(N.H, 0) ^ power    (where N.L > 0)
    alpha    = diffuse_m's alpha

L is the unit vector to the light (against the direction of a directional light), H the
halfway vector between L and the unit vector to the eye (a local viewer), att =
1 / (a0 + a1 d + a2 d^2) within dvRange (0 beyond it), and a spot's factor is 1 inside
theta / 2, 0 outside phi / 2, and ((cos a - cos(phi/2)) / (cos(theta/2) - cos(phi/2)))^falloff
between. With COLORVERTEX on, a vertex diffuse colour stands in for the material's
diffuse, and a vertex specular colour for its specular.
"""
import numpy as np

from . import constants as K


def _unit(v):
    n = np.sqrt((v * v).sum(axis=1, keepdims=True))
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def color4(cv):
    """A D3DCOLORVALUE as an array r g b a."""
    return np.array([cv.r, cv.g, cv.b, cv.a], np.float64)


def light_vertices(world_pos, world_normal, eye, material, lights, ambient, verts, color_vertex):
    """(diffuse, specular) (n, 4) each, clamped to [0, 1].

    material: D3DMATERIAL or None (black); lights: D3DLIGHT2 structures; ambient: r g b a
    of the AMBIENT light state."""
    n = len(world_pos)
    if material is None:
        m_dif = m_amb = m_spec = m_emi = np.zeros(4)
        power = 0.0
    else:
        m_dif, m_amb = color4(material.diffuse), color4(material.ambient)
        m_spec, m_emi = color4(material.specular), color4(material.emissive)
        power = float(material.power)
    dif_m = np.tile(m_dif, (n, 1))
    amb_m = np.tile(m_amb, (n, 1))
    spec_m = np.tile(m_spec, (n, 1))
    # COLORVERTEX: the vertex colours stand in for the material's diffuse and specular
    # (wined3d's material sources COLOR1 and COLOR2); ambient and emissive stay the material's.
    if color_vertex and verts.has_diffuse:
        dif_m = verts.diffuse
    if color_vertex and verts.has_specular:
        spec_m = verts.specular
    N = _unit(world_normal)
    V = _unit(eye[None, :] - world_pos)
    diffuse = np.tile(m_emi[:3], (n, 1)) + amb_m[:, :3] * ambient[None, :3]
    specular = np.zeros((n, 3))
    for lt in lights:
        if not lt.dwFlags & K.D3DLIGHT_ACTIVE:
            continue
        col = np.array([lt.dcvColor.r, lt.dcvColor.g, lt.dcvColor.b])
        kind = lt.dltType
        if kind == K.D3DLIGHT_DIRECTIONAL:
            L = np.tile(_unit(-np.array([[lt.dvDirection.x, lt.dvDirection.y, lt.dvDirection.z]]))[0], (n, 1))
            k = np.ones(n)
        else:
            to = np.array([lt.dvPosition.x, lt.dvPosition.y, lt.dvPosition.z])[None, :] - world_pos
            d = np.sqrt((to * to).sum(axis=1))
            L = _unit(to)
            if kind == K.D3DLIGHT_PARALLELPOINT:
                k = np.ones(n)
            else:
                den = lt.dvAttenuation0 + lt.dvAttenuation1 * d + lt.dvAttenuation2 * d * d
                k = np.divide(1.0, den, out=np.zeros(n), where=den > 0)
                if lt.dvRange > 0:
                    k = np.where(d <= lt.dvRange, k, 0.0)
            if kind in (K.D3DLIGHT_SPOT, K.D3DLIGHT_GLSPOT):
                sd = _unit(np.array([[lt.dvDirection.x, lt.dvDirection.y, lt.dvDirection.z]]))[0]
                rho = (-L * sd[None, :]).sum(axis=1)
                ct, cp = np.cos(lt.dvTheta / 2.0), np.cos(lt.dvPhi / 2.0)
                between = np.clip((rho - cp) / (ct - cp) if ct != cp else (rho > cp) * 1.0, 0.0, 1.0)
                spot = np.where(rho > ct, 1.0, np.where(rho <= cp, 0.0,
                                                        between ** lt.dvFalloff if lt.dvFalloff != 1 else between))
                k = k * spot
        ndl = (N * L).sum(axis=1)
        lit = ndl > 0
        diffuse += (k * np.maximum(ndl, 0.0))[:, None] * dif_m[:, :3] * col[None, :]
        if not lt.dwFlags & K.D3DLIGHT_NO_SPECULAR and power > 0:
            H = _unit(L + V)
            ndh = np.maximum((N * H).sum(axis=1), 0.0)
            s = np.where(lit, ndh ** power, 0.0) * k
            specular += s[:, None] * spec_m[:, :3] * col[None, :]
    out_d = np.empty((n, 4))
    out_d[:, :3] = np.clip(diffuse, 0.0, 1.0)
    out_d[:, 3] = np.clip(dif_m[:, 3], 0.0, 1.0)
    out_s = np.empty((n, 4))
    out_s[:, :3] = np.clip(specular, 0.0, 1.0)
    out_s[:, 3] = 1.0
    return out_d, out_s
