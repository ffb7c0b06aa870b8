"""trackball.py: the virtual trackball of GLUT 3.7's progs/examples (trackball.c, trackball.h),
ported from C: the functions dinodraw.py uses, with their C names and argument order
(results written into the caller's lists, as the C code writes into its arrays).

Source: GLUT 3.7, progs/examples/trackball.c.

    (c) Copyright 1993, 1994, Silicon Graphics, Inc.
    ALL RIGHTS RESERVED
    Permission to use, copy, modify, and distribute this software for any purpose and
    without fee is hereby granted, provided that the above copyright notice appear in all
    copies and that both the copyright notice and this permission notice appear in
    supporting documentation, and that the name of Silicon Graphics, Inc. not be used in
    advertising or publicity pertaining to distribution of the software without specific,
    written prior permission.

    THE MATERIAL EMBODIED ON THIS SOFTWARE IS PROVIDED TO YOU "AS-IS" AND WITHOUT WARRANTY
    OF ANY KIND, EXPRESS, IMPLIED OR OTHERWISE, INCLUDING WITHOUT LIMITATION, ANY WARRANTY
    OF MERCHANTABILITY OR FITNESS FOR A PARTICULAR PURPOSE. [...]

    Implementation of a virtual trackball by Gavin Bell, lots of ideas from Thant Tessman
    and the August '88 issue of Siggraph's "Computer Graphics," pp. 121-129. Vector
    manipulation code originally by David M. Ciemiewicz, Mark Grossman, Henry Moreton and
    Paul Haeberli.

The C code computes in float; Python's floats are doubles, so a long drag can differ from
C in the last bits.
"""
from math import asin, cos, sin, sqrt

# This size should really be based on the distance from the center of rotation to the
# point on the object underneath the mouse.
TRACKBALLSIZE = 0.8
RENORMCOUNT = 97
_count = 0


def vzero(v):
    v[0] = v[1] = v[2] = 0.0


def vset(v, x, y, z):
    v[0], v[1], v[2] = x, y, z


def vsub(src1, src2, dst):
    for i in range(3):
        dst[i] = src1[i] - src2[i]


def vcopy(v1, v2):
    for i in range(3):
        v2[i] = v1[i]


def vcross(v1, v2, cross):
    temp = [(v1[1] * v2[2]) - (v1[2] * v2[1]),
            (v1[2] * v2[0]) - (v1[0] * v2[2]),
            (v1[0] * v2[1]) - (v1[1] * v2[0])]
    vcopy(temp, cross)


def vlength(v):
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def vscale(v, div):
    for i in range(3):
        v[i] *= div


def vnormal(v):
    vscale(v, 1.0 / vlength(v))


def vdot(v1, v2):
    return v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2]


def vadd(src1, src2, dst):
    for i in range(3):
        dst[i] = src1[i] + src2[i]


def trackball(q, p1x, p1y, p2x, p2y):
    """The rotation (a quaternion, into q) of dragging the ball from p1 to p2 (-1..1)."""
    a = [0.0] * 3   # Axis of rotation
    p1, p2, d = [0.0] * 3, [0.0] * 3, [0.0] * 3

    if p1x == p2x and p1y == p2y:
        # Zero rotation
        vzero(q)
        q[3] = 1.0
        return

    # First, figure out z-coordinates for projection of P1 and P2 to deformed sphere.
    vset(p1, p1x, p1y, tb_project_to_sphere(TRACKBALLSIZE, p1x, p1y))
    vset(p2, p2x, p2y, tb_project_to_sphere(TRACKBALLSIZE, p2x, p2y))

    # Now, we want the cross product of P1 and P2.
    vcross(p2, p1, a)

    # Figure out how much to rotate around that axis.
    vsub(p1, p2, d)
    t = vlength(d) / (2.0 * TRACKBALLSIZE)

    # Avoid problems with out-of-control values...
    t = max(-1.0, min(1.0, t))
    phi = 2.0 * asin(t)

    axis_to_quat(a, phi, q)


def axis_to_quat(a, phi, q):
    """Given an axis and angle, compute quaternion."""
    vnormal(a)
    vcopy(a, q)
    vscale(q, sin(phi / 2.0))
    q[3] = cos(phi / 2.0)


def tb_project_to_sphere(r, x, y):
    """Project an x,y pair onto a sphere of radius r OR a hyperbolic sheet if we are away
    from the center of the sphere."""
    d = sqrt(x * x + y * y)
    if d < r * 0.70710678118654752440:   # Inside sphere
        return sqrt(r * r - d * d)
    t = r / 1.41421356237309504880       # On hyperbola
    return t * t / d


def add_quats(q1, q2, dest):
    """dest = the rotation q1 followed by q2 (dest may be q1 or q2); renormalized every
    RENORMCOUNT calls to keep error from creeping in."""
    global _count
    t1, t2, t3, tf = [0.0] * 4, [0.0] * 4, [0.0] * 4, [0.0] * 4

    vcopy(q1, t1)
    vscale(t1, q2[3])

    vcopy(q2, t2)
    vscale(t2, q1[3])

    vcross(q2, q1, t3)
    vadd(t1, t2, tf)
    vadd(t3, tf, tf)
    tf[3] = q1[3] * q2[3] - vdot(q1, q2)

    dest[0], dest[1], dest[2], dest[3] = tf

    _count += 1
    if _count > RENORMCOUNT:
        _count = 0
        normalize_quat(dest)


def normalize_quat(q):
    mag = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    for i in range(4):
        q[i] /= mag


def build_rotmatrix(m, q):
    """The rotation matrix of quaternion q, into the 4x4 nested list m (C's m[4][4])."""
    m[0][0] = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2])
    m[0][1] = 2.0 * (q[0] * q[1] - q[2] * q[3])
    m[0][2] = 2.0 * (q[2] * q[0] + q[1] * q[3])
    m[0][3] = 0.0

    m[1][0] = 2.0 * (q[0] * q[1] + q[2] * q[3])
    m[1][1] = 1.0 - 2.0 * (q[2] * q[2] + q[0] * q[0])
    m[1][2] = 2.0 * (q[1] * q[2] - q[0] * q[3])
    m[1][3] = 0.0

    m[2][0] = 2.0 * (q[2] * q[0] - q[1] * q[3])
    m[2][1] = 2.0 * (q[1] * q[2] + q[0] * q[3])
    m[2][2] = 1.0 - 2.0 * (q[1] * q[1] + q[0] * q[0])
    m[2][3] = 0.0

    m[3][0] = 0.0
    m[3][1] = 0.0
    m[3][2] = 0.0
    m[3][3] = 1.0
