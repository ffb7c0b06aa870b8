"""One scene, two APIs: a DX6 scene description drawn through d3demu and, converted by
the documented convention differences, through glemu (imported by the conformance tests;
not a test module).

A scene is a list of steps written in Direct3D's terms:

- `Clear(flags, z, stencil, rects)`: `IDirect3DViewport3::Clear2`, rects (x1, y1, x2, y2)
  in render-target pixels, y down.
- `States({D3DRENDERSTATE_*: value})` (`states(STENCILFUNC=..., ...)` builds one):
  `IDirect3DDevice3::SetRenderState` for each.
- `TL(ptype, points)`: `DrawPrimitive(ptype, D3DFVF_TLVERTEX, ...)`, points (sx, sy, sz)
  or (sx, sy, sz, rhw) in D3D screen coordinates (pixel centres on integers, y down).
- `Mesh(ptype, points, world, view, proj)`: untransformed `D3DFVF_LVERTEX` vertices under
  the three D3D transforms (row vectors, clip z from 0 to w).
- `Viewport(x, y, w, h, min_z, max_z)`: `SetViewport2` (clip volume -1, 1, 2, 2); a scene
  starts with the whole target, depth 0..1.

`render_d3d` issues those calls. `render_gl` issues what a GL 1.x program writes for the
same picture, each difference being one of the documented conventions, applied in the
scene's translation and never in the comparison:

1. A D3D screen point (X, Y) is on the pixel of the GL window point (X + 0.5, H - Y - 0.5);
   GL rows are bottom-up, so GL's buffers are compared flipped vertically.
2. Pre-transformed sz (0..1) is GL's window z under glOrtho(0, W, 0, H, 0, -1)
   (z_ndc = 2 sz - 1); a D3DTLVERTEX with rhw becomes glVertex4f(x/rhw, y/rhw, z/rhw, 1/rhw).
3. Untransformed: GL's projection is the transpose of D3D's W V P (column vectors), with
   clip z mapped 0..w -> -w..w (z' = 2z - w) and the half-pixel shift of rule 1 in clip
   space (x' = x + w/vw, y' = y - w/vh for a viewport vw x vh): D3D's viewport puts NDC -1
   on a pixel centre, GL's on a pixel edge. The viewport (x, y, w, h), y down, is
   glViewport(x, H - y - h, w, h), MinZ..MaxZ glDepthRange. Pre-transformed vertices are
   clipped to the viewport's rectangle: the twin's glOrtho spans that rectangle.
4. CULLMODE CCW culls what appears counterclockwise on the screen: GL's front faces under
   glFrontFace(GL_CCW), so glCullFace(GL_FRONT); CULLMODE CW is glCullFace(GL_BACK).
5. ZBIAS n is glPolygonOffset(-n, -n) on filled polygons (Wine's mapping).
6. Stencil ops: INCRSAT/DECRSAT are GL_INCR/GL_DECR (clamp), INCR/DECR are
   GL_INCR_WRAP/GL_DECR_WRAP (EXT_stencil_wrap, in glemu).
7. Clear2 writes every stencil bit whatever STENCILWRITEMASK says, and the depth whatever
   ZWRITEENABLE says (d3demu's documented choice, as Wine's wined3d); glClear honours
   glStencilMask and glDepthMask, so the GL twin opens both masks around the clear. A
   rect becomes glScissor(x1, H - y2, x2 - x1, y2 - y1), after clipping it to the viewport
   (Clear2 clips rects to the viewport, and skips inverted ones).

Fill-rule ties are the one difference these rules cannot remove (D3D owns top and left
edges in its y-down screen, GL's llvmpipe rule owns left and bottom edges in its y-up
window; after the flip a horizontal edge through pixel centres belongs to different
pixels). `tie_pixels` finds them, and `assert_twins_agree` refuses a scene that has any:
the tie tests assert each API's ownership against `owned_pixels` instead.
"""
import ctypes
import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

import d3demu as dx
import glemu
from d3demu import present
from glemu import *  # noqa: F401,F403

from contexts import make_ctx

W, H = 64, 48
DEPTH_MAX = (1 << 24) - 1


# ---------------------------------------------------------------- scene description

@dataclass(frozen=True)
class Clear:
    flags: int
    z: float = 1.0
    stencil: int = 0
    rects: tuple = ((0, 0, W, H),)


@dataclass(frozen=True)
class States:
    values: dict


def states(**kw):
    """States from D3DRENDERSTATE_ names without the prefix: states(STENCILFUNC=D3DCMP_LESS)."""
    return States({getattr(dx, "D3DRENDERSTATE_" + k): v for k, v in kw.items()})


@dataclass(frozen=True)
class TL:
    ptype: int
    points: tuple


@dataclass(frozen=True)
class Mesh:
    ptype: int
    points: tuple
    world: np.ndarray = field(default_factory=lambda: np.eye(4))
    view: np.ndarray = field(default_factory=lambda: np.eye(4))
    proj: np.ndarray = field(default_factory=lambda: np.eye(4))


@dataclass(frozen=True)
class Viewport:
    x: int
    y: int
    w: int
    h: int
    min_z: float = 0.0
    max_z: float = 1.0


CLEAR_ALL = Clear(dx.D3DCLEAR_TARGET | dx.D3DCLEAR_ZBUFFER | dx.D3DCLEAR_STENCIL)

# The counting setup of the Wine reference scenes: stencil counts coverage.
COUNTING = dict(STENCILENABLE=1, STENCILFUNC=dx.D3DCMP_ALWAYS, STENCILPASS=dx.D3DSTENCILOP_INCR,
                STENCILZFAIL=dx.D3DSTENCILOP_KEEP, STENCILFAIL=dx.D3DSTENCILOP_KEEP,
                ZFUNC=dx.D3DCMP_ALWAYS, ZWRITEENABLE=0, CULLMODE=dx.D3DCULL_NONE)


def quad(x0, y0, x1, y1, z=0.5):
    """A TRIANGLELIST rectangle in D3D screen coordinates, as the Wine scenes draw it."""
    return TL(dx.D3DPT_TRIANGLELIST, ((x0, y0, z), (x1, y0, z), (x0, y1, z),
                                      (x1, y0, z), (x1, y1, z), (x0, y1, z)))


def f32(m):
    """A matrix as a D3DMATRIX holds it (float32), back in float64."""
    return np.asarray(m, np.float32).astype(np.float64)


# D3D's render-state defaults (DX6 SDK, as the facts file lists them; a Z surface attached):
# the states the GL twin translates (render_gl refuses any other).
D3D_DEFAULTS = {
    dx.D3DRENDERSTATE_ZENABLE: dx.D3DZB_TRUE, dx.D3DRENDERSTATE_ZWRITEENABLE: 1,
    dx.D3DRENDERSTATE_ZFUNC: dx.D3DCMP_LESSEQUAL, dx.D3DRENDERSTATE_CULLMODE: dx.D3DCULL_CCW,
    dx.D3DRENDERSTATE_ZBIAS: 0, dx.D3DRENDERSTATE_STENCILENABLE: 0,
    dx.D3DRENDERSTATE_STENCILFAIL: dx.D3DSTENCILOP_KEEP, dx.D3DRENDERSTATE_STENCILZFAIL: dx.D3DSTENCILOP_KEEP,
    dx.D3DRENDERSTATE_STENCILPASS: dx.D3DSTENCILOP_KEEP, dx.D3DRENDERSTATE_STENCILFUNC: dx.D3DCMP_ALWAYS,
    dx.D3DRENDERSTATE_STENCILREF: 0, dx.D3DRENDERSTATE_STENCILMASK: 0xFFFFFFFF,
    dx.D3DRENDERSTATE_STENCILWRITEMASK: 0xFFFFFFFF,
}


# ---------------------------------------------------------------- D3D matrices and meshes

def perspective_fov_lh(fov, aspect, zn, zf):
    """D3D's left-handed perspective (row vectors; clip z from 0 at zn to w at zf)."""
    ys = 1.0 / math.tan(fov / 2)
    xs = ys / aspect
    q = zf / (zf - zn)
    return np.array([[xs, 0, 0, 0], [0, ys, 0, 0], [0, 0, q, 1], [0, 0, -zn * q, 0]], np.float64)


def rotation_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, -s, 0], [0, 1, 0, 0], [s, 0, c, 0], [0, 0, 0, 1]], np.float64)


def rotation_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1]], np.float64)


def translation(x, y, z):
    m = np.eye(4)
    m[3, :3] = x, y, z
    return m


def box(x0, y0, z0, x1, y1, z1):
    """A closed box as a TRIANGLELIST (row vectors, left-handed), every face clockwise seen
    from outside: D3D's front faces, which the default CULLMODE CCW keeps."""
    c = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    out = []
    for a, b, cc, dd in faces:
        out += [c[a], c[b], c[cc], c[a], c[cc], c[dd]]
    return tuple(out)


# ---------------------------------------------------------------- the D3D renderer

def d3d_viewport(vp, x, y, w, h, min_z=0.0, max_z=1.0):
    v = dx.D3DVIEWPORT2()
    v.dwSize = ctypes.sizeof(v)
    v.dwX, v.dwY, v.dwWidth, v.dwHeight = x, y, w, h
    v.dvClipX, v.dvClipY, v.dvClipWidth, v.dvClipHeight = -1.0, 1.0, 2.0, 2.0
    v.dvMinZ, v.dvMaxZ = min_z, max_z
    assert vp.SetViewport2(v) == dx.D3D_OK


def d3d_setup(width=W, height=H):
    """DirectDraw 4, Direct3D 3, a 32-bit target with a D24S8 Z surface attached, a HAL
    device and a current viewport covering the target (MinZ 0, MaxZ 1)."""
    present.reset()
    dx.configure_headless(output=None, quiet=True)
    hr, dd = dx.DirectDrawCreate(None, None)
    assert hr == dx.DD_OK
    hr, dd4 = dd.QueryInterface(dx.IID_IDirectDraw4)
    assert hr == dx.DD_OK and dd4.SetCooperativeLevel(None, dx.DDSCL_NORMAL) == dx.DD_OK
    hr, d3d = dd4.QueryInterface(dx.IID_IDirect3D3)
    assert hr == dx.DD_OK
    ddsd = dx.DDSURFACEDESC2()
    ddsd.dwSize = ctypes.sizeof(ddsd)
    ddsd.dwFlags = dx.DDSD_CAPS | dx.DDSD_WIDTH | dx.DDSD_HEIGHT
    ddsd.ddsCaps.dwCaps = dx.DDSCAPS_OFFSCREENPLAIN | dx.DDSCAPS_3DDEVICE
    ddsd.dwWidth, ddsd.dwHeight = width, height
    hr, target = dd4.CreateSurface(ddsd, None)
    assert hr == dx.DD_OK

    found = []

    def each_format(pf, ctx):
        ctx.append(dx.DDPIXELFORMAT.from_buffer_copy(pf))
        return dx.D3DENUMRET_OK

    assert d3d.EnumZBufferFormats(dx.IID_IDirect3DHALDevice, each_format, found) == dx.D3D_OK
    d24s8 = [pf for pf in found if pf.dwFlags & dx.DDPF_STENCILBUFFER and pf.dwStencilBitDepth == 8
             and pf.dwZBitMask == 0x00FFFFFF]
    zd = dx.DDSURFACEDESC2()
    zd.dwSize = ctypes.sizeof(zd)
    zd.dwFlags = dx.DDSD_CAPS | dx.DDSD_WIDTH | dx.DDSD_HEIGHT | dx.DDSD_PIXELFORMAT
    zd.ddsCaps.dwCaps = dx.DDSCAPS_ZBUFFER
    zd.dwWidth, zd.dwHeight = width, height
    zd.ddpfPixelFormat = d24s8[0]
    hr, zsurf = dd4.CreateSurface(zd, None)
    assert hr == dx.DD_OK and target.AddAttachedSurface(zsurf) == dx.DD_OK
    hr, dev = d3d.CreateDevice(dx.IID_IDirect3DHALDevice, target, None)
    assert hr == dx.D3D_OK
    hr, vp = d3d.CreateViewport(None)
    assert hr == dx.D3D_OK and dev.AddViewport(vp) == dx.D3D_OK
    d3d_viewport(vp, 0, 0, width, height)
    assert dev.SetCurrentViewport(vp) == dx.D3D_OK
    return dd4, target, zsurf, dev, vp


def _d3d_matrix(a):
    m = dx.D3DMATRIX()
    for r in range(4):
        for c in range(4):
            setattr(m, f"_{r + 1}{c + 1}", float(a[r][c]))
    return m


def read_z_surface(zsurf):
    """(stencil, depth) of a locked Z surface, rows top first, decoded by its pixel format's masks."""
    ddsd = dx.DDSURFACEDESC2()
    ddsd.dwSize = ctypes.sizeof(ddsd)
    assert zsurf.Lock(None, ddsd, dx.DDLOCK_WAIT, None) == dx.DD_OK
    mem = np.asarray(ddsd.lpSurface, np.uint8).reshape(-1)
    words = np.stack([mem[y * ddsd.lPitch: y * ddsd.lPitch + 4 * ddsd.dwWidth].view(np.uint32)
                      for y in range(ddsd.dwHeight)]).astype(np.int64)
    pf = ddsd.ddpfPixelFormat
    assert zsurf.Unlock(None) == dx.DD_OK
    smask, zmask = int(pf.dwStencilBitMask), int(pf.dwZBitMask)
    sshift = (smask & -smask).bit_length() - 1
    zshift = (zmask & -zmask).bit_length() - 1
    return (words & smask) >> sshift, (words & zmask) >> zshift


def render_d3d(scene, width=W, height=H):
    """Draw the scene through d3demu; (stencil, depth) as (H, W) int64, row 0 at the top."""
    _, _, zsurf, dev, vp = d3d_setup(width, height)
    assert dev.BeginScene() == dx.D3D_OK
    for step in scene:
        if isinstance(step, Clear):
            rects = (dx.D3DRECT * len(step.rects))()
            for r, (x1, y1, x2, y2) in zip(rects, step.rects):
                r.x1, r.y1, r.x2, r.y2 = x1, y1, x2, y2
            assert vp.Clear2(len(step.rects), rects, step.flags, 0, step.z, step.stencil) == dx.D3D_OK
        elif isinstance(step, Viewport):
            d3d_viewport(vp, step.x, step.y, step.w, step.h, step.min_z, step.max_z)
        elif isinstance(step, States):
            for state, value in step.values.items():
                assert dev.SetRenderState(state, value) == dx.D3D_OK, (state, value)
        elif isinstance(step, TL):
            verts = (dx.D3DTLVERTEX * len(step.points))()
            for v, p in zip(verts, step.points):
                v.sx, v.sy, v.sz = p[:3]
                v.rhw = p[3] if len(p) > 3 else 1.0
                v.color, v.specular = 0xFFFFFFFF, 0xFF000000
            assert dev.DrawPrimitive(step.ptype, dx.D3DFVF_TLVERTEX, verts, len(verts), 0) == dx.D3D_OK
        elif isinstance(step, Mesh):
            for kind, m in ((dx.D3DTRANSFORMSTATE_WORLD, step.world), (dx.D3DTRANSFORMSTATE_VIEW, step.view),
                            (dx.D3DTRANSFORMSTATE_PROJECTION, step.proj)):
                assert dev.SetTransform(kind, _d3d_matrix(m)) == dx.D3D_OK
            verts = (dx.D3DLVERTEX * len(step.points))()
            for v, p in zip(verts, step.points):
                v.x, v.y, v.z = p
                v.color, v.specular = 0xFFFFFFFF, 0xFF000000
            assert dev.DrawPrimitive(step.ptype, dx.D3DFVF_LVERTEX, verts, len(verts), 0) == dx.D3D_OK
        else:
            raise TypeError(step)
    assert dev.EndScene() == dx.D3D_OK
    return read_z_surface(zsurf)


# ---------------------------------------------------------------- the GL renderer

# Tables of the conventions (from the GL 1.x spec and the DX6 headers, not from d3demu).
GL_FUNC = {dx.D3DCMP_NEVER: GL_NEVER, dx.D3DCMP_LESS: GL_LESS, dx.D3DCMP_EQUAL: GL_EQUAL,
           dx.D3DCMP_LESSEQUAL: GL_LEQUAL, dx.D3DCMP_GREATER: GL_GREATER, dx.D3DCMP_NOTEQUAL: GL_NOTEQUAL,
           dx.D3DCMP_GREATEREQUAL: GL_GEQUAL, dx.D3DCMP_ALWAYS: GL_ALWAYS}
GL_STENCIL_OP = {dx.D3DSTENCILOP_KEEP: GL_KEEP, dx.D3DSTENCILOP_ZERO: GL_ZERO,
                 dx.D3DSTENCILOP_REPLACE: GL_REPLACE, dx.D3DSTENCILOP_INCRSAT: GL_INCR,
                 dx.D3DSTENCILOP_DECRSAT: GL_DECR, dx.D3DSTENCILOP_INVERT: GL_INVERT,
                 dx.D3DSTENCILOP_INCR: GL_INCR_WRAP, dx.D3DSTENCILOP_DECR: GL_DECR_WRAP}
GL_PRIMITIVE = {dx.D3DPT_TRIANGLELIST: GL_TRIANGLES, dx.D3DPT_TRIANGLESTRIP: GL_TRIANGLE_STRIP,
                dx.D3DPT_TRIANGLEFAN: GL_TRIANGLE_FAN}


def _enable(cap, on):
    (glEnable if on else glDisable)(cap)


def gl_apply_states(rs):
    """GL calls for a full set of D3D render states `rs`."""
    _enable(GL_DEPTH_TEST, rs[dx.D3DRENDERSTATE_ZENABLE] != dx.D3DZB_FALSE)
    glDepthMask(GL_TRUE if rs[dx.D3DRENDERSTATE_ZWRITEENABLE] else GL_FALSE)
    glDepthFunc(GL_FUNC[rs[dx.D3DRENDERSTATE_ZFUNC]])
    _enable(GL_STENCIL_TEST, rs[dx.D3DRENDERSTATE_STENCILENABLE] != 0)
    # STENCILREF is a DWORD; glStencilFunc's ref a GLint: the same 32 bits.
    ref = rs[dx.D3DRENDERSTATE_STENCILREF]
    glStencilFunc(GL_FUNC[rs[dx.D3DRENDERSTATE_STENCILFUNC]], ref - (1 << 32) if ref & 0x80000000 else ref,
                  rs[dx.D3DRENDERSTATE_STENCILMASK])
    glStencilOp(GL_STENCIL_OP[rs[dx.D3DRENDERSTATE_STENCILFAIL]], GL_STENCIL_OP[rs[dx.D3DRENDERSTATE_STENCILZFAIL]],
                GL_STENCIL_OP[rs[dx.D3DRENDERSTATE_STENCILPASS]])
    glStencilMask(rs[dx.D3DRENDERSTATE_STENCILWRITEMASK])
    cull = rs[dx.D3DRENDERSTATE_CULLMODE]
    _enable(GL_CULL_FACE, cull != dx.D3DCULL_NONE)
    glFrontFace(GL_CCW)
    # Rule 4: counterclockwise on the screen is GL's front face under GL_CCW.
    glCullFace(GL_FRONT if cull == dx.D3DCULL_CCW else GL_BACK)
    # Rule 5.
    zbias = rs[dx.D3DRENDERSTATE_ZBIAS]
    _enable(GL_POLYGON_OFFSET_FILL, zbias != 0)
    glPolygonOffset(-float(zbias), -float(zbias))


def gl_projection_from_d3d(world, view, proj, width=W, height=H):
    """Rule 3: the GL (column-vector) projection drawing D3D's untransformed vertices on
    the same pixels with the same depth, as a row-major 4x4 (for glLoadTransposeMatrixd);
    width and height are the viewport's."""
    d3d_rows = f32(world) @ f32(view) @ f32(proj)          # clip = [x y z 1] @ d3d_rows
    z_range = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 2, -1], [0, 0, 0, 1]], np.float64)
    half_pixel = np.array([[1, 0, 0, 1.0 / width], [0, 1, 0, -1.0 / height], [0, 0, 1, 0], [0, 0, 0, 1]])
    return half_pixel @ z_range @ d3d_rows.T


def render_gl(scene, width=W, height=H):
    """Draw the scene's GL twin through glemu; (stencil, depth) as (H, W) int64, flipped
    so that row 0 is the top row, as D3D's."""
    ctx = make_ctx(width, height, alpha_bits=8, depth_bits=24, stencil_bits=8)
    glemu.set_raise_errors(True)
    view = Viewport(0, 0, width, height)
    rs = dict(D3D_DEFAULTS)
    gl_apply_states(rs)
    for step in scene:
        if isinstance(step, Clear):
            bits = 0
            if step.flags & dx.D3DCLEAR_TARGET:
                bits |= GL_COLOR_BUFFER_BIT
            if step.flags & dx.D3DCLEAR_ZBUFFER:
                bits |= GL_DEPTH_BUFFER_BIT
            if step.flags & dx.D3DCLEAR_STENCIL:
                bits |= GL_STENCIL_BUFFER_BIT
            # Rule 7.
            glStencilMask(0xFFFFFFFF)
            glDepthMask(GL_TRUE)
            glClearDepth(step.z)
            glClearStencil(step.stencil)
            glEnable(GL_SCISSOR_TEST)
            for x1, y1, x2, y2 in step.rects:
                x1, y1 = max(x1, view.x, 0), max(y1, view.y, 0)
                x2, y2 = min(x2, view.x + view.w, width), min(y2, view.y + view.h, height)
                if x1 < x2 and y1 < y2:
                    glScissor(x1, height - y2, x2 - x1, y2 - y1)
                    glClear(bits)
            glDisable(GL_SCISSOR_TEST)
            gl_apply_states(rs)
        elif isinstance(step, Viewport):
            view = step
        elif isinstance(step, States):
            untranslated = set(step.values) - set(D3D_DEFAULTS)
            if untranslated:
                raise NotImplementedError(f"render states without a GL twin here: {sorted(untranslated)}")
            rs.update(step.values)
            gl_apply_states(rs)
        elif isinstance(step, TL):
            # Rules 1 and 2; the ortho box is the viewport's rectangle (rule 3).
            if (view.min_z, view.max_z) != (0.0, 1.0):
                raise NotImplementedError("pre-transformed sz under a viewport depth range other than 0..1")
            gx, gy = view.x, height - view.y - view.h
            glViewport(gx, gy, view.w, view.h)
            glDepthRange(0.0, 1.0)
            glMatrixMode(GL_PROJECTION)
            glLoadIdentity()
            glOrtho(gx, gx + view.w, gy, gy + view.h, 0, -1)
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glBegin(GL_PRIMITIVE[step.ptype])
            for p in step.points:
                x, y, z = float(np.float32(p[0])) + 0.5, height - float(np.float32(p[1])) - 0.5, float(np.float32(p[2]))
                w = 1.0 / float(np.float32(p[3])) if len(p) > 3 else 1.0
                glVertex4f(x * w, y * w, z * w, w)
            glEnd()
        elif isinstance(step, Mesh):
            glViewport(view.x, height - view.y - view.h, view.w, view.h)
            glDepthRange(view.min_z, view.max_z)
            glMatrixMode(GL_PROJECTION)
            glLoadTransposeMatrixd(gl_projection_from_d3d(step.world, step.view, step.proj, view.w, view.h))
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glBegin(GL_PRIMITIVE[step.ptype])
            for p in step.points:
                glVertex3f(*(float(c) for c in np.float32(p)))   # the floats a D3DLVERTEX holds
            glEnd()
        else:
            raise TypeError(step)
    stencil = np.asarray(glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_INT))
    stencil = stencil.reshape(height, width)[::-1].astype(np.int64)
    depth = ctx.fb.depth_values()[::-1].astype(np.int64)
    return stencil, depth


# ---------------------------------------------------------------- ties

# Both rasterizers snap window positions to 1/2^SUBPIXEL_BITS pixel (GL_SUBPIXEL_BITS, which
# test_conformance_raster checks), and a position a twin computes through other arithmetic
# lands on the same subpixel unless it lies within rounding of a half subpixel:
# SNAP_GUARD (in subpixels) is far above the float64 differences of the two transforms.
SUBPIXEL_BITS = 8
SNAP_GUARD = 1e-6


def screen_triangles(scene, width=W, height=H):
    """Every triangle the scene draws, as three (x, y) D3D screen points (culled or not),
    computed here from the scene (not by either renderer), before snapping. Untransformed
    triangles are cut at the near and far planes as both APIs clip them; nothing is cut
    in x and y (both rasterizers clip there against a guard band far outside the target
    and scissor to the viewport, where no edge is made)."""
    out = []
    view = Viewport(0, 0, width, height)
    for step in scene:
        if isinstance(step, Viewport):
            view = step
        if isinstance(step, TL):
            pts = [(float(np.float32(p[0])), float(np.float32(p[1]))) for p in step.points]
        elif isinstance(step, Mesh):
            v = np.c_[np.asarray(step.points, np.float32).astype(np.float64), np.ones(len(step.points))]
            clip = v @ (f32(step.world) @ f32(step.view) @ f32(step.proj))
            for tri in assemble(step.ptype, len(clip)):
                poly = clip_z(clip[list(tri)])
                scr = [(view.x + view.w * (1 + c[0] / c[3]) / 2, view.y + view.h * (1 - c[1] / c[3]) / 2)
                       for c in poly]
                out += [(scr[0], scr[k], scr[k + 1]) for k in range(1, len(scr) - 1)]
            continue
        else:
            continue
        out += [tuple(pts[i] for i in tri) for tri in assemble(step.ptype, len(pts))]
    return out


def clip_z(poly):
    """A clip-space polygon (D3D's, rows x y z w) clipped to 0 <= z <= w (Sutherland-Hodgman):
    where the near and far planes cut a triangle, the screen edges are the clipped ones."""
    for dist in (lambda c: c[2], lambda c: c[3] - c[2]):
        out = []
        for k in range(len(poly)):
            a, b = poly[k], poly[(k + 1) % len(poly)]
            da, db = dist(a), dist(b)
            if da >= 0:
                out.append(a)
            if (da >= 0) != (db >= 0):
                out.append(a + (b - a) * (da / (da - db)))
        poly = out
        if not poly:
            break
    return poly


def snap(c):
    """(snapped coordinate, ambiguous): the subpixel a rasterizer puts c on, and whether c
    is so close to a half subpixel that two computations of it could snap apart."""
    scaled = c * (1 << SUBPIXEL_BITS)
    frac = scaled - np.floor(scaled)
    return float(np.rint(scaled)) / (1 << SUBPIXEL_BITS), abs(frac - 0.5) < SNAP_GUARD


def assemble(ptype, n):
    """Vertex index triples of a D3D primitive (the strip's odd triangles swapped, as both APIs)."""
    if ptype == dx.D3DPT_TRIANGLELIST:
        return [(i, i + 1, i + 2) for i in range(0, n - 2, 3)]
    if ptype == dx.D3DPT_TRIANGLESTRIP:
        return [(i + 1, i, i + 2) if i % 2 else (i, i + 1, i + 2) for i in range(n - 2)]
    return [(0, i, i + 1) for i in range(1, n - 1)]


def _exact(values):
    """Rationals (the float32 coordinates exactly) as Python ints over one power-of-two denominator."""
    fr = [Fraction(v) for v in values]
    den = 1
    for f in fr:
        den = max(den, f.denominator)
    return [int(f * den) for f in fr], den


def _edges(pts):
    """Per edge (A, B, ax, ay): A (px - ax) + B (py - ay) >= 0 towards the interior."""
    area = (pts[1][0] - pts[0][0]) * (pts[2][1] - pts[0][1]) - (pts[2][0] - pts[0][0]) * (pts[1][1] - pts[0][1])
    s = 1 if area >= 0 else -1
    return area, [(-s * (pts[(k + 1) % 3][1] - pts[k][1]), s * (pts[(k + 1) % 3][0] - pts[k][0]),
                   pts[k][0], pts[k][1]) for k in range(3)]


def tie_pixels(tri, width=W, height=H):
    """D3D pixels whose centre lies exactly on an edge of tri (given as snapped positions)
    and in the closed triangle: the pixels where a fill rule decides. Exact: integer
    arithmetic on the coordinates."""
    ints, den = _exact([c for p in tri for c in p])
    pts = [(ints[0], ints[1]), (ints[2], ints[3]), (ints[4], ints[5])]
    area, edges = _edges(pts)
    if area == 0:
        return set()
    cen_x, cen_y = np.meshgrid(np.arange(width, dtype=object) * den, np.arange(height, dtype=object) * den)
    dist = [A * (cen_x - ax) + B * (cen_y - ay) for A, B, ax, ay in edges]
    closed = np.logical_and.reduce([(d >= 0).astype(bool) for d in dist])
    on_edge = np.logical_or.reduce([(d == 0).astype(bool) for d in dist])
    return {(int(i), int(j)) for j, i in np.argwhere(closed & on_edge)}


def scene_ties(scene):
    """Pixels (x, y) where the scene puts a pixel centre on an edge, after snapping; and
    ("snap", x, y) for each vertex too close to a half subpixel to say where it snaps."""
    found = set()
    for tri in screen_triangles(scene):
        snapped = []
        for x, y in tri:
            (sx, ax), (sy, ay) = snap(x), snap(y)
            if ax or ay:
                found.add(("snap", x, y))
            snapped.append((sx, sy))
        found |= tie_pixels(snapped)
    return found


def owned_pixels(tri, width=W, height=H, api="d3d"):
    """Which pixels a triangle given in D3D screen coordinates covers, as a boolean (H, W)
    array with row 0 at the top, by each API's stated tie rule, in its own window:

    - d3d: centres on integers, y down; a centre on an edge belongs to the triangle when
      the edge is a left edge (interior towards +x) or a top edge (horizontal, interior
      towards +y, which is down the screen).
    - gl: the triangle mapped by rule 1 into GL's window (centres on +0.5, y up); a centre
      on an edge belongs when the edge is a left edge or a bottom edge (horizontal,
      interior towards +y, which is up the window): llvmpipe's rule.
    The same words in each window's own y; the flip between the windows is the difference.
    Exact (integer arithmetic on the float32 coordinates), written from the rules, not
    from either rasterizer.
    """
    ints, den = _exact([c for p in tri for c in p] + [0.5])
    half = ints[6]
    if api == "d3d":
        pts = [(ints[0], ints[1]), (ints[2], ints[3]), (ints[4], ints[5])]
        cen = 0
    else:
        pts = [(ints[k] + half, height * den - ints[k + 1] - half) for k in (0, 2, 4)]
        cen = half
    area, edges = _edges(pts)
    cen_x, cen_y = np.meshgrid(np.arange(width, dtype=object) * den + cen,
                               np.arange(height, dtype=object) * den + cen)
    inside = np.ones((height, width), bool)
    if area == 0:
        return ~inside
    for A, B, ax, ay in edges:
        e = A * (cen_x - ax) + B * (cen_y - ay)
        owns = A > 0 or (A == 0 and B > 0)
        inside &= (e > 0).astype(bool) | ((e == 0).astype(bool) & owns)
    # Rows of `inside` are the window's own rows; GL's are bottom-up.
    return inside if api == "d3d" else inside[::-1]


# ---------------------------------------------------------------- comparing

def describe_difference(name, a, b, limit=12):
    diff = np.argwhere(a != b)
    lines = [f"{name}: {len(diff)} pixels differ (row from the top, column): d3d vs gl"]
    for r, c in diff[:limit]:
        lines.append(f"  ({r}, {c}): {a[r, c]:#x} vs {b[r, c]:#x}")
    return "\n".join(lines)


def assert_twins_agree(scene, allow_ties=False):
    """Draw the scene through both APIs; assert identical stencil and depth within one
    24-bit unit. Returns D3D's (stencil, depth), row 0 at the top, for further checks.

    A scene with a pixel centre on an edge is refused unless allow_ties: there the fill
    rules differ, which the tie tests assert on their own."""
    if not allow_ties:
        ties = scene_ties(scene)
        assert not ties, \
            f"scene puts pixel centres on edges, where the fill rules differ: {sorted(ties, key=str)[:8]}"
    s_d3d, z_d3d = render_d3d(scene)
    s_gl, z_gl = render_gl(scene)
    assert np.array_equal(s_d3d, s_gl), describe_difference("stencil", s_d3d, s_gl)
    dz = np.abs(z_d3d - z_gl)
    assert dz.max() <= 1, describe_difference("depth (beyond one unit)", np.where(dz > 1, z_d3d, 0),
                                              np.where(dz > 1, z_gl, 0))
    return s_d3d, z_d3d
