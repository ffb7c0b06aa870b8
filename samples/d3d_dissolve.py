"""d3d_dissolve.py: a digital dissolve between two scenes through a stencil pattern, in
DirectX 6 (DirectDraw 4 + Direct3D 3), written as a 1998 DX6 SDK sample would have been.

Technique: the seed's "Other Stencil Uses: Digital dissolve effects" and "Digital Dissolve:
stencil buffer holds dissolve pattern; stencil test two scenes against the pattern"
(../shared/seed/000_584cd9486b79ae53.txt, Mark Kilgard, "Creating Reflections and Shadows
Using Stencil Buffers"), with its DX6 pages: "SetRenderState controls update", "Be sure to
query capability bits!" and "creating and attaching a depth/stencil surface".
GL twin: Mesa demos' src/demos/dissolve.c (Brian Paul, "Dissolve between two images using
randomized/patterned stencil buffer and varying stencil ref"), whose fill functions and
Draw() this program follows: the pattern, one byte per pixel, goes into the stencil
buffer once; every frame draws the first scene with STENCILFUNC LESS (where the reference
is below the pattern) and the second with GREATEREQUAL, the reference rising frame by
frame. (samples/dissolve.py, GLUT's advanced/dissolve.c, dissolves through a stencil
pattern too, one painted by an eraser.)

DX6 for dissolve.c's GL:
  - glDrawPixels(GL_STENCIL_INDEX): DX6 has no way to draw stencil values; the program
    Locks the Z/stencil surface and writes the pattern into the stencil bits of each packed
    word, as the pixel format's dwStencilBitMask places them, keeping the depth bits
    (InitStencilBuffer). The pattern's rows run bottom-up as glDrawPixels reads them; the
    surface's rows run top-down, so pattern row iy is surface row height - 1 - iy.
  - glClear(GL_COLOR_BUFFER_BIT) each frame: Clear2 of the target and the Z buffer only,
    never D3DCLEAR_STENCIL, which would wipe the pattern.
  - the two images (bw.rgb and arch.rgb, drawn with glDrawPixels): two scenes drawn with
    Direct3D, a black and white checkerboard of D3DTLVERTEX tiles, and a lit cube (D3DVERTEX
    with a D3DLIGHT2 and a D3DMATERIAL) before a D3DTLVERTEX gradient. A scene's
    background is a full-screen quad, not a Clear2: clearing ignores the stencil test.
  - rand(): the Microsoft C run-time's, seeded with 1 as a program that never calls srand
    is, so the random patterns are what a 1998 Windows build drew.

Windowed: rendered into an offscreen 3D surface and Blt to the primary surface, which
presents it (d3demu writes out/d3d_dissolve.png: the reference starts at 128, halfway
through the random dissolve; GLEMU_FRAMES=n gives n frames, the reference rising by 16).

Run: python samples/d3d_dissolve.py [-geometry WxH] [-mode N] [-ref R] [-nostenciltest]
-mode picks the pattern (dissolve.c's 'm' key): 0 random pixels, 1 random rectangles,
2 wipe, 3 moire, 4 waves; -ref sets the first frame's reference (its '+' and '-' keys);
-nostenciltest draws both scenes without the stencil test (the bad variant: the second
covers the first everywhere).
"""
import math
import sys

import numpy as np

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
g_pmtrlCube = None
g_hmtrlCube = 0

WinWidth, WinHeight = 400, 400
g_rcScreenRect = RECT(0, 0, 400, 400)
g_ddpfZBuffer = DDPIXELFORMAT()
g_guidDevice = None
g_bHardware = FALSE

StencilRef = 128            # a GLubyte in dissolve.c: it wraps
STENCIL_STEP = 16           # per frame
Mode = 0
g_bStencilTest = TRUE       # FALSE: the bad variant
g_fCubeAngle = 0.5

STENCIL_BITS_NEEDED = 8     # the pattern is a byte per pixel
STENCIL_CAPS_NEEDED = D3DSTENCILCAPS_KEEP
CMP_CAPS_NEEDED = D3DPCMPCAPS_LESS | D3DPCMPCAPS_GREATEREQUAL

g_pvChecker = None          # scene 0: D3DTLVERTEX triangle list
g_dwCheckerVertices = 0
g_pvGradient = None         # scene 1's background: a D3DTLVERTEX fan
g_pvCube = None             # scene 1's cube: D3DVERTEX triangle list
g_dwCubeVertices = 0
CHECKS = 8


# -------------------------------------------------------------------------------------
# rand() of the Microsoft C run-time
# -------------------------------------------------------------------------------------
_holdrand = 1


def srand(seed):
    global _holdrand
    _holdrand = seed & 0xFFFFFFFF


def rand():
    global _holdrand
    _holdrand = (_holdrand * 214013 + 2531011) & 0xFFFFFFFF
    return (_holdrand >> 16) & 0x7FFF


# -------------------------------------------------------------------------------------
# The patterns: dissolve.c's fill functions, WinWidth * WinHeight bytes, rows bottom-up
# -------------------------------------------------------------------------------------
def FillRandomPixels(b):
    for i in range(WinWidth * WinHeight):
        b[i] = rand() & 0xff


def FillRandomRects(b):
    b[:] = bytes(len(b))
    for i in range(256):
        x = rand() % WinWidth
        y = rand() % WinHeight
        w = rand() % 60
        h = rand() % 60

        if x + w > WinWidth:
            w = WinWidth - x
        if y + h > WinHeight:
            h = WinHeight - y

        for iy in range(h):
            p = (y + iy) * WinWidth + x
            b[p:p + w] = bytes([i]) * w


def FillWipe(b):
    for iy in range(WinHeight):
        for ix in range(WinWidth):
            p = iy * WinWidth + ix
            b[p] = (2 * ix + iy // 2) & 0xff


def FillMoire(b):
    for iy in range(WinHeight):
        for ix in range(WinWidth):
            p = iy * WinWidth + ix
            b[p] = ((ix // 2) * (ix // 2) - (iy // 2) * (iy // 2)) & 0xff


def FillWaves(b):
    for iy in range(WinHeight):
        for ix in range(WinWidth):
            p = iy * WinWidth + ix
            x = 8.0 * 3.1415 * ix / float(WinWidth)
            b[p] = (int(25.0 * math.sin(x)) - iy * 2) & 0xff


Funcs = [FillRandomPixels, FillRandomRects, FillWipe, FillMoire, FillWaves]
NUM_MODES = len(Funcs)


def InitStencilBuffer():
    """Make the pattern and write it into the stencil bits of the Z/stencil surface,
    through Lock: the DX6 way of glDrawPixels(GL_STENCIL_INDEX)."""
    b = bytearray(WinWidth * WinHeight)
    Funcs[Mode](b)

    ddsd = DDSURFACEDESC2()
    ZeroMemory(ddsd, sizeof(ddsd))
    ddsd.dwSize = sizeof(ddsd)
    hr = g_pddsZBuffer.Lock(None, ddsd, DDLOCK_WAIT, None)
    if FAILED(hr):
        return hr

    # Where the stencil bits are in each word, and how wide a word is.
    dwMask = ddsd.ddpfPixelFormat.dwStencilBitMask
    dwShift = (dwMask & -dwMask).bit_length() - 1
    wordtype = np.uint32 if ddsd.ddpfPixelFormat.dwZBufferBitDepth == 32 else np.uint16
    dwBytesPerPixel = ddsd.ddpfPixelFormat.dwZBufferBitDepth // 8
    pattern = np.frombuffer(bytes(b), np.uint8).astype(wordtype)
    keep = wordtype(~dwMask & ((1 << 8 * dwBytesPerPixel) - 1))
    for y in range(ddsd.dwHeight):
        # DWORD* pRow = (DWORD*)((BYTE*)ddsd.lpSurface + y * ddsd.lPitch);
        pRow = ddsd.lpSurface[y * ddsd.lPitch:
                              y * ddsd.lPitch + ddsd.dwWidth * dwBytesPerPixel].view(wordtype)
        iy = ddsd.dwHeight - 1 - y                      # glDrawPixels' rows run bottom-up
        src = pattern[iy * WinWidth: iy * WinWidth + ddsd.dwWidth]
        pRow[:] = (pRow & keep) | ((src << wordtype(dwShift)) & wordtype(dwMask))

    return g_pddsZBuffer.Unlock(None)


# -------------------------------------------------------------------------------------
# The two scenes
# -------------------------------------------------------------------------------------
def TLVertex(x, y, color):
    return D3DTLVERTEX(x, y, 0.0, 1.0, color, 0, 0.0, 0.0)


def makeScenes():
    global g_pvChecker, g_dwCheckerVertices, g_pvGradient, g_pvCube, g_dwCubeVertices
    # Scene 0: black and white checks over the window (dissolve.c's bw.rgb).
    g_pvChecker = (D3DTLVERTEX * (CHECKS * CHECKS * 6))()
    n = 0
    w, h = WinWidth / CHECKS, WinHeight / CHECKS
    for i in range(CHECKS):
        for j in range(CHECKS):
            color = 0xFFFFFFFF if (i + j) % 2 else 0xFF000000
            x0, y0, x1, y1 = i * w, j * h, (i + 1) * w, (j + 1) * h
            for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)):
                g_pvChecker[n] = TLVertex(x, y, color)
                n += 1
    g_dwCheckerVertices = n

    # Scene 1: a gradient from sky blue to sand, and a lit cube before it (arch.rgb).
    top, bottom = D3DRGB(0.35, 0.55, 0.9), D3DRGB(0.85, 0.7, 0.45)
    g_pvGradient = (D3DTLVERTEX * 4)()
    for k, (x, y, c) in enumerate(((0.0, 0.0, top), (float(WinWidth), 0.0, top),
                                   (float(WinWidth), float(WinHeight), bottom),
                                   (0.0, float(WinHeight), bottom))):
        g_pvGradient[k] = TLVertex(x, y, c)

    g_pvCube = (D3DVERTEX * 36)()
    faces = ((((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)), (0, 0, -1)),
             (((1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1)), (0, 0, 1)),
             (((-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1)), (-1, 0, 0)),
             (((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)), (1, 0, 0)),
             (((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)), (0, 1, 0)),
             (((-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1)), (0, -1, 0)))
    n = 0
    for quad, nrm in faces:
        for k in (0, 1, 2, 0, 2, 3):
            p = quad[k]
            g_pvCube[n] = D3DVERTEX(p[0], p[1], p[2], nrm[0], nrm[1], nrm[2], 0.0, 0.0)
            n += 1
    g_dwCubeVertices = n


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
    """A device with stencil caps and the LESS and GREATEREQUAL comparisons; hardware ends
    the search."""
    bIsHardware = pHALDesc.dwFlags != 0
    pDesc = pHALDesc if bIsHardware else pHELDesc

    # The seed: "Be sure to query capability bits!" (the stencil test compares with the
    # depth test's functions: dwZCmpCaps lists them).
    if (pDesc.dwStencilCaps & STENCIL_CAPS_NEEDED) != STENCIL_CAPS_NEEDED:
        return D3DENUMRET_OK
    if (pDesc.dpcTriCaps.dwZCmpCaps & CMP_CAPS_NEEDED) != CMP_CAPS_NEEDED:
        return D3DENUMRET_OK
    if not pDesc.dwDeviceZBufferBitDepth:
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
        g_pDD4, g_pD3D, g_guidDevice, g_bHardware, WinWidth, WinHeight, STENCIL_BITS_NEEDED, g_ddpfZBuffer)
    return hr


def InitDeviceObjects():
    global g_pmtrlCube, g_hmtrlCube, g_pLight

    mtrl = D3DMATERIAL()
    D3DUtil_InitMaterial(mtrl, 0.9, 0.3, 0.1, 1.0)
    hr, g_pmtrlCube = g_pD3D.CreateMaterial(None)
    if FAILED(hr):
        return hr
    g_pmtrlCube.SetMaterial(mtrl)
    hr, g_hmtrlCube = g_pmtrlCube.GetHandle(g_pd3dDevice)
    if FAILED(hr):
        return hr

    hr, g_pLight = g_pD3D.CreateLight(None)
    if FAILED(hr):
        return hr
    light = D3DLIGHT2()
    D3DUtil_InitLight(light, D3DLIGHT_DIRECTIONAL, -3.0, 4.0, -5.0)
    g_pLight.SetLight(light)
    hr = g_pvViewport.AddLight(g_pLight)
    if FAILED(hr):
        return hr

    makeScenes()

    # dissolve.c's Reshape: glFrustum(-1, 1, -1, 1, 5, 25) and the scene 15 units away.
    matView, matProj = D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetViewMatrix(matView, D3DVECTOR(0.0, 0.0, -15.0), D3DVECTOR(0.0, 0.0, 0.0),
                          D3DVECTOR(0.0, 1.0, 0.0))
    D3DUtil_SetProjectionMatrix(matProj, 2.0 * math.atan(1.0 / 5.0), WinHeight / WinWidth, 5.0, 25.0)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_VIEW, matView)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_PROJECTION, matProj)
    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_AMBIENT, 0x00303030)

    # dissolve.c's Init: the stencil test on, nothing ever written by drawing.
    rs = g_pd3dDevice.SetRenderState
    rs(D3DRENDERSTATE_STENCILFAIL, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILZFAIL, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILPASS, D3DSTENCILOP_KEEP)
    rs(D3DRENDERSTATE_STENCILMASK, 0xFFFFFFFF)
    rs(D3DRENDERSTATE_STENCILWRITEMASK, 0xFFFFFFFF)

    return InitStencilBuffer()


# -------------------------------------------------------------------------------------
# Drawing
# -------------------------------------------------------------------------------------
def drawScene0():
    rs = g_pd3dDevice.SetRenderState
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_FALSE)
    return g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_TLVERTEX, g_pvChecker,
                                      g_dwCheckerVertices, D3DDP_WAIT)


def drawScene1():
    rs = g_pd3dDevice.SetRenderState
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_FALSE)
    hr = g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLEFAN, D3DFVF_TLVERTEX, g_pvGradient, 4, D3DDP_WAIT)
    if FAILED(hr):
        return hr
    rs(D3DRENDERSTATE_ZENABLE, D3DZB_TRUE)
    matRotY, matRotX, matWorld = D3DMATRIX(), D3DMATRIX(), D3DMATRIX()
    D3DUtil_SetRotateYMatrix(matRotY, g_fCubeAngle)
    D3DUtil_SetRotateXMatrix(matRotX, 0.6)
    D3DMath_MatrixMultiply(matWorld, matRotY, matRotX)
    g_pd3dDevice.SetTransform(D3DTRANSFORMSTATE_WORLD, matWorld)
    g_pd3dDevice.SetLightState(D3DLIGHTSTATE_MATERIAL, g_hmtrlCube)
    return g_pd3dDevice.DrawPrimitive(D3DPT_TRIANGLELIST, D3DFVF_VERTEX, g_pvCube, g_dwCubeVertices,
                                      D3DDP_WAIT)


def Render():
    dev = g_pd3dDevice
    rs = dev.SetRenderState

    # The colour and depth, never the stencil: it holds the pattern.
    rect = D3DRECT(0, 0, WinWidth, WinHeight)
    hr = g_pvViewport.Clear2(1, rect, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0x00000000, 1.0, 0)
    if FAILED(hr):
        return hr
    hr = dev.BeginScene()
    if FAILED(hr):
        return hr

    rs(D3DRENDERSTATE_STENCILENABLE, TRUE if g_bStencilTest else FALSE)
    rs(D3DRENDERSTATE_STENCILREF, StencilRef)

    rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_LESS)           # where StencilRef < pattern
    hr = drawScene0()

    if SUCCEEDED(hr):
        rs(D3DRENDERSTATE_STENCILFUNC, D3DCMP_GREATEREQUAL)   # where StencilRef >= pattern
        hr = drawScene1()

    rs(D3DRENDERSTATE_STENCILENABLE, FALSE)
    hr2 = dev.EndScene()
    return hr if FAILED(hr) else hr2


def ShowFrame():
    """Windowed: Blt the rendered picture into the window's part of the primary surface."""
    return g_pddsPrimary.Blt(g_rcScreenRect, g_pddsBackBuffer, None, DDBLT_WAIT, None)


def FrameMove():
    """dissolve.c's Idle: the reference rises (a GLubyte: it wraps), and the cube turns."""
    global StencilRef, g_fCubeAngle
    StencilRef = (StencilRef + STENCIL_STEP) & 0xff
    g_fCubeAngle += 0.05


def Cleanup():
    global g_pLight, g_pmtrlCube, g_pvViewport, g_pd3dDevice, g_pD3D
    global g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4
    for obj in (g_pLight, g_pmtrlCube, g_pvViewport, g_pd3dDevice, g_pD3D,
                g_pddsZBuffer, g_pddsBackBuffer, g_pddsPrimary, g_pDD4):
        if obj is not None:
            obj.Release()
    g_pLight = g_pmtrlCube = g_pvViewport = g_pd3dDevice = g_pD3D = None
    g_pddsZBuffer = g_pddsBackBuffer = g_pddsPrimary = g_pDD4 = None


def ParseCommandLine(argv):
    global WinWidth, WinHeight, g_rcScreenRect, Mode, StencilRef, g_bStencilTest
    args = list(argv[1:])
    while args:
        arg = args.pop(0)
        if arg == "-geometry" and args:
            w, _, h = args.pop(0).partition("x")
            WinWidth, WinHeight = int(w), int(h)
        elif arg == "-mode" and args:
            Mode = int(args.pop(0)) % NUM_MODES
        elif arg == "-ref" and args:
            StencilRef = int(args.pop(0)) & 0xff
        elif arg == "-nostenciltest":
            g_bStencilTest = FALSE
    g_rcScreenRect = RECT(0, 0, WinWidth, WinHeight)


def main(argv):
    """WinMain: initialise, run the message loop until the wanted frames were presented
    (d3demu's stand-in for WM_QUIT), clean up."""
    return D3DFrame_WinMain("d3d_dissolve", argv, ParseCommandLine, (InitDirectDraw, InitDirect3D, InitDeviceObjects),
                            Render, ShowFrame, Cleanup, FrameMove)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
