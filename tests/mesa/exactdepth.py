"""Exact (float64) window depth of a scene's polygons: a judge for depth mismatches.

llvmpipe keeps matrices, vertex transforms, plane setup and depth interpolation in float32.
On steep or thin triangles its depth is then off from the exact interpolated value by up
to tens of units of a 24-bit buffer, and in ordinary perspective scenes by 2-3 units
(float32 carries 24 bits of mantissa: one ulp of z near 1 is already one unit). GL 1.5
(2.1.1) only asks for "about 1 part in 10^5", so that is not a spec violation, but it
means "within 1 unit of llvmpipe" cannot be the criterion there: the criterion is
"within 1 unit of the exact value", and llvmpipe must be within its float32 error of it.

`record(scene)` runs a scene against a recording namespace (no rendering) that follows the
matrix stacks, viewport and depth range in float64 and keeps the window-space depth plane
of every polygon drawn. `planes_at(rec, w, h)` evaluates all of them at every pixel centre.
Lines and points are not recorded (their depth is not a plane); scenes that depth-test
lines are judged against Mesa alone.
"""
import math
import types

import numpy as np

# GL enums used by the recorder (values from the GL 1.x headers)
GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE = 0x1700, 0x1701, 0x1702
GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 0, 1, 2, 3
GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 4, 5, 6
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 7, 8, 9
GL_DEPTH_CLAMP = 0x864F


def _ortho(l, r, b, t, n, f):
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (r - l), 2 / (t - b), -2 / (f - n)
    m[0, 3], m[1, 3], m[2, 3] = -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)
    return m


def _frustum(l, r, b, t, n, f):
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = 2 * n / (r - l), 2 * n / (t - b)
    m[0, 2], m[1, 2] = (r + l) / (r - l), (t + b) / (t - b)
    m[2, 2], m[2, 3] = -(f + n) / (f - n), -2 * f * n / (f - n)
    m[3, 2] = -1
    return m


def _rotate(angle, x, y, z):
    v = np.array([x, y, z], float)
    n = np.linalg.norm(v)
    m = np.eye(4)
    if n == 0:
        return m
    x, y, z = v / n
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    m[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                 [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                 [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]]
    return m


def _lookat(ex, ey, ez, cx, cy, cz, ux, uy, uz):
    f = np.array([cx - ex, cy - ey, cz - ez], float)
    f /= np.linalg.norm(f)
    up = np.array([ux, uy, uz], float)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    t = np.eye(4)
    t[:3, 3] = [-ex, -ey, -ez]
    return m @ t


class Recorder(types.SimpleNamespace):
    """A stand-in GL namespace: follows transforms, records polygons, draws nothing."""

    def __init__(self, constants):
        super().__init__(**constants)
        self.stacks = {GL_MODELVIEW: [np.eye(4)], GL_PROJECTION: [np.eye(4)], GL_TEXTURE: [np.eye(4)]}
        self.mode = GL_MODELVIEW
        self.viewport = (0, 0, 1, 1)
        self.depth_range = (0.0, 1.0)
        self.clear_depth = 1.0
        self.clear_depths = []
        self.polygons = []       # (clip-space vertices (n, 4), viewport, depth range, depth clamp)
        self.depth_clamp = False
        self.prim = None
        self.verts = []

    def __getattr__(self, name):          # every GL call the recorder does not model: no-op
        if name.startswith(("gl", "glu")):
            return lambda *a, **k: None
        raise AttributeError(name)

    # matrices
    def _mul(self, m):
        st = self.stacks[self.mode]
        st[-1] = st[-1] @ m

    def glMatrixMode(self, mode):
        self.mode = mode

    def glLoadIdentity(self):
        self.stacks[self.mode][-1] = np.eye(4)

    def glPushMatrix(self):
        self.stacks[self.mode].append(self.stacks[self.mode][-1].copy())

    def glPopMatrix(self):
        self.stacks[self.mode].pop()

    def glLoadMatrixf(self, m):
        self.stacks[self.mode][-1] = np.asarray(m, float).reshape(4, 4).T

    glLoadMatrixd = glLoadMatrixf

    def glMultMatrixf(self, m):
        self._mul(np.asarray(m, float).reshape(4, 4).T)

    glMultMatrixd = glMultMatrixf

    def glOrtho(self, *a):
        self._mul(_ortho(*a))

    def gluOrtho2D(self, l, r, b, t):
        self._mul(_ortho(l, r, b, t, -1, 1))

    def glFrustum(self, *a):
        self._mul(_frustum(*a))

    def gluPerspective(self, fovy, aspect, n, f):
        t = n * math.tan(math.radians(fovy) / 2)
        self._mul(_frustum(-t * aspect, t * aspect, -t, t, n, f))

    def gluLookAt(self, *a):
        self._mul(_lookat(*a))

    def glTranslatef(self, x, y, z):
        m = np.eye(4)
        m[:3, 3] = [x, y, z]
        self._mul(m)

    glTranslated = glTranslatef

    def glScalef(self, x, y, z):
        self._mul(np.diag([x, y, z, 1.0]))

    glScaled = glScalef

    def glRotatef(self, a, x, y, z):
        self._mul(_rotate(a, x, y, z))

    glRotated = glRotatef

    def glViewport(self, x, y, w, h):
        self.viewport = (x, y, w, h)

    def glDepthRange(self, n, f):
        self.depth_range = (min(max(n, 0.0), 1.0), min(max(f, 0.0), 1.0))

    def glClearDepth(self, d):
        self.clear_depth = min(max(d, 0.0), 1.0)

    def glClear(self, mask):
        self.clear_depths.append(self.clear_depth)

    # geometry
    def glEnable(self, cap):
        if cap == GL_DEPTH_CLAMP:
            self.depth_clamp = True

    def glDisable(self, cap):
        if cap == GL_DEPTH_CLAMP:
            self.depth_clamp = False

    def glBegin(self, mode):
        self.prim, self.verts = mode, []

    def _vertex(self, x, y, z=0.0, w=1.0):
        mvp = self.stacks[GL_PROJECTION][-1] @ self.stacks[GL_MODELVIEW][-1]
        self.verts.append(mvp @ np.array([x, y, z, w], float))

    def glVertex2f(self, x, y):
        self._vertex(x, y)

    def glVertex3f(self, x, y, z):
        self._vertex(x, y, z)

    def glVertex4f(self, x, y, z, w):
        self._vertex(x, y, z, w)

    glVertex2d = glVertex2i = glVertex2f
    glVertex3d = glVertex3i = glVertex3f
    glVertex4d = glVertex4f

    def glVertex2fv(self, v):
        self._vertex(*v)

    glVertex3fv = glVertex2fv

    def _polygon(self, vs):
        self.polygons.append((np.array(vs), self.viewport, self.depth_range, self.depth_clamp))

    def glEnd(self):
        v, p = self.verts, self.prim
        if p == GL_TRIANGLES:
            for i in range(0, len(v) - 2, 3):
                self._polygon(v[i:i + 3])
        elif p == GL_TRIANGLE_STRIP:
            for i in range(len(v) - 2):
                self._polygon(v[i:i + 3])
        elif p in (GL_TRIANGLE_FAN, GL_POLYGON):
            for i in range(1, len(v) - 1):
                self._polygon([v[0], v[i], v[i + 1]])
        elif p == GL_QUADS:
            for i in range(0, len(v) - 3, 4):
                self._polygon([v[i], v[i + 1], v[i + 2]])
                self._polygon([v[i], v[i + 2], v[i + 3]])
        elif p == GL_QUAD_STRIP:
            for i in range(0, len(v) - 3, 2):
                self._polygon([v[i], v[i + 1], v[i + 3]])
                self._polygon([v[i], v[i + 3], v[i + 2]])
        self.prim, self.verts = None, []

    def glRectf(self, x0, y0, x1, y1):
        self.glBegin(GL_POLYGON)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            self._vertex(x, y)
        self.glEnd()

    glRecti = glRectd = glRectf

    def glRectfv(self, a, b):
        self.glRectf(a[0], a[1], b[0], b[1])


def _near_clip(vs, depth_clamp=False):
    """Clip a clip-space polygon against z >= -w (the near plane); keeps w > 0 for a frustum.
    Under depth clamp against w >= 1e-9 instead (only the part in front of the eye)."""
    out = []
    n = len(vs)
    for i in range(n):
        a, b = vs[i], vs[(i + 1) % n]
        if depth_clamp:
            da, db = a[3] - 1e-9, b[3] - 1e-9
        else:
            da, db = a[2] + a[3], b[2] + b[3]
        if da >= 0:
            out.append(a)
        if (da >= 0) != (db >= 0):
            t = da / (da - db)
            out.append(a + t * (b - a))
    return out


def window_plane(clip_vs, viewport, depth_range, depth_clamp=False):
    """(a, b, c) with window z = a x + b y + c over the polygon, or None if it is edge-on."""
    vs = _near_clip(list(clip_vs), depth_clamp)
    vs = [v for v in vs if v[3] > 0]
    if len(vs) < 3:
        return None
    x0, y0, w, h = viewport
    n, f = depth_range
    P = np.array([[x0 + (v[0] / v[3] + 1) * w / 2, y0 + (v[1] / v[3] + 1) * h / 2,
                   n + (f - n) * (v[2] / v[3] + 1) / 2] for v in vs])
    # the three points spanning the largest area give the best-conditioned plane
    best, tri = 0.0, None
    for i in range(len(P)):
        for j in range(i + 1, len(P)):
            for k in range(j + 1, len(P)):
                area = abs((P[j, 0] - P[i, 0]) * (P[k, 1] - P[i, 1]) - (P[k, 0] - P[i, 0]) * (P[j, 1] - P[i, 1]))
                if area > best:
                    best, tri = area, (P[i], P[j], P[k])
    if tri is None or best < 1e-9:
        return None
    A = np.array([[p[0], p[1], 1.0] for p in tri])
    return np.linalg.solve(A, np.array([p[2] for p in tri]))


def record(scene, constants):
    rec = Recorder(constants)
    scene(rec)
    return rec


def planes_at(rec, w, h, depth_bits=24):
    """(n_planes, h, w) exact depth in buffer units of every recorded polygon (and each clear
    value), at every pixel centre; values outside [0, 1] are dropped (NaN)."""
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    scale = float((1 << depth_bits) - 1)
    layers = [np.full((h, w), d * scale) for d in set(rec.clear_depths)]
    for clip_vs, vp, dr, clamp in rec.polygons:
        pl = window_plane(clip_vs, vp, dr, clamp)
        if pl is None:
            continue
        z = pl[0] * xs + pl[1] * ys + pl[2]
        if clamp:                   # depth clamp: to the depth range
            z = np.clip(z, min(dr), max(dr))
        z = np.where((z >= 0) & (z <= 1), z * scale, np.nan)
        layers.append(z)
    return np.array(layers) if layers else np.full((1, h, w), np.nan)


def nearest_plane_error(planes, depth):
    """Per pixel: distance (in units) from `depth` to the nearest recorded exact plane value."""
    d = np.abs(planes - depth[None].astype(np.float64))
    d = np.where(np.isnan(d), np.inf, d)
    return d.min(axis=0), d.argmin(axis=0)
