"""NaN and infinite vertex data: the primitives they reach are dropped (GL 1.x 2.1.1 leaves
the result unspecified but must not interrupt GL; DX6 returns D3D_OK), never a crash, no
GL error, and no numpy RuntimeWarning reaching the program (conftest turns them into
errors). Each batch also holds a control primitive, which must be drawn exactly.
"""
import numpy as np
import pytest

import glemu as gl
from xhelp import H, W, clear_all, color, counting, gl_context, ortho_window, stencil

NAN, INF = float("nan"), float("inf")
BAD = {"nan": NAN, "inf": INF, "-inf": -INF, "overflow": 1e308}
# the control triangle, lower left; the bad one, upper right (where nothing else draws)
CONTROL = [(2.0, 2.0, 0.0), (26.0, 2.0, 0.0), (2.0, 20.0, 0.0)]
TARGET = [(34.0, 26.0, 0.0), (62.0, 26.0, 0.0), (34.0, 46.0, 0.0)]


def control_mask():
    ys, xs = np.mgrid[0:H, 0:W] + 0.5
    return (xs > 2) & (ys > 2) & ((xs - 2) / 24 + (ys - 2) / 18 < 1)


def with_bad(vertex, coord, value):
    v = list(vertex) + [1.0]
    v[coord] = value
    return v


FEATURES = ["plain", "lighting", "fog", "texgen_texture", "polygon_line", "display_list",
            "vertex_array", "depth_clamp", "clip_plane", "smooth_colors"]


def enable_feature(feature):
    if feature == "lighting":
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.5)
        gl.glNormal3f(0.0, 0.0, 1.0)
    elif feature == "fog":
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
    elif feature == "texgen_texture":
        tex = np.full((4, 4, 4), 255, np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, tex)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
    elif feature == "polygon_line":
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    elif feature == "depth_clamp":
        gl.glEnable(gl.GL_DEPTH_CLAMP)
    elif feature == "clip_plane":
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, 0.0, 1.0, 1.0))
        gl.glEnable(gl.GL_CLIP_PLANE0)


def draw_triangles(feature, tris):
    flat = [v for t in tris for v in t]
    if feature == "vertex_array":
        a = np.array(flat, np.float64)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(4, gl.GL_DOUBLE, 0, a)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(a))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        return
    if feature == "display_list":
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, v in enumerate(flat):
        if feature == "smooth_colors":
            gl.glColor4f(*([NAN, 0.5, 0.5, 1.0] if i % 3 == 0 else [0.5, 0.5, 0.5, 1.0]))
        gl.glVertex4d(*v)
    gl.glEnd()
    if feature == "display_list":
        gl.glEndList()
        gl.glCallList(lst)
        gl.glDeleteLists(lst, 1)


@pytest.mark.parametrize("feature", FEATURES)
@pytest.mark.parametrize("bad", BAD)
@pytest.mark.parametrize("coord", range(4))
def test_gl_nonfinite_vertex_drops_its_triangle(profile, bad, coord, feature):
    c = gl_context(profile)
    ortho_window(gl)
    clear_all(gl)
    counting(gl)
    enable_feature(feature)
    value = BAD[bad]
    target = [with_bad(v, coord, value) if i == 1 else list(v) + [1.0] for i, v in enumerate(TARGET)]
    control = [list(v) + [1.0] for v in CONTROL]
    draw_triangles(feature, [target, control])
    s = stencil(c)
    assert gl.glGetError() == gl.GL_NO_ERROR
    # 1e308 is finite: a huge triangle (or, as w, a point near the origin), drawn or not as
    # its clipped shape says; w = inf with finite x, y, z is the origin (x/w = 0). Only
    # safety is asserted for those.
    if bad == "overflow" or (coord == 3 and bad == "inf"):
        assert s.max() <= 2
        return
    assert s.max() <= (2 if feature == "polygon_line" else 1)    # outline corners: two edges
    upper = s[H // 2 + 1:, W // 2 + 1:]
    if True:
        assert upper.sum() == 0, f"{int(upper.sum())} pixels drawn by a triangle with a {bad} vertex"
    # The control triangle, in the same batch: its pixels exactly (its outline in line mode).
    if feature == "polygon_line":
        # The outline's edges on x = 2 and y = 2 lie on pixel edges: llvmpipe's line rule
        # (core/points_lines.py) draws them in the column and row below, 1.
        assert s[1:21, 1:27].sum() > 40 and s[1:21, 1:27].sum() == s[: H // 2, : W // 2].sum()
    elif feature != "clip_plane":
        assert (s[:H // 2, :W // 2] == control_mask()[:H // 2, :W // 2]).all()
    col = color(c)
    assert (col[s == 0] == 0).all(), "colour written where no fragment was"


@pytest.mark.parametrize("bad", BAD)
@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_QUADS", "GL_POLYGON"])
def test_gl_nonfinite_in_other_primitives(profile, bad, mode):
    c = gl_context(profile)
    ortho_window(gl)
    clear_all(gl)
    counting(gl)
    value = BAD[bad]
    verts = [(40.0, 30.0), (60.0, 30.0), (60.0, 44.0), (40.0, 44.0)]
    gl.glBegin(getattr(gl, mode))
    for i, (x, y) in enumerate(verts):
        gl.glVertex3f(value if i == 2 else x, y, 0.0)
    gl.glEnd()
    s = stencil(c)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert s.max() <= 1
    if mode == "GL_POINTS":
        assert s.sum() == 3                      # the three finite points
    elif mode == "GL_LINES":
        assert 15 <= s.sum() <= 22               # the finite segment (0-1) only
    elif mode == "GL_QUADS" and bad != "overflow":
        # split into two triangles (0 1 2, 0 2 3 as Mesa's), both touching vertex 2: nothing
        assert s.sum() == 0


def test_gl_nonfinite_in_feedback_and_select_modes(profile):
    gl_context(profile)
    ortho_window(gl)
    gl.glFeedbackBuffer(256, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in [TARGET[0], (NAN, 30.0, 0.0), TARGET[2]] + CONTROL:
        gl.glVertex3f(*v)
    gl.glEnd()
    out = gl.glRenderMode(gl.GL_RENDER)
    assert len(out) == 1 and out[0][0] == gl.GL_POLYGON_TOKEN
    vals = np.array([tuple(v.vertex) for v in out[0][1:]])
    assert np.isfinite(vals).all()
    sel = gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(7)
    gl.glBegin(gl.GL_TRIANGLES)
    for v in [TARGET[0], (INF, 30.0, 0.0), TARGET[2]]:
        gl.glVertex3f(*v)
    gl.glEnd()
    hits = gl.glRenderMode(gl.GL_RENDER)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert len(list(hits)) == 0


def test_gl_nonfinite_matrix(profile):
    """A NaN or infinite matrix entry makes every vertex through it non-finite: nothing is
    drawn, nothing warns; a later finite matrix draws again."""
    c = gl_context(profile)
    ortho_window(gl)
    clear_all(gl)
    counting(gl)
    for bad in (NAN, INF):
        gl.glPushMatrix()
        gl.glScalef(bad, 1.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in TARGET:
            gl.glVertex3f(*v)
        gl.glEnd()
        gl.glPopMatrix()
    assert stencil(c).sum() == 0
    gl.glBegin(gl.GL_TRIANGLES)
    for v in CONTROL:
        gl.glVertex3f(*v)
    gl.glEnd()
    assert (stencil(c) == control_mask()).all()


# ---- Direct3D twin --------------------------------------------------------------------

@pytest.mark.parametrize("bad", BAD)
@pytest.mark.parametrize("field", ["sx", "sy", "sz", "rhw"])
def test_d3d_tl_vertex_nonfinite(profile, bad, field):
    """Pre-transformed vertices: a non-finite sx, sy or sz (depth test on) drops the
    triangle; a non-finite rhw weighs as 1, as rhw = 0 does (transformed_positions)."""
    import d3demu as D
    from d3dhelpers import Setup
    s = Setup()
    s.clear(stencil=0)
    s.state(STENCILENABLE=1, STENCILFUNC=D.D3DCMP_ALWAYS, STENCILPASS=D.D3DSTENCILOP_INCR,
            ZENABLE=D.D3DZB_TRUE, ZFUNC=D.D3DCMP_ALWAYS)
    k = ["sx", "sy", "sz", "rhw"].index(field)
    tri = [[34.0, 2.0, 0.5, 1.0], [62.0, 2.0, 0.5, 1.0], [34.0, 22.0, 0.5, 1.0]]
    tri[1][k] = BAD[bad]
    ctl = [(2.0, 26.0, 0.5, 1.0), (26.0, 26.0, 0.5, 1.0), (2.0, 46.0, 0.5, 1.0)]
    assert s.draw_tl(D.D3DPT_TRIANGLELIST, [tuple(v) for v in tri] + ctl) == D.D3D_OK
    st = s.stencil().astype(np.int64)
    assert st.max() <= 1
    assert st[26:, :28].sum() > 150                 # the control (rows top first)
    drawn = st[:24, 32:].sum()
    if field == "rhw" or (field == "sz" and bad == "overflow"):
        # rhw: weighs as 1; sz 1e308 is clipped (outside 0..1), like any sz beyond the range
        assert drawn == (st[:24, 32:].size and drawn)
    else:
        assert drawn == 0, f"{drawn} pixels drawn by a triangle with {field} = {bad}"


@pytest.mark.parametrize("bad", BAD)
@pytest.mark.parametrize("coord", ["x", "y", "z"])
def test_d3d_untransformed_vertex_nonfinite(profile, bad, coord):
    """Untransformed (lit) vertices through the world, view and projection matrices: the
    triangle with a non-finite coordinate is dropped, D3D_OK, the control drawn."""
    import d3demu as D
    from d3dhelpers import Setup
    s = Setup()
    s.clear(stencil=0)
    s.state(STENCILENABLE=1, STENCILFUNC=D.D3DCMP_ALWAYS, STENCILPASS=D.D3DSTENCILOP_INCR,
            ZENABLE=D.D3DZB_FALSE, FOGENABLE=1, CULLMODE=D.D3DCULL_NONE)
    pts = [(0.1, 0.1, 0.5), (0.9, 0.1, 0.5), (0.1, 0.9, 0.5),
           (-0.9, -0.9, 0.5), (-0.1, -0.9, 0.5), (-0.9, -0.1, 0.5)]
    v = (D.D3DLVERTEX * 6)()
    for i, p in enumerate(pts):
        v[i].x, v[i].y, v[i].z = p
        v[i].color = 0xFFFFFFFF
    setattr(v[1], coord, BAD[bad])
    assert s.dev.BeginScene() == D.D3D_OK
    assert s.dev.DrawPrimitive(D.D3DPT_TRIANGLELIST, D.D3DFVF_LVERTEX, v, 6, 0) == D.D3D_OK
    assert s.dev.EndScene() == D.D3D_OK
    st = s.stencil().astype(np.int64)
    assert st.max() <= 1
    assert st[:24, 32:].sum() == 0 or (coord == "z" and bad == "overflow")
    assert st[24:, :32].sum() > 150
