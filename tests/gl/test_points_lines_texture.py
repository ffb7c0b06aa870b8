"""Texturing and fog on points and lines (GL 1.5 3.8, 3.10: they apply to every fragment,
whatever primitive made it), also for wide ones and for polygons in line and point mode.

A point's fragments take its vertex's texture coordinates and fog coordinate; a line's
are interpolated along it (perspective-correctly). Expected values come from the spec's
formulas on textures whose texels are far apart in value."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import new_ctx, pixel_space, read_rgba

W = H = 16
# A 4x2 RGB texture: row 0 (t < 1/2) and row 1, four columns in s.
TEXELS = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]],
                   [[0, 255, 255], [255, 0, 255], [255, 255, 255], [128, 64, 32]]], np.uint8)


def textured(env=GL_REPLACE):
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, TEXELS.tobytes())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
    glEnable(GL_TEXTURE_2D)


@pytest.fixture
def px():
    new_ctx(W, H)
    pixel_space()


def test_point_takes_the_texel_of_its_coordinate(px):
    textured()
    glPointSize(3)
    glBegin(GL_POINTS)
    glTexCoord2f(0.6, 0.7)          # texel (2, 1): white
    glVertex2f(4.5, 4.5)
    glTexCoord2f(0.3, 0.2)          # texel (1, 0): green
    glVertex2f(10.5, 10.5)
    glEnd()
    img = read_rgba()[..., :3]
    assert (img[3:6, 3:6] == (255, 255, 255)).all()
    assert (img[9:12, 9:12] == (0, 255, 0)).all()
    assert (img.reshape(-1, 3) != 0).any(axis=1).sum() == 18


def test_line_interpolates_texture_coordinates(px):
    textured()
    glBegin(GL_LINES)
    glTexCoord2f(0.0, 0.25)
    glVertex2f(0.0, 8.5)
    glTexCoord2f(1.0, 0.25)
    glVertex2f(16.0, 8.5)
    glEnd()
    row = read_rgba()[8, :, :3]
    for x in range(W):
        # s at the pixel centre (x + 1/2) / 16 picks texel floor(4 s) of row 0.
        assert tuple(row[x]) == tuple(TEXELS[0, x // 4]), x


def test_texture_is_perspective_correct_along_a_line():
    new_ctx(W, H)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1, 3)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    textured()
    # From eye z = -1 (window x = 0) to z = -3 (window x = 16): s/w and 1/w are linear in
    # the window, so s reaches 1/2 only three quarters of the way (a linear s: half way).
    glBegin(GL_LINES)
    glTexCoord2f(0.0, 0.25)
    glVertex3f(-1.0, 0.05, -1.0)
    glTexCoord2f(1.0, 0.25)
    glVertex3f(3.0, 0.15, -3.0)
    glEnd()
    img = read_rgba()[..., :3]
    cols = {x: tuple(img[:, x][(img[:, x] != 0).any(axis=1)][0]) for x in range(W)
            if (img[:, x] != 0).any()}
    assert len(cols) == W
    # With u = (x_ndc + 1) / 2 the window fraction: s = (u / 3) / (1 - u + u / 3).
    for x, c in cols.items():
        u = (x + 0.5) / W
        s = (u / 3) / (1 - u + u / 3)
        assert c == tuple(TEXELS[0, int(s * 4)]), (x, s)


def test_fog_on_points_and_lines(px):
    # Fog coordinate |z_eye| (pixel_space leaves z as it is): f = (end - z) / (end - start).
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 0.0)
    glFogf(GL_FOG_END, 1.0)
    glFogfv(GL_FOG_COLOR, (0.0, 0.0, 1.0, 1.0))
    glColor3f(1.0, 0.0, 0.0)
    glBegin(GL_POINTS)
    glVertex3f(2.5, 2.5, -0.25)        # f = 0.75
    glEnd()
    glBegin(GL_LINES)
    glVertex3f(0.0, 12.5, 0.0)         # f from 1 ...
    glVertex3f(16.0, 12.5, -1.0)       # ... to 0
    glEnd()
    img = read_rgba()
    assert tuple(img[2, 2, :3]) == (191, 0, 64)
    row = img[12, :, :3].astype(int)
    for x in range(W):
        f = 1.0 - (x + 0.5) / W
        assert abs(row[x, 0] - 255 * f) <= 1 and abs(row[x, 2] - 255 * (1 - f)) <= 1


def test_flat_line_keeps_a_varying_texture(px):
    textured(GL_MODULATE)
    glShadeModel(GL_FLAT)
    glBegin(GL_LINES)
    glColor3f(1.0, 0.0, 0.0)
    glTexCoord2f(0.0, 0.25)
    glVertex2f(0.0, 8.5)
    glColor3f(1.0, 1.0, 1.0)           # the provoking vertex: the line is white
    glTexCoord2f(1.0, 0.25)
    glVertex2f(16.0, 8.5)
    glEnd()
    row = read_rgba()[8, :, :3]
    assert [tuple(row[x]) for x in (1, 5, 9, 13)] == [tuple(t) for t in TEXELS[0]]


def test_wide_line_is_textured_across_its_width(px):
    textured()
    glLineWidth(3)
    glBegin(GL_LINES)
    glTexCoord2f(0.0, 0.75)
    glVertex2f(0.0, 8.5)
    glTexCoord2f(1.0, 0.75)
    glVertex2f(16.0, 8.5)
    glEnd()
    img = read_rgba()[..., :3]
    for y in (7, 8, 9):
        assert [tuple(img[y, x]) for x in (1, 5, 9, 13)] == [tuple(t) for t in TEXELS[1]]


@pytest.mark.parametrize("mode", [GL_LINE, GL_POINT])
def test_polygon_mode_edges_and_vertices_are_textured(px, mode):
    textured()
    glPolygonMode(GL_FRONT_AND_BACK, mode)
    glBegin(GL_QUADS)
    for (x, y), (s, t) in zip(((2.5, 2.5), (13.5, 2.5), (13.5, 13.5), (2.5, 13.5)),
                              ((0.1, 0.2), (0.9, 0.2), (0.9, 0.7), (0.1, 0.7))):
        glTexCoord2f(s, t)
        glVertex2f(x, y)
    glEnd()
    img = read_rgba()[..., :3]
    assert tuple(img[2, 2]) == tuple(TEXELS[0, 0])
    assert tuple(img[13, 13]) == tuple(TEXELS[1, 3])
    if mode == GL_LINE:
        assert tuple(img[2, 8]) == tuple(TEXELS[0, 2])      # s = 0.1 + 0.8 * 6/11 along the bottom
        # On the left edge t = 0.7 - 0.5 (13.5 - y) / 11 crosses 1/2 at y = 9.1.
        assert tuple(img[10, 2]) == tuple(TEXELS[1, 0]) and tuple(img[8, 2]) == tuple(TEXELS[0, 0])


def test_untextured_lines_keep_their_colours(px):
    glBegin(GL_LINES)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(0.0, 8.5)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(16.0, 8.5)
    glEnd()
    row = read_rgba()[8, :, :3].astype(int)
    assert row[0, 0] > 230 and row[15, 2] > 230 and abs(row[7, 0] - row[8, 2]) <= 16
