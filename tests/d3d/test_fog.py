"""Fog render states: FOGENABLE with table fog on the depth, or vertex fog through the specular alpha."""
import struct

import numpy as np

from d3dhelpers import Setup, tl_vertices
from xformhelp import lvertices
from d3demu import *  # noqa: F401,F403


def _f(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def _quad(s, verts, fvf=D3DFVF_TLVERTEX):
    s.state(CULLMODE=D3DCULL_NONE)
    s.dev.BeginScene()
    assert s.dev.DrawPrimitive(D3DPT_TRIANGLESTRIP, fvf, verts, 4, 0) == D3D_OK
    s.dev.EndScene()
    return s.color()


def test_vertex_fog_from_the_specular_alpha():
    s = Setup(16, 8)
    s.clear()
    s.state(FOGENABLE=TRUE, FOGCOLOR=0x000000FF)
    v = tl_vertices([(0, 0), (16, 0), (0, 8), (16, 8)], 0xFFFF0000)
    for vert in v:
        vert.specular = 0x40000000          # f = 64/255: mostly fog
    c = _quad(s, v)
    f = 64 / 255
    assert abs(int(c[4, 8] >> 16) - 255 * f) <= 1 and abs(int(c[4, 8] & 255) - 255 * (1 - f)) <= 1
    s.state(FOGENABLE=FALSE)
    assert (_quad(s, v) == 0xFF0000).all()


def test_table_fog_on_the_depth():
    s = Setup(16, 8)
    s.clear()
    s.state(FOGENABLE=TRUE, FOGCOLOR=0x00FFFFFF, FOGTABLEMODE=D3DFOG_LINEAR,
            FOGTABLESTART=_f(0.25), FOGTABLEEND=_f(0.75))
    v = tl_vertices([(x, y, 0.5) for x, y in [(0, 0), (16, 0), (0, 8), (16, 8)]], 0xFF000000)
    c = _quad(s, v)
    assert (np.abs((c & 255).astype(int) - 128) <= 1).all()   # halfway: f = 0.5


def test_vertex_fog_mode_on_eye_z():
    s = Setup(16, 8)
    s.clear()
    s.state(FOGENABLE=TRUE, FOGCOLOR=0x00FFFFFF)
    s.dev.SetLightState(D3DLIGHTSTATE_FOGMODE, D3DFOG_LINEAR)
    s.dev.SetLightState(D3DLIGHTSTATE_FOGSTART, _f(0.0))
    s.dev.SetLightState(D3DLIGHTSTATE_FOGEND, _f(1.0))
    quad = lvertices([(-1, 1, 0.75), (1, 1, 0.75), (-1, -1, 0.75), (1, -1, 0.75)], 0xFF000000)
    c = _quad(s, quad, D3DFVF_LVERTEX)
    assert (np.abs((c & 255).astype(int) - 191) <= 1).all()   # f = 0.25 at eye z 0.75
