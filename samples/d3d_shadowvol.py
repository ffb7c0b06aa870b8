"""d3d_shadowvol.py: stenciled shadow volumes by counting (z-pass), in DirectX 6
(DirectDraw 4 + Direct3D 3), written as a 1998 DX6 SDK sample would have been.

Technique: the seed's "Stenciled Shadow Volumes", "Counting Enters & Leaves", "Stencil
Counting" and "Multiple Objects and Lights" pages (../shared/seed/000_584cd9486b79ae53.txt,
Mark Kilgard, "Creating Reflections and Shadows Using Stencil Buffers"), with its DX6
"Increment, Decrement (wrap, DX6 option)", "Be sure to query capability bits!" and
"creating and attaching a depth/stencil surface".
GL twin: samples/shadowvol.py (GLUT 3.7.6 progs/advanced/shadowvol.c), whose redraw()
Render() follows: the scene into the depth buffer only, the volumes' front faces
incrementing the stencil where they pass the depth test and their back faces decrementing
it, then the scene without the light where the stencil is not 0 and with it where it is 0.
Here two occluding triangles cast shadows onto a floor and a box, and their volumes overlap:
a count of 2 must stay shadowed, which parity (shadowfun's INVERT, g_bCounting = FALSE)
gets wrong.

DX6 for shadowvol's GL:
  - glColorMask(GL_FALSE, ...): alpha blending ZERO / ONE (DX6 has no colour write mask).
  - glCullFace(GL_BACK) + GL_INCR, glCullFace(GL_FRONT) + GL_DECR: CULLMODE CCW (keeps the
    faces clockwise on the screen, Direct3D's front faces) + D3DSTENCILOP_INCR, then
    CULLMODE CW + D3DSTENCILOP_DECR. INCR and DECR wrap, the DX6 option; a device without
    them in dwStencilCaps gets INCRSAT / DECRSAT, which count the same here because the
    front faces go first and the eye is outside every volume.
  - glDisable(GL_LIGHT0): the light's D3DLIGHT2 set again without D3DLIGHT_ACTIVE.
  - the volume: each occluder's three edges extruded away from the light down to the plane
    y = -20 below the floor, closed there by the far cap; the occluder itself stands in
    for the near cap (z-pass needs none: a ray entering there hits the occluder first).

Vertices: untransformed D3DVERTEX (position, normal) lit by a point D3DLIGHT2 through one
D3DMATERIAL per object; the volumes are drawn with the same vertex type, never lit colour.

Windowed: rendered into an offscreen 3D surface and Blt to the primary surface, which
presents it (d3demu writes out/d3d_shadowvol.png).

Run: python samples/d3d_shadowvol.py [-geometry WxH] [-noshadows | -nolight | -showvolume]
     [-parity]
-noshadows, -nolight, -showvolume are shadowvol's menu (its "Shadows" is the default
here); -parity counts with INVERT instead of INCR / DECR. g_dwRenderMode and g_bCounting
are the same modes for a program that imports this one.
"""
import math
import sys

from d3demu import *
from d3dutil import *

# -------------------------------------------------------------------------------------
# Globals
# -------------------------------------------------------------------------------------
g_pDD4 = None
g_pddsPrimary = None
g_pddsBackBuffer = None     # offscreen 3D render target, Blt to the primary
g_pddsZBuffer = None
g_pD3D = None
g_pd3dDevice = None
g_pvViewport = None
g_pLight = None
g_pmtrlFloor = g_pmtrlBox = g_pmtrlOccluder = g_pmtrlVolume = None
g_hmtrlFloor = g_hmtrlBox = g_hmtrlOccluder = g_hmtrlVolume = 0

g_dwWidth, g_dwHeight = 300, 300
g_rcScreenRect = RECT(0, 0, 300, 300)
g_ddpfZBuffer = DDPIXELFORMAT()
g_guidDevice = None
g_bHardware = FALSE
g_dwIncrOp, g_dwDecrOp = D3DSTENCILOP_INCR, D3DSTENCILOP_DECR

# shadowvol's menu
NONE, NOLIGHT, VOLUME, SHADOW = range(4)
g_dwRenderMode = SHADOW
g_bCounting = TRUE          # FALSE: parity, D3DSTENCILOP_INVERT on both passes

STENCIL_BITS_NEEDED = 2     # two volumes overlap
STENCIL_CAPS_NEEDED = D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_INVERT
STENCIL_CAPS_COUNT = D3DSTENCILCAPS_INCR | D3DSTENCILCAPS_DECR
STENCIL_CAPS_COUNT_SAT = D3DSTENCILCAPS_INCRSAT | D3DSTENCILCAPS_DECRSAT

g_vLightPos = D3DVECTOR(-4.0, 34.0, -6.0)
g_vEyePt = D3DVECTOR(0.0, 44.0, -46.0)
g_vLookatPt = D3DVECTOR(0.0, 3.0, 2.0)
g_vUpVec = D3DVECTOR(0.0, 1.0, 0.0)
VOLUME_BOTTOM = -20.0       # the volumes end on this plane, below the floor

# The receivers: the floor (y = 0) and a box standing on it; the occluders: two triangles.
FLOOR_SIZE = 20.0
FLOOR_TILES = 10
BOX = (3.0, 0.0, 0.0, 11.0, 7.0, 8.0)      # x0 y0 z0 x1 y1 z1
g_vOccluders = [
    [[-9.0, 15.0, -6.0], [4.0, 15.0, -9.0], [-2.0, 15.0, 4.0]],
    [[-3.0, 10.0, -4.0], [9.0, 11.0, 0.0], [1.0, 10.0, 8.0]],
]

g_pvFloor = g_pvBox = g_pvOccluders = g_pvVolumes = None
g_dwFloorVertices = g_dwBoxVertices = g_dwOccluderVertices = g_dwVolumeVertices = 0


# -------------------------------------------------------------------------------------
# Geometry
# -------------------------------------------------------------------------------------
def Sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def Cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def Dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def AddTriangle(pVertices, n, a, b, c, normal=None, inside=None):
    """One D3DVERTEX triangle, ordered clockwise as seen from the side its normal points to
    (Direct3D's front face: in left-handed coordinates (b - a) x (c - a) then points along
    the normal). With `inside` the normal is the one pointing away from that point."""
    face = Cross(Sub(b, a), Sub(c, a))
    if normal is None:
        length = math.sqrt(Dot(face, face))
        normal = [face[0] / length, face[1] / length, face[2] / length]
        if inside is not None and Dot(normal, Sub(a, inside)) < 0:
            normal = [-normal[0], -normal[1], -normal[2]]
    if Dot(face, normal) < 0:
        b, c = c, b
    for p in (a, b, c):
        pVertices[n] = D3DVERTEX(p[0], p[1], p[2], normal[0], normal[1], normal[2], 0.0, 0.0)
        n += 1
    return n


def AddQuad(pVertices, n, a, b, c, d, normal=None, inside=None):
    n = AddTriangle(pVertices, n, a, b, c, normal, inside)
    return AddTriangle(pVertices, n, a, c, d, normal, inside)


def makeScene():
    global g_pvFloor, g_pvBox, g_pvOccluders, g_dwFloorVertices, g_dwBoxVertices, g_dwOccluderVertices
    # The floor in tiles, so that the per-vertex lighting of the point light shows.
    g_pvFloor = (D3DVERTEX * (FLOOR_TILES * FLOOR_TILES * 6))()
    n = 0
    step = 2 * FLOOR_SIZE / FLOOR_TILES
    up = [0.0, 1.0, 0.0]
    for i in range(FLOOR_TILES):
        for j in range(FLOOR_TILES):
            x0, z0 = -FLOOR_SIZE + i * step, -FLOOR_SIZE + j * step
            n = AddQuad(g_pvFloor, n, [x0, 0.0, z0], [x0, 0.0, z0 + step],
                        [x0 + step, 0.0, z0 + step], [x0 + step, 0.0, z0], up)
    g_dwFloorVertices = n

    x0, y0, z0, x1, y1, z1 = BOX
    centre = [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]
    g_pvBox = (D3DVERTEX * 36)()
    n = 0
    for quad in (([x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]),
                 ([x0, y0, z1], [x0, y1, z1], [x1, y1, z1], [x1, y0, z1]),
                 ([x0, y0, z0], [x0, y1, z0], [x0, y1, z1], [x0, y0, z1]),
                 ([x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]),
                 ([x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]),
                 ([x0, y0, z0], [x0, y0, z1], [x1, y0, z1], [x1, y0, z0])):
        n = AddQuad(g_pvBox, n, *quad, inside=centre)
    g_dwBoxVertices = n

    # Each occluder both ways round, so that culling keeps the side facing the eye.
    g_pvOccluders = (D3DVERTEX * (6 * len(g_vOccluders)))()
    n = 0
    for a, b, c in g_vOccluders:
        normal = Cross(Sub(b, a), Sub(c, a))
        length = math.sqrt(Dot(normal, normal))
        normal = [normal[0] / length, normal[1] / length, normal[2] / length]
        n = AddTriangle(g_pvOccluders, n, a, b, c, normal)
        n = AddTriangle(g_pvOccluders, n, a, b, c, [-normal[0], -normal[1], -normal[2]])
    g_dwOccluderVertices = n


def extend(light, vertex):
    """simple way to extend a point to build shadow volume: along the ray from the light
    through the vertex, down to the plane y = VOLUME_BOTTOM"""
    t = (light[1] - VOLUME_BOTTOM) / (light[1] - vertex[1])
    return [light[0] + (vertex[0] - light[0]) * t, light[1] + (vertex[1] - light[1]) * t,
            light[2] + (vertex[2] - light[2]) * t]


def makeShadowVolumes(light):
    """For each occluder: the quads from its edges away from the light and the far cap,
    every face clockwise seen from outside the volume."""
    global g_pvVolumes, g_dwVolumeVertices
    g_pvVolumes = (D3DVERTEX * (24 * len(g_vOccluders)))()
    n = 0
    for v in g_vOccluders:
        far = [extend(light, p) for p in v]
        inside = [sum(p[k] for p in v + far) / 6.0 for k in range(3)]
        for i in range(3):
            j = (i + 1) % 3
            n = AddQuad(g_pvVolumes, n, v[i], far[i], far[j], v[j], inside=inside)
        n = AddTriangle(g_pvVolumes, n, far[0], far[1], far[2], inside=inside)
    g_dwVolumeVertices = n


# -------------------------------------------------------------------------------------
# Initialisation
# -------------------------------------------------------------------------------------
def InitDirectDraw():
    """DirectDraw 4, windowed: the primary surface with a clipper for the window."""
    global g_pDD4, g_pddsPrimary
    hr, g_pDD4, g_pddsPrimary = D3DFrame_CreateWindowedDirectDraw()
    return hr


class DEVICEINFO:
    """What EnumDeviceCallback chose: the structure its pContext points to."""
    pGUID = None
    bIsHardware = FALSE
    bWrap = FALSE           # INCR and DECR, not only INCRSAT and DECRSAT


def EnumDeviceCallback(pGUID, strDesc, strName, pHALDesc, pHELDesc, pContext):
    """A device whose stencil caps can count (wrapping ops preferred); hardware ends the search."""
    bIsHardware = pHALDesc.dwFlags != 0
    pDesc = pHALDesc if bIsHardware else pHELDesc

    # The seed: "Be sure to query capability bits!"
    dwCaps = pDesc.dwStencilCaps
    if (dwCaps & STENCIL_CAPS_NEEDED) != STENCIL_CAPS_NEEDED:
        return D3DENUMRET_OK
    if (dwCaps & STENCIL_CAPS_COUNT) != STENCIL_CAPS_COUNT and \
            (dwCaps & STENCIL_CAPS_COUNT_SAT) != STENCIL_CAPS_COUNT_SAT:
        return D3DENUMRET_OK
    if not pDesc.dwDeviceZBufferBitDepth:
        return D3DENUMRET_OK
    if not pDesc.dpcTriCaps.dwMiscCaps & D3DPMISCCAPS_CULLCW:
        return D3DENUMRET_OK
    pContext.pGUID = pGUID
    pContext.bIsHardware = bIsHardware
    pContext.bWrap = (dwCaps & STENCIL_CAPS_COUNT) == STENCIL_CAPS_COUNT
    return D3DENUMRET_CANCEL if bIsHardware else D3DENUMRET_OK


def InitDirect3D():
    """Direct3D 3: pick a device, create the render target and its Z/stencil surface,
    attach them, create the device and a viewport."""
    global g_pD3D, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport
    global g_guidDevice, g_bHardware, g_dwIncrOp, g_dwDecrOp

    device = DEVICEINFO()
    hr, g_pD3D = D3DFrame_CreateDirect3D(g_pDD4, EnumDeviceCallback, device)
    if FAILED(hr):
        return hr                       # DDERR_UNSUPPORTED: no device has the stencil caps needed
    g_guidDevice, g_bHardware = device.pGUID, device.bIsHardware
    if device.bWrap:
        g_dwIncrOp, g_dwDecrOp = D3DSTENCILOP_INCR, D3DSTENCILOP_DECR
    else:
        g_dwIncrOp, g_dwDecrOp = D3DSTENCILOP_INCRSAT, D3DSTENCILOP_DECRSAT
    hr, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport = D3DFrame_CreateStencilDevice(
        g_pDD4, g_pD3D, g_guidDevice, g_bHardware, g_dwWidth, g_dwHeight, STENCIL_BITS_NEEDED, g_ddpfZBuffer)
    return hr


def CreateMaterial(r, g, b, a=1.0, bEmissive=FALSE):
    mtrl = D3DMATERIAL()
    D3DUtil_InitMaterial(mtrl, r, g, b, a)
    if bEmissive:       # its own colour whatever the lights: no diffuse or ambient part
        mtrl.dcvEmissive.r, mtrl.dcvEmissive.g, mtrl.dcvEmissive.b = r, g, b
        mtrl.dcvDiffuse.r = mtrl.dcvDiffuse.g = mtrl.dcvDiffuse.b = 0.0
        mtrl.dcvAmbient.r = mtrl.dcvAmbient.g = mtrl.dcvAmbient.b = 0.0
    hr, pmtrl = g_pD3D.CreateMaterial(None)
    if FAILED(hr):
        return hr, None, 0
    pmtrl.SetMaterial(mtrl)
    hr, hmtrl = pmtrl.GetHandle(g_pd3dDevice)
    return hr, pmtrl, hmtrl


def InitDeviceObjects():
    global g_pmtrlFloor, g_pmtrlBox, g_pmtrlOccluder, g_pmtrlVolume
    global g_hmtrlFloor, g_hmtrlBox, g_hmtrlOccluder, g_hmtrlVolume, g_pLight

    hr, g_pmtrlFloor, g_hmtrlFloor = CreateMaterial(0.7, 0.7, 0.7)      # shadowvol's wall_mat, grayer
    if FAILED(hr):
        return hr
    hr, g_pmtrlBox, g_hmtrlBox = CreateMaterial(1.0, 0.5, 0.0)          # its sphere's
    if FAILED(hr):
        return hr
    hr, g_pmtrlOccluder, g_hmtrlOccluder = CreateMaterial(0.0, 0.5, 1.0)  # its cone's
    if FAILED(hr):
        return hr
    hr, g_pmtrlVolume, g_hmtrlVolume = CreateMaterial(0.2, 0.8, 0.4, 0.3, TRUE)  # shown volume
    if FAILED(hr):
        return hr

    hr, g_pLight = g_pD3D.CreateLight(None)
    if FAILED(hr):
        return hr
    hr = g_pvViewport.AddLight(g_pLight)
    if FAILED(hr):
        return hr

    makeScene()
    makeShadowVolumes([g_vLightPos.x, g_vLightPos.y, g_vLightPos.z])

    matView, matProj = D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetViewMatrix(matView, g_vEyePt, g_vLookatPt, g_vUpVec)
    D3DUtil_SetProjectionMatrix(matProj, math.radians(45.0), g_dwHeight / g_dwWidth, 10.0, 150.0)
    matWorld = D3DMATRIX()
    D3DUtil_SetIdentityMatrix(matWorld)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_WORLD, matWorld)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_VIEW, matView)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_PROJECTION, matProj)

    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00404040)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_SHADEMODE, D3DSHADE_GOURAUD)
    return D3D_OK


def SetLight(bOn):
    """The point light, active or not (glEnable / glDisable(GL_LIGHT0))."""
    light = D3DLIGHT2()
    D3DUtil_InitLight(light, D3DLIGHT_POINT, g_vLightPos.x, g_vLightPos.y, g_vLightPos.z)
    light.dvAttenuation0 = 1.0
    light.dwFlags = D3DLIGHT_ACTIVE if bOn else 0
    return g_pLight.SetLight(light)


# -------------------------------------------------------------------------------------
# Drawing
# -------------------------------------------------------------------------------------
def Draw(hmtrl, pVertices, dwCount):
    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_MATERIAL, hmtrl)
    return g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, pVertices, dwCount,
                                      D3DDP_WAIT)


def render():
    """The scene: floor, box, occluders."""
    Draw(g_hmtrlFloor, g_pvFloor, g_dwFloorVertices)
    Draw(g_hmtrlBox, g_pvBox, g_dwBoxVertices)
    Draw(g_hmtrlOccluder, g_pvOccluders, g_dwOccluderVertices)


def drawShadowVolumes():
    return g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, g_pvVolumes,
                                      g_dwVolumeVertices, D3DDP_WAIT | D3DDP_DONOTLIGHT)


def Render():
    dev = g_pd3dDevice
    rs = dev.SetRenderState

    rect = D3DRECT(0, 0, g_dwWidth, g_dwHeight)
    hr = g_pvViewport.Clear2(1, rect, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                             0x00000000, 1.0, 0)
    if FAILED(hr):
        return hr
    hr = dev.BeginScene()
    if FAILED(hr):
        return hr

    if g_dwRenderMode == NONE:
        SetLight(TRUE)
        render()
    elif g_dwRenderMode == NOLIGHT:
        SetLight(FALSE)
        render()
    elif g_dwRenderMode == VOLUME:
        SetLight(TRUE)
        render()
        # The volumes, blended over the scene in their material's emissive colour.
        rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)
        rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_SRCALPHA)
        rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_INVSRCALPHA)
        rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE)
        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_NONE)
        dev.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlVolume)
        dev.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, g_pvVolumes, g_dwVolumeVertices,
                          D3DDP_WAIT)
        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)
        rs(D3DRENDERSTATE_ZWRITEENABLE, TRUE)
        rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE)
    elif g_dwRenderMode == SHADOW:
        # Render the scene into the depth buffer only: no colour, ZERO * src + ONE * dest.
        rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)
        rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_ZERO)
        rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_ONE)
        SetLight(FALSE)
        render()

        # Count the volume faces in front of the scene: no depth writes, the stencil
        # incremented by front faces and decremented by back faces that pass the depth test.
        rs(D3DRENDERSTATE_ZWRITEENABLE, FALSE)
        rs(D3DRENDERSTATE_STENCILENABLE, TRUE)
        rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
        rs(D3DRENDERSTATE_STENCILREF, 0)
        rs(D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF)
        rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)
        rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
        rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)

        rs(D3DRENDERSTATE_STENCILPASS, g_dwIncrOp if g_bCounting else D3DSTENCILOP_INVERT)
        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)      # the front faces of the volumes
        drawShadowVolumes()

        rs(D3DRENDERSTATE_STENCILPASS, g_dwDecrOp if g_bCounting else D3DSTENCILOP_INVERT)
        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CW)       # their back faces
        drawShadowVolumes()

        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)
        rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE)
        rs(D3DRENDERSTATE_ZFUNC, D3DCMP_LESSEQUAL)
        rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP)

        # Draw the shadowed part: without the light where the stencil is not 0.
        rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_NOTEQUAL)   # passes where 0 != stencil
        SetLight(FALSE)
        render()

        # Draw the lit part: with the light where it is 0.
        rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_EQUAL)
        SetLight(TRUE)
        render()

        rs(D3DRENDERSTATE_ZWRITEENABLE, TRUE)
        rs(D3DRENDERSTATE_STENCILENABLE, FALSE)

    return dev.EndScene()


def ShowFrame():
    """Windowed: Blt the rendered picture into the window's part of the primary surface."""
    return g_pddsPrimary.Blt(g_rcScreenRect, g_pddsBackBuffer, None, DDBLT_WAIT, None)


def Cleanup():
    global g_pLight, g_pmtrlFloor, g_pmtrlBox, g_pmtrlOccluder, g_pmtrlVolume, g_pvViewport
    global g_pd3dDevice, g_pD3D, g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4
    for obj in (g_pLight, g_pmtrlFloor, g_pmtrlBox, g_pmtrlOccluder, g_pmtrlVolume, g_pvViewport,
                g_pd3dDevice, g_pD3D, g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4):
        if obj is not None:
            obj.Release()
    g_pLight = g_pmtrlFloor = g_pmtrlBox = g_pmtrlOccluder = g_pmtrlVolume = g_pvViewport = None
    g_pd3dDevice = g_pD3D = g_pddsZBuffer = g_pddsBackBuffer = g_pddsPrimary = g_pDD4 = None


def ParseCommandLine(argv):
    global g_dwWidth, g_dwHeight, g_rcScreenRect, g_dwRenderMode, g_bCounting
    args = list(argv[1:])
    while args:
        arg = args.pop(0)
        if arg == "-geometry" and args:
            w, _, h = args.pop(0).partition("x")
            g_dwWidth, g_dwHeight = int(w), int(h)
        elif arg == "-noshadows":
            g_dwRenderMode = NONE
        elif arg == "-nolight":
            g_dwRenderMode = NOLIGHT
        elif arg == "-showvolume":
            g_dwRenderMode = VOLUME
        elif arg == "-parity":
            g_bCounting = FALSE
    g_rcScreenRect = RECT(0, 0, g_dwWidth, g_dwHeight)


def main(argv):
    """WinMain: initialise, run the message loop until the wanted frames were presented
    (d3demu's stand-in for WM_QUIT), clean up."""
    return D3DFrame_WinMain("d3d_shadowvol", argv, ParseCommandLine, (InitDirectDraw, InitDirect3D, InitDeviceObjects),
                            Render, ShowFrame, Cleanup)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
