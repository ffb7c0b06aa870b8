"""Helpers of the numerical-extremes suite: contexts in a named depth/stencil format, the
buffers read back, and an exact (float64) reference for the coverage of clipped triangles."""
import numpy as np

import diffutil
import glemu
from core import formats
from glemu import context as _context

W, H = 64, 48


def gl_context(profile, width=W, height=H, *, ds_format="D24S8", alpha_bits=8):
    """A current glemu context with the named depth/stencil format and the test's profile."""
    c = _context.create_context(width, height, alpha_bits=alpha_bits, ds_format=formats.FORMATS[ds_format])
    _context.make_current(c)
    glemu.set_raise_errors(True)
    glemu.set_profile(profile)
    assert glemu.get_profile() == profile
    return c


def stencil(c):
    """Stencil values (h, w), rows bottom-up, after everything drawn."""
    glemu.glFinish()
    return c.fb.stencil_values().astype(np.int64)


def depth(c):
    glemu.glFinish()
    return c.fb.depth_values().astype(np.int64)


def color(c):
    glemu.glFinish()
    return c.fb.colors[-1].copy()


def depth_tolerance(profile, depth_bits=24):
    """How far a fragment's depth may be from exact's: the fast profile steps depth along a
    span in fixed point, within one unit of exact, on planes of at most 24 bits."""
    return 1 if profile == "fast" and depth_bits <= 24 else 0


def ortho_window(gl, w=W, h=H, near=-1.0, far=1.0):
    """Object coordinates = window coordinates (pixel units), z in [-1, 1] -> depth [0, 1]."""
    diffutil.ortho_window(gl, w, h, near, far)


def clear_all(gl, stencil=0, depth=1.0, rgba=(0, 0, 0, 0)):
    gl.glClearColor(*rgba)
    gl.glClearStencil(stencil)
    gl.glClearDepth(depth)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def counting(gl, op="GL_INCR"):
    """Stencil on, every fragment passes and applies op."""
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFFFFFFFF)
    o = getattr(gl, op)
    gl.glStencilOp(o, o, o)


# ---- exact reference for clipped triangles -------------------------------------------

def clip_polygon(poly, planes):
    """Sutherland-Hodgman in float64: poly (n, 4) clip-space rows, planes rows (a, b, c, d)
    with a x + b y + c z + d w >= 0 inside."""
    pts = [np.asarray(p, np.float64) for p in poly]
    for pl in planes:
        out = []
        n = len(pts)
        for i in range(n):
            a, b = pts[i], pts[(i + 1) % n]
            da, db = pl @ a, pl @ b
            if da >= 0:
                out.append(a)
            if (da >= 0) != (db >= 0):
                t = da / (da - db)
                out.append(a + t * (b - a))
        pts = out
        if len(pts) < 3:
            return np.zeros((0, 4))
    return np.array(pts)


NEAR_FAR = np.array([[0, 0, 1, 1], [0, 0, -1, 1]], np.float64)      # -w <= z <= w


def window_polygon(clip_vertices, w=W, h=H):
    """The triangle's part inside -w <= z <= w (and w > 0), in window pixels (x, y)."""
    poly = clip_polygon(clip_vertices, NEAR_FAR)
    if len(poly) == 0:
        return np.zeros((0, 2))
    if not (poly[:, 3] > 0).all():
        # Only the eye point (0, 0, 0, 0) lies inside with w = 0: a triangle through the eye
        # is seen edge-on, its window image a segment that covers no pixel centre.
        return np.zeros((0, 2))
    ndc = poly[:, :2] / poly[:, 3:4]
    return np.stack([(ndc[:, 0] + 1) * w / 2, (ndc[:, 1] + 1) * h / 2], axis=1)


def coverage(poly2d, w=W, h=H):
    """(covered, distance): pixel centres strictly inside the convex polygon, and each centre's
    distance in pixels to the polygon's nearest edge line (where rounding may decide)."""
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    if len(poly2d) < 3:
        return np.zeros((h, w), bool), np.full((h, w), np.inf)
    # Orientation-independent: inside when every edge function has the polygon's sign.
    area = 0.0
    for i in range(len(poly2d)):
        (x0, y0), (x1, y1) = poly2d[i], poly2d[(i + 1) % len(poly2d)]
        area += x0 * y1 - x1 * y0
    sign = 1.0 if area > 0 else -1.0
    inside = np.ones((h, w), bool)
    dist = np.full((h, w), np.inf)
    for i in range(len(poly2d)):
        (x0, y0), (x1, y1) = poly2d[i], poly2d[(i + 1) % len(poly2d)]
        ln = np.hypot(x1 - x0, y1 - y0)
        if ln == 0:
            continue
        e = ((x1 - x0) * (ys - y0) - (y1 - y0) * (xs - x0)) * sign / ln
        inside &= e > 0
        dist = np.minimum(dist, np.abs(e))
    return inside, dist
