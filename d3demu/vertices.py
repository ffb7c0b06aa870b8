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


def _floats(rows, n):
    return np.ascontiguousarray(rows[:, :4 * n]).view(np.float32).astype(np.float64)


def _colours(rows):
    return d3dcolor_rgba(np.ascontiguousarray(rows).view(np.uint32)[:, 0])


# Components of a vertex: (name in D3DDRAWPRIMITIVESTRIDEDDATA, Layout field, bytes).
_COMPONENTS = (("position", "position", None), ("normal", "normal", 12), ("diffuse", "diffuse", 4),
               ("specular", "specular", 4), ("textureCoords", "tex0", 8))


def _vertices(lay, count, rows):
    """Vertices from the byte rows (count, size) of each component present (a dict)."""
    white = np.ones((count, 4))
    black = np.tile([0.0, 0.0, 0.0, 1.0], (count, 1))
    return Vertices(
        _floats(rows["position"], 4 if lay.transformed else 3),
        _floats(rows["normal"], 3) if "normal" in rows else None,
        _colours(rows["diffuse"]) if "diffuse" in rows else white,
        _colours(rows["specular"]) if "specular" in rows else black,
        _floats(rows["textureCoords"], 2) if "textureCoords" in rows else None,
        lay.transformed, "diffuse" in rows, "specular" in rows)


def _present(lay):
    for name, field, size in _COMPONENTS:
        off = getattr(lay, field)
        if off is not None:
            yield name, off, size or (16 if lay.transformed else 12)


def decode(lay, raw, count):
    """Vertices from raw bytes: count vertices of lay.stride bytes each."""
    rows = raw[:count * lay.stride].reshape(count, lay.stride)
    return _vertices(lay, count, {name: rows[:, off:off + size] for name, off, size in _present(lay)})


def decode_strided(lay, data, count):
    """Vertices from D3DDRAWPRIMITIVESTRIDEDDATA, each component from its own memory and
    stride (texture coordinates from set 0); None when a component's memory is short."""
    rows = {}
    for name, _, size in _present(lay):
        comp = getattr(data, name)
        if name == "textureCoords":
            comp = comp[0]
        raw = as_bytes(comp.lpvData)
        stride = int(comp.dwStride)
        if raw is None or stride < size or (count and (count - 1) * stride + size > raw.size):
            return None
        # The last vertex may end before a whole stride: pad the memory to count strides.
        padded = np.zeros(count * stride, np.uint8)
        n = min(raw.size, count * stride)
        padded[:n] = raw[:n]
        rows[name] = padded.reshape(count, stride)[:, :size]
    return _vertices(lay, count, rows)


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
