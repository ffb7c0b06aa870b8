"""d3dutil.py: the little helpers every DirectX 6 SDK sample pulled in with
`#include "D3DUtil.h"` and `"D3DMath.h"` (the D3DFrame library of the SDK's d3dim
samples), for the DX6 ports in this directory (d3d_*.py).

Written here after the headers' interfaces, not copied: ZeroMemory (windows.h),
CopyMemory, D3DUtil_InitSurfaceDesc / InitViewport / InitMaterial / InitLight, the D3DUtil_Set*Matrix
family and D3DMath_MatrixMultiply, plus the D3D_OVERLOADS vector operators the C++ used
(`vAt - vFrom`, CrossProduct, Normalize) as functions.

Conventions, as Direct3D's: left-handed coordinates, row vectors (v' = v M, translation in
_41.._43). D3DMath_MatrixMultiply(q, a, b) makes q = a * b, the transform that applies a
first and then b (the SDK's own version multiplied in the other order; this one says what
it does).
"""
import ctypes
import math
import sys
import time

from d3demu import *  # noqa: F401,F403
from d3demu import present

TRUE, FALSE = 1, 0


# ------------------------------------------------------------------ the framework's WinMain
def D3DFrame_WinMain(name, argv, ParseCommandLine, steps, Render, ShowFrame, Cleanup, FrameMove=None):
    """WinMain of a D3DFrame sample: parse the command line, run the initialisation steps,
    then the message loop (render, show, move) until the wanted frames were presented
    (d3demu's stand-in for WM_QUIT), and clean up. Returns the process exit code.
    Like the framework's frame-rate statistics, it says what the frames cost: one line
    on stderr at the end, in glemu.glut's format (quiet, GLEMU_QUIET=1, leaves it out)."""
    ParseCommandLine(argv)
    for step in steps:
        hr = step()
        if FAILED(hr):
            print("%s: %s failed: %s" % (name, step.__name__, hresult_name(hr)))
            Cleanup()
            return 1
    frame_ms = []
    while not present.done():
        start = time.perf_counter()
        hr = Render()
        if SUCCEEDED(hr):
            hr = ShowFrame()
        if FAILED(hr):
            print("%s: drawing failed: %s" % (name, hresult_name(hr)))
            break
        if FrameMove is not None:
            FrameMove()
        frame_ms.append((time.perf_counter() - start) * 1000.0)
    Cleanup()
    if frame_ms and not present.quiet():
        n = len(frame_ms)
        print(f"{name}: {n} frame{'s' if n != 1 else ''}, {sum(frame_ms) / n:.1f} ms per frame "
              f"(min {min(frame_ms):.1f}, max {max(frame_ms):.1f})", file=sys.stderr)
    return 0


# ------------------------------------------------------------------ the framework's device
def D3DFrame_CreateWindowedDirectDraw():
    """DirectDraw 4 for a windowed sample: the primary surface with a clipper for the
    window (hwnd None: there is no window). Returns (hr, pDD4, pddsPrimary)."""
    hr, pDD = DirectDrawCreate(None, None)
    if FAILED(hr):
        return hr, None, None
    hr, pDD4 = pDD.QueryInterface(IID_IDirectDraw4)
    pDD.Release()
    if FAILED(hr):
        return hr, None, None
    hr = pDD4.SetCooperativeLevel(None, DDSCL_NORMAL)
    if FAILED(hr):
        return hr, pDD4, None
    ddsd = DDSURFACEDESC2()
    D3DUtil_InitSurfaceDesc(ddsd, DDSD_CAPS, DDSCAPS_PRIMARYSURFACE)
    hr, pddsPrimary = pDD4.CreateSurface(ddsd, None)
    if FAILED(hr):
        return hr, pDD4, None
    hr, pcClipper = pDD4.CreateClipper(0, None)
    if FAILED(hr):
        return hr, pDD4, pddsPrimary
    pcClipper.SetHWnd(0, None)
    hr = pddsPrimary.SetClipper(pcClipper)
    pcClipper.Release()
    return hr, pDD4, pddsPrimary


def D3DFrame_CreateDirect3D(pDD4, EnumDeviceCallback, pContext):
    """Direct3D 3 from DirectDraw 4, and the device the sample's EnumDeviceCallback picks
    into pContext (its pGUID stays None when no device has the caps the sample needs:
    DDERR_UNSUPPORTED). Returns (hr, pD3D)."""
    hr, pD3D = pDD4.QueryInterface(IID_IDirect3D3)
    if FAILED(hr):
        return hr, pD3D
    hr = pD3D.EnumDevices(EnumDeviceCallback, pContext)
    if FAILED(hr):
        return hr, pD3D
    if pContext.pGUID is None:
        return DDERR_UNSUPPORTED, pD3D
    return hr, pD3D


def D3DFrame_CreateStencilDevice(pDD4, pD3D, guidDevice, bHardware, dwWidth, dwHeight, dwStencilBits,
                                 ddpfZBuffer):
    """What the SDK's D3DFrame framework did for its samples when asked for a stencil
    buffer: the render target, an offscreen surface the 3D device can draw into; the
    depth/stencil surface in the first format EnumZBufferFormats offers with at least
    dwStencilBits stencil bits (copied into ddpfZBuffer), attached to the target (the
    seed's "creating and attaching a depth/stencil surface"); the device on the target,
    and a viewport covering it, made current.

    Returns (hr, pddsBackBuffer, pddsZBuffer, pd3dDevice, pvViewport)."""
    failed = (None, None, None, None)
    dwMemory = DDSCAPS_VIDEOMEMORY if bHardware else DDSCAPS_SYSTEMMEMORY

    ddsd = DDSURFACEDESC2()
    D3DUtil_InitSurfaceDesc(ddsd, DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT,
                            DDSCAPS_OFFSCREENPLAIN | DDSCAPS_3DDEVICE | dwMemory)
    ddsd.dwWidth = dwWidth
    ddsd.dwHeight = dwHeight
    hr, pddsBackBuffer = pDD4.CreateSurface(ddsd, None)
    if FAILED(hr):
        return (hr,) + failed

    def EnumZBufferCallback(pddpf, pddpfDesired):
        if pddpf.dwFlags & DDPF_STENCILBUFFER and pddpf.dwStencilBitDepth >= dwStencilBits:
            CopyMemory(pddpfDesired, pddpf, sizeof(DDPIXELFORMAT))
            return D3DENUMRET_CANCEL
        return D3DENUMRET_OK

    ZeroMemory(ddpfZBuffer, sizeof(DDPIXELFORMAT))
    hr = pD3D.EnumZBufferFormats(guidDevice, EnumZBufferCallback, ddpfZBuffer)
    if FAILED(hr):
        return (hr,) + failed
    if ddpfZBuffer.dwSize != sizeof(DDPIXELFORMAT):
        return (D3DERR_STENCILBUFFER_NOTPRESENT,) + failed   # no format with enough stencil bits

    D3DUtil_InitSurfaceDesc(ddsd, DDSD_CAPS | DDSD_WIDTH | DDSD_HEIGHT | DDSD_PIXELFORMAT,
                            DDSCAPS_ZBUFFER | dwMemory)
    ddsd.dwWidth = dwWidth
    ddsd.dwHeight = dwHeight
    CopyMemory(ddsd.ddpfPixelFormat, ddpfZBuffer, sizeof(DDPIXELFORMAT))
    hr, pddsZBuffer = pDD4.CreateSurface(ddsd, None)
    if FAILED(hr):
        return (hr,) + failed
    hr = pddsBackBuffer.AddAttachedSurface(pddsZBuffer)
    if FAILED(hr):
        return (hr,) + failed

    hr, pd3dDevice = pD3D.CreateDevice(guidDevice, pddsBackBuffer, None)
    if FAILED(hr):
        return (hr,) + failed

    hr, pvViewport = pD3D.CreateViewport(None)
    if FAILED(hr):
        return (hr,) + failed
    hr = pd3dDevice.AddViewport(pvViewport)
    if FAILED(hr):
        return (hr,) + failed
    vp = D3DVIEWPORT2()
    D3DUtil_InitViewport(vp, dwWidth, dwHeight)
    hr = pvViewport.SetViewport2(vp)
    if SUCCEEDED(hr):
        hr = pd3dDevice.SetCurrentViewport(pvViewport)
    return hr, pddsBackBuffer, pddsZBuffer, pd3dDevice, pvViewport


def ZeroMemory(dest, length):
    """windows.h: fill `length` bytes of a ctypes structure (or array) with zeros."""
    ctypes.memset(ctypes.addressof(dest), 0, length)


def CopyMemory(dest, src, length):
    """windows.h: copy `length` bytes from one ctypes structure into another (C's
    `*pDest = *pSrc` for structures)."""
    ctypes.memmove(ctypes.addressof(dest), ctypes.addressof(src), length)


# ------------------------------------------------------------------ structure set-up
def D3DUtil_InitSurfaceDesc(ddsd, dwFlags=0, dwCaps=0):
    ZeroMemory(ddsd, sizeof(ddsd))
    ddsd.dwSize = sizeof(ddsd)
    ddsd.dwFlags = dwFlags
    ddsd.ddsCaps.dwCaps = dwCaps
    ddsd.ddpfPixelFormat.dwSize = 32


def D3DUtil_InitViewport(vdesc, dwWidth=0, dwHeight=0):
    """A D3DVIEWPORT2 over the whole target: clip volume x -1..1, y 1..-1, z 0..1."""
    ZeroMemory(vdesc, sizeof(D3DVIEWPORT2))
    vdesc.dwSize = sizeof(D3DVIEWPORT2)
    vdesc.dwWidth = dwWidth
    vdesc.dwHeight = dwHeight
    vdesc.dvClipX = -1.0
    vdesc.dvClipY = 1.0
    vdesc.dvClipWidth = 2.0
    vdesc.dvClipHeight = 2.0
    vdesc.dvMinZ = 0.0
    vdesc.dvMaxZ = 1.0


def D3DUtil_InitMaterial(mtrl, r=0.0, g=0.0, b=0.0, a=1.0):
    """Diffuse and ambient (r, g, b, a); no specular, no emission."""
    ZeroMemory(mtrl, sizeof(D3DMATERIAL))
    mtrl.dwSize = sizeof(D3DMATERIAL)
    mtrl.dcvDiffuse.r = mtrl.dcvAmbient.r = r
    mtrl.dcvDiffuse.g = mtrl.dcvAmbient.g = g
    mtrl.dcvDiffuse.b = mtrl.dcvAmbient.b = b
    mtrl.dcvDiffuse.a = mtrl.dcvAmbient.a = a


def D3DUtil_InitLight(light, ltType, x=0.0, y=0.0, z=0.0):
    """A white, active D3DLIGHT2 of type ltType at (x, y, z), pointing from there to the
    origin; no attenuation, unlimited range."""
    ZeroMemory(light, sizeof(D3DLIGHT2))
    light.dwSize = sizeof(D3DLIGHT2)
    light.dltType = ltType
    light.dcvColor.r = light.dcvColor.g = light.dcvColor.b = 1.0
    light.dvPosition.x, light.dvPosition.y, light.dvPosition.z = x, y, z
    d = Normalize(D3DVECTOR(-x, -y, -z)) if (x or y or z) else D3DVECTOR(0.0, 0.0, 1.0)
    light.dvDirection.x, light.dvDirection.y, light.dvDirection.z = d.x, d.y, d.z
    light.dvAttenuation0 = 1.0
    light.dvRange = math.sqrt(3.402823466e38)   # D3DLIGHT_RANGE_MAX
    light.dwFlags = 1                          # D3DLIGHT_ACTIVE


# ------------------------------------------------------------------ vectors (D3D_OVERLOADS)
def VectorSub(a, b):
    return D3DVECTOR(a.x - b.x, a.y - b.y, a.z - b.z)


def DotProduct(a, b):
    return a.x * b.x + a.y * b.y + a.z * b.z


def CrossProduct(a, b):
    return D3DVECTOR(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)


def Normalize(v):
    n = math.sqrt(DotProduct(v, v))
    return D3DVECTOR(v.x / n, v.y / n, v.z / n)


# ------------------------------------------------------------------ matrices
def D3DUtil_SetIdentityMatrix(m):
    ZeroMemory(m, sizeof(D3DMATRIX))
    m._11 = m._22 = m._33 = m._44 = 1.0


def D3DUtil_SetTranslateMatrix(m, tx, ty, tz):
    D3DUtil_SetIdentityMatrix(m)
    m._41, m._42, m._43 = tx, ty, tz


def D3DUtil_SetScaleMatrix(m, sx, sy, sz):
    D3DUtil_SetIdentityMatrix(m)
    m._11, m._22, m._33 = sx, sy, sz


def D3DUtil_SetRotateXMatrix(mat, fRads):
    D3DUtil_SetIdentityMatrix(mat)
    mat._22 = math.cos(fRads)
    mat._23 = math.sin(fRads)
    mat._32 = -math.sin(fRads)
    mat._33 = math.cos(fRads)


def D3DUtil_SetRotateYMatrix(mat, fRads):
    D3DUtil_SetIdentityMatrix(mat)
    mat._11 = math.cos(fRads)
    mat._13 = -math.sin(fRads)
    mat._31 = math.sin(fRads)
    mat._33 = math.cos(fRads)


def D3DUtil_SetViewMatrix(mat, vFrom, vAt, vWorldUp):
    """A left-handed look-at: the eye at vFrom looking at vAt, vWorldUp up on the screen.
    Returns E_INVALIDARG-like False when the directions are degenerate, else True."""
    vView = VectorSub(vAt, vFrom)
    fLength = math.sqrt(DotProduct(vView, vView))
    if fLength < 1e-6:
        return False
    vView = D3DVECTOR(vView.x / fLength, vView.y / fLength, vView.z / fLength)
    fDotProduct = DotProduct(vWorldUp, vView)
    vUp = D3DVECTOR(vWorldUp.x - fDotProduct * vView.x, vWorldUp.y - fDotProduct * vView.y,
                    vWorldUp.z - fDotProduct * vView.z)
    fLength = math.sqrt(DotProduct(vUp, vUp))
    if fLength < 1e-6:
        return False
    vUp = D3DVECTOR(vUp.x / fLength, vUp.y / fLength, vUp.z / fLength)
    vRight = CrossProduct(vUp, vView)
    D3DUtil_SetIdentityMatrix(mat)
    mat._11, mat._12, mat._13 = vRight.x, vUp.x, vView.x
    mat._21, mat._22, mat._23 = vRight.y, vUp.y, vView.y
    mat._31, mat._32, mat._33 = vRight.z, vUp.z, vView.z
    mat._41 = -DotProduct(vFrom, vRight)
    mat._42 = -DotProduct(vFrom, vUp)
    mat._43 = -DotProduct(vFrom, vView)
    return True


def D3DUtil_SetProjectionMatrix(mat, fFOV=1.570795, fAspect=1.0, fNearPlane=1.0, fFarPlane=1000.0):
    """A left-handed perspective: fFOV the vertical field of view in radians, fAspect the
    height / width ratio (as the SDK's), z from 0 at the near plane to 1 at the far plane."""
    if abs(fFarPlane - fNearPlane) < 0.01 or abs(math.sin(fFOV / 2)) < 0.01:
        return False
    h = math.cos(fFOV / 2) / math.sin(fFOV / 2)
    w = fAspect * h
    Q = fFarPlane / (fFarPlane - fNearPlane)
    ZeroMemory(mat, sizeof(D3DMATRIX))
    mat._11 = w
    mat._22 = h
    mat._33 = Q
    mat._34 = 1.0
    mat._43 = -Q * fNearPlane
    return True


def D3DMath_MatrixMultiply(q, a, b):
    """q = a * b (row vectors: a applies first, then b); q may be a or b."""
    A = [[getattr(a, "_%d%d" % (r, c)) for c in range(1, 5)] for r in range(1, 5)]
    B = [[getattr(b, "_%d%d" % (r, c)) for c in range(1, 5)] for r in range(1, 5)]
    for r in range(4):
        for c in range(4):
            setattr(q, "_%d%d" % (r + 1, c + 1), sum(A[r][k] * B[k][c] for k in range(4)))

