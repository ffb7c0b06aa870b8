"""glGetPixelMap{fv,uiv,usv} against Mesa: colour maps scaled to the integer type, index
maps as they are, the initial one-entry maps.

Mesa 22 scales index maps to the type too in glGetPixelMapuiv (3 reads back as 2^32 - 3:
a float-to-uint conversion out of range); GL 1.1 6.1.3 returns index maps as integers, so
that case is checked against the spec's values instead."""
import numpy as np
import pytest

from oracle import requires_mesa, run_glemu, run_mesa


@requires_mesa
@pytest.mark.parametrize("get", ["glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv"])
@pytest.mark.parametrize("map_", ["GL_PIXEL_MAP_I_TO_R", "GL_PIXEL_MAP_A_TO_A", "GL_PIXEL_MAP_S_TO_S",
                                  "GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_G_TO_G"])
def test_maps_read_back_as_mesa(get, map_):
    out = []

    def scene(g):
        m = getattr(g, map_)
        out.append(np.asarray(getattr(g, get)(m)).reshape(-1).astype(float))    # initial map
        if map_ in ("GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_I_TO_I"):
            g.glPixelMapfv(m, 4, np.array([3, 1, 255, 7], np.float32))
        else:
            g.glPixelMapfv(m, 4, np.array([0.0, 0.25, 0.5, 1.0], np.float32))
        out.append(np.asarray(getattr(g, get)(m)).reshape(-1).astype(float))
    run_mesa(scene)
    run_glemu(scene)
    if get == "glGetPixelMapuiv" and map_ in ("GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_I_TO_I"):
        assert list(out[3]) == [3, 1, 255, 7] and list(out[2]) == [0]
        return
    for mesa, ours in zip(out[:2], out[2:]):
        np.testing.assert_allclose(ours, mesa, rtol=0, atol=1.0 if get != "glGetPixelMapfv" else 1e-7)
