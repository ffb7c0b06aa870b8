"""IDirect3DDevice3::BeginScene and EndScene."""
from d3dhelpers import Setup
from d3demu import *  # noqa: F401,F403


def test_scenes_pair_up():
    s = Setup()
    assert s.dev.EndScene() == D3DERR_SCENE_NOT_IN_SCENE
    assert s.dev.BeginScene() == D3D_OK
    assert s.dev.BeginScene() == D3DERR_SCENE_IN_SCENE
    assert s.dev.EndScene() == D3D_OK
    assert s.dev.EndScene() == D3DERR_SCENE_NOT_IN_SCENE
    assert s.dev.BeginScene() == D3D_OK
    assert s.dev.EndScene() == D3D_OK
