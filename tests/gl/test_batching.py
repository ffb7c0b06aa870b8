"""Immediate-mode batching: primitives drawn under unchanged state are queued and drawn
together at the next flush (glemu/state.py, glemu/immediate.py: consecutive primitives
share the vertex lists). The picture must not depend on where the flushes fall: every
scene here is drawn once merged and once with glFinish after each glEnd (each primitive
its own batch), and the two results must be identical to the bit.

GL_QUADS are left out: how Mesa splits them depends on the draws they merge into
(glemu/quads.py), so there the flushes do matter, by design.
"""
import random

import numpy as np
import pytest

import glemu
from glemu import *  # noqa: F401,F403
from glemu import context as _context

W, H = 48, 40
MODES = (GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
         GL_TRIANGLE_FAN, GL_QUAD_STRIP, GL_POLYGON)


def _context_for_scene():
    c = _context.create_context(W, H, alpha_bits=8, depth_bits=24, stencil_bits=8)
    _context.make_current(c)
    glemu.set_raise_errors(True)
    glViewport(0, 0, W, H)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0.1, 0.2, 0.3, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    return c


def _primitives(rnd, count, each, *, normals=False, texcoords=False, edge_flags=False, materials=False):
    coord = lambda: rnd.uniform(-1.3, 1.3)            # noqa: E731  (some vertices outside)
    component = lambda: rnd.choice([0.0, -0.0, 0.5, 1.0, 1.5, -0.2, rnd.random()])   # noqa: E731
    for _ in range(count):
        glBegin(rnd.choice(MODES))
        for _ in range(rnd.choice([0, 1, 2, 3, 4, 5, 6, 8])):     # some too short to draw
            if rnd.random() < 0.5:
                glColor4f(component(), component(), component(), component())
            if normals and rnd.random() < 0.5:
                glNormal3f(coord(), coord(), coord())
            if texcoords and rnd.random() < 0.5:
                glTexCoord2f(coord(), coord())
            if edge_flags and rnd.random() < 0.3:
                glEdgeFlag(rnd.random() < 0.5)
            if materials and rnd.random() < 0.2:
                glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (rnd.random(), rnd.random(), rnd.random(), 1.0))
            r = rnd.random()
            if r < 0.3:
                glVertex2f(coord(), coord())
            elif r < 0.6:
                glVertex3f(coord(), coord(), coord())
            elif r < 0.8:
                glVertex3fv((coord(), coord(), coord()))
            else:
                glVertex4f(coord(), coord(), coord(), rnd.choice([1.0, 0.5, 2.0]))
        glEnd()
        each()


def _setup_texture():
    tex = (np.arange(8 * 8 * 4) % 251).astype(np.uint8).reshape(8, 8, 4)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)


def _plain(rnd, each):
    glEnable(GL_DEPTH_TEST)
    _primitives(rnd, 150, each)


def _flat_polygon_modes(rnd, each):
    # One mode for both faces: with two, a batch draws its polygons' lines, then their
    # points, so the flushes would show where lines and points overlap.
    glShadeModel(GL_FLAT)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    _primitives(rnd, 100, each, edge_flags=True)
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    _primitives(rnd, 100, each, edge_flags=True)


def _lighting_two_sided(rnd, each):
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
    _primitives(rnd, 100, each, normals=True)
    glEnable(GL_COLOR_MATERIAL)
    _primitives(rnd, 100, each, normals=True, materials=True)


def _matrices_and_fog(rnd, each):
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_END, 2.0)
    for _ in range(10):
        glRotatef(17, 0, 0, 1)
        _primitives(rnd, 8, each)
        glPushMatrix()
        glTranslatef(0.1, 0.0, -0.3)
        _primitives(rnd, 4, each)
        glPopMatrix()


def _textured(rnd, each):
    _setup_texture()
    _primitives(rnd, 60, each, texcoords=True)
    glMatrixMode(GL_TEXTURE)
    glRotatef(30, 0, 0, 1)
    glMatrixMode(GL_MODELVIEW)
    _primitives(rnd, 60, each, texcoords=True)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glEnable(GL_TEXTURE_GEN_S)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_T)
    _primitives(rnd, 60, each, texcoords=True, normals=True)


def _clip_plane_and_arrays(rnd, each):
    glClipPlane(GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
    glEnable(GL_CLIP_PLANE0)
    v = np.array([[rnd.uniform(-1, 1) for _ in range(3)] for _ in range(12)], np.float32)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, v)
    for _ in range(20):
        _primitives(rnd, 3, each)
        glDrawArrays(GL_TRIANGLES, 0, 12)
        each()
    glDisableClientState(GL_VERTEX_ARRAY)


def _display_lists(rnd, each):
    glNewList(1, GL_COMPILE)
    _primitives(rnd, 10, lambda: None, edge_flags=True)
    glEndList()
    glNewList(2, GL_COMPILE)
    glColor3f(1, 0, 0)
    glVertex2f(0.5, 0.5)
    glColor3f(0, 1, 0)
    glVertex2f(-0.5, 0.5)
    glEndList()
    for k in range(10):
        glColor3f(k / 10, 0.5, 0.2)
        glCallList(1)
        each()
        glBegin(GL_TRIANGLES)
        glVertex2f(rnd.uniform(-1, 1), rnd.uniform(-1, 1))
        glCallList(2)           # vertices of the caller's primitive
        glEnd()
        each()
        _primitives(rnd, 3, each)


SCENES = [_plain, _flat_polygon_modes, _lighting_two_sided, _matrices_and_fog, _textured,
          _clip_plane_and_arrays, _display_lists]


@pytest.mark.parametrize("scene", SCENES, ids=[s.__name__.strip("_") for s in SCENES])
def test_picture_does_not_depend_on_flushes(scene):
    results = []
    for each in (lambda: None, glFinish):
        c = _context_for_scene()
        try:
            scene(random.Random(scene.__name__), each)
            glFinish()
            results.append((c.fb.colors[0].copy(), np.asarray(c.fb.depth_stencil).copy()))
        finally:
            _context.make_current(None)
    (merged_colour, merged_ds), (alone_colour, alone_ds) = results
    assert (merged_colour != np.array([25, 51, 76, 0], np.uint8)).any()    # something was drawn
    np.testing.assert_array_equal(merged_colour, alone_colour)
    np.testing.assert_array_equal(merged_ds, alone_ds)


def test_rows_of_dropped_primitives_do_not_shift_the_next():
    """A primitive too short to draw leaves no rows behind in the shared lists."""
    c = _context_for_scene()
    try:
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0)
        glVertex2f(-1, -1)
        glVertex2f(1, -1)
        glVertex2f(0, 1)
        glEnd()
        glBegin(GL_TRIANGLES)          # two vertices: nothing drawn
        glColor3f(0, 0, 1)
        glVertex2f(-1, -1)
        glVertex2f(1, 1)
        glEnd()
        st = c.state
        assert len(st.vcolors) == 3 and len(st.verts) == 12     # the first triangle's rows only
        glBegin(GL_TRIANGLES)
        glColor3f(0, 1, 0)
        glVertex2f(0.8, 0.8)
        glVertex2f(1.0, 0.8)
        glVertex2f(1.0, 1.0)
        glEnd()
        glFinish()
        rgba = c.fb.colors[0]
        assert tuple(rgba[H // 2, W // 2, :3]) == (255, 0, 0)
        assert (rgba[..., 1] == 255).any() and not (rgba[..., 2] == 255).any()
    finally:
        _context.make_current(None)
