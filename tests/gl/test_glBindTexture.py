"""glGenTextures, glBindTexture, glDeleteTextures, glIsTexture and the default texture 0
(GL 1.1 3.8.12): binding a new name creates the object; deleting the bound texture binds 0."""
import numpy as np

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, pixel_space, read_rgba, size


def textured_quad():
    """The whole window, texture coordinates 0..1 across it (texel centres at pixel centres
    when the window is the texture's size)."""
    pixel_space()
    w, h = size()
    glBegin(GL_QUADS)
    for x, y in ((0, 0), (w, 0), (w, h), (0, h)):
        glTexCoord2f(x / w, y / h)
        glVertex2f(x, y)
    glEnd()


def _texture(color):
    img = np.array([color], np.uint8).reshape(1, 1, 4)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)


def _draw():
    glClear(GL_COLOR_BUFFER_BIT)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_2D)
    textured_quad()
    return tuple(read_rgba()[2, 2])


def test_gen_bind_delete():
    new_ctx(4, 4)
    a, b = glGenTextures(2)
    assert a != b and 0 not in (a, b)
    assert not glIsTexture(a)            # a name is not an object until bound
    glBindTexture(GL_TEXTURE_2D, a)
    assert glIsTexture(a)
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == a
    _texture((255, 0, 0, 255))
    glBindTexture(GL_TEXTURE_2D, b)
    _texture((0, 255, 0, 255))
    assert _draw() == (0, 255, 0, 255)
    glBindTexture(GL_TEXTURE_2D, a)
    assert _draw() == (255, 0, 0, 255)
    glDeleteTextures([a])
    assert not glIsTexture(a)
    assert glGetIntegerv(GL_TEXTURE_BINDING_2D) == 0
    # texture 0 has no image: incomplete, so texturing is off and the colour is the vertex's
    glColor4f(0, 0, 1, 1)
    assert _draw() == (0, 0, 255, 255)
    # Names lie above the largest ever used, deleted ones are not reused (as Mesa).
    assert glGenTextures(1) == max(a, b) + 1
    glBindTexture(GL_TEXTURE_2D, 40)
    assert list(glGenTextures(2)) == [41, 42]
    assert_raises_gl(GL_OUT_OF_MEMORY, glGenTextures, 2 ** 31 - 1)


def test_default_texture_object():
    new_ctx(4, 4)
    assert not glIsTexture(0)
    _texture((10, 20, 30, 255))
    assert _draw() == (10, 20, 30, 255)


def test_errors():
    new_ctx(4, 4)
    assert_raises_gl(GL_INVALID_ENUM, glBindTexture, GL_TEXTURE, 1)
    assert_raises_gl(GL_INVALID_VALUE, glGenTextures, -1)
