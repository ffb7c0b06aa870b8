"""Alpha test, blending (every GL 1.1 factor pair), colour mask, culling and glFrontFace,
flat vs smooth shading and the provoking vertex of each primitive type."""
import numpy as np
import pytest

from diffutil import compare, ortho_window

W, H = 64, 48
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]


def gradient_quad(gl, x0, y0, x1, y1, c00, c10, c11, c01):
    gl.glBegin(gl.GL_QUADS)
    for (x, y), c in (((x0, y0), c00), ((x1, y0), c10), ((x1, y1), c11), ((x0, y1), c01)):
        gl.glColor4f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("func", FUNCS)
def test_alpha_test(func):
    """Alpha gradient in x; one row band per reference value, including exact 8-bit steps."""
    refs = [0.0, 0.25, 100 / 255, 0.5, 1.0, 0.7]

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)   # alpha test precedes the stencil test
        for k, ref in enumerate(refs):
            gl.glAlphaFunc(getattr(gl, func), ref)
            gradient_quad(gl, 0, 8 * k, W, 8 * k + 8, (1, 0.5, 0, 0), (0, 0.5, 1, 1), (0, 0.5, 1, 1), (1, 0.5, 0, 0))
        gl.glAlphaFunc(gl.GL_ALWAYS, 0)
        # flat alpha exactly at the reference: EQUAL passes
        gl.glAlphaFunc(getattr(gl, func), 0.5)
        gl.glColor4f(1, 1, 1, 0.5)
        gl.glRectf(28, 44, 36, 48)

    # NEVER draws nothing; NOTEQUAL and ALWAYS pass everywhere (stencil all 1): only colour varies
    compare(scene, color_levels=2 if func != "GL_NEVER" else 1,
            stencil_levels=1 if func in ("GL_NEVER", "GL_NOTEQUAL", "GL_ALWAYS") else 2)


SRC_FACTORS = ["GL_ZERO", "GL_ONE", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA",
               "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE"]
DST_FACTORS = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
               "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA"]


@pytest.mark.parametrize("src", SRC_FACTORS)
def test_blend_factors(src):
    """One source factor against all eight destination factors (one 8-pixel column each),
    over a destination with colour and alpha gradients, with a smooth-shaded source."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gradient_quad(gl, 0, 0, W, H, (0.1, 0.9, 0.3, 0.0), (0.8, 0.2, 0.6, 0.35),
                      (1.0, 1.0, 0.0, 1.0), (0.0, 0.4, 1.0, 0.7))
        gl.glEnable(gl.GL_BLEND)
        for k, dst in enumerate(DST_FACTORS):
            gl.glBlendFunc(getattr(gl, src), getattr(gl, dst))
            gradient_quad(gl, 8 * k, 0, 8 * k + 8, H, (0.9, 0.1, 0.5, 1.0), (0.3, 0.7, 0.2, 0.6),
                          (0.6, 0.5, 0.9, 0.0), (0.0, 1.0, 0.4, 0.25))

    compare(scene, color_levels=100, stencil=False, depth=False)


def test_blend_exact_values():
    """Flat colours chosen on 8-bit steps: results that are exact in 8 bits (x/255 * y/255)."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for k, (dst, src) in enumerate([((255, 0, 128, 255), (128, 255, 0, 128)),
                                        ((1, 2, 3, 4), (254, 253, 252, 251)),
                                        ((200, 100, 50, 25), (64, 32, 16, 8)),
                                        ((0, 255, 127, 129), (255, 0, 129, 127))]):
            gl.glDisable(gl.GL_BLEND)
            gl.glColor4ub(*dst)
            gl.glRecti(0, 12 * k, W, 12 * k + 12)
            gl.glEnable(gl.GL_BLEND)
            for j, (s, d) in enumerate([("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"), ("GL_ONE", "GL_ONE"),
                                        ("GL_DST_COLOR", "GL_ZERO"), ("GL_ONE_MINUS_DST_ALPHA", "GL_DST_ALPHA"),
                                        ("GL_SRC_ALPHA_SATURATE", "GL_ONE"), ("GL_ZERO", "GL_SRC_COLOR"),
                                        ("GL_ONE_MINUS_DST_COLOR", "GL_ONE_MINUS_SRC_COLOR"),
                                        ("GL_DST_ALPHA", "GL_SRC_ALPHA")]):
                gl.glBlendFunc(getattr(gl, s), getattr(gl, d))
                gl.glColor4ub(*src)
                gl.glRecti(8 * j, 12 * k, 8 * j + 8, 12 * k + 12)

    compare(scene, color_levels=20, stencil=False, depth=False)


@pytest.mark.parametrize("mask", [(True, False, True, False), (False, True, False, True),
                                  (False, False, False, True), (True, True, True, False)])
def test_color_mask(mask):
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClearColor(0.2, 0.4, 0.6, 0.8)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(*mask)
        gradient_quad(gl, 4, 4, 60, 44, (1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 0), (1, 1, 1, 0.25))
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glColor4f(0.1, 0.1, 0.1, 0.1)
        gl.glRecti(20, 10, 40, 40)

    compare(scene, color_levels=10, stencil=False, depth=False)


@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
@pytest.mark.parametrize("cull", [None, "GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"])
def test_culling(front, cull):
    """Counter-clockwise and clockwise triangles, strips (alternating winding) and quads."""
    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glFrontFace(getattr(gl, front))
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
            gl.glCullFace(getattr(gl, cull))
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(2, 2), gl.glVertex2f(20, 2), gl.glVertex2f(10, 20)      # CCW
        gl.glColor3f(0, 1, 0)
        gl.glVertex2f(22, 2), gl.glVertex2f(30, 20), gl.glVertex2f(40, 2)     # CW
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_STRIP)                                       # CCW, CW-as-listed, ...
        for k in range(6):
            gl.glColor3f(k / 5, 0.5, 1 - k / 5)
            gl.glVertex2f(2 + 10 * (k // 2), 26 if k % 2 == 0 else 44)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(1, 1, 0)
        gl.glVertex2f(44, 2), gl.glVertex2f(62, 2), gl.glVertex2f(62, 20), gl.glVertex2f(44, 20)
        gl.glColor3f(0, 1, 1)
        gl.glVertex2f(44, 26), gl.glVertex2f(44, 44), gl.glVertex2f(62, 44), gl.glVertex2f(62, 26)
        gl.glEnd()

    nothing = cull == "GL_FRONT_AND_BACK"
    compare(scene, color_levels=1 if nothing else 3, stencil_levels=1 if nothing else 2)


PROVOKING_CASES = {
    # GL 1.5 table 2.9: flat colour comes from vertex 3i (triangles), i+2 (strip, fan),
    # 4i (quads), 2i+2 (quad strip), 1 (polygon), i+1 (lines), 2i (independent lines)
    "GL_TRIANGLES": [(2, 2), (30, 4), (12, 40), (34, 6), (62, 10), (40, 44)],
    "GL_TRIANGLE_STRIP": [(2, 2), (4, 44), (20, 3), (22, 45), (40, 2), (42, 44), (62, 3)],
    "GL_TRIANGLE_FAN": [(32, 24), (60, 24), (50, 44), (20, 46), (4, 30), (10, 4), (50, 2)],
    "GL_QUADS": [(2, 2), (28, 2), (28, 44), (2, 44), (34, 4), (62, 4), (60, 40), (36, 46)],
    "GL_QUAD_STRIP": [(2, 2), (2, 44), (20, 4), (20, 46), (40, 2), (40, 44), (62, 4), (62, 46)],
    "GL_POLYGON": [(10, 2), (50, 4), (62, 30), (30, 46), (2, 30)],
    "GL_LINES": [(2, 2.5), (60, 40.5), (2, 40.5), (60, 2.5), (30.5, 2), (31.5, 46)],
    "GL_LINE_STRIP": [(2, 2.5), (60, 10.5), (3, 20.5), (61, 30.5), (4, 45.5)],
    "GL_LINE_LOOP": [(4.5, 4.5), (58.5, 6.5), (52.5, 42.5), (8.5, 40.5)],
}


@pytest.mark.parametrize("shade", ["GL_FLAT", "GL_SMOOTH"])
@pytest.mark.parametrize("mode", list(PROVOKING_CASES))
def test_shading_and_provoking_vertex(mode, shade):
    """Colours only: for lines they are compared where both sides drew a fragment (line
    coverage has its own tests in test_diff_primitives.py)."""
    verts = PROVOKING_CASES[mode]
    is_line = mode.startswith("GL_LINE")

    def scene(gl):
        ortho_window(gl, W, H)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        gl.glShadeModel(getattr(gl, shade))
        gl.glBegin(getattr(gl, mode))
        for k, v in enumerate(verts):
            gl.glColor4ub((k * 91 + 20) % 256, (k * 53 + 200) % 256, (k * 37 + 90) % 256, 255 - 17 * k)
            gl.glVertex2f(*v)
        gl.glEnd()

    levels = 2 if shade == "GL_FLAT" else 10
    if not is_line:
        compare(scene, color_levels=levels, stencil=False, depth=False)
        return
    mesa, ours = compare(scene, color_levels=levels, stencil=False, color=False, depth=False)
    if ours is None:
        return
    both = (mesa.stencil == 1) & (ours.stencil == 1)     # drawn once on each side
    assert both.sum() > 50
    cd = np.abs(mesa.color.astype(int) - ours.color.astype(int)).max(axis=2)
    bad = np.argwhere(both & (cd > 1))
    assert len(bad) == 0, (f"{len(bad)} line pixels differ in colour, first (row, col) {bad[0].tolist()}: "
                           f"mesa {mesa.color[tuple(bad[0])]} glemu {ours.color[tuple(bad[0])]}")
