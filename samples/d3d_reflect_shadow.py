"""d3d_reflect_shadow.py: a planar reflection kept on a stenciled floor and a projected
planar shadow blended once, in DirectX 6 (DirectDraw 4 + Direct3D 3), written as a 1998
DX6 SDK sample would have been.

Technique: the seed's "Planar Reflections", "Stencil Maintains the Floor", "Constructing a
Shadow Matrix", "How to Render the Shadow" and "Note Quite So Easy (1) and (2)" pages
(../shared/seed/000_584cd9486b79ae53.txt, Mark Kilgard, "Creating Reflections and Shadows
Using Stencil Buffers"), with its DX6 pages: "SetRenderState controls update",
"Be sure to query capability bits!" and "creating and attaching a depth/stencil surface".
GL twin: samples/dinoshade.py (GLUT 3.7 progs/examples/dinoshade.c), whose redraw() this
Render() follows step for step; the dinosaur is replaced by a table made of five boxes,
built here, whose legs and top cast overlapping shadows as the dinosaur's parts do.

Vertices: the table is untransformed D3DVERTEX (position, normal) lit by one directional
D3DLIGHT2 with a D3DMATERIAL; the floor is D3DLVERTEX with its own colours (no normal, so
Direct3D does not light it). The shadow is the table again, drawn with a black material of
diffuse alpha 0.5: lit, it comes out exactly (0, 0, 0, 0.5), the DX6 way of dinoshade's
glDisable(GL_LIGHTING) + glColor4f(0, 0, 0, 0.5).

DX6 for dinoshade's GL:
  - glColorMask(GL_FALSE, ...): DX6 has no colour write mask; the floor is drawn into the
    stencil with alpha blending ZERO / ONE, which leaves the colour as it was.
  - glScalef(1, -1, 1) + glCullFace(GL_FRONT): a world matrix scaled by -1 in y, and
    CULLMODE CW instead of the default CCW for the mirrored pass.
  - the light re-issued under the mirrored modelview: Direct3D lights live in world space,
    so the mirrored pass sets the light's direction mirrored (SetLight), then restores it.
  - glPolygonOffset: D3DRENDERSTATE_ZBIAS (when the device's dwRasterCaps has ZBIAS). The
    depth test stays Direct3D's default LESSEQUAL, where dinoshade's GL has LESS: on d3demu
    the shadow's depth equals the floor's exactly, which LESSEQUAL passes even without the
    bias; under LESS, or where a rasterizer rounds the two planes apart, the bias is what
    keeps the shadow from fighting with the floor.
  - glMultMatrixf(floorShadow): the seed's shadowMatrix fills a GLfloat[4][4] whose memory,
    read by Direct3D's row-vector convention, is the same transform: it fills the
    D3DMATRIX member for member (shadowMat[i][j] is _(i+1)(j+1)).

Windowed, as the SDK samples ran by default: the scene is rendered into an offscreen 3D
surface (the "back buffer") and each frame is Blt to the primary surface, which presents
it (d3demu writes out/d3d_reflect_shadow.png; GLEMU_FRAMES=n for n frames, the light
turning as dinoshade's idle() turns it).

Run: python samples/d3d_reflect_shadow.py [-geometry WxH] [-nostencilreflection]
     [-nostencilshadow] [-nooffset] [-noshadow] [-noreflection] [-noobject]
The switches are dinoshade's menu toggles; g_b* below are the same modes for a program
that imports this one.
"""
import math
import sys

from d3demu import *
from d3dutil import *

# -------------------------------------------------------------------------------------
# Globals
# -------------------------------------------------------------------------------------
g_pDD4 = None               # IDirectDraw4
g_pddsPrimary = None        # the primary surface (the screen)
g_pddsBackBuffer = None     # offscreen 3D render target, Blt to the primary
g_pddsZBuffer = None        # the depth/stencil surface attached to it
g_pD3D = None               # IDirect3D3
g_pd3dDevice = None         # IDirect3DDevice3
g_pvViewport = None         # IDirect3DViewport3
g_pLight = None             # IDirect3DLight
g_pmtrlObject = None        # IDirect3DMaterial3 of the table
g_pmtrlShadow = None        # 50% black
g_hmtrlObject = 0
g_hmtrlShadow = 0

g_dwWidth, g_dwHeight = 300, 300
g_rcScreenRect = RECT(0, 0, 300, 300)   # where the window's client area is on the screen
g_ddpfZBuffer = DDPIXELFORMAT()
g_guidDevice = None
g_bHardware = FALSE
g_bCanZBias = FALSE

# Rendering modes (dinoshade's menu).
g_bStencilReflection = TRUE
g_bStencilShadow = TRUE
g_bOffsetShadow = TRUE
g_bRenderShadow = TRUE
g_bRenderReflection = TRUE
g_bRenderObject = TRUE

# The stencil values: 1 where the floor was marked for the reflection, 3 on the floor's
# top, 2 where the shadow has been blended.
STENCIL_BITS_NEEDED = 2
STENCIL_CAPS_NEEDED = D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_REPLACE

# Time varying state.
g_fLightAngle = -2.2        # radians, about the y axis
g_fLightHeight = 30.0
g_fJump = 2.0               # the table floats above the floor, as the dinosaur jumps
g_vLightPosition = [0.0, 0.0, 0.0, 0.0]   # w = 0: a directional light, as dinoshade's default

g_vEyePt = D3DVECTOR(0.0, 22.0, -42.0)
g_vLookatPt = D3DVECTOR(0.0, 2.0, -4.0)
g_vUpVec = D3DVECTOR(0.0, 1.0, 0.0)

# The floor: dinoshade's floorVertices, in y = 0. Seen from above they run clockwise on
# the screen, which Direct3D's default CULLMODE (CCW) keeps.
floorVertices = [[-20.0, 0.0, 20.0], [20.0, 0.0, 20.0], [20.0, 0.0, -20.0], [-20.0, 0.0, -20.0]]
FLOOR_TILES = 8
g_pvFloorTop = None         # D3DLVERTEX triangle list, the checkered top
g_pvFloorMark = None        # D3DLVERTEX fan, the whole floor in one colour
g_pvFloorBottom = None      # D3DLVERTEX fan, the other way round
g_dwFloorTopVertices = 0
g_pvTable = None            # D3DVERTEX triangle list
g_dwTableVertices = 0

g_matIdentity = D3DMATRIX()
D3DUtil_SetIdentityMatrix(g_matIdentity)
g_matWorld = D3DMATRIX()    # the table's place
g_matFloorShadow = D3DMATRIX()
g_vFloorPlane = [0.0] * 4

X, Y, Z, W = range(4)
A, B, C, D = range(4)


def shadowMatrix(shadowMat, groundplane, lightpos):
    """The seed's shadow matrix, written into a D3DMATRIX: shadowMat[i][j] of the C code is
    member _(i+1)(j+1) (the same memory, so the same transform)."""
    # Find dot product between light position vector and ground plane normal.
    dot = (groundplane[X] * lightpos[X] + groundplane[Y] * lightpos[Y] +
           groundplane[Z] * lightpos[Z] + groundplane[W] * lightpos[W])

    shadowMat._11 = dot - lightpos[X] * groundplane[X]
    shadowMat._21 = 0.0 - lightpos[X] * groundplane[Y]
    shadowMat._31 = 0.0 - lightpos[X] * groundplane[Z]
    shadowMat._41 = 0.0 - lightpos[X] * groundplane[W]

    shadowMat._12 = 0.0 - lightpos[Y] * groundplane[X]
    shadowMat._22 = dot - lightpos[Y] * groundplane[Y]
    shadowMat._32 = 0.0 - lightpos[Y] * groundplane[Z]
    shadowMat._42 = 0.0 - lightpos[Y] * groundplane[W]

    shadowMat._13 = 0.0 - lightpos[Z] * groundplane[X]
    shadowMat._23 = 0.0 - lightpos[Z] * groundplane[Y]
    shadowMat._33 = dot - lightpos[Z] * groundplane[Z]
    shadowMat._43 = 0.0 - lightpos[Z] * groundplane[W]

    shadowMat._14 = 0.0 - lightpos[W] * groundplane[X]
    shadowMat._24 = 0.0 - lightpos[W] * groundplane[Y]
    shadowMat._34 = 0.0 - lightpos[W] * groundplane[Z]
    shadowMat._44 = dot - lightpos[W] * groundplane[W]


def findPlane(plane, v0, v1, v2):
    """Find the plane equation given 3 points."""
    vec0 = [v1[X] - v0[X], v1[Y] - v0[Y], v1[Z] - v0[Z]]
    vec1 = [v2[X] - v0[X], v2[Y] - v0[Y], v2[Z] - v0[Z]]

    # find cross product to get A, B, and C of plane equation
    plane[A] = vec0[Y] * vec1[Z] - vec0[Z] * vec1[Y]
    plane[B] = -(vec0[X] * vec1[Z] - vec0[Z] * vec1[X])
    plane[C] = vec0[X] * vec1[Y] - vec0[Y] * vec1[X]

    plane[D] = -(plane[A] * v0[X] + plane[B] * v0[Y] + plane[C] * v0[Z])


# -------------------------------------------------------------------------------------
# Geometry
# -------------------------------------------------------------------------------------
def AddBox(pVertices, n, x0, y0, z0, x1, y1, z1):
    """Twelve triangles (36 D3DVERTEX from index n) of the box [x0,x1]x[y0,y1]x[z0,z1], each
    face clockwise seen from outside (Direct3D's front faces), with its outward normal.
    Returns the next free index."""
    faces = (((x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0), (0.0, 0.0, -1.0)),  # front
             ((x1, y0, z1), (x1, y1, z1), (x0, y1, z1), (x0, y0, z1), (0.0, 0.0, 1.0)),   # back
             ((x0, y0, z1), (x0, y1, z1), (x0, y1, z0), (x0, y0, z0), (-1.0, 0.0, 0.0)),  # left
             ((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1), (1.0, 0.0, 0.0)),   # right
             ((x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (0.0, 1.0, 0.0)),   # top
             ((x0, y0, z1), (x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (0.0, -1.0, 0.0)))  # bottom
    for p0, p1, p2, p3, nrm in faces:
        for p in (p0, p1, p2, p0, p2, p3):
            pVertices[n] = D3DVERTEX(p[0], p[1], p[2], nrm[0], nrm[1], nrm[2], 0.0, 0.0)
            n += 1
    return n


def makeTable():
    """A table top and four legs: five boxes, 180 vertices."""
    global g_pvTable, g_dwTableVertices
    g_pvTable = (D3DVERTEX * (5 * 36))()
    n = AddBox(g_pvTable, 0, -6.0, 6.0, -4.0, 6.0, 7.0, 4.0)
    for x in (-6.0, 4.5):
        for z in (-4.0, 2.5):
            n = AddBox(g_pvTable, n, x, 0.0, z, x + 1.5, 6.0, z + 1.5)
    g_dwTableVertices = n


def makeFloor():
    """The top (checkered tiles, alpha 0.6 so the reflection shows through), one fan of the
    whole floor for the stencil, and the blue bottom (the fan the other way round)."""
    global g_pvFloorTop, g_pvFloorMark, g_pvFloorBottom, g_dwFloorTopVertices
    g_pvFloorTop = (D3DLVERTEX * (FLOOR_TILES * FLOOR_TILES * 6))()
    x0, z0 = floorVertices[3][X], floorVertices[3][Z]
    size = (floorVertices[1][X] - floorVertices[3][X]) / FLOOR_TILES
    n = 0
    for i in range(FLOOR_TILES):
        for j in range(FLOOR_TILES):
            # Nice green and light gray, dinoshade's floor texture colours.
            color = D3DRGBA(0x1f / 255.0, 0x8f / 255.0, 0x1f / 255.0, 0.6) if (i + j) % 2 else \
                D3DRGBA(0xaa / 255.0, 0xaa / 255.0, 0xaa / 255.0, 0.6)
            xa, xb = x0 + i * size, x0 + (i + 1) * size
            za, zb = z0 + j * size, z0 + (j + 1) * size
            # far-left, far-right, near-right, near-left: clockwise from above
            quad = ((xa, zb), (xb, zb), (xb, za), (xa, za))
            for k in (0, 1, 2, 0, 2, 3):
                g_pvFloorTop[n] = D3DLVERTEX(quad[k][0], 0.0, quad[k][1], 0, color, 0, 0.0, 0.0)
                n += 1
    g_dwFloorTopVertices = n
    g_pvFloorMark = (D3DLVERTEX * 4)()
    g_pvFloorBottom = (D3DLVERTEX * 4)()
    blue = D3DRGBA(0.1, 0.1, 0.7, 1.0)
    for k in range(4):
        v = floorVertices[k]
        g_pvFloorMark[k] = D3DLVERTEX(v[X], v[Y], v[Z], 0, 0xFFFFFFFF, 0, 0.0, 0.0)
        v = floorVertices[3 - k]
        g_pvFloorBottom[k] = D3DLVERTEX(v[X], v[Y], v[Z], 0, blue, 0, 0.0, 0.0)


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
    bCanZBias = FALSE


def EnumDeviceCallback(pGUID, strDesc, strName, pHALDesc, pHELDesc, pContext):
    """Take a device whose caps say it can do what the program does with the stencil; a
    hardware one ends the search."""
    # A hardware device describes itself in the HAL description, a software one in the HEL's.
    bIsHardware = pHALDesc.dwFlags != 0
    pDesc = pHALDesc if bIsHardware else pHELDesc

    # The seed: "Be sure to query capability bits!"
    if (pDesc.dwStencilCaps & STENCIL_CAPS_NEEDED) != STENCIL_CAPS_NEEDED:
        return D3DENUMRET_OK
    if not pDesc.dwDeviceZBufferBitDepth:
        return D3DENUMRET_OK
    if not pDesc.dpcTriCaps.dwSrcBlendCaps & D3DPBLENDCAPS_SRCALPHA:
        return D3DENUMRET_OK
    pContext.pGUID = pGUID
    pContext.bIsHardware = bIsHardware
    pContext.bCanZBias = bool(pDesc.dpcTriCaps.dwRasterCaps & D3DPRASTERCAPS_ZBIAS)
    return D3DENUMRET_CANCEL if bIsHardware else D3DENUMRET_OK


def InitDirect3D():
    """Direct3D 3: pick a device, create the render target and its Z/stencil surface,
    attach them, create the device and a viewport."""
    global g_pD3D, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport
    global g_guidDevice, g_bHardware, g_bCanZBias

    device = DEVICEINFO()
    hr, g_pD3D = D3DFrame_CreateDirect3D(g_pDD4, EnumDeviceCallback, device)
    if FAILED(hr):
        return hr                       # DDERR_UNSUPPORTED: no device has the stencil caps needed
    g_guidDevice, g_bHardware, g_bCanZBias = device.pGUID, device.bIsHardware, device.bCanZBias
    hr, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport = D3DFrame_CreateStencilDevice(
        g_pDD4, g_pD3D, g_guidDevice, g_bHardware, g_dwWidth, g_dwHeight, STENCIL_BITS_NEEDED, g_ddpfZBuffer)
    return hr


def InitDeviceObjects():
    """Materials, the light, the geometry, the transforms and the render states that stay."""
    global g_pmtrlObject, g_pmtrlShadow, g_hmtrlObject, g_hmtrlShadow, g_pLight

    mtrl = D3DMATERIAL()
    hr, g_pmtrlObject = g_pD3D.CreateMaterial(None)
    if FAILED(hr):
        return hr
    D3DUtil_InitMaterial(mtrl, 0.1, 1.0, 0.1, 1.0)   # dinoshade's skinColor
    g_pmtrlObject.SetMaterial(mtrl)
    hr, g_hmtrlObject = g_pmtrlObject.GetHandle(g_pd3dDevice)
    if FAILED(hr):
        return hr

    # The shadow: black with diffuse alpha 0.5, and no ambient, so lighting gives (0, 0, 0, 0.5).
    hr, g_pmtrlShadow = g_pD3D.CreateMaterial(None)
    if FAILED(hr):
        return hr
    D3DUtil_InitMaterial(mtrl, 0.0, 0.0, 0.0, 0.5)
    mtrl.dcvAmbient.a = 0.0
    g_pmtrlShadow.SetMaterial(mtrl)
    hr, g_hmtrlShadow = g_pmtrlShadow.GetHandle(g_pd3dDevice)
    if FAILED(hr):
        return hr

    hr, g_pLight = g_pD3D.CreateLight(None)
    if FAILED(hr):
        return hr
    hr = g_pvViewport.AddLight(g_pLight)
    if FAILED(hr):
        return hr

    makeTable()
    makeFloor()
    # Setup floor plane for projected shadow calculations.
    findPlane(g_vFloorPlane, floorVertices[1], floorVertices[2], floorVertices[3])

    matView, matProj = D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetViewMatrix(matView, g_vEyePt, g_vLookatPt, g_vUpVec)
    D3DUtil_SetProjectionMatrix(matProj, math.radians(40.0), g_dwHeight / g_dwWidth, 20.0, 100.0)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_VIEW, matView)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_PROJECTION, matProj)

    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00333333)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_SHADEMODE, D3DSHADE_GOURAUD)
    return D3D_OK


def SetLight(fx, fy, fz):
    """The directional light shining from (fx, fy, fz) towards the origin."""
    light = D3DLIGHT2()
    D3DUtil_InitLight(light, D3DLIGHT_DIRECTIONAL, fx, fy, fz)
    light.dcvColor.r, light.dcvColor.g, light.dcvColor.b = 0.8, 1.0, 0.8   # green-tinted
    return g_pLight.SetLight(light)


# -------------------------------------------------------------------------------------
# Drawing
# -------------------------------------------------------------------------------------
def drawFloor(pVertices, dwCount, dwType):
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_WORLD, g_matIdentity)
    return g_pd3dDevice.DrawPrimitive(dwType, D3DFVF_LVERTEX, pVertices, dwCount, D3DDP_WAIT)


def drawTable(matWorld):
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_WORLD, matWorld)
    return g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, g_pvTable,
                                      g_dwTableVertices, D3DDP_WAIT)



def Render():
    dev = g_pd3dDevice
    rs = dev.SetRenderState

    # Clear; the stencil clears to zero.
    rect = D3DRECT(0, 0, g_dwWidth, g_dwHeight)
    hr = g_pvViewport.Clear2(1, rect, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                             0x00000000, 1.0, 0)
    if FAILED(hr):
        return hr

    # Reposition the light source.
    g_vLightPosition[0] = 12 * math.cos(g_fLightAngle)
    g_vLightPosition[1] = g_fLightHeight
    g_vLightPosition[2] = 12 * math.sin(g_fLightAngle)
    g_vLightPosition[3] = 0.0
    shadowMatrix(g_matFloorShadow, g_vFloorPlane, g_vLightPosition)
    SetLight(g_vLightPosition[0], g_vLightPosition[1], g_vLightPosition[2])

    D3DUtil_SetTranslateMatrix(g_matWorld, 0.0, g_fJump, -10.0)

    hr = dev.BeginScene()
    if FAILED(hr):
        return hr

    if g_bRenderReflection:
        if g_bStencilReflection:
            # Draw the floor without colour or depth update, so that the stencil is 1
            # where the floor will be; the reflection is then drawn only there.
            rs(D3DRENDERSTATE_ZENABLE, D3DZB_FALSE)
            rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)       # no colour: ZERO * src + ONE * dest
            rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_ZERO)
            rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_ONE)

            rs(D3DRENDERSTATE_STENCILENABLE, TRUE)
            rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
            rs(D3DRENDERSTATE_STENCILREF, 1)
            rs(D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF)
            rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)
            rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_REPLACE)
            rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_REPLACE)
            rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE)

            # Now render floor; floor pixels just get their stencil set to 1.
            drawFloor(g_pvFloorMark, 4, D3DPT_TRIANGLEFAN)

            # Re-enable update of color and depth.
            rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE)
            rs(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)

            # Now, only render where stencil is set to 1.
            rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_EQUAL)
            rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
            rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
            rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP)

        # The critical reflection step: reflect the table through the floor (the y = 0
        # plane): scale by -1 in y after placing it.
        matMirror, matReflected = D3DMATRIX(), D3DMATRIX()
        D3DUtil_SetScaleMatrix(matMirror, 1.0, -1.0, 1.0)
        D3DMath_MatrixMultiply(matReflected, g_matWorld, matMirror)

        # Reflect the light too; the mirror reverses the winding, so cull the other way.
        SetLight(g_vLightPosition[0], -g_vLightPosition[1], g_vLightPosition[2])
        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CW)
        dev.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlObject)

        # Draw the reflected table.
        drawTable(matReflected)

        rs(D3DRENDERSTATE_CULLMODE, D3DCULL_CCW)
        SetLight(g_vLightPosition[0], g_vLightPosition[1], g_vLightPosition[2])

        if g_bStencilReflection:
            rs(D3DRENDERSTATE_STENCILENABLE, FALSE)

    # Back face culling shows either the top or the bottom of the floor: the top is
    # reflective and checkered, the bottom blue. Draw the bottom.
    drawFloor(g_pvFloorBottom, 4, D3DPT_TRIANGLEFAN)

    if g_bRenderShadow and g_bStencilShadow:
        # Draw the floor with stencil value 3. This helps us only draw the shadow once
        # per floor pixel (and only on the floor pixels).
        rs(D3DRENDERSTATE_STENCILENABLE, TRUE)
        rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
        rs(D3DRENDERSTATE_STENCILREF, 3)
        rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
        rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
        rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE)

    # Draw the top of the floor, blending the reflection in.
    rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)
    rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_SRCALPHA)
    rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_INVSRCALPHA)
    drawFloor(g_pvFloorTop, g_dwFloorTopVertices, D3DPT_TRIANGLELIST)
    rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE)

    if g_bRenderObject:
        # Draw the "actual" table, not its reflection.
        dev.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlObject)
        drawTable(g_matWorld)

    if g_bRenderShadow:
        # Render the projected shadow.
        if g_bStencilShadow:
            # Only render where the stencil is above 2 (3, where the floor's top is), and
            # set it to 2 where the shadow gets drawn, so that no pixel is blended twice.
            rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_LESS)   # passes where 2 < stencil
            rs(D3DRENDERSTATE_STENCILREF, 2)
            rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_REPLACE)
            rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_REPLACE)
            rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_REPLACE)

        # To eliminate depth buffer artifacts, raise the shadow slightly towards the eye
        # so that it does not fight with the floor: ZBIAS, if the device has it.
        if g_bOffsetShadow and g_bCanZBias:
            rs(D3DRENDERSTATE_ZBIAS, 1)

        # Render 50% black shadow color on top of whatever the floor appearance is.
        rs(D3DRENDERSTATE_ALPHABLENDENABLE, TRUE)
        rs(D3DRENDERSTATE_SRCBLEND, D3DBLEND_SRCALPHA)
        rs(D3DRENDERSTATE_DESTBLEND, D3DBLEND_INVSRCALPHA)
        dev.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlShadow)   # force the 50% black

        # Project the shadow.
        matShadow = D3DMATRIX()
        D3DMath_MatrixMultiply(matShadow, g_matWorld, g_matFloorShadow)
        drawTable(matShadow)

        rs(D3DRENDERSTATE_ALPHABLENDENABLE, FALSE)
        dev.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlObject)
        if g_bOffsetShadow and g_bCanZBias:
            rs(D3DRENDERSTATE_ZBIAS, 0)
        if g_bStencilShadow:
            rs(D3DRENDERSTATE_STENCILENABLE, FALSE)

    return dev.EndScene()


def ShowFrame():
    """Windowed: Blt the rendered picture into the window's part of the primary surface."""
    return g_pddsPrimary.Blt(g_rcScreenRect, g_pddsBackBuffer, None, DDBLT_WAIT, None)


def FrameMove():
    """Advance the light as dinoshade's idle() does."""
    global g_fLightAngle
    g_fLightAngle += 0.03


def Cleanup():
    global g_pLight, g_pmtrlObject, g_pmtrlShadow, g_pvViewport, g_pd3dDevice, g_pD3D
    global g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4
    for obj in (g_pLight, g_pmtrlObject, g_pmtrlShadow, g_pvViewport, g_pd3dDevice, g_pD3D,
                g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4):
        if obj is not None:
            obj.Release()
    g_pLight = g_pmtrlObject = g_pmtrlShadow = g_pvViewport = g_pd3dDevice = g_pD3D = None
    g_pddsZBuffer = g_pddsBackBuffer = g_pddsPrimary = g_pDD4 = None


def ParseCommandLine(argv):
    global g_dwWidth, g_dwHeight, g_rcScreenRect
    global g_bStencilReflection, g_bStencilShadow, g_bOffsetShadow
    global g_bRenderShadow, g_bRenderReflection, g_bRenderObject
    args = list(argv[1:])
    while args:
        arg = args.pop(0)
        if arg == "-geometry" and args:
            w, _, h = args.pop(0).partition("x")
            g_dwWidth, g_dwHeight = int(w), int(h)
        elif arg == "-nostencilreflection":
            g_bStencilReflection = FALSE
        elif arg == "-nostencilshadow":
            g_bStencilShadow = FALSE
        elif arg == "-nooffset":
            g_bOffsetShadow = FALSE
        elif arg == "-noshadow":
            g_bRenderShadow = FALSE
        elif arg == "-noreflection":
            g_bRenderReflection = FALSE
        elif arg == "-noobject":
            g_bRenderObject = FALSE
    g_rcScreenRect = RECT(0, 0, g_dwWidth, g_dwHeight)


def main(argv):
    """WinMain: initialise, run the message loop until the wanted frames were presented
    (d3demu's stand-in for WM_QUIT), clean up."""
    return D3DFrame_WinMain("d3d_reflect_shadow", argv, ParseCommandLine, (InitDirectDraw, InitDirect3D, InitDeviceObjects),
                            Render, ShowFrame, Cleanup, FrameMove)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
