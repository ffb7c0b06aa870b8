"""d3d_complexity.py: depth complexity counted in the stencil buffer and shown in colour, in
DirectX 6 (DirectDraw 4 + Direct3D 3), written as a 1998 DX6 SDK sample would have been.

Technique: the seed's "Other Stencil Uses: Measuring depth complexity" and "Visualizing
Depth Complexity: use stencil to count pixel updates, then color code results"
(../shared/seed/000_584cd9486b79ae53.txt, Mark Kilgard, "Creating Reflections and Shadows
Using Stencil Buffers"), with its DX6 pages: "SetRenderState controls update", "Be sure to
query capability bits!" and "creating and attaching a depth/stencil surface".
GL twin: samples/complexity.py (GLUT 3.7.6 progs/advanced97/complexity.c): the same scene
(a tetrahedron, four spheres and four cubes), every fragment counted with STENCILFUNC
ALWAYS and an increment; complexity.c then reads the stencil back and draws it through
pixel maps, which DX6 does not have: here each level n is shown by a full-screen
D3DTLVERTEX quad in the colour map's n-th colour drawn with STENCILFUNC EQUAL n (and the
last colour for every count from 15 on, LESSEQUAL 15).

Counting: D3DSTENCILOP_INCRSAT, the DX6 op that does what GL_INCR does (it clamps at the
top instead of wrapping back to 0, so the top level means "that many or more"). What is
counted (g_dwCountMode, complexity.c's "Toggle Depth Test"): every fragment (STENCILZFAIL
and STENCILPASS both INCRSAT, the default: the number of surfaces over each pixel), the
ones that pass the depth test (complexity.c's default: the pixel writes) or the ones that
fail it. Culling is off, so back faces count as complexity.c counts them.

Vertices: untransformed D3DVERTEX (position, normal) lit by a point D3DLIGHT2 (complexity.c's
lightpos) through one D3DMATERIAL, as complexity.c's GL_LIGHT0 lights GL's default
material; the colour quads are pre-transformed D3DTLVERTEX.

Windowed: rendered into an offscreen 3D surface and Blt to the primary surface, which
presents it (d3demu writes out/d3d_complexity.png).

Run: python samples/d3d_complexity.py [-geometry WxH] [-scene] [-passed | -failed]
     [-rotate LR UD] [-nostenciltest]
-scene shows the lit scene instead of the counts (complexity.c's "Draw Scene"); -passed and
-failed count only the fragments that pass or fail the depth test; -rotate turns the scene
as complexity.c's mouse does (degrees); -nostenciltest draws the colour quads without the
stencil test (the bad variant: the last level covers everything).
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
g_pmtrlScene = None
g_hmtrlScene = 0

# complexity.c's window is 512x512; the desktop here (d3demu's primary) is 640x480.
g_dwWidth, g_dwHeight = 480, 480
g_rcScreenRect = RECT(0, 0, 480, 480)
g_ddpfZBuffer = DDPIXELFORMAT()
g_guidDevice = None
g_bHardware = FALSE

COUNT_ALL, COUNT_PASSED, COUNT_FAILED = range(3)
g_dwCountMode = COUNT_ALL
g_bShowComplexity = TRUE    # FALSE: complexity.c's "Draw Scene"
g_bStencilTest = TRUE       # FALSE: the bad variant, colour quads without the stencil test
g_fLRAngle = 40.0           # degrees, complexity.c's lrangle and udangle (set by its mouse)
g_fUDAngle = 30.0

STENCIL_BITS_NEEDED = 4     # counts up to 15 and "more"
STENCIL_CAPS_NEEDED = D3DSTENCILCAPS_KEEP | D3DSTENCILCAPS_INCRSAT

# color map to indicate different depth complexities
# black shading to green to yellow to red
colormap = [
    (0., 0., 0.), (0., .25, 0.), (0., .5, 0.), (0., .75, 0.),
    (0., 1., 0.), (.25, 1., 0.), (.5, 1., 0.), (.75, 1., 0.),
    (1., 1., 0.), (1., .75, 0.), (1., .5, 0.), (1., .25, 0.),
    (1., .0, 0.), (1., .0, 0.), (1., .0, 0.), (1., .0, 0.),
]
# mapsize should be a power of two
mapsize = 16
lightpos = [.5, .5, -1.]    # complexity.c's, with z turned for left-handed coordinates

g_Objects = []              # [vertices, count, placement matrix, world matrix of the frame]
g_pvLevelQuad = None        # a full-screen D3DTLVERTEX fan


# -------------------------------------------------------------------------------------
# Geometry (GLUT's solids, built here: sphere, cube, tetrahedron)
# -------------------------------------------------------------------------------------
def Vertex(p, n):
    return D3DVERTEX(p[0], p[1], p[2], n[0], n[1], n[2], 0.0, 0.0)


def makeSphere(radius, slices, stacks):
    """A latitude-longitude sphere as a triangle list, normals outward."""
    def point(i, j):
        theta = math.pi * i / stacks            # from the +y pole down
        phi = 2 * math.pi * j / slices
        n = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
        return (radius * n[0], radius * n[1], radius * n[2]), n

    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b, c, d = point(i, j), point(i, j + 1), point(i + 1, j + 1), point(i + 1, j)
            if i > 0:
                tris.append((a, b, c))
            if i < stacks - 1:
                tris.append((a, c, d))
    pVertices = (D3DVERTEX * (3 * len(tris)))()
    for k, tri in enumerate(tris):
        for m, (p, n) in enumerate(tri):
            pVertices[3 * k + m] = Vertex(p, n)
    return pVertices, 3 * len(tris)


def makeCube(size):
    h = size / 2
    faces = ((((-h, -h, -h), (-h, h, -h), (h, h, -h), (h, -h, -h)), (0, 0, -1)),
             (((h, -h, h), (h, h, h), (-h, h, h), (-h, -h, h)), (0, 0, 1)),
             (((-h, -h, h), (-h, h, h), (-h, h, -h), (-h, -h, -h)), (-1, 0, 0)),
             (((h, -h, -h), (h, h, -h), (h, h, h), (h, -h, h)), (1, 0, 0)),
             (((-h, h, -h), (-h, h, h), (h, h, h), (h, h, -h)), (0, 1, 0)),
             (((-h, -h, h), (-h, -h, -h), (h, -h, -h), (h, -h, h)), (0, -1, 0)))
    pVertices = (D3DVERTEX * 36)()
    n = 0
    for quad, nrm in faces:
        for k in (0, 1, 2, 0, 2, 3):
            pVertices[n] = Vertex(quad[k], nrm)
            n += 1
    return pVertices, n


def makeTetrahedron(scale):
    """GLUT's tetrahedron (corners at +-sqrt(3) on every axis), scaled."""
    t = 1.73205080756887729 * scale
    corners = ((t, t, t), (t, -t, -t), (-t, t, -t), (-t, -t, t))
    pVertices = (D3DVERTEX * 12)()
    n = 0
    for skip in range(4):
        a, b, c = (corners[k] for k in range(4) if k != skip)
        e1 = [b[i] - a[i] for i in range(3)]
        e2 = [c[i] - a[i] for i in range(3)]
        nrm = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        length = math.sqrt(sum(v * v for v in nrm))
        nrm = [v / length for v in nrm]
        if sum(nrm[i] * (a[i] - corners[skip][i]) for i in range(3)) < 0:
            nrm = [-v for v in nrm]
        for p in (a, b, c):
            pVertices[n] = Vertex(p, nrm)
            n += 1
    return pVertices, n


def makeScene():
    """complexity.c's display list: its glTranslatef steps accumulate, so each object's
    place is the running sum."""
    del g_Objects[:]
    sphere = makeSphere(.25, 8, 8)
    cube = makeCube(.3)
    placements = [(makeTetrahedron(.2), (0., 0., 0.)),      # center
                  (sphere, (.4, 0., 0.)),                    # right
                  (sphere, (-.4, 0., 0.)),                   # left
                  (sphere, (0., -.4, 0.)),                   # bottom
                  (sphere, (0., .4, 0.)),                    # top
                  (cube, (-.5, .5, 0.)),                     # lefttop
                  (cube, (.5, .5, 0.)),                      # righttop
                  (cube, (.5, -.5, 0.)),                     # rightbot
                  (cube, (-.5, -.5, 0.))]                    # leftbot
    for (pVertices, dwCount), (x, y, z) in placements:
        mat = D3DMATRIX()
        D3DUtil_SetTranslateMatrix(mat, x, y, z)
        g_Objects.append([pVertices, dwCount, mat, D3DMATRIX()])


def makeLevelQuad():
    global g_pvLevelQuad
    w, h = float(g_dwWidth), float(g_dwHeight)
    g_pvLevelQuad = (D3DTLVERTEX * 4)()
    for k, (x, y) in enumerate(((0.0, 0.0), (w, 0.0), (w, h), (0.0, h))):
        g_pvLevelQuad[k] = D3DTLVERTEX(x, y, 0.0, 1.0, 0, 0, 0.0, 0.0)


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


def EnumDeviceCallback(pGUID, strDesc, strName, pHALDesc, pHELDesc, pContext):
    """A device whose caps have the saturating increment; hardware ends the search."""
    bIsHardware = pHALDesc.dwFlags != 0
    pDesc = pHALDesc if bIsHardware else pHELDesc

    # The seed: "Be sure to query capability bits!"
    if (pDesc.dwStencilCaps & STENCIL_CAPS_NEEDED) != STENCIL_CAPS_NEEDED:
        return D3DENUMRET_OK
    if not pDesc.dwDeviceZBufferBitDepth:
        return D3DENUMRET_OK
    if not pDesc.dpcTriCaps.dwMiscCaps & D3DPMISCCAPS_CULLNONE:
        return D3DENUMRET_OK
    pContext.pGUID = pGUID
    pContext.bIsHardware = bIsHardware
    return D3DENUMRET_CANCEL if bIsHardware else D3DENUMRET_OK


def InitDirect3D():
    """Direct3D 3: pick a device, create the render target and its Z/stencil surface,
    attach them, create the device and a viewport."""
    global g_pD3D, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport
    global g_guidDevice, g_bHardware

    device = DEVICEINFO()
    hr, g_pD3D = D3DFrame_CreateDirect3D(g_pDD4, EnumDeviceCallback, device)
    if FAILED(hr):
        return hr                       # DDERR_UNSUPPORTED: no device has the stencil caps needed
    g_guidDevice, g_bHardware = device.pGUID, device.bIsHardware
    hr, g_pddsBackBuffer, g_pddsZBuffer, g_pd3dDevice, g_pvViewport = D3DFrame_CreateStencilDevice(
        g_pDD4, g_pD3D, g_guidDevice, g_bHardware, g_dwWidth, g_dwHeight, STENCIL_BITS_NEEDED, g_ddpfZBuffer)
    return hr


def InitDeviceObjects():
    global g_pmtrlScene, g_hmtrlScene, g_pLight

    mtrl = D3DMATERIAL()
    D3DUtil_InitMaterial(mtrl, 0.8, 0.8, 0.8, 1.0)       # GL's default diffuse
    mtrl.dcvAmbient.r = mtrl.dcvAmbient.g = mtrl.dcvAmbient.b = 0.2
    hr, g_pmtrlScene = g_pD3D.CreateMaterial(None)
    if FAILED(hr):
        return hr
    g_pmtrlScene.SetMaterial(mtrl)
    hr, g_hmtrlScene = g_pmtrlScene.GetHandle(g_pd3dDevice)
    if FAILED(hr):
        return hr
    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlScene)

    hr, g_pLight = g_pD3D.CreateLight(None)
    if FAILED(hr):
        return hr
    light = D3DLIGHT2()
    D3DUtil_InitLight(light, D3DLIGHT_POINT, lightpos[0], lightpos[1], lightpos[2])
    g_pLight.SetLight(light)
    hr = g_pvViewport.AddLight(g_pLight)
    if FAILED(hr):
        return hr

    makeScene()
    makeLevelQuad()

    # complexity.c draws with GL's identity projection: the cube -1..1 on every axis,
    # looking down -z. Here the same box seen down +z (left-handed), z from -1..1 to 0..1.
    matView, matProj = D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetIdentityMatrix(matView)
    D3DUtil_SetIdentityMatrix(matProj)
    matProj._33 = 0.5
    matProj._43 = 0.5
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_VIEW, matView)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_PROJECTION, matProj)

    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00333333)   # GL's 0.2 scene ambient
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_CULLMODE, D3DCULL_NONE)
    g_pd3dDevice.SetRenderState(D3DRENDERSTATE_SHADEMODE, D3DSHADE_GOURAUD)
    return D3D_OK


# -------------------------------------------------------------------------------------
# Drawing
# -------------------------------------------------------------------------------------
def drawScene():
    """The scene, turned as complexity.c turns it (glRotatef(lrangle, 0, 1, 0) then
    glRotatef(udangle, 1, 0, 0))."""
    matLR, matUD, matRotate = D3DMATRIX(), D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetRotateYMatrix(matLR, math.radians(g_fLRAngle))
    D3DUtil_SetRotateXMatrix(matUD, math.radians(g_fUDAngle))
    D3DMath_MatrixMultiply(matRotate, matUD, matLR)
    for obj in g_Objects:
        pVertices, dwCount, matPlace, matWorld = obj
        D3DMath_MatrixMultiply(matWorld, matPlace, matRotate)
        g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_WORLD, matWorld)
        hr = g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, pVertices, dwCount,
                                        D3DDP_WAIT)
        if FAILED(hr):
            return hr
    return D3D_OK


def showstencil():
    """Colour-code the counts: a full-screen quad per level where the stencil equals it."""
    rs = g_pd3dDevice.SetRenderState
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_FALSE)
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE if g_bStencilTest else FALSE)
    rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP)
    for level in range(mapsize):
        if level < mapsize - 1:
            rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_EQUAL)
        else:
            rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_LESSEQUAL)   # passes where 15 <= stencil
        rs(D3DRENDERSTATE_STENCILREF, level)
        r, g, b = colormap[level]
        color = D3DRGB(r, g, b)
        for v in g_pvLevelQuad:
            v.color = color
        hr = g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLEFAN, D3DFVF_TLVERTEX, g_pvLevelQuad, 4,
                                        D3DDP_WAIT)
        if FAILED(hr):
            return hr
    rs(D3DRENDERSTATE_STENCILENABLE, FALSE)
    return D3D_OK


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

    # Count: every fragment passes the stencil test and increments what it reaches.
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)
    rs(D3DRENDERSTATE_STENCILENABLE, TRUE)
    rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_ALWAYS)
    rs(D3DRENDERSTATE_STENCILREF, 0)
    rs(D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF)
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)
    rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILZFAIL,
       D3DSTENCILOP_KEEP if g_dwCountMode == COUNT_PASSED else D3DSTENCILOP_INCRSAT)
    rs(D3DRENDERSTATE_STENCILPASS,
       D3DSTENCILOP_KEEP if g_dwCountMode == COUNT_FAILED else D3DSTENCILOP_INCRSAT)
    hr = drawScene()
    rs(D3DRENDERSTATE_STENCILENABLE, FALSE)

    if SUCCEEDED(hr) and g_bShowComplexity:
        hr = showstencil()
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)

    hr2 = dev.EndScene()
    return hr if FAILED(hr) else hr2


def ShowFrame():
    """Windowed: Blt the rendered picture into the window's part of the primary surface."""
    return g_pddsPrimary.Blt(g_rcScreenRect, g_pddsBackBuffer, None, DDBLT_WAIT, None)


def Cleanup():
    global g_pLight, g_pmtrlScene, g_pvViewport, g_pd3dDevice, g_pD3D
    global g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4
    for obj in (g_pLight, g_pmtrlScene, g_pvViewport, g_pd3dDevice, g_pD3D,
                g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4):
        if obj is not None:
            obj.Release()
    g_pLight = g_pmtrlScene = g_pvViewport = g_pd3dDevice = g_pD3D = None
    g_pddsZBuffer = g_pddsBackBuffer = g_pddsPrimary = g_pDD4 = None


def ParseCommandLine(argv):
    global g_dwWidth, g_dwHeight, g_rcScreenRect, g_dwCountMode, g_bShowComplexity
    global g_bStencilTest, g_fLRAngle, g_fUDAngle
    args = list(argv[1:])
    while args:
        arg = args.pop(0)
        if arg == "-geometry" and args:
            w, _, h = args.pop(0).partition("x")
            g_dwWidth, g_dwHeight = int(w), int(h)
        elif arg == "-scene":
            g_bShowComplexity = FALSE
        elif arg == "-passed":
            g_dwCountMode = COUNT_PASSED
        elif arg == "-failed":
            g_dwCountMode = COUNT_FAILED
        elif arg == "-rotate" and len(args) >= 2:
            g_fLRAngle, g_fUDAngle = float(args.pop(0)), float(args.pop(0))
        elif arg == "-nostenciltest":
            g_bStencilTest = FALSE
    g_rcScreenRect = RECT(0, 0, g_dwWidth, g_dwHeight)


def main(argv):
    """WinMain: initialise, run the message loop until the wanted frames were presented
    (d3demu's stand-in for WM_QUIT), clean up."""
    return D3DFrame_WinMain("d3d_complexity", argv, ParseCommandLine, (InitDirectDraw, InitDirect3D, InitDeviceObjects),
                            Render, ShowFrame, Cleanup)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
