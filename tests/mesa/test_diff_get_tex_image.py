"""glGetTexImage against Mesa: every base internal format read back in the colour formats
(GL 1.1 6.1.4, table 6.1; LUMINANCE reads R, as Mesa and later specs have it)."""
import numpy as np
import pytest

from oracle import requires_mesa, run_glemu, run_mesa

RGBA = (np.arange(4 * 2 * 4).reshape(2, 4, 4) * 7 % 256).astype(np.uint8)   # 4 wide, 2 high
INTERNAL = ["GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_INTENSITY"]
FORMATS = ["GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_RED"]


def upload(g, internal):
    g.glPixelStorei(g.GL_UNPACK_ALIGNMENT, 1)
    g.glBindTexture(g.GL_TEXTURE_2D, g.glGenTextures(1))
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, getattr(g, internal), 4, 2, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, RGBA)


@requires_mesa
@pytest.mark.parametrize("internal", INTERNAL)
@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("type_", ["GL_FLOAT", "GL_UNSIGNED_BYTE"])
def test_formats_match_mesa(internal, fmt, type_):
    out = []

    def scene(g):
        upload(g, internal)
        got = g.glGetTexImage(g.GL_TEXTURE_2D, 0, getattr(g, fmt), getattr(g, type_))
        out.append(np.frombuffer(got, np.uint8) if isinstance(got, bytes) else np.asarray(got).reshape(-1))
    run_mesa(scene)
    run_glemu(scene)
    mesa, ours = out
    assert mesa.size == ours.size
    np.testing.assert_allclose(ours.astype(float), mesa.astype(float), atol=1e-6)
