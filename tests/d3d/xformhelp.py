"""Matrices and untransformed vertices for device tests (row vectors, as D3D)."""
import math

import numpy as np

from d3demu import *  # noqa: F401,F403


def matrix(a):
    m = D3DMATRIX()
    for r in range(4):
        for c in range(4):
            setattr(m, f"_{r + 1}{c + 1}", float(a[r][c]))
    return m


def array(m):
    return np.array([[getattr(m, f"_{r}{c}") for c in range(1, 5)] for r in range(1, 5)])


def perspective(fov_deg, aspect, zn, zf):
    """The D3D perspective matrix of the SDK samples (left-handed, z 0..1)."""
    h = 1.0 / math.tan(math.radians(fov_deg) / 2)
    w = h / aspect
    q = zf / (zf - zn)
    return [[w, 0, 0, 0], [0, h, 0, 0], [0, 0, q, 1], [0, 0, -q * zn, 0]]


def translation(x, y, z):
    m = np.eye(4)
    m[3, :3] = (x, y, z)
    return m


def lvertices(points, color=0xFFFFFFFF):
    verts = (D3DLVERTEX * len(points))()
    for v, (x, y, z) in zip(verts, points):
        v.x, v.y, v.z = x, y, z
        v.color = color
    return verts


def vertices(points, normal=(0, 0, -1)):
    verts = (D3DVERTEX * len(points))()
    for v, (x, y, z) in zip(verts, points):
        v.x, v.y, v.z = x, y, z
        v.nx, v.ny, v.nz = normal
    return verts
