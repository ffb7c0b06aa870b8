"""IDirect3DDevice3: render states, transforms, light states, scenes and drawing.

The device draws into its render target surface and the Z surface attached to it at the
time of each draw (attaching after CreateDevice rebinds, leaving ZENABLE as it was).

Scenes: the DX6 SDK requires drawing between BeginScene and EndScene. Wine draws outside a
scene and takes primitive type 0 without complaint; d3demu follows the SDK, returning
D3DERR_SCENE_NOT_IN_SCENE and D3DERR_INVALIDPRIMITIVETYPE and drawing nothing, so that a
program relying on Wine's leniency learns of it here.
"""
import ctypes

import numpy as np

from core import pipeline
from core import state as S
from core.state import PipelineState

from . import constants as K
from . import draw as D
from . import guids as G
from . import hresults as E
from . import lighting
from . import present
from . import renderstates as R
from .caps import fill_device_desc
from .com import Unknown
from .fog import fog_coordinates
from .profile import profile_code
from .texture import bind_texture, stage_default
from .structs import D3DMATRIX
from .vertices import PRIMITIVE_TYPES, as_bytes, decode, decode_strided, layout

# The vertex fog light states are the table fog render states under other names (Wine).
_SHARED_FOG_STATES = {K.D3DLIGHTSTATE_FOGSTART: K.D3DRENDERSTATE_FOGTABLESTART,
                      K.D3DLIGHTSTATE_FOGEND: K.D3DRENDERSTATE_FOGTABLEEND,
                      K.D3DLIGHTSTATE_FOGDENSITY: K.D3DRENDERSTATE_FOGTABLEDENSITY}
_PRIMITIVE_NAMES = {v: k[6:] for k, v in vars(K).items() if k.startswith("D3DPT_") and isinstance(v, int)}
TRANSFORM_STATES = (K.D3DTRANSFORMSTATE_WORLD, K.D3DTRANSFORMSTATE_VIEW, K.D3DTRANSFORMSTATE_PROJECTION)
MAX_VERTICES = 1 << 24


def _indices(memory, nindices, nverts):
    """The WORD indices as int64, or None when the memory is short or an index names a
    vertex past nverts (undefined in C; here the draw is refused)."""
    raw = as_bytes(memory)
    if raw is None or not 0 <= nindices <= MAX_VERTICES or 2 * nindices > raw.size:
        return None
    idx = raw[:2 * nindices].view(np.uint16).astype(np.int64)
    if len(idx) and idx.max() >= nverts:
        return None
    return idx


def _strided(lay, data, count):
    if data is None or not 0 <= count <= MAX_VERTICES:
        return None
    return decode_strided(lay, data, count)


def matrix_array(m):
    """A D3DMATRIX as a 4x4 float64 array (row i = _i1.._i4)."""
    return np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)], np.float64)


def fill_matrix(m, a):
    for r in range(4):
        for c in range(4):
            setattr(m, f"_{r + 1}{c + 1}", float(a[r, c]))


class Device3(Unknown):
    def __init__(self, direct3d, guid, target):
        super().__init__()
        self.direct3d = direct3d
        self.guid = guid
        self.target = target
        target.AddRef()
        self.rs = R.RenderStates(target.z_buffer() is not None)
        self.light_states = {K.D3DLIGHTSTATE_MATERIAL: 0, K.D3DLIGHTSTATE_AMBIENT: 0,
                             K.D3DLIGHTSTATE_COLORMODEL: K.D3DCOLOR_RGB, K.D3DLIGHTSTATE_FOGMODE: K.D3DFOG_NONE,
                             K.D3DLIGHTSTATE_COLORVERTEX: 1}
        self.transforms = {t: np.eye(4) for t in TRANSFORM_STATES}
        self.viewports = []
        self.viewport = None
        self.in_scene = False
        self.textures = [None] * 8
        self.stage_states = [dict() for _ in range(8)]
        self.ps = PipelineState()
        self.profile = None     # d3demu.set_profile(name, device); None follows the default
        present.start_steps(lambda: self.framebuffer()[0].stencil_values())

    def interfaces(self):
        return {G.IID_IUnknown: lambda: self, G.IID_IDirect3DDevice3: lambda: self}

    # -- caps -----------------------------------------------------------------------------
    def GetCaps(self, hal, hel):
        for desc, hw in ((hal, True), (hel, False)):
            if desc is None or desc.dwSize != ctypes.sizeof(type(desc)):
                return E.DDERR_INVALIDPARAMS
        fill_device_desc(hal, self.guid == G.IID_IDirect3DHALDevice)
        fill_device_desc(hel, True)
        return E.D3D_OK

    def GetDirect3D(self):
        self.direct3d.AddRef()
        return E.D3D_OK, self.direct3d

    def GetRenderTarget(self):
        self.target.AddRef()
        return E.D3D_OK, self.target

    def SetRenderTarget(self, surface, flags=0):
        if surface is None or not surface.caps & K.DDSCAPS_3DDEVICE:
            return E.DDERR_INVALIDCAPS if surface is not None else E.DDERR_INVALIDPARAMS
        surface.AddRef()
        self.target.Release()
        self.target = surface
        return E.D3D_OK

    # -- states ---------------------------------------------------------------------------
    def SetRenderState(self, state, value):
        if not 0 <= state < R.MAX_RENDER_STATE:
            return E.DDERR_INVALIDPARAMS
        if state in R.NOT_IMPLEMENTED:
            return E.E_NOTIMPL
        if state == K.D3DRENDERSTATE_TEXTUREHANDLE:
            return self._set_texture_handle(value)
        self.rs.set(state, value)
        return E.D3D_OK

    def GetRenderState(self, state):
        # Measured under Wine: a state of 256 or more reads as 0 with D3D_OK, though
        # setting it fails.
        if not 0 <= state < R.MAX_RENDER_STATE:
            return E.D3D_OK, 0
        if state in R.NOT_IMPLEMENTED:
            return E.E_NOTIMPL, None
        return E.D3D_OK, self.rs.get(state)

    def _set_texture_handle(self, handle):
        """The DX5 way of binding a texture: a handle from IDirect3DTexture2::GetHandle."""
        if handle == 0:
            self.textures[0] = None
        else:
            tex = self.direct3d.texture_by_handle(handle)
            if tex is None:
                return E.DDERR_INVALIDPARAMS
            self.textures[0] = tex
        self.rs.set(K.D3DRENDERSTATE_TEXTUREHANDLE, handle)
        return E.D3D_OK

    def SetLightState(self, state, value):
        value = int(value) & 0xFFFFFFFF
        if state in _SHARED_FOG_STATES:
            self.rs.set(_SHARED_FOG_STATES[state], value)
            return E.D3D_OK
        if state not in self.light_states:
            return E.DDERR_INVALIDPARAMS
        if state == K.D3DLIGHTSTATE_MATERIAL and value and not self.direct3d.is_material_handle(value):
            return E.DDERR_INVALIDPARAMS
        if state == K.D3DLIGHTSTATE_COLORMODEL:
            if value not in (K.D3DCOLOR_RGB, K.D3DCOLOR_MONO):
                return E.DDERR_INVALIDPARAMS
            return E.D3D_OK     # Wine keeps nothing: the model is always RGB
        self.light_states[state] = value
        return E.D3D_OK

    def GetLightState(self, state):
        if state in _SHARED_FOG_STATES:
            return E.D3D_OK, self.rs.get(_SHARED_FOG_STATES[state])
        if state not in self.light_states:
            return E.DDERR_INVALIDPARAMS, None
        return E.D3D_OK, self.light_states[state]

    def SetTransform(self, kind, m):
        if kind not in self.transforms or not isinstance(m, D3DMATRIX):
            return E.DDERR_INVALIDPARAMS
        self.transforms[kind] = matrix_array(m)
        return E.D3D_OK

    def GetTransform(self, kind, m):
        if kind not in self.transforms or not isinstance(m, D3DMATRIX):
            return E.DDERR_INVALIDPARAMS
        fill_matrix(m, self.transforms[kind])
        return E.D3D_OK

    def MultiplyTransform(self, kind, m):
        """The new matrix is m times the current one (row vectors: m applies first)."""
        if kind not in self.transforms or not isinstance(m, D3DMATRIX):
            return E.DDERR_INVALIDPARAMS
        self.transforms[kind] = matrix_array(m) @ self.transforms[kind]
        return E.D3D_OK

    def SetTexture(self, stage, texture):
        if not 0 <= stage < 8:
            return E.DDERR_INVALIDPARAMS
        self.textures[stage] = texture
        return E.D3D_OK

    def GetTexture(self, stage):
        if not 0 <= stage < 8:
            return E.DDERR_INVALIDPARAMS, None
        return E.D3D_OK, self.textures[stage]

    def SetTextureStageState(self, stage, state, value):
        if not 0 <= stage < 8:
            return E.DDERR_INVALIDPARAMS
        self.stage_states[stage][state] = int(value) & 0xFFFFFFFF
        return E.D3D_OK

    def GetTextureStageState(self, stage, state):
        if not 0 <= stage < 8:
            return E.DDERR_INVALIDPARAMS, None
        return E.D3D_OK, self.stage_states[stage].get(state, stage_default(stage, state))

    # -- viewports ------------------------------------------------------------------------
    def AddViewport(self, vp):
        if vp is None:
            return E.DDERR_INVALIDPARAMS
        if vp.device is not None:
            return E.DDERR_INVALIDPARAMS
        vp.device = self
        vp.AddRef()
        self.viewports.append(vp)
        return E.D3D_OK

    def DeleteViewport(self, vp):
        if vp not in self.viewports:
            return E.DDERR_INVALIDPARAMS
        self.viewports.remove(vp)
        vp.device = None
        if self.viewport is vp:
            self.viewport = None
        vp.Release()
        return E.D3D_OK

    def SetCurrentViewport(self, vp):
        if vp is None or vp not in self.viewports:
            return E.DDERR_INVALIDPARAMS
        self.viewport = vp
        return E.D3D_OK

    def GetCurrentViewport(self):
        if self.viewport is None:
            return E.D3DERR_NOCURRENTVIEWPORT, None
        self.viewport.AddRef()
        return E.D3D_OK, self.viewport

    # -- scenes ---------------------------------------------------------------------------
    def BeginScene(self):
        if self.in_scene:
            return E.D3DERR_SCENE_IN_SCENE
        self.in_scene = True
        return E.D3D_OK

    def EndScene(self):
        if not self.in_scene:
            return E.D3DERR_SCENE_NOT_IN_SCENE
        self.in_scene = False
        return E.D3D_OK

    # -- drawing --------------------------------------------------------------------------
    def framebuffer(self):
        """Core's view of the render target and its current Z surface."""
        return self.target.framebuffer()

    def _check_draw(self, ptype, fvf):
        if not self.in_scene:
            return E.D3DERR_SCENE_NOT_IN_SCENE, None
        if ptype not in PRIMITIVE_TYPES:
            return E.D3DERR_INVALIDPRIMITIVETYPE, None
        lay = layout(fvf)
        if lay is None:
            return E.D3DERR_INVALIDVERTEXFORMAT, None
        if self.viewport is None or self.viewport.data is None:
            return E.D3DERR_INVALIDCURRENTVIEWPORT, None
        z = self.target.z_buffer()
        if self.target.locked is not None or (z is not None and z.locked is not None):
            return E.DDERR_SURFACEBUSY, None
        return E.D3D_OK, lay

    def DrawPrimitive(self, ptype, fvf, vertices, count, flags=0):
        hr, lay = self._check_draw(ptype, fvf)
        if hr != E.D3D_OK:
            return hr
        verts = self._vertices(lay, vertices, count)
        if verts is None:
            return E.DDERR_INVALIDPARAMS
        return self._draw(ptype, verts, np.arange(count, dtype=np.int64), flags, "DrawPrimitive")

    def DrawIndexedPrimitive(self, ptype, fvf, vertices, nverts, indices, nindices, flags=0):
        hr, lay = self._check_draw(ptype, fvf)
        if hr != E.D3D_OK:
            return hr
        verts = self._vertices(lay, vertices, nverts)
        idx = _indices(indices, nindices, nverts)
        if verts is None or idx is None:
            return E.DDERR_INVALIDPARAMS
        return self._draw(ptype, verts, idx, flags, "DrawIndexedPrimitive")

    def DrawPrimitiveStrided(self, ptype, fvf, data, count, flags=0):
        hr, lay = self._check_draw(ptype, fvf)
        if hr != E.D3D_OK:
            return hr
        verts = _strided(lay, data, count)
        if verts is None:
            return E.DDERR_INVALIDPARAMS
        return self._draw(ptype, verts, np.arange(count, dtype=np.int64), flags, "DrawPrimitiveStrided")

    def DrawIndexedPrimitiveStrided(self, ptype, fvf, data, nverts, indices, nindices, flags=0):
        hr, lay = self._check_draw(ptype, fvf)
        if hr != E.D3D_OK:
            return hr
        verts = _strided(lay, data, nverts)
        idx = _indices(indices, nindices, nverts)
        if verts is None or idx is None:
            return E.DDERR_INVALIDPARAMS
        return self._draw(ptype, verts, idx, flags, "DrawIndexedPrimitiveStrided")

    @staticmethod
    def _vertices(lay, memory, count):
        """count vertices of layout lay from memory, or None when it holds fewer."""
        raw = as_bytes(memory)
        if raw is None or not 0 <= count <= MAX_VERTICES or count * lay.stride > raw.size:
            return None
        return decode(lay, raw, count)

    def _draw(self, ptype, verts, idx, flags, call):
        if len(idx) == 0:
            return E.D3D_OK
        fb, _ = self.framebuffer()
        ps = self.ps
        R.apply(self.rs, ps, fb.stencil_bits)
        ps.i[S.I_PROFILE] = profile_code(self)
        vp = self.viewport.data
        D.viewport_state(ps, vp, fb.width, fb.height, verts.transformed)
        dropped = eye_z = None
        if verts.transformed:
            clip, rhw, dropped = D.transformed_positions(verts, ps.i[S.I_DEPTH_TEST] != 0 and fb.depth_bits > 0)
            diffuse, specular = verts.diffuse, verts.specular
        else:
            rhw = None
            world, view, proj = (self.transforms[t] for t in TRANSFORM_STATES)
            clip = D.clip_positions(verts, world, view, proj, vp)
            diffuse, specular = self._light(verts, world, view, flags)
            eye_z = D.eye_depth(verts, world, view)
        colors = diffuse.copy()
        if self.rs[K.D3DRENDERSTATE_SPECULARENABLE]:
            colors[:, :3] = np.minimum(colors[:, :3] + specular[:, :3], 1.0)
        tex = bind_texture(self, ps, verts)
        fog = fog_coordinates(self, ps, verts, clip, specular, eye_z)
        attrs = D.attributes(colors, tex, fog, rhw, ps)
        fill = {K.D3DFILL_POINT: "point", K.D3DFILL_WIREFRAME: "wireframe"}.get(
            self.rs[K.D3DRENDERSTATE_FILLMODE], "solid")
        D.draw(fb, ps, ptype, np.ascontiguousarray(clip), attrs, idx, fill, dropped)
        if present.recording_steps():
            present.record_step(f"{call}({_PRIMITIVE_NAMES.get(ptype, ptype)})", R.describe_stencil(self.rs),
                                fb.stencil_values())
        return E.D3D_OK

    def _light(self, verts, world, view, flags):
        """Diffuse and specular colours of untransformed vertices: lit when the FVF has a
        normal, a material is set and D3DDP_DONOTLIGHT is not passed; else their own."""
        handle = self.light_states[K.D3DLIGHTSTATE_MATERIAL]
        if verts.normal is None or flags & K.D3DDP_DONOTLIGHT or not handle:
            return verts.diffuse, verts.specular
        material = self.direct3d.material_by_handle(handle)
        n = len(verts.position)
        p = np.empty((n, 4))
        p[:, :3] = verts.position
        p[:, 3] = 1.0
        wpos = (p @ world)[:, :3]
        # Normals by the inverse transpose of the world matrix's upper 3x3 (row vectors).
        m3 = world[:3, :3]
        try:
            nmat = np.linalg.inv(m3).T
        except np.linalg.LinAlgError:
            nmat = m3
        wn = verts.normal @ nmat
        eye = np.linalg.inv(view)[3, :3] if np.linalg.det(view) != 0 else np.zeros(3)
        lights = self.viewport.lights() if self.viewport is not None else []
        amb = self.light_states[K.D3DLIGHTSTATE_AMBIENT]
        ambient = np.array([(amb >> 16) & 255, (amb >> 8) & 255, amb & 255, (amb >> 24) & 255]) / 255.0
        return lighting.light_vertices(wpos, wn, eye, material, lights, ambient, verts,
                                       self.light_states[K.D3DLIGHTSTATE_COLORVERTEX] != 0)

    def clear(self, rects, flags, color, z, stencil):
        """Clear2's work on the render target and its Z surface, rects already clipped."""
        fb, zs = self.framebuffer()
        rgba = None
        if flags & K.D3DCLEAR_TARGET:
            rgba = (((color >> 16) & 255) / 255.0, ((color >> 8) & 255) / 255.0, (color & 255) / 255.0,
                    ((color >> 24) & 255) / 255.0)
        depth = float(z) if flags & K.D3DCLEAR_ZBUFFER else None
        sval = int(stencil) if flags & K.D3DCLEAR_STENCIL else None
        for r in rects:
            # Every stencil bit is cleared, whatever STENCILWRITEMASK says (as Wine does).
            pipeline.clear(fb, fb.colors[0], r, rgba=rgba, color_write=15, depth=depth, stencil=sval,
                           stencil_write_mask=-1)
        if depth is not None and zs is not None:
            zs.cleared_depth = int(np.rint(min(max(depth, 0.0), 1.0) * zs.z.core.depth_max))
        if present.recording_steps():
            present.record_step("Clear2", R.describe_stencil(self.rs), fb.stencil_values())
