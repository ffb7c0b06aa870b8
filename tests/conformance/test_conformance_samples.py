"""The DX6 samples' scenes drawn again through glemu, as their GL twins, and the stencil
and depth buffers compared.

Each sample (samples/d3d_*.py) runs on d3demu as its own tests run it
(tests/samples/d3dsamplehelp.py: the sample's ParseCommandLine, InitDirectDraw,
InitDirect3D, InitDeviceObjects, then Render and ShowFrame), with a recorder spying on the
device, its viewport and its Z surface from InitDirect3D on: every SetRenderState,
SetTransform / MultiplyTransform, Clear2, SetViewport2, DrawPrimitive /
DrawIndexedPrimitive (the vertex positions copied at the call) and every writing Lock of
the Z surface (its stencil read back at Unlock) becomes one step of a recording, which
starts from the state read back with GetRenderState, GetTransform and GetViewport2 when the
spies go in. Nothing of the scene is written here: geometry, matrices and the order of the
calls are the sample's own.

The recording is then replayed through glemu with the documented conversions, which live in
tests/conformance/conformance_twins.py (reused here: `gl_apply_states` for the depth,
stencil, cull and ZBIAS states, `gl_projection_from_d3d` for the matrices, its tables for
functions, ops and primitives) and are applied in the replay, never in the comparison:

- untransformed vertices: GL's projection is the transpose of D3D's W V P with clip z mapped
  0..w -> -w..w and the half-pixel shift; the viewport (y down) becomes glViewport of the
  same rectangle (y up), dvMinZ..dvMaxZ glDepthRange;
- D3DTLVERTEX: glOrtho over the viewport's rectangle, (sx, sy) -> (sx + 0.5, H - sy - 0.5);
- CULLMODE CCW -> glCullFace(GL_FRONT) under glFrontFace(GL_CCW), CW -> GL_BACK;
- ZBIAS n -> glPolygonOffset(-n, -n) with GL_POLYGON_OFFSET_FILL;
- stencil INCR/DECR (wrapping) -> GL_INCR_WRAP/GL_DECR_WRAP, INCRSAT/DECRSAT -> GL_INCR/GL_DECR;
- Clear2 -> glScissor + glClear with glStencilMask(~0) and glDepthMask(GL_TRUE);
- ALPHABLENDENABLE, SRCBLEND, DESTBLEND -> GL_BLEND and glBlendFunc; SHADEMODE -> glShadeModel
  (colour only: the colour buffers are not compared, lighting being outside the twins' rules);
- a stencil pattern written through Lock (d3d_dissolve) -> glDrawPixels(GL_STENCIL_INDEX)
  of the same values, rows flipped (GL's rows run bottom-up), at glWindowPos2i(0, 0) with
  glStencilMask(~0) (a Lock writes every stencil bit).

The GL window has the planes of the Z format the sample picked from EnumZBufferFormats
(the same depth and stencil bits, hence the same packed core format), and the render
target's alpha bits. Any render state the replay does not translate makes it fail loudly
(NotImplementedError) instead of being skipped.

Compared: stencil identical, depth within one unit of the 24-bit buffer, after flipping
GL's rows. The one difference the rules cannot remove is a pixel centre exactly on a
horizontal edge (D3D's top-left rule in y-down storage, GL's left-bottom rule in y-up; after
the flip they pick different pixels). Those pixels are computed exactly from the recorded
geometry: for every triangle drawn under states that can write the depth or stencil buffer,
its screen positions (`conformance_twins.screen_triangles`, snapped to the subpixel grid)
and the pixels where `owned_pixels` by D3D's stated rule and by GL's disagree. A
difference is allowed on those pixels and nowhere else. A vertex too close to a half
subpixel to say where either rasterizer snaps it fails the test (as `assert_twins_agree`
refuses such scenes).

Found: at the sizes the samples' own tests use and at their own window sizes, no writing
triangle puts a pixel centre on a horizontal edge (the only centres on edges are on the
vertical line through the eye, x = W/2, where both rules take the same side), and all four
samples agree exactly, depth to the unit. d3d_complexity turned to the axes
(`-rotate 0 0`) does land on ties: there the pixels that differ are tie pixels and each
API counts by its own rule (test_axis_aligned_complexity_lands_on_ties_and_differs_only_there).
Three tests replay with one conversion deliberately wrong and must fail.
"""
import ctypes
import math
import pathlib
import sys

import numpy as np
import pytest

import d3demu as dx
import glemu
from glemu import *  # noqa: F401,F403
from glemu import context as glcontext

from contexts import make_ctx
from conformance_twins import (D3D_DEFAULTS, GL_PRIMITIVE, GL_STENCIL_OP, TL, Mesh, Viewport, describe_difference,
                               gl_apply_states, gl_projection_from_d3d, owned_pixels, screen_triangles, snap,
                               tie_pixels)

_SAMPLE_TESTS = pathlib.Path(__file__).resolve().parents[1] / "samples"
if str(_SAMPLE_TESTS) not in sys.path:
    sys.path.insert(0, str(_SAMPLE_TESTS))
from d3dsamplehelp import fresh_present, load, read_depth_stencil  # noqa: E402,F401  (fresh_present: autouse)

DEPTH_TOLERANCE = 1

# ---------------------------------------------------------------- which states the replay knows

# Translated by conformance_twins.gl_apply_states (depth, stencil, cull, ZBIAS).
TWIN_STATES = tuple(D3D_DEFAULTS)
# Translated here: colour only (blending, shading), so they cannot change depth or stencil.
BLEND_STATES = (dx.D3DRENDERSTATE_ALPHABLENDENABLE, dx.D3DRENDERSTATE_SRCBLEND, dx.D3DRENDERSTATE_DESTBLEND)
SHADE_STATES = (dx.D3DRENDERSTATE_SHADEMODE,)
KNOWN_STATES = TWIN_STATES + BLEND_STATES + SHADE_STATES
# States that would change which fragments reach the depth and stencil buffers and that the
# replay does not translate: they must keep their defaults for the whole recording.
MUST_STAY = {dx.D3DRENDERSTATE_ALPHATESTENABLE: 0, dx.D3DRENDERSTATE_FILLMODE: dx.D3DFILL_SOLID}

GL_BLEND_FACTOR = {dx.D3DBLEND_ZERO: GL_ZERO, dx.D3DBLEND_ONE: GL_ONE, dx.D3DBLEND_SRCCOLOR: GL_SRC_COLOR,
                   dx.D3DBLEND_INVSRCCOLOR: GL_ONE_MINUS_SRC_COLOR, dx.D3DBLEND_SRCALPHA: GL_SRC_ALPHA,
                   dx.D3DBLEND_INVSRCALPHA: GL_ONE_MINUS_SRC_ALPHA, dx.D3DBLEND_DESTALPHA: GL_DST_ALPHA,
                   dx.D3DBLEND_INVDESTALPHA: GL_ONE_MINUS_DST_ALPHA, dx.D3DBLEND_DESTCOLOR: GL_DST_COLOR,
                   dx.D3DBLEND_INVDESTCOLOR: GL_ONE_MINUS_DST_COLOR,
                   dx.D3DBLEND_SRCALPHASAT: GL_SRC_ALPHA_SATURATE}

TRANSFORMS = (dx.D3DTRANSFORMSTATE_WORLD, dx.D3DTRANSFORMSTATE_VIEW, dx.D3DTRANSFORMSTATE_PROJECTION)


# ---------------------------------------------------------------- recording the sample

def matrix_of(m):
    """A D3DMATRIX as a 4x4 float64 array (row r is _r1.._r4), the float32 values exactly."""
    return np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)], np.float64)


def fvf_stride(fvf):
    """Bytes per vertex of a DX6 FVF (the facts file's layouts), and whether it is XYZRHW."""
    pos = fvf & 0x00E
    if pos not in (dx.D3DFVF_XYZ, dx.D3DFVF_XYZRHW):
        raise NotImplementedError(f"FVF {fvf:#x}")
    size = 16 if pos == dx.D3DFVF_XYZRHW else 12
    size += 12 * bool(fvf & dx.D3DFVF_NORMAL) + 4 * bool(fvf & dx.D3DFVF_RESERVED1)
    size += 4 * bool(fvf & dx.D3DFVF_DIFFUSE) + 4 * bool(fvf & dx.D3DFVF_SPECULAR)
    size += 8 * ((fvf >> 8) & 0xF)
    return size, pos == dx.D3DFVF_XYZRHW


def vertex_positions(fvf, memory, count):
    """(count, 3) x y z or (count, 4) sx sy sz rhw float32, copied from the vertex memory."""
    stride, transformed = fvf_stride(fvf)
    if isinstance(memory, ctypes.Array):
        assert ctypes.sizeof(memory._type_) == stride, (fvf, ctypes.sizeof(memory._type_))
        raw = bytes(memory)
    else:
        raw = np.ascontiguousarray(memory).tobytes()
    words = np.frombuffer(raw[:count * stride], np.float32).reshape(count, stride // 4)
    return words[:, :4 if transformed else 3].copy()


class Recorder:
    """The calls a sample makes on its device, viewport and Z surface, in order.

    steps: ("state", state, value), ("transform", kind, 4x4), ("viewport", dict),
    ("clear", flags, color, z, stencil, rects), ("draw", ptype, fvf, positions),
    ("stencil_image", (h, w) values, row 0 at the top)."""

    def __init__(self, app):
        self.app = app
        self.dev, self.vp, self.zsurf = app.g_pd3dDevice, app.g_pvViewport, app.g_pddsZBuffer
        dev = self.dev
        self.initial_states = {}
        for s in KNOWN_STATES + tuple(MUST_STAY):
            hr, value = dev.GetRenderState(s)
            assert hr == dx.D3D_OK
            self.initial_states[s] = value
        for s, value in MUST_STAY.items():
            assert self.initial_states[s] == value, (s, self.initial_states[s])
        self.initial_transforms = {k: self._transform(k) for k in TRANSFORMS}
        self.initial_viewport = self._viewport()
        self.steps = []
        self._installed = []
        self._spy(dev, "SetRenderState", self._on_state)
        self._spy(dev, "SetTransform", self._on_transform)
        self._spy(dev, "MultiplyTransform", self._on_transform)
        self._spy(dev, "DrawPrimitive", self._on_draw)
        self._spy(dev, "DrawIndexedPrimitive", self._on_draw_indexed)
        for name in ("DrawPrimitiveStrided", "DrawIndexedPrimitiveStrided", "SetCurrentViewport",
                     "SetRenderTarget"):
            self._spy(dev, name, self._unsupported(name))
        self._spy(self.vp, "Clear2", self._on_clear)
        self._spy(self.vp, "SetViewport2", self._on_viewport)
        for name in ("Clear", "SetViewport"):
            self._spy(self.vp, name, self._unsupported(name))
        self._spy(self.zsurf, "Lock", self._on_lock, before=self._before_lock)
        self._spy(self.zsurf, "Unlock", self._on_unlock)
        self._writing_lock = False

    # -- spies ----------------------------------------------------------------------------
    def _spy(self, obj, name, after, before=None):
        real = getattr(obj, name)

        def spy(*args):
            if before is not None:
                before(*args)
            result = real(*args)
            hr = result[0] if isinstance(result, tuple) else result
            if hr == dx.D3D_OK:
                after(*args)
            return result

        spy.real = real
        setattr(obj, name, spy)
        self._installed.append((obj, name))

    def remove(self):
        for obj, name in self._installed:
            delattr(obj, name)          # back to the class's method
        self._installed = []

    @staticmethod
    def _unsupported(name):
        def refuse(*args):
            raise NotImplementedError(f"the replay has no twin for {name}")
        return refuse

    def _transform(self, kind):
        m = dx.D3DMATRIX()
        assert type(self.dev).GetTransform(self.dev, kind, m) == dx.D3D_OK
        return matrix_of(m)

    def _viewport(self):
        v = dx.D3DVIEWPORT2()
        v.dwSize = ctypes.sizeof(v)
        assert type(self.vp).GetViewport2(self.vp, v) == dx.D3D_OK
        return dict(x=int(v.dwX), y=int(v.dwY), w=int(v.dwWidth), h=int(v.dwHeight),
                    clip=(float(v.dvClipX), float(v.dvClipY), float(v.dvClipWidth), float(v.dvClipHeight)),
                    min_z=float(v.dvMinZ), max_z=float(v.dvMaxZ))

    def _on_state(self, state, value):
        self.steps.append(("state", int(state), int(value) & 0xFFFFFFFF))

    def _on_transform(self, kind, m):
        self.steps.append(("transform", kind, self._transform(kind)))   # the device's result

    def _on_draw(self, ptype, fvf, vertices, count, flags=0):
        self.steps.append(("draw", ptype, fvf, vertex_positions(fvf, vertices, count)))

    def _on_draw_indexed(self, ptype, fvf, vertices, nverts, indices, nindices, flags=0):
        pos = vertex_positions(fvf, vertices, nverts)
        raw = indices.tobytes() if isinstance(indices, np.ndarray) else bytes(indices)
        idx = np.frombuffer(raw[:2 * nindices], np.uint16).astype(np.int64)
        self.steps.append(("draw", ptype, fvf, pos[idx]))

    def _on_clear(self, count, rects, flags, color, z, stencil):
        if isinstance(rects, dx.D3DRECT):
            rects = [rects]
        rects = tuple((int(r.x1), int(r.y1), int(r.x2), int(r.y2)) for r in list(rects)[:int(count)])
        self.steps.append(("clear", int(flags), int(color) & 0xFFFFFFFF, float(z), int(stencil), rects))

    def _on_viewport(self, vp):
        self.steps.append(("viewport", self._viewport()))

    def _before_lock(self, rect, ddsd, flags=0, event=None):
        if rect is not None:
            raise NotImplementedError("a Lock of part of the Z surface")
        if not flags & dx.DDLOCK_READONLY:
            self._depth_before = self._read_unspied()[0]

    def _on_lock(self, rect, ddsd, flags=0, event=None):
        self._writing_lock = not flags & dx.DDLOCK_READONLY

    def _on_unlock(self, rect=None):
        if self._writing_lock:
            depth, stencil = self._read_unspied()
            # The replay writes stencil only: the Lock must have kept the depth bits.
            assert np.array_equal(depth, self._depth_before), "a Lock wrote depth bits"
            self.steps.append(("stencil_image", stencil.astype(np.int64)))
            self._writing_lock = False

    def _read_unspied(self):
        z = self.zsurf
        spies = {name: z.__dict__.pop(name) for name in ("Lock", "Unlock")}
        try:
            return read_depth_stencil(z)
        finally:
            z.__dict__.update(spies)


def run_recorded(name, width, height, argv=(), frames=1, **settings):
    """The sample started and rendered as d3dsamplehelp.start/render do, recorded from the end
    of InitDirect3D on; (app, recorder). FrameMove (where the sample has one) between frames."""
    app = load(name, **settings)
    app.ParseCommandLine([app.__name__, "-geometry", f"{width}x{height}", *argv])
    for step in (app.InitDirectDraw, app.InitDirect3D):
        assert step() == dx.DD_OK, step.__name__
    rec = Recorder(app)
    assert app.InitDeviceObjects() == dx.DD_OK
    for k in range(frames):
        if k:
            app.FrameMove()
        assert app.Render() == dx.DD_OK
        assert app.ShowFrame() == dx.DD_OK
    rec.remove()
    return app, rec


def d3d_buffers(app):
    """(stencil, depth, depth_bits, stencil_bits) of the sample's Z surface, through Lock, by its masks."""
    depth, stencil = read_depth_stencil(app.g_pddsZBuffer)
    pf = app.g_ddpfZBuffer
    stencil_bits = pf.dwStencilBitDepth if pf.dwFlags & dx.DDPF_STENCILBUFFER else 0
    return (stencil.astype(np.int64), depth.astype(np.int64), bin(pf.dwZBitMask).count("1"), stencil_bits)


def target_alpha_bits(app):
    pf = dx.DDPIXELFORMAT()
    pf.dwSize = ctypes.sizeof(pf)
    assert app.g_pddsBackBuffer.GetPixelFormat(pf) == dx.DD_OK
    return bin(pf.dwRGBAlphaBitMask).count("1") if pf.dwFlags & dx.DDPF_ALPHAPIXELS else 0


# ---------------------------------------------------------------- the GL twin

def _enable(cap, on):
    (glEnable if on else glDisable)(cap)


# Deliberately wrong twins, for the tests that show the comparison can fail (mistake=...):
# "cull" maps CULLMODE CCW to GL_BACK, "wrap" the wrapping INCR/DECR to the clamping
# GL_INCR/GL_DECR, "z_range" (in replay_gl) skips the clip z conversion.
CLAMPED = {GL_INCR_WRAP: GL_INCR, GL_DECR_WRAP: GL_DECR}


def gl_states(rs, mistake=None):
    """All of the replay's render states in GL: the twins' translation plus blending and shading."""
    for s, value in MUST_STAY.items():
        if rs.get(s, value) != value:
            raise NotImplementedError(f"render state {s} = {rs[s]} has no twin in the replay")
    gl_apply_states(rs)
    if mistake == "wrap":
        ops = (rs[dx.D3DRENDERSTATE_STENCILFAIL], rs[dx.D3DRENDERSTATE_STENCILZFAIL], rs[dx.D3DRENDERSTATE_STENCILPASS])
        glStencilOp(*(CLAMPED.get(GL_STENCIL_OP[op], GL_STENCIL_OP[op]) for op in ops))
    if mistake == "cull":
        cull = rs[dx.D3DRENDERSTATE_CULLMODE]
        glCullFace(GL_BACK if cull == dx.D3DCULL_CCW else GL_FRONT)
    _enable(GL_BLEND, rs[dx.D3DRENDERSTATE_ALPHABLENDENABLE] != 0)
    glBlendFunc(GL_BLEND_FACTOR[rs[dx.D3DRENDERSTATE_SRCBLEND]], GL_BLEND_FACTOR[rs[dx.D3DRENDERSTATE_DESTBLEND]])
    glShadeModel(GL_FLAT if rs[dx.D3DRENDERSTATE_SHADEMODE] == dx.D3DSHADE_FLAT else GL_SMOOTH)


def replay_gl(rec, width, height, depth_bits, stencil_bits, alpha_bits, mistake=None):
    """The recording drawn through glemu; (stencil, depth) as (h, w) int64, rows flipped so
    that row 0 is the top row, as D3D's."""
    ctx = make_ctx(width, height, alpha_bits=alpha_bits, depth_bits=depth_bits, stencil_bits=stencil_bits)
    glemu.set_raise_errors(True)
    fb = ctx.fb
    assert (fb.depth_bits, fb.stencil_bits) == (depth_bits, stencil_bits), fb.ds_format
    rs = dict(rec.initial_states)
    xf = dict(rec.initial_transforms)
    view = rec.initial_viewport
    gl_states(rs, mistake)
    for step in rec.steps:
        kind = step[0]
        if kind == "state":
            _, state, value = step
            if state not in rs:
                raise NotImplementedError(f"render state {state} ({value:#x}) has no twin in the replay")
            rs[state] = value
            gl_states(rs, mistake)
        elif kind == "transform":
            xf[step[1]] = step[2]
        elif kind == "viewport":
            view = step[1]
        elif kind == "clear":
            _, flags, color, z, stencil, rects = step
            bits = 0
            if flags & dx.D3DCLEAR_TARGET:
                bits |= GL_COLOR_BUFFER_BIT
            if flags & dx.D3DCLEAR_ZBUFFER:
                bits |= GL_DEPTH_BUFFER_BIT
            if flags & dx.D3DCLEAR_STENCIL:
                bits |= GL_STENCIL_BUFFER_BIT
            # Clear2 writes every stencil bit and the depth whatever the write states say.
            glStencilMask(0xFFFFFFFF)
            glDepthMask(GL_TRUE)
            glClearColor(((color >> 16) & 255) / 255.0, ((color >> 8) & 255) / 255.0, (color & 255) / 255.0,
                         ((color >> 24) & 255) / 255.0)
            glClearDepth(z)
            glClearStencil(stencil)
            glEnable(GL_SCISSOR_TEST)
            for x1, y1, x2, y2 in rects:
                # Clear2 clips the rects to the viewport and skips inverted ones.
                x1, y1 = max(x1, view["x"], 0), max(y1, view["y"], 0)
                x2, y2 = min(x2, view["x"] + view["w"], width), min(y2, view["y"] + view["h"], height)
                if x1 < x2 and y1 < y2:
                    glScissor(x1, height - y2, x2 - x1, y2 - y1)
                    glClear(bits)
            glDisable(GL_SCISSOR_TEST)
            gl_states(rs, mistake)
        elif kind == "draw":
            _, ptype, fvf, pos = step
            if ptype not in GL_PRIMITIVE:
                raise NotImplementedError(f"primitive type {ptype}")
            if view["clip"] != (-1.0, 1.0, 2.0, 2.0):
                raise NotImplementedError(f"viewport clip volume {view['clip']}")
            gx, gy = view["x"], height - view["y"] - view["h"]
            glViewport(gx, gy, view["w"], view["h"])
            glMatrixMode(GL_MODELVIEW)
            glLoadIdentity()
            glMatrixMode(GL_PROJECTION)
            if pos.shape[1] == 4:
                # D3DTLVERTEX: window coordinates through glOrtho over the viewport's rectangle.
                if (view["min_z"], view["max_z"]) != (0.0, 1.0):
                    raise NotImplementedError("pre-transformed sz under a depth range other than 0..1")
                glDepthRange(0.0, 1.0)
                glLoadIdentity()
                glOrtho(gx, gx + view["w"], gy, gy + view["h"], 0, -1)
                glBegin(GL_PRIMITIVE[ptype])
                for sx, sy, sz, rhw in pos.astype(np.float64):
                    w = 1.0 / rhw if rhw > 0 else 1.0          # rhw 0 (or less) acts as 1
                    x, y = sx + 0.5, height - sy - 0.5
                    glVertex4f(x * w, y * w, sz * w, w)
                glEnd()
            else:
                glDepthRange(view["min_z"], view["max_z"])
                proj = xf[dx.D3DTRANSFORMSTATE_PROJECTION]
                if mistake == "z_range":
                    # Undo gl_projection_from_d3d's z' = 2z - w: D3D's clip z taken as GL's.
                    proj = proj @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0.5, 0], [0, 0, 0.5, 1]])
                glLoadTransposeMatrixd(gl_projection_from_d3d(
                    xf[dx.D3DTRANSFORMSTATE_WORLD], xf[dx.D3DTRANSFORMSTATE_VIEW], proj, view["w"], view["h"]))
                glBegin(GL_PRIMITIVE[ptype])
                for p in pos:
                    glVertex3f(*(float(c) for c in p))
                glEnd()
        elif kind == "stencil_image":
            # The Lock-written pattern: the same values, GL's rows bottom-up.
            glStencilMask(0xFFFFFFFF)
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
            glWindowPos2i(0, 0)
            glDrawPixels(width, height, GL_STENCIL_INDEX, GL_UNSIGNED_INT,
                         np.ascontiguousarray(step[1][::-1], np.uint32))
            gl_states(rs, mistake)
        else:
            raise TypeError(kind)
    stencil = np.asarray(glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_INT))
    stencil = stencil.reshape(height, width)[::-1].astype(np.int64)
    depth = fb.depth_values()[::-1].astype(np.int64)
    glcontext.make_current(None)
    return stencil, depth


# ---------------------------------------------------------------- ties

def writes_depth_or_stencil(rs):
    """Whether a draw under the states rs can change the depth or the stencil buffer."""
    depth = rs[dx.D3DRENDERSTATE_ZENABLE] != dx.D3DZB_FALSE and rs[dx.D3DRENDERSTATE_ZWRITEENABLE] != 0
    ops = (rs[dx.D3DRENDERSTATE_STENCILFAIL], rs[dx.D3DRENDERSTATE_STENCILZFAIL], rs[dx.D3DRENDERSTATE_STENCILPASS])
    stencil = (rs[dx.D3DRENDERSTATE_STENCILENABLE] != 0 and rs[dx.D3DRENDERSTATE_STENCILWRITEMASK] != 0
               and any(op != dx.D3DSTENCILOP_KEEP for op in ops))
    return depth or stencil


def writing_scene(rec):
    """The recording's draws that can write depth or stencil, as conformance_twins scene steps
    (Viewport, TL, Mesh), for `screen_triangles`."""
    rs = dict(rec.initial_states)
    xf = dict(rec.initial_transforms)
    v = rec.initial_viewport
    scene = [Viewport(v["x"], v["y"], v["w"], v["h"], v["min_z"], v["max_z"])]
    for step in rec.steps:
        if step[0] == "state":
            rs[step[1]] = step[2]
        elif step[0] == "transform":
            xf[step[1]] = step[2]
        elif step[0] == "viewport":
            v = step[1]
            scene.append(Viewport(v["x"], v["y"], v["w"], v["h"], v["min_z"], v["max_z"]))
        elif step[0] == "draw" and writes_depth_or_stencil(rs):
            _, ptype, fvf, pos = step
            if pos.shape[1] == 4:
                scene.append(TL(ptype, tuple(map(tuple, pos.astype(np.float64)))))
            else:
                scene.append(Mesh(ptype, pos, xf[dx.D3DTRANSFORMSTATE_WORLD], xf[dx.D3DTRANSFORMSTATE_VIEW],
                                  xf[dx.D3DTRANSFORMSTATE_PROJECTION]))
    return scene


def recorded_ties(rec, width, height):
    """(tie mask (h, w), ambiguous snaps): the D3D pixels where the two fill rules disagree on
    a writing triangle (a pixel centre exactly on one of its horizontal edges, after
    snapping: `owned_pixels` by D3D's rule and by GL's differ there), and the vertices too
    close to a half subpixel to know where they snap. Exact (integer arithmetic)."""
    mask = np.zeros((height, width), bool)
    ambiguous = []
    seen = set()
    for tri in screen_triangles(writing_scene(rec), width, height):
        snapped = []
        for x, y in tri:
            (sx, ax), (sy, ay) = snap(x), snap(y)
            if ax or ay:
                ambiguous.append((x, y))
            snapped.append((sx, sy))
        key = tuple(snapped)
        if key in seen:
            continue
        seen.add(key)
        xs, ys = [p[0] for p in snapped], [p[1] for p in snapped]
        if not all(map(math.isfinite, xs + ys)):
            raise AssertionError(f"a triangle off to infinity: {tri}")
        x0, y0 = max(math.floor(min(xs)), 0), max(math.floor(min(ys)), 0)
        x1, y1 = min(math.ceil(max(xs)) + 1, width), min(math.ceil(max(ys)) + 1, height)
        if x0 >= x1 or y0 >= y1:
            continue
        # Only a centre on an edge can be owned differently: skip the triangles with none.
        local = [(x - x0, y - y0) for x, y in snapped]   # whole-pixel shifts: exact here
        if not tie_pixels(local, x1 - x0, y1 - y0):
            continue
        # Over the bounding box: GL's window flip inside the box differs from the flip
        # inside the target by a whole-pixel translation, so ownership is the same.
        disagree = owned_pixels(local, x1 - x0, y1 - y0, "d3d") != owned_pixels(local, x1 - x0, y1 - y0, "gl")
        mask[y0:y1, x0:x1] |= disagree
    return mask, ambiguous


# ---------------------------------------------------------------- comparing

def compare(name, width, height, argv=(), frames=1, mistake=None, **settings):
    """Record the sample on d3demu, replay it through glemu; assert the stencil identical and
    the depth within one unit everywhere but at tie pixels. Returns a summary for further
    checks: D3D's (stencil, depth), the tie mask and the pixels that differ."""
    app, rec = run_recorded(name, width, height, argv, frames, **settings)
    s_d3d, z_d3d, depth_bits, stencil_bits = d3d_buffers(app)
    s_gl, z_gl = replay_gl(rec, width, height, depth_bits, stencil_bits, target_alpha_bits(app), mistake)
    ties, ambiguous = recorded_ties(rec, width, height)
    app.Cleanup()
    assert not ambiguous, f"vertices too close to a half subpixel to compare: {ambiguous[:8]}"
    s_diff = s_d3d != s_gl
    z_diff = np.abs(z_d3d - z_gl) > DEPTH_TOLERANCE
    assert not (s_diff & ~ties).any(), describe_difference(
        "stencil (off the tie pixels)", np.where(ties, 0, s_d3d), np.where(ties, 0, s_gl))
    assert not (z_diff & ~ties).any(), describe_difference(
        "depth beyond one unit (off the tie pixels)", np.where(z_diff & ~ties, z_d3d, 0),
        np.where(z_diff & ~ties, z_gl, 0))
    return dict(rec=rec, stencil=s_d3d, depth=z_d3d, gl_stencil=s_gl, gl_depth=z_gl, ties=ties,
                differ=s_diff | z_diff, stencil_bits=stencil_bits, depth_bits=depth_bits)


# ---------------------------------------------------------------- the samples

REFLECT, SHADOWVOL, COMPLEXITY, DISSOLVE = "d3d_reflect_shadow", "d3d_shadowvol", "d3d_complexity", "d3d_dissolve"

# The shadow volumes with the eye moved (the sample's g_vEyePt) into the first occluder's
# volume, under the occluder: z-pass counts then go below 0, and the wrapping
# D3DSTENCILOP_DECR takes them to 15 and 14 (4 stencil bits), which the twin's GL_DECR_WRAP
# must do too. None of the cases below wraps.
EYE_IN_VOLUME = dict(g_vEyePt=dx.D3DVECTOR(-2.16, 13.0, -3.42))

# (sample, its size in the sample's own tests, command line, frames, stencil values it must show)
CASES = [
    (REFLECT, 150, (), 1, {0, 2, 3}),
    (REFLECT, 150, (), 3, {0, 2, 3}),                       # the light turned by FrameMove
    (REFLECT, 150, ("-nooffset",), 1, {0, 2, 3}),
    (REFLECT, 150, ("-nostencilreflection",), 1, {0, 2, 3}),
    (REFLECT, 150, ("-nostencilshadow",), 1, {0, 1}),
    (REFLECT, 150, ("-noreflection", "-noobject"), 1, {0, 2, 3}),
    (REFLECT, 300, (), 1, {0, 2, 3}),                       # the sample's own window
    (SHADOWVOL, 160, (), 1, {0, 1, 2}),
    (SHADOWVOL, 160, ("-parity",), 1, {0, 15}),            # INVERT in 4 bits
    (SHADOWVOL, 160, ("-showvolume",), 1, {0}),
    (SHADOWVOL, 160, ("-noshadows",), 1, {0}),
    (SHADOWVOL, 160, ("-nolight",), 1, {0}),
    (SHADOWVOL, 300, (), 1, {0, 1, 2}),
    (COMPLEXITY, 160, (), 1, {0, 2, 4, 6}),
    (COMPLEXITY, 160, ("-passed",), 1, {0, 1, 2, 3, 4, 5}),
    (COMPLEXITY, 160, ("-failed",), 1, {0, 1, 2, 3, 4, 5}),
    (COMPLEXITY, 160, ("-rotate", "-25", "60"), 1, {0, 2, 4, 6}),
    (COMPLEXITY, 160, ("-scene",), 1, {0, 2, 4, 6}),
    (COMPLEXITY, 480, (), 1, {0, 2, 4, 6}),
    (DISSOLVE, 120, ("-mode", "0"), 1, set(range(256))),
    (DISSOLVE, 120, ("-mode", "1", "-ref", "240"), 1, {0, 255}),   # the late rects cover the cube at 128
    (DISSOLVE, 120, ("-mode", "2"), 1, {0, 255}),
    (DISSOLVE, 120, ("-mode", "3"), 1, {0, 255}),
    (DISSOLVE, 120, ("-mode", "4"), 1, {0, 255}),
    (DISSOLVE, 120, ("-ref", "250"), 3, set(range(256))),   # the reference wraps
    (DISSOLVE, 120, ("-nostenciltest",), 1, set(range(256))),
    (DISSOLVE, 400, (), 1, set(range(256))),
]


@pytest.mark.parametrize("name,size,argv,frames,levels", CASES,
                         ids=[f"{c[0][4:]}-{c[1]}-{'_'.join(c[2]) or 'default'}-{c[3]}f" for c in CASES])
def test_sample_and_its_gl_twin_agree(name, size, argv, frames, levels):
    got = compare(name, size, size, argv, frames)
    # Not vacuous: the technique's stencil values are there, and something wrote depth.
    assert levels <= set(np.unique(got["stencil"]).tolist())
    assert (got["depth"] < (1 << got["depth_bits"]) - 1).sum() > 200


def test_shadow_volume_counts_that_wrap_agree():
    got = compare(SHADOWVOL, 160, 160, **EYE_IN_VOLUME)
    ops = {step[2] for step in got["rec"].steps if step[:2] == ("state", dx.D3DRENDERSTATE_STENCILPASS)}
    assert {dx.D3DSTENCILOP_INCR, dx.D3DSTENCILOP_DECR} <= ops
    assert {0, 14, 15} <= set(np.unique(got["stencil"]).tolist())
    assert not got["ties"].any() and not got["differ"].any()


def test_the_gl_window_has_the_planes_of_the_chosen_z_format():
    """The Z formats the samples pick (the first with enough stencil bits in EnumZBufferFormats'
    order), and the GL window the replay makes for each: the same bits, packed alike (the
    DDPIXELFORMAT's word size and masks are the GL window's)."""
    chosen = {}
    for name, need in ((REFLECT, 2), (SHADOWVOL, 2), (COMPLEXITY, 4), (DISSOLVE, 8)):
        app, rec = run_recorded(name, 32, 32)
        _, _, depth_bits, stencil_bits = d3d_buffers(app)
        assert stencil_bits >= need
        ctx = make_ctx(32, 32, depth_bits=depth_bits, stencil_bits=stencil_bits)
        f, pf = ctx.fb.ds_format, app.g_ddpfZBuffer
        assert (f.depth_bits, f.stencil_bits) == (depth_bits, stencil_bits)
        assert (f.word_bits, f.depth_mask, f.stencil_mask) == (pf.dwZBufferBitDepth, pf.dwZBitMask, pf.dwStencilBitMask)
        glcontext.make_current(None)
        chosen[name] = f.name
        app.Cleanup()
    assert chosen == {REFLECT: "D24X4S4", SHADOWVOL: "D24X4S4", COMPLEXITY: "D24X4S4", DISSOLVE: "D24S8"}


def owned_counts(rec, width, height, api):
    """Per pixel, how many of the recording's writing triangles cover it by `api`'s stated
    fill rule (conformance_twins.owned_pixels, exact), D3D rows (row 0 at the top)."""
    count = np.zeros((height, width), np.int64)
    for tri in screen_triangles(writing_scene(rec), width, height):
        snapped = [(snap(x)[0], snap(y)[0]) for x, y in tri]
        xs, ys = [p[0] for p in snapped], [p[1] for p in snapped]
        x0, y0 = max(math.floor(min(xs)), 0), max(math.floor(min(ys)), 0)
        x1, y1 = min(math.ceil(max(xs)) + 1, width), min(math.ceil(max(ys)) + 1, height)
        if x0 < x1 and y0 < y1:
            local = [(x - x0, y - y0) for x, y in snapped]
            count[y0:y1, x0:x1] += owned_pixels(local, x1 - x0, y1 - y0, api)
    return count


@pytest.mark.parametrize("rotate", [("0", "0"), ("0", "90"), ("90", "0")])
def test_axis_aligned_complexity_lands_on_ties_and_differs_only_there(rotate):
    """d3d_complexity turned to the axes: its cubes' edges lie on pixel centres (y = 0.5 and
    0.2 are rows 40 and 64 of 160), where the two fill rules give different pixels. The
    pixels that differ are tie pixels, computed from the geometry; elsewhere both APIs agree
    exactly; and on the ties each API counts by its own stated rule (every fragment counted,
    INCRSAT clamping at 15 in the 4 stencil bits)."""
    size = 160
    got = compare(COMPLEXITY, size, size, ("-rotate", *rotate))
    assert got["differ"].any() and got["ties"].any()
    assert not (got["differ"] & ~got["ties"]).any()
    rec = got["rec"]
    top = (1 << got["stencil_bits"]) - 1
    assert np.array_equal(got["stencil"], np.minimum(owned_counts(rec, size, size, "d3d"), top))
    assert np.array_equal(got["gl_stencil"], np.minimum(owned_counts(rec, size, size, "gl"), top))


def test_a_wrong_cull_mapping_is_caught():
    """The comparison can fail: the shadow volumes replayed with CULLMODE CCW as
    glCullFace(GL_BACK) (the mapping that forgets the y flip is no flip of winding)."""
    with pytest.raises(AssertionError, match="stencil"):
        compare(SHADOWVOL, 160, 160, mistake="cull")


def test_a_clamping_twin_of_the_wrapping_ops_is_caught():
    with pytest.raises(AssertionError, match="stencil"):
        compare(SHADOWVOL, 160, 160, mistake="wrap", **EYE_IN_VOLUME)


def test_a_wrong_depth_range_is_caught():
    """... and a projection replayed without the z range conversion (0..w taken as -w..w)
    leaves the stencil right here but the depth off."""
    with pytest.raises(AssertionError, match="depth"):
        compare(REFLECT, 150, 150, mistake="z_range")
