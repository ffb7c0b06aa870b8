"""GL_QUADS split into triangles as llvmpipe splits them (glemu/quads.py).

The spec leaves the diagonal to the implementation; these scenes pin Mesa's choice with
four-colour smooth quads, whose two splits differ on hundreds of pixels: along 0-2 when
all vertices of the draw are inside the view volume, along 1-3 for every quad of a draw
with a vertex outside, where a draw is a run of glBegin(GL_QUADS) pairs with nothing but
vertex calls between them, or one glDrawArrays; always along 1-3 in display lists."""
import numpy as np
import pytest

from diffutil import compare

COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
INSIDE = [(-0.9, -0.9, 0), (-0.1, -0.8, 0), (-0.2, -0.1, 0), (-0.8, -0.2, 0)]


def crossing(x=1.3, z=0.0):
    return [(0.1, 0.1, 0), (x, 0.2, z), (0.9, 0.9, 0), (0.2, 0.8, 0)]


def setup(g, persp=False):
    g.glClearColor(0, 0, 0, 0)
    g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
    g.glMatrixMode(g.GL_PROJECTION)
    g.glLoadIdentity()
    if persp:
        g.glFrustum(-1, 1, -1, 1, 1, 10)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLoadIdentity()


def quad(g, pts):
    for c, p in zip(COLORS, pts):
        g.glColor3f(*c)
        g.glVertex3f(*p)


def check(scene):
    compare(scene, width=64, height=64, stencil=False, depth=False, color_levels=100)


@pytest.mark.parametrize("pts", [INSIDE, crossing(), crossing(1.01), crossing(0.95, 1.5)],
                         ids=["inside", "crossing_x", "just_outside", "beyond_far"])
def test_one_quad(pts):
    def scene(g):
        setup(g)
        g.glBegin(g.GL_QUADS)
        quad(g, pts)
        g.glEnd()
    check(scene)


def test_perspective_quad_inside():
    pts = [(-1.3, -1.3, -1.5), (1.3, -0.6, -3), (0.7, 1.3, -2), (-0.5, 0.9, -1.2)]

    def scene(g):
        setup(g, persp=True)
        g.glBegin(g.GL_QUADS)
        quad(g, pts)
        g.glEnd()
    check(scene)


@pytest.mark.parametrize("between", ["nothing", "color", "triangle", "matrix"])
def test_draw_of_consecutive_quads(between):
    # One glBegin's quads, or consecutive glBegin(GL_QUADS) pairs, are one draw: the inside
    # quad follows the crossing one's split unless something else comes between them.
    def scene(g):
        setup(g)
        g.glBegin(g.GL_QUADS)
        quad(g, INSIDE)
        g.glEnd()
        if between == "color":
            g.glColor3f(0.5, 0.5, 0.5)
        elif between == "triangle":
            g.glBegin(g.GL_TRIANGLES)
            g.glVertex3f(-0.9, 0.5, 0)
            g.glVertex3f(-0.5, 0.5, 0)
            g.glVertex3f(-0.7, 0.9, 0)
            g.glEnd()
        elif between == "matrix":
            g.glTranslatef(0.0, 0.0, 0.0)
        g.glBegin(g.GL_QUADS)
        quad(g, crossing())
        g.glEnd()
    check(scene)


@pytest.mark.parametrize("dy", [0.0, 1.5], ids=["inside", "crossing"])
def test_display_list(dy):
    def scene(g):
        setup(g)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glBegin(g.GL_QUADS)
        quad(g, INSIDE)
        g.glEnd()
        g.glEndList()
        g.glTranslatef(0.0, dy, 0.0)
        g.glCallList(lst)
    check(scene)


@pytest.mark.parametrize("dy", [0.0, 1.5], ids=["inside", "crossing"])
def test_draw_arrays(dy):
    verts = np.array(INSIDE, np.float32)
    cols = np.array(COLORS, np.float32)

    def scene(g):
        setup(g)
        g.glTranslatef(0.0, dy, 0.0)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, verts)
        g.glColorPointer(3, g.GL_FLOAT, 0, cols)
        g.glDrawArrays(g.GL_QUADS, 0, 4)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
        g.glDisableClientState(g.GL_COLOR_ARRAY)
    check(scene)
