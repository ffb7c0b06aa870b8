"""IDirect3DDevice3::DrawPrimitiveStrided: each component from its own memory and stride."""
import numpy as np

from d3dhelpers import Setup
from d3demu import *  # noqa: F401,F403


def test_strided_positions_and_colours():
    s = Setup(16, 8)
    s.clear()
    s.state(CULLMODE=D3DCULL_NONE)
    # Positions interleaved with padding (stride 20), colours packed (stride 4).
    pos = np.zeros((3, 5), np.float32)
    pos[:, :3] = [(-1, 1, 0.5), (1, 1, 0.5), (-1, -1, 0.5)]
    col = np.full(3, 0xFF00FF00, np.uint32)
    data = D3DDRAWPRIMITIVESTRIDEDDATA()
    data.position.lpvData, data.position.dwStride = pos, 20
    data.diffuse.lpvData, data.diffuse.dwStride = col, 4
    s.dev.BeginScene()
    assert s.dev.DrawPrimitiveStrided(D3DPT_TRIANGLELIST, D3DFVF_XYZ | D3DFVF_DIFFUSE, data, 3, 0) == D3D_OK
    s.dev.EndScene()
    c = s.color()
    assert c[1, 1] == 0x00FF00 and c[7, 15] == 0


def test_a_stride_shorter_than_its_component_is_invalid():
    s = Setup(16, 8)
    data = D3DDRAWPRIMITIVESTRIDEDDATA()
    data.position.lpvData, data.position.dwStride = np.zeros(9, np.float32), 8
    s.dev.BeginScene()
    assert s.dev.DrawPrimitiveStrided(D3DPT_TRIANGLELIST, D3DFVF_XYZ, data, 3, 0) == DDERR_INVALIDPARAMS
    s.dev.EndScene()
