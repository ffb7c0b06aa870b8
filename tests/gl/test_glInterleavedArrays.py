"""glInterleavedArrays(format, stride, pointer) (GL 1.1 2.8, table 2.5): the 14 formats set the
texture-coordinate, colour, normal and vertex pointers into one block of records (offsets
per the table, colours of 4 unsigned bytes padded to a float), enable the arrays the format
has and disable the others (edge flag and index arrays too); stride 0 is the record size.
The pointer is raw memory (PyOpenGL passes it as void*).
"""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import error_of, new_ctx, pixel_space, read_rgba

# format: (texcoord size, colour (size, 'ub' or 'f') or None, normal?, vertex size, record bytes)
FORMATS = {
    "GL_V2F": (0, None, False, 2, 8), "GL_V3F": (0, None, False, 3, 12),
    "GL_C4UB_V2F": (0, (4, "ub"), False, 2, 12), "GL_C4UB_V3F": (0, (4, "ub"), False, 3, 16),
    "GL_C3F_V3F": (0, (3, "f"), False, 3, 24), "GL_N3F_V3F": (0, None, True, 3, 24),
    "GL_C4F_N3F_V3F": (0, (4, "f"), True, 3, 40), "GL_T2F_V3F": (2, None, False, 3, 20),
    "GL_T4F_V4F": (4, None, False, 4, 32), "GL_T2F_C4UB_V3F": (2, (4, "ub"), False, 3, 24),
    "GL_T2F_C3F_V3F": (2, (3, "f"), False, 3, 32), "GL_T2F_N3F_V3F": (2, None, True, 3, 32),
    "GL_T2F_C4F_N3F_V3F": (2, (4, "f"), True, 3, 48), "GL_T4F_C4F_N3F_V4F": (4, (4, "f"), True, 4, 60),
}

# Per vertex k: the values each field holds.
def tex(k, n):
    return [0.1 * k + 0.01 * j for j in range(n)]


def col(k, n, kind):
    return [(40 * k + 10 * j) % 256 for j in range(n)] if kind == "ub" else [0.1 * k + 0.2 * j for j in range(n)]


def nrm(k):
    return [0.0, 0.6, 0.8] if k % 2 else [0.8, 0.0, 0.6]


def vtx(k, n):
    return [float(k), 2.0 * k, 0.25, 1.0][:n] if n < 4 else [float(k), 2.0 * k, 0.25, 1.0 + k]


def records(fmt, count, stride=None):
    """The format's records packed as C would lay them out, as raw bytes in a uint8 array."""
    t, c, n, v, size = FORMATS[fmt]
    stride = stride or size
    out = np.zeros((count, stride), np.uint8)
    for k in range(count):
        parts = []
        if t:
            parts.append(np.array(tex(k, t), np.float32).tobytes())
        if c:
            parts.append(np.array(col(k, c[0], c[1]), np.uint8 if c[1] == "ub" else np.float32).tobytes())
        if n:
            parts.append(np.array(nrm(k), np.float32).tobytes())
        parts.append(np.array(vtx(k, v), np.float32).tobytes())
        rec = b"".join(parts)
        assert len(rec) == size
        out[k, :size] = np.frombuffer(rec, np.uint8)
    return out


@pytest.fixture
def c():
    return new_ctx(16, 16)


@pytest.mark.parametrize("fmt", list(FORMATS))
def test_enables_sizes_and_strides(c, fmt):
    import glemu
    t, col_, n, v, size = FORMATS[fmt]
    glEnableClientState(GL_EDGE_FLAG_ARRAY)
    glEnableClientState(GL_INDEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glInterleavedArrays(getattr(glemu, fmt), 0, records(fmt, 3))
    assert not glIsEnabled(GL_EDGE_FLAG_ARRAY) and not glIsEnabled(GL_INDEX_ARRAY)
    assert glIsEnabled(GL_VERTEX_ARRAY)
    assert bool(glIsEnabled(GL_TEXTURE_COORD_ARRAY)) == bool(t)
    assert bool(glIsEnabled(GL_COLOR_ARRAY)) == bool(col_)
    assert bool(glIsEnabled(GL_NORMAL_ARRAY)) == n
    assert (glGetIntegerv(GL_VERTEX_ARRAY_SIZE), glGetIntegerv(GL_VERTEX_ARRAY_TYPE),
            glGetIntegerv(GL_VERTEX_ARRAY_STRIDE)) == (v, GL_FLOAT, size)
    if t:
        assert (glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE), glGetIntegerv(GL_TEXTURE_COORD_ARRAY_STRIDE)) == (t, size)
    if col_:
        assert glGetIntegerv(GL_COLOR_ARRAY_SIZE) == col_[0]
        assert glGetIntegerv(GL_COLOR_ARRAY_TYPE) == (GL_UNSIGNED_BYTE if col_[1] == "ub" else GL_FLOAT)
        assert glGetIntegerv(GL_COLOR_ARRAY_STRIDE) == size
    if n:
        assert glGetIntegerv(GL_NORMAL_ARRAY_STRIDE) == size


@pytest.mark.parametrize("fmt", list(FORMATS))
@pytest.mark.parametrize("pad", [0, 8])
def test_offsets_through_glArrayElement(c, fmt, pad):
    # The current values glArrayElement sets read each field at its offset in the record.
    import glemu
    t, col_, n, v, size = FORMATS[fmt]
    glInterleavedArrays(getattr(glemu, fmt), size + pad if pad else 0, records(fmt, 4, size + pad))
    for k in (1, 3):
        glArrayElement(k)
        if t:
            want = tex(k, t) + [0.0, 1.0] if t == 2 else tex(k, t)
            np.testing.assert_allclose(glGetFloatv(GL_CURRENT_TEXTURE_COORDS), want, atol=1e-6)
        if col_:
            cv = col(k, col_[0], col_[1])
            want = [x / 255.0 for x in cv] if col_[1] == "ub" else cv
            want = want + [1.0] * (4 - len(want))
            np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), want, atol=1e-6)
        if n:
            np.testing.assert_allclose(glGetFloatv(GL_CURRENT_NORMAL), nrm(k), atol=1e-6)


@pytest.mark.parametrize("fmt", ["GL_C4UB_V2F", "GL_T2F_C4F_N3F_V3F", "GL_T4F_C4F_N3F_V4F"])
def test_draws_as_the_calls_it_stands_for(c, fmt):
    import glemu
    t, col_, n, v, size = FORMATS[fmt]
    pixel_space()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    quad = np.array([[0, 0], [16, 0], [16, 16], [0, 16]], np.float32)
    data = records(fmt, 4).copy()
    floats = data.view(np.float32)                  # place the vertices at the quad's corners
    voff = (size - 4 * v) // 4
    floats[:, voff:voff + 2] = quad
    glInterleavedArrays(getattr(glemu, fmt), 0, data)
    glDrawArrays(GL_QUADS, 0, 4)
    got = read_rgba()
    glClear(GL_COLOR_BUFFER_BIT)
    glDisableClientState(GL_VERTEX_ARRAY)
    glBegin(GL_QUADS)
    for k in range(4):
        glArrayElement(k)          # the current values, checked above against the table
        zw = (vtx(k, v)[2:] + [0.0, 1.0][v - 2:])[:2]      # missing z = 0, w = 1
        glVertex4fv([float(quad[k][0]), float(quad[k][1])] + zw)
    glEnd()
    assert (read_rgba() == got).all()
    assert len(np.unique(got.reshape(-1, 4), axis=0)) > 4


def test_sequence_of_floats(c):
    glInterleavedArrays(GL_C3F_V3F, 0, [0.25, 0.5, 1.0, 0, 0, 0, 1.0, 0.0, 0.5, 1, 1, 1])
    glArrayElement(1)
    np.testing.assert_allclose(glGetFloatv(GL_CURRENT_COLOR), [1.0, 0.0, 0.5, 1.0])


def test_errors(c):
    assert error_of(glInterleavedArrays, GL_RGBA, 0, np.zeros(8, np.float32)) == GL_INVALID_ENUM
    assert error_of(glInterleavedArrays, GL_V3F, -4, np.zeros(8, np.float32)) == GL_INVALID_VALUE
    assert not glIsEnabled(GL_VERTEX_ARRAY)
