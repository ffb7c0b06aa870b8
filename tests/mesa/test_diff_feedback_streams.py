"""Feedback streams against Mesa, token for token: every primitive type in every polygon
mode, clipped by each face of the view volume and by user planes, culled, two-sided,
offset, from immediate mode, display lists and vertex arrays, in every feedback type;
then random scenes (hypothesis).

The scenes run on Mesa llvmpipe and on glemu in GL_FEEDBACK mode (test_diff_feedback.py's
run_both: 64x48 window, raw C results) and the two buffers are compared record by record:
the same tokens in the same order (GL_LINE_RESET_TOKEN apart from GL_LINE_TOKEN, pixel
and pass-through tokens included), the same vertex count per polygon, and each value
within test_diff_feedback.assert_vertices_close's tolerances (Mesa works in float32).

Feedback is Mesa's common code (the gallium draw module with the state tracker's
feedback stage), the same for llvmpipe and softpipe: test_softpipe_gives_the_same_stream
checks that once.

Left out, where glemu keeps the spec rather than a Mesa defect:
- GL_FLAT in fill mode: Mesa reports each vertex's own colour (and, for the vertices
  clipping makes, whatever its scratch vertices held); glemu the provoking vertex's
  (spec 2.14.7). Flat scenes compare positions only.
- glEdgeFlag: Mesa 22 reports nothing for a glBegin that uses it (tests/gl covers it).
- Primitives merged in a display list: Mesa joins consecutive triangle strips of a list
  with degenerate triangles, which show in feedback, and loses a second GL_LINE_LOOP;
  glemu does neither. The list test compiles one primitive per list.
- Polygon offset of a zero-area triangle whose depth is linear along its line: Mesa's
  float32 slopes come out 0/0 (depth 0), glemu's float64 ones need not.
"""
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from oracle import requires_mesa
from test_diff_feedback import SIZES, compare_streams, mesa_feedback

TYPES = {"2D": 0x0600, "3D": 0x0601, "3D_COLOR": 0x0602, "3D_COLOR_TEXTURE": 0x0603, "4D_COLOR_TEXTURE": 0x0604}


# ---- scene pieces ----------------------------------------------------------------------
COLOURS = [(1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 1), (1, 1, 0, 0.25), (0, 1, 1, 0.75)]
SQUARE = [(-0.5, -0.5, 0.1), (0.5, -0.45, 0.2), (0.55, 0.5, -0.3), (-0.45, 0.55, 0.0)]
PENTAGON = [(0, -0.6, 0.1), (0.6, -0.2, 0.3), (0.4, 0.5, -0.2), (-0.4, 0.5, 0.0), (-0.6, -0.2, 0.4)]
STRIP = [(-0.5, -0.5, 0), (-0.45, 0.5, 0.1), (0, -0.5, 0.2), (0.05, 0.5, 0.3), (0.5, -0.45, 0.4),
         (0.55, 0.5, 0.5)]
PRIMITIVES = {
    "GL_POINTS": PENTAGON, "GL_LINES": SQUARE, "GL_LINE_STRIP": PENTAGON, "GL_LINE_LOOP": PENTAGON,
    "GL_TRIANGLES": PENTAGON[:3] + SQUARE[:3], "GL_TRIANGLE_STRIP": STRIP, "GL_TRIANGLE_FAN": PENTAGON,
    "GL_QUADS": SQUARE + [(x * 0.5, y * 0.5 + 0.2, z) for x, y, z in SQUARE], "GL_QUAD_STRIP": STRIP,
    "GL_POLYGON": PENTAGON,
}
# How each clipping case moves and scales the shapes so that one face cuts them.
CLIPS = {
    "inside": ((0, 0, 0), (1, 1, 1)),
    "right": ((0.9, 0, 0), (1, 1, 1)), "left": ((-0.9, 0, 0), (1, 1, 1)),
    "top": ((0, 0.8, 0), (1, 1, 1)), "bottom": ((0, -0.8, 0), (1, 1, 1)),
    "near": ((0, 0, -0.8), (1, 1, 3)), "far": ((0, 0, 0.8), (1, 1, 3)),
    "corner": ((0.9, 0.85, 0.5), (1.5, 1.5, 3)), "all": ((0, 0, 0), (2.6, 2.4, 6)),
}


def draw(g, mode, verts, move=(0, 0, 0), scale=(1, 1, 1), colours=COLOURS):
    g.glBegin(getattr(g, mode))
    for k, v in enumerate(verts):
        g.glColor4f(*colours[k % len(colours)])
        g.glTexCoord4f(v[0] * 0.5 + 0.5, v[1] * 0.25, 0.5, 1.0)
        g.glVertex3f(*(m + s * c for m, s, c in zip(move, scale, v)))
    g.glEnd()


def polygon_mode(g, front, back):
    g.glPolygonMode(g.GL_FRONT, getattr(g, front))
    g.glPolygonMode(g.GL_BACK, getattr(g, back))


# ---- fixed scenes ----------------------------------------------------------------------
# glPolygonMode concerns polygons only: points and lines run in GL_FILL alone.
PRIMITIVE_MODES = [(p, m) for p in PRIMITIVES for m in ("GL_FILL", "GL_LINE", "GL_POINT")
                   if m == "GL_FILL" or p not in ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP")]


@requires_mesa
@pytest.mark.parametrize("clip", list(CLIPS))
@pytest.mark.parametrize("prim,mode", PRIMITIVE_MODES)
def test_primitive_clipped_equals_mesa(prim, mode, clip):
    move, scale = CLIPS[clip]

    def scene(g):
        polygon_mode(g, mode, mode)
        draw(g, prim, PRIMITIVES[prim], move, scale)
        # The same shape mirrored: its faces turn the other way.
        draw(g, prim, [(-x, y, z) for x, y, z in PRIMITIVES[prim]], move, scale, COLOURS[::-1])
        draw(g, "GL_POINTS", [(0.1, 0.2, 0.3)])    # never empty, even where all is cut away
    compare_streams(scene)


@requires_mesa
@pytest.mark.parametrize("type", list(TYPES))
def test_feedback_types_equal_mesa(type):
    def scene(g):
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-0.6, 0.6, -0.5, 0.5, 1, 5)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glTranslatef(0.1, -0.2, -2.4)
        g.glRotatef(55, 1, 0.4, 0)
        for prim in PRIMITIVES:
            draw(g, prim, [(2 * x, 2 * y, 2 * z) for x, y, z in PRIMITIVES[prim]])
        g.glPassThrough(7.0)
        g.glRasterPos3f(-0.2, 0.1, 0.3)
        g.glBitmap(0, 0, 0, 0, 2.0, 1.0, None)
        g.glDrawPixels(1, 1, g.GL_RGBA, g.GL_UNSIGNED_BYTE, b"\0\0\0\0")
        g.glCopyPixels(0, 0, 2, 2, g.GL_COLOR)
    compare_streams(scene, TYPES[type])


STATES = {
    "cull_back": lambda g: g.glEnable(g.GL_CULL_FACE),
    "cull_front": lambda g: (g.glEnable(g.GL_CULL_FACE), g.glCullFace(g.GL_FRONT)),
    "cull_both": lambda g: (g.glEnable(g.GL_CULL_FACE), g.glCullFace(g.GL_FRONT_AND_BACK)),
    "cw_cull_back": lambda g: (g.glFrontFace(g.GL_CW), g.glEnable(g.GL_CULL_FACE)),
    "line_front_point_back": lambda g: polygon_mode(g, "GL_LINE", "GL_POINT"),
    "fill_front_line_back_cw": lambda g: (g.glFrontFace(g.GL_CW), polygon_mode(g, "GL_FILL", "GL_LINE")),
    "offset_fill": lambda g: (g.glEnable(g.GL_POLYGON_OFFSET_FILL), g.glPolygonOffset(2.5, 4.0)),
    "offset_line_point": lambda g: (polygon_mode(g, "GL_LINE", "GL_POINT"), g.glEnable(g.GL_POLYGON_OFFSET_LINE),
                                    g.glEnable(g.GL_POLYGON_OFFSET_POINT), g.glPolygonOffset(-3.0, 1.0)),
    "offset_huge": lambda g: (g.glEnable(g.GL_POLYGON_OFFSET_FILL), g.glPolygonOffset(-400.0, 0.0)),
    "user_planes": lambda g: (g.glClipPlane(g.GL_CLIP_PLANE0, (1.0, 0.5, 0.0, -0.13)), g.glEnable(g.GL_CLIP_PLANE0),
                              g.glClipPlane(g.GL_CLIP_PLANE3, (0.0, -1.0, 0.3, 0.41)), g.glEnable(g.GL_CLIP_PLANE3)),
    "user_planes_lines": lambda g: (STATES["user_planes"](g), polygon_mode(g, "GL_LINE", "GL_LINE")),
    "user_planes_points": lambda g: (STATES["user_planes"](g), polygon_mode(g, "GL_POINT", "GL_POINT")),
    "wide_stippled_lines_big_points": lambda g: (g.glLineWidth(5), g.glEnable(g.GL_LINE_STIPPLE),
                                                 g.glLineStipple(3, 0x0F0F), g.glPointSize(6),
                                                 g.glEnable(g.GL_LINE_SMOOTH)),
}


def _two_sided(g, extra=None):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, 1)
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.1, 0.8, 0.3, 1.0))
    g.glNormal3f(0.1, 0.2, 0.97)


STATES["two_sided"] = _two_sided
STATES["cull_front_line_front_point_back"] = lambda g: (STATES["cull_front"](g), STATES["line_front_point_back"](g))
STATES["two_sided_lines"] = lambda g: (_two_sided(g), polygon_mode(g, "GL_LINE", "GL_FILL"))


@requires_mesa
@pytest.mark.parametrize("state", list(STATES))
def test_state_equals_mesa(state):
    def scene(g):
        STATES[state](g)
        for k, prim in enumerate(PRIMITIVES):
            move, scale = list(CLIPS.values())[k % len(CLIPS)]
            draw(g, prim, PRIMITIVES[prim], move, scale)
            draw(g, prim, [(-x, y, z) for x, y, z in PRIMITIVES[prim]], move, scale)
    compare_streams(scene, ztol=1e-5 if "offset" in state else None)


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE"])
def test_flat_shading_positions_equal_mesa(mode):
    def scene(g):
        g.glShadeModel(g.GL_FLAT)
        polygon_mode(g, mode, mode)
        for prim in PRIMITIVES:
            draw(g, prim, PRIMITIVES[prim], *CLIPS["corner"])
    compare_streams(scene, colours=False)


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE", "GL_POINT"])
def test_display_lists_equal_mesa(mode):
    # One glBegin/glEnd per list, the lists compiled before entering GL_FEEDBACK: Mesa 22
    # joins consecutive primitives of a list (strips with degenerate triangles, and a
    # second GL_LINE_LOOP vanishes) and crashes replaying some longer lists in feedback.
    def setup(g):
        for k, prim in enumerate(PRIMITIVES):
            for j, place in enumerate((CLIPS["corner"], CLIPS["inside"])):
                g.glNewList(1 + 2 * k + j, g.GL_COMPILE)
                draw(g, prim, PRIMITIVES[prim], *place)
                g.glEndList()

    def scene(g):
        polygon_mode(g, mode, mode)
        for k in range(2 * len(PRIMITIVES)):
            g.glCallList(1 + k)
        g.glRectf(-0.5, -0.5, 0.5, 0.4)
        g.glRectf(-2, -0.2, 0.3, 3)
    compare_streams(scene, setup=setup)


@requires_mesa
@pytest.mark.parametrize("mode", ["GL_FILL", "GL_LINE"])
def test_vertex_arrays_equal_mesa(mode):
    verts = np.array(STRIP, np.float32) * np.float32(1.8)
    cols = np.array([COLOURS[k % len(COLOURS)] for k in range(len(STRIP))], np.float32)

    def scene(g):
        polygon_mode(g, mode, mode)
        g.glEnableClientState(g.GL_VERTEX_ARRAY)
        g.glEnableClientState(g.GL_COLOR_ARRAY)
        g.glVertexPointer(3, g.GL_FLOAT, 0, verts)
        g.glColorPointer(4, g.GL_FLOAT, 0, cols)
        for prim in PRIMITIVES:
            g.glDrawArrays(getattr(g, prim), 0, len(STRIP))
        g.glDrawElements(g.GL_QUADS, 8, g.GL_UNSIGNED_INT, np.array([5, 4, 2, 3, 0, 1, 3, 2], np.uint32))
        g.glDrawElements(g.GL_TRIANGLE_FAN, 5, g.GL_UNSIGNED_INT, np.array([3, 0, 1, 4, 5], np.uint32))
        g.glDisableClientState(g.GL_COLOR_ARRAY)
        g.glDisableClientState(g.GL_VERTEX_ARRAY)
    compare_streams(scene)


@requires_mesa
@pytest.mark.parametrize("state", [None, "cull_back", "cull_front", "two_sided", "line_front_point_back",
                                   "cull_front_line_front_point_back"])
def test_degenerate_triangles_equal_mesa(state):
    """Zero-area triangles (a repeated vertex, three collinear ones): Mesa emits them with
    the front colour; with culling on they are back faces (culled so, drawn in the back
    face's polygon mode), with culling off they take a clockwise face's polygon mode."""
    tris = [(-0.5, -0.5, 0), (0.5, 0.5, 0.25), (0.5, 0.5, 0.25), (-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0),
            (-0.5, -0.5, 0), (0.5, 0.5, 0.25), (0, 0, 0.5)]

    def scene(g):
        if state:
            STATES[state](g)
        draw(g, "GL_TRIANGLES", tris)
        g.glFrontFace(g.GL_CW)
        draw(g, "GL_TRIANGLES", tris)
    compare_streams(scene, 0x0602)


@requires_mesa
def test_reset_pending_after_a_polygon_goes_to_the_next_line():
    """A polygon in line mode whose edges are all clipped away leaves its stipple reset to
    the next line reported, a plain GL_LINES segment here."""
    def scene(g):
        polygon_mode(g, "GL_LINE", "GL_LINE")
        # Near-clipped to a sliver whose remaining edges lie on the cut: none is drawn.
        draw(g, "GL_TRIANGLES", [(-0.5, -0.5, -1.5), (0.5, -0.5, -1.5), (0.0, 0.5, -0.5)])
        draw(g, "GL_LINES", SQUARE)
        draw(g, "GL_TRIANGLES", PENTAGON[:3])
        draw(g, "GL_LINE_STRIP", PENTAGON)
    compare_streams(scene)


@requires_mesa
def test_softpipe_gives_the_same_stream():
    """Feedback is Mesa's common code: llvmpipe and softpipe agree. Run in a subprocess,
    as PyOpenGL and OSMesa pick the driver once per process."""
    import subprocess
    import sys
    here = os.path.dirname(os.path.abspath(__file__))
    code = (
        "import sys, numpy as np; sys.path[:0] = [%r, %r];"
        "import test_diff_feedback_streams as T;"
        "n, v = T.mesa_feedback(T.softpipe_scene, 0x0603, 8192); np.save(sys.argv[1], v[:n])"
    ) % (here, os.path.dirname(here))
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "soft.npy")
        env = dict(os.environ, GALLIUM_DRIVER="softpipe", PYOPENGL_PLATFORM="osmesa")
        subprocess.run([sys.executable, "-c", code, out], check=True, env=env, timeout=300)
        soft = np.load(out)
    n, llvm = mesa_feedback(softpipe_scene, 0x0603, 8192)
    assert n > 0 and len(soft) == n
    np.testing.assert_array_equal(soft, llvm[:n])


def softpipe_scene(g):
    STATES["line_front_point_back"](g)
    for prim in PRIMITIVES:
        draw(g, prim, PRIMITIVES[prim], *CLIPS["corner"])


# ---- random scenes ---------------------------------------------------------------------
# Vertices near a grid of 1/8 (within +-1.6: the view volume's faces cut many
# primitives), each moved off it by a small smooth function of its position: repeated
# vertices stay repeated (zero-area triangles, exactly so on both sides), while three
# vertices or cut points are collinear only by accident. A triangle that clipping leaves
# with nearly no area has a facing that float32 and float64 rounding decide differently,
# which the grid alone would produce often (cut points on one line through grid points).
def _off_grid(k):
    x, y, z = (c / 8 for c in k)
    j = 0.01 * np.sin(7.1 * x + 3.3 * y + 5.7 * z + 0.4)
    return (x + j, y - 0.7 * j, z + 0.3 * j)


coord = st.integers(-12, 12)
vertex = st.tuples(coord, coord, coord).map(_off_grid)
primitive = st.tuples(st.sampled_from(sorted(PRIMITIVES)), st.lists(vertex, min_size=1, max_size=9))
scene_state = st.fixed_dictionaries({
    "front": st.sampled_from(["GL_FILL", "GL_LINE", "GL_POINT"]),
    "back": st.sampled_from(["GL_FILL", "GL_LINE", "GL_POINT"]),
    "cull": st.sampled_from([None, "GL_BACK", "GL_FRONT"]),
    "cw": st.booleans(),
    "offset": st.sampled_from([None, 1.5, -2.0]),
    "plane": st.booleans(),
})


@requires_mesa
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(state=scene_state, prims=st.lists(primitive, min_size=1, max_size=5), type=st.sampled_from(sorted(SIZES)))
def test_random_scenes_equal_mesa(state, prims, type):
    def scene(g):
        polygon_mode(g, state["front"], state["back"])
        if state["cull"]:
            g.glEnable(g.GL_CULL_FACE)
            g.glCullFace(getattr(g, state["cull"]))
        if state["cw"]:
            g.glFrontFace(g.GL_CW)
        if state["offset"] is not None:
            for cap in ("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT"):
                g.glEnable(getattr(g, cap))
            g.glPolygonOffset(state["offset"], 1.0)
        if state["plane"]:
            g.glClipPlane(g.GL_CLIP_PLANE1, (0.5, -1.0, 0.25, 0.5))
            g.glEnable(g.GL_CLIP_PLANE1)
        for mode, verts in prims:
            draw(g, mode, verts)
        g.glPassThrough(1.0)
    compare_streams(scene, type, allow_empty=True, ztol=None if state["offset"] is None else 1e-4)
