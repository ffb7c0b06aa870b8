"""IDirect3DViewport3::AddLight and the DX6 lighting of untransformed D3DVERTEX vertices."""
import math

import numpy as np

from d3dhelpers import Setup
from lighthelp import light, material
from xformhelp import vertices
from d3demu import *  # noqa: F401,F403

QUAD = [(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5), (1, -1, 0.5)]


def _lit(s, normal=(0, 0, -1)):
    s.clear()
    s.state(CULLMODE=D3DCULL_NONE)
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_VERTEX, vertices(QUAD, normal), 4, 0) == D3D_OK
    s.dev.EndScene()
    return s.color()


def _red(c):
    return int((c >> 16) & 255)


def test_directional_light_is_n_dot_l():
    s = Setup(8, 4)
    _, h = material(s, diffuse=(1, 1, 1, 1))
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    light(s, D3DLIGHT_DIRECTIONAL, color=(1, 0, 0), direction=(0, -math.sin(1.0), math.cos(1.0)))
    c = _lit(s)
    # The light travels along +z tilted by 1 radian; the normal faces -z: N.L = cos(1).
    assert abs(_red(c[2, 4]) - 255 * math.cos(1.0)) <= 1
    assert (c & 0x00FFFF == 0).all()


def test_ambient_and_emissive():
    s = Setup(8, 4)
    _, h = material(s, diffuse=(0, 0, 0, 1), ambient=(1, 0.5, 0, 1), emissive=(0, 0, 0.25, 1))
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    s.dev.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00808080)
    c = _lit(s)[2, 4]
    assert abs(_red(c) - 128) <= 1 and abs(((c >> 8) & 255) - 64) <= 1 and abs((c & 255) - 64) <= 1


def test_point_light_attenuation_and_range():
    s = Setup(8, 4)
    _, h = material(s)
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    light(s, D3DLIGHT_POINT, color=(1, 1, 1), position=(0, 0, -1.5), attenuation=(0.5, 0.5, 0.0))
    c = _lit(s)
    # The vertex at (-1, 1, 0.5) is 2.449 away: 1 / (0.5 + 0.5 d) times N.L = 2 / d.
    d = math.sqrt(1 + 1 + 4)
    expect = (1 / (0.5 + 0.5 * d)) * (2 / d) * 255
    assert abs(_red(c[0, 0]) - expect) <= 1.5
    s2 = Setup(8, 4)
    _, h = material(s2)
    s2.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    light(s2, D3DLIGHT_POINT, position=(0, 0, -1.5), light_range=1.0)
    assert not _lit(s2).any()           # every vertex beyond the range


def test_inactive_lights_and_no_material_leave_the_vertex_unlit():
    s = Setup(8, 4)
    _, h = material(s)
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    light(s, D3DLIGHT_DIRECTIONAL, flags=0)
    assert not _lit(s).any()
    s2 = Setup(8, 4)
    light(s2, D3DLIGHT_DIRECTIONAL)
    # No material handle: DX6 does not light, the vertex colour (white by default) is drawn.
    assert (_lit(s2) == 0xFFFFFF).all()


def test_specular_is_added_only_with_specularenable():
    s = Setup(8, 4)
    _, h = material(s, diffuse=(0, 0, 0, 1), specular=(1, 1, 1, 1), power=10.0)
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    light(s, D3DLIGHT_DIRECTIONAL, direction=(0, 0, 1))
    assert not _lit(s).any()
    s.state(SPECULARENABLE=TRUE)
    c = _lit(s)
    # At each corner (+-1, +-1, 0.5), seen from the eye at the origin: H is the unit sum
    # of L = (0, 0, -1) and V = -P / |P|; every corner has N.H = (1 + 0.5/1.5) / |L + V|.
    v = -np.array([1.0, 1.0, 0.5]) / 1.5
    hv = np.array([0, 0, -1.0]) + v
    ndh = -hv[2] / np.linalg.norm(hv)
    assert abs(_red(c[2, 4]) - 255 * ndh ** 10) <= 1


def test_add_light_rules():
    s = Setup(8, 4)
    lt = light(s, D3DLIGHT_DIRECTIONAL)
    assert s.vp.AddLight(lt) == D3DERR_LIGHTHASVIEWPORT
    assert s.vp.DeleteLight(lt) == D3D_OK
    assert s.vp.DeleteLight(lt) == D3DERR_LIGHTNOTINTHISVIEWPORT
    assert s.vp.AddLight(None) == DDERR_INVALIDPARAMS


def test_colorvertex_takes_the_vertex_diffuse_but_not_the_ambient():
    """With D3DFVF_DIFFUSE in the vertex and COLORVERTEX on (the default), the vertex
    colour is the diffuse material; the material's ambient still answers AMBIENT."""
    s = Setup(8, 4)
    _, h = material(s, diffuse=(1, 1, 1, 1), ambient=(0, 0, 1, 1))
    s.dev.SetLightState(D3DLIGHTSTATE_MATERIAL, h)
    s.dev.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00FFFFFF)
    light(s, D3DLIGHT_DIRECTIONAL, direction=(0, 0, 1))
    verts = np.zeros(4, [("xyz", "<f4", 3), ("n", "<f4", 3), ("color", "<u4")])
    verts["xyz"] = QUAD
    verts["n"] = (0, 0, -1)
    verts["color"] = 0xFFFF0000
    s.clear()
    s.state(CULLMODE=D3DCULL_NONE)
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE, verts, 4, 0) == D3D_OK
    s.dev.EndScene()
    assert (s.color() == 0xFF00FF).all()        # red from the light on the vertex colour, blue ambient
