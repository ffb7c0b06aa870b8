"""Flexible vertex formats: reading a program's vertex memory into arrays, and primitive assembly.

Vertex memory may be a ctypes array of vertex structures, a numpy array (structured or
plain) with the FVF's layout, or any object with the buffer protocol; it is read as bytes,
so only its layout matters, as in C.
"""
from dataclasses import dataclass

import numpy as np

from . import constants as K

_KNOWN_FVF = (K.D3DFVF_POSITION_MASK | K.D3DFVF_NORMAL | K.D3DFVF_RESERVED1 | K.D3DFVF_DIFFUSE
              | K.D3DFVF_SPECULAR | K.D3DFVF_TEXCOUNT_MASK)


@dataclass
class Layout:
    stride: int
    position: int          # byte offset
    transformed: bool      # XYZRHW
    normal: int | None
    diffuse: int | None
    specular: int | None
    tex0: int | None       # first texture coordinate set
    ntex: int


def layout(fvf):
    """The byte layout of an FVF, or None when the FVF is not one DX6 defines."""
    if fvf & ~_KNOWN_FVF:
        return None
    pos = fvf & K.D3DFVF_POSITION_MASK
    if pos not in (K.D3DFVF_XYZ, K.D3DFVF_XYZRHW):
        return None
    off = 16 if pos == K.D3DFVF_XYZRHW else 12
    normal = diffuse = specular = None
    if fvf & K.D3DFVF_NORMAL:
        if pos == K.D3DFVF_XYZRHW:
            return None
        normal, off = off, off + 12
    if fvf & K.D3DFVF_RESERVED1:
        off += 4
    if fvf & K.D3DFVF_DIFFUSE:
        diffuse, off = off, off + 4
    if fvf & K.D3DFVF_SPECULAR:
        specular, off = off, off + 4
    ntex = (fvf & K.D3DFVF_TEXCOUNT_MASK) >> K.D3DFVF_TEXCOUNT_SHIFT
    if ntex > 8:
        return None
    tex0 = off if ntex else None
    off += 8 * ntex
    return Layout(off, 0, pos == K.D3DFVF_XYZRHW, normal, diffuse, specular, tex0, ntex)


def as_bytes(memory):
    """The bytes of vertex or index memory as a flat uint8 array (no copy where possible)."""
    if isinstance(memory, np.ndarray):
        return np.ascontiguousarray(memory).reshape(-1).view(np.uint8)
    try:
        return np.frombuffer(memoryview(memory).cast("B"), np.uint8)
    except TypeError:
        return None


@dataclass
class Vertices:
    """Decoded vertices; colours as (n, 4) float RGBA in [0, 1]."""
    position: np.ndarray           # (n, 3) float64, or (n, 4) sx sy sz rhw when transformed
    normal: np.ndarray | None
    diffuse: np.ndarray            # (n, 4); white where the FVF has none
    specular: np.ndarray           # (n, 4); black, alpha 1 where the FVF has none
    tex: np.ndarray | None         # (n, 2) of the first set
    transformed: bool
    has_diffuse: bool
    has_specular: bool


def d3dcolor_rgba(words):
    """D3DCOLOR words (0xAARRGGBB) as (n, 4) float RGBA."""
    w = words.astype(np.uint32)
    return np.stack([(w >> 16) & 255, (w >> 8) & 255, w & 255, (w >> 24) & 255], axis=1) / 255.0


def _floats(rows, off, n):
    return np.ascontiguousarray(rows[:, off:off + 4 * n]).view(np.float32).astype(np.float64)


def _words(rows, off):
    return np.ascontiguousarray(rows[:, off:off + 4]).view(np.uint32)[:, 0]


def decode(lay, raw, count, stride=None):
    """Vertices from raw bytes (count vertices of lay.stride bytes, or `stride`)."""
    stride = lay.stride if stride is None else stride
    rows = raw[:count * stride].reshape(count, stride)
    pos = _floats(rows, lay.position, 4 if lay.transformed else 3)
    normal = _floats(rows, lay.normal, 3) if lay.normal is not None else None
    return Vertices(
        pos, normal,
        d3dcolor_rgba(_words(rows, lay.diffuse)) if lay.diffuse is not None else np.ones((count, 4)),
        d3dcolor_rgba(_words(rows, lay.specular)) if lay.specular is not None
        else np.tile([0.0, 0.0, 0.0, 1.0], (count, 1)),
        _floats(rows, lay.tex0, 2) if lay.tex0 is not None else None,
        lay.transformed, lay.diffuse is not None, lay.specular is not None)


def decode_strided(fvf, lay, data, count):
    """Vertices from D3DDRAWPRIMITIVESTRIDEDDATA: each component from its own (memory, stride)."""
    parts = {}
    for name, present in (("position", True), ("normal", lay.normal is not None),
                          ("diffuse", lay.diffuse is not None), ("specular", lay.specular is not None),
                          ("textureCoords", lay.tex0 is not None)):
        if not present:
            continue
        comp = getattr(data, name)
        if name == "textureCoords":
            comp = comp[0]
        raw = as_bytes(comp.lpvData)
        size = {"position": 16 if lay.transformed else 12, "normal": 12, "diffuse": 4, "specular": 4,
                "textureCoords": 8}[name]
        stride = int(comp.dwStride)
        if raw is None or stride < size or count and (count - 1) * stride + size > raw.size:
            return None
        padded = np.zeros(count * stride, np.uint8)
        n = min(raw.size, count * stride)
        padded[:n] = raw[:n]
        parts[name] = padded.reshape(count, stride)[:, :size]
    pos = _floats(parts["position"], 0, 4 if lay.transformed else 3)
    return Vertices(
        pos, _floats(parts["normal"], 0, 3) if "normal" in parts else None,
        d3dcolor_rgba(_words(parts["diffuse"], 0)) if "diffuse" in parts else np.ones((count, 4)),
        d3dcolor_rgba(_words(parts["specular"], 0)) if "specular" in parts
        else np.tile([0.0, 0.0, 0.0, 1.0], (count, 1)),
        _floats(parts["textureCoords"], 0, 2) if "textureCoords" in parts else None,
        lay.transformed, "diffuse" in parts, "specular" in parts)


PRIMITIVE_TYPES = (K.D3DPT_POINTLIST, K.D3DPT_LINELIST, K.D3DPT_LINESTRIP, K.D3DPT_TRIANGLELIST,
                   K.D3DPT_TRIANGLESTRIP, K.D3DPT_TRIANGLEFAN)


def assemble(ptype, idx):
    """Primitives of `ptype` over the vertex index sequence idx: (kind, prims, provoking),
    kind 'points' | 'lines' | 'triangles'. The provoking vertex (flat shading) is each
    primitive's first, and a fan's triangle takes its second vertex, as in Direct3D."""
    n = len(idx)
    if ptype == K.D3DPT_POINTLIST:
        return "points", idx.copy(), idx.copy()
    if ptype == K.D3DPT_LINELIST:
        m = n // 2
        segs = idx[:2 * m].reshape(m, 2)
        return "lines", segs, segs[:, 0].copy()
    if ptype == K.D3DPT_LINESTRIP:
        m = max(n - 1, 0)
        segs = np.stack([idx[:m], idx[1:m + 1]], axis=1)
        return "lines", segs, segs[:, 0].copy()
    if ptype == K.D3DPT_TRIANGLELIST:
        m = n // 3
        tris = idx[:3 * m].reshape(m, 3)
        return "triangles", tris, tris[:, 0].copy()
    m = max(n - 2, 0)
    t = np.arange(m)
    if ptype == K.D3DPT_TRIANGLESTRIP:
        # Odd triangles swap their first two vertices to keep the strip's winding.
        odd = t % 2 == 1
        a = np.where(odd, idx[t + 1], idx[t])
        b = np.where(odd, idx[t], idx[t + 1])
        tris = np.stack([a, b, idx[t + 2]], axis=1)
        return "triangles", tris, idx[t].copy()
    tris = np.stack([np.full(m, idx[0]) if n else np.zeros(0, idx.dtype), idx[t + 1], idx[t + 2]], axis=1)
    return "triangles", tris, idx[t + 1].copy()
