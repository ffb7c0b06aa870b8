"""GLUT 3.7's geometric objects (glut_shapes.c, glut_teapot.c), as GLUT 3.7 builds them.

Everything is drawn through the public GL immediate-mode calls in GLUT's order (so display
lists record it), in GLUT's float types (float32 where the C code uses GLfloat):

- spheres and cones through one shared GLU quadric, as GLUT does (GLU_FILL or GLU_LINE,
  GLU_SMOOTH normals, outside orientation, no texture coordinates);
- cube, dodecahedron, octahedron, icosahedron, tetrahedron with GLUT's face order, vertex
  order and face normals;
- the torus as GLUT 3.7's doughnut() builds it (one quad strip per ring, each starting one
  side step past angle 0 and ending on it). Later GLUT releases (2001, quadloop()) seam the
  strips differently; 3.7's version is the one here. glutWireTorus draws it with
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE) inside glPushAttrib(GL_POLYGON_BIT) where glemu
  has those calls, otherwise each quad of the strip as a GL_LINE_LOOP (the same edges).
- the teapot: GLUT evaluates its 32 Bezier patches with glMap2f/glMapGrid2f/glEvalMesh2
  and GL_AUTO_NORMAL. The same evaluation is done here with glemu/evaluators.py's numpy
  evaluator and emitted exactly as GL's glEvalMesh2 is defined (GL 1.1 section 5.1): for GL_FILL one
  quad strip per row of the grid, each vertex (u, v) = (j/n, i/n) with texture coordinate
  (u, v) from GLUT's bilinear texture map and normal dP/du x dP/dv normalized (GL_AUTO_NORMAL;
  zero where the patch is degenerate); for GL_LINE the rows and then the columns as line
  strips. GL_NORMALIZE is enabled during the teapot and restored, as glPushAttrib/glPopAttrib
  of GL_ENABLE_BIT would. The patch arithmetic is float64 rounded to float32 at the end:
  Mesa's evaluator (Horner in float32) can differ in the last bit of a vertex.
"""
import math

import numpy as np

from .. import enums as E
from .. import gl as _gl
from .. import quadrics as _q

_f = np.float32
_quadObj = None
_GL_POLYGON_BIT = 0x00000008   # GL 1.1 glPushAttrib mask bit


def _quadric():
    global _quadObj
    if _quadObj is None:
        _quadObj = _q.gluNewQuadric()
    return _quadObj


# ---------------------------------------------------------------- sphere, cone

def glutWireSphere(radius, slices, stacks):
    q = _quadric()
    _q.gluQuadricDrawStyle(q, _q.GLU_LINE)
    _q.gluQuadricNormals(q, _q.GLU_SMOOTH)
    _q.gluSphere(q, radius, slices, stacks)


def glutSolidSphere(radius, slices, stacks):
    q = _quadric()
    _q.gluQuadricDrawStyle(q, _q.GLU_FILL)
    _q.gluQuadricNormals(q, _q.GLU_SMOOTH)
    _q.gluSphere(q, radius, slices, stacks)


def glutWireCone(base, height, slices, stacks):
    q = _quadric()
    _q.gluQuadricDrawStyle(q, _q.GLU_LINE)
    _q.gluQuadricNormals(q, _q.GLU_SMOOTH)
    _q.gluCylinder(q, base, 0.0, height, slices, stacks)


def glutSolidCone(base, height, slices, stacks):
    q = _quadric()
    _q.gluQuadricDrawStyle(q, _q.GLU_FILL)
    _q.gluQuadricNormals(q, _q.GLU_SMOOTH)
    _q.gluCylinder(q, base, 0.0, height, slices, stacks)


# ---------------------------------------------------------------- cube

_BOX_NORMALS = np.array([[-1, 0, 0], [0, 1, 0], [1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], _f)
_BOX_FACES = [[0, 1, 2, 3], [3, 2, 6, 7], [7, 6, 5, 4], [4, 5, 1, 0], [5, 6, 2, 1], [7, 4, 0, 3]]


def _draw_box(size, mode):
    h = _f(size) / _f(2)
    v = np.empty((8, 3), _f)
    v[[0, 1, 2, 3], 0], v[[4, 5, 6, 7], 0] = -h, h
    v[[0, 1, 4, 5], 1], v[[2, 3, 6, 7], 1] = -h, h
    v[[0, 3, 4, 7], 2], v[[1, 2, 5, 6], 2] = -h, h
    for i in range(5, -1, -1):
        _gl.glBegin(mode)
        _gl.glNormal3f(*_BOX_NORMALS[i].astype(float))
        for k in _BOX_FACES[i]:
            _gl.glVertex3f(*v[k].astype(float))
        _gl.glEnd()


def glutWireCube(size):
    _draw_box(size, E.GL_LINE_LOOP)


def glutSolidCube(size):
    _draw_box(size, E.GL_QUADS)


# ---------------------------------------------------------------- torus (GLUT 3.7 doughnut)

def _doughnut_strips(r, R, nsides, rings):
    """[(normals, vertices)] of each ring's quad strip, in GLUT 3.7's float32 arithmetic."""
    r, R = _f(r), _f(R)
    ringDelta = _f(2.0 * math.pi / rings)
    sideDelta = _f(2.0 * math.pi / nsides)
    # phi += sideDelta in float, nsides + 1 times
    phis = np.empty(nsides + 1, _f)
    phi = _f(0.0)
    for j in range(nsides + 1):
        phi = _f(phi + sideDelta)
        phis[j] = phi
    cosPhi = _f([math.cos(float(p)) for p in phis])
    sinPhi = _f([math.sin(float(p)) for p in phis])
    dist = R + r * cosPhi
    strips = []
    theta, cosTheta, sinTheta = _f(0.0), _f(1.0), _f(0.0)
    for _ in range(rings):
        theta1 = _f(theta + ringDelta)
        cosTheta1, sinTheta1 = _f(math.cos(float(theta1))), _f(math.sin(float(theta1)))
        n = np.empty((nsides + 1, 2, 3), _f)
        v = np.empty((nsides + 1, 2, 3), _f)
        for k, (ct, st) in enumerate(((cosTheta1, sinTheta1), (cosTheta, sinTheta))):
            n[:, k, 0], n[:, k, 1], n[:, k, 2] = ct * cosPhi, -st * cosPhi, sinPhi
            v[:, k, 0], v[:, k, 1], v[:, k, 2] = ct * dist, -st * dist, r * sinPhi
        strips.append((n.reshape(-1, 3), v.reshape(-1, 3)))
        theta, cosTheta, sinTheta = theta1, cosTheta1, sinTheta1
    return strips


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    for n, v in _doughnut_strips(innerRadius, outerRadius, int(nsides), int(rings)):
        _q._emit(E.GL_QUAD_STRIP, v, n)


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    strips = _doughnut_strips(innerRadius, outerRadius, int(nsides), int(rings))
    push, mode = getattr(_gl, "glPushAttrib", None), getattr(_gl, "glPolygonMode", None)
    if push is not None and mode is not None:
        push(_GL_POLYGON_BIT)
        mode(E.GL_FRONT_AND_BACK, E.GL_LINE)
        for n, v in strips:
            _q._emit(E.GL_QUAD_STRIP, v, n)
        _gl.glPopAttrib()
        return
    # No polygon mode yet: each quad (2k, 2k+1, 2k+3, 2k+2) of a strip as a line loop.
    for n, v in strips:
        for k in range(0, len(v) - 2, 2):
            idx = [k, k + 1, k + 3, k + 2]
            _q._emit(E.GL_LINE_LOOP, v[idx], n[idx])


# ---------------------------------------------------------------- platonic solids

def _normalize(v):
    """GLUT's normalize(): float32 length (sqrt in double), multiply by 1/d."""
    v = np.asarray(v, _f)
    d = _f(math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    if d == 0.0:
        v = v.copy()
        v[0] = d = _f(1.0)
    return v * (_f(1) / d)


def _crossprod(a, b):
    return np.array([a[1] * b[2] - b[1] * a[2], a[2] * b[0] - b[2] * a[0],
                     a[0] * b[1] - b[0] * a[1]], _f)


def _dodec_vertices():
    alpha = _f(math.sqrt(2.0 / (3.0 + math.sqrt(5.0))))
    beta = _f(1.0 + math.sqrt(6.0 / (3.0 + math.sqrt(5.0)) - 2.0 + 2.0 * math.sqrt(2.0 / (3.0 + math.sqrt(5.0)))))
    a, b = alpha, beta
    return np.array([[-a, 0, b], [a, 0, b], [-1, -1, -1], [-1, -1, 1], [-1, 1, -1], [-1, 1, 1],
                     [1, -1, -1], [1, -1, 1], [1, 1, -1], [1, 1, 1], [b, a, 0], [b, -a, 0],
                     [-b, a, 0], [-b, -a, 0], [-a, 0, -b], [a, 0, -b], [0, b, a], [0, b, -a],
                     [0, -b, a], [0, -b, -a]], _f)


_DODEC = _dodec_vertices()
_PENTAGONS = [(0, 1, 9, 16, 5), (1, 0, 3, 18, 7), (1, 7, 11, 10, 9), (11, 7, 18, 19, 6),
              (8, 17, 16, 9, 10), (2, 14, 15, 6, 19), (2, 13, 12, 4, 14), (2, 19, 18, 3, 13),
              (3, 0, 5, 12, 13), (6, 15, 8, 10, 11), (4, 17, 8, 15, 14), (4, 12, 5, 16, 17)]


def _dodecahedron(mode):
    for a, b, c, d, e in _PENTAGONS:
        n0 = _normalize(_crossprod(_DODEC[a] - _DODEC[b], _DODEC[b] - _DODEC[c]))
        _gl.glBegin(mode)
        _gl.glNormal3f(*n0.astype(float))
        for k in (a, b, c, d, e):
            _gl.glVertex3f(*_DODEC[k].astype(float))
        _gl.glEnd()


def glutWireDodecahedron():
    _dodecahedron(E.GL_LINE_LOOP)


def glutSolidDodecahedron():
    _dodecahedron(E.GL_TRIANGLE_FAN)


def _unit(w):
    w = np.asarray(w, _f)
    l = _f(math.sqrt(float(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])))
    return w / l


def _drawtriangle(i, data, ndx, mode):
    """GLUT's drawtriangle -> subdivide (depth 1) -> recorditem(w1, w0, w2): the corners
    made unit length and drawn in the order x0, x2, x1, with the face normal of that order."""
    x0, x1, x2 = data[ndx[i][0]], data[ndx[i][1]], data[ndx[i][2]]
    # depth 1: w0 = x2, w1 = x0, w2 = x1 (0 * v + 1 * v sums are exact in float)
    w0, w1, w2 = _unit(x2), _unit(x0), _unit(x1)
    n1, n2, n3 = w1, w0, w2
    q1 = _normalize(_crossprod(n1 - n2, n2 - n3))
    _gl.glBegin(mode)
    _gl.glNormal3f(*q1.astype(float))
    for p in (n1, n2, n3):
        _gl.glVertex3f(*p.astype(float))
    _gl.glEnd()


_ODATA = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], _f)
_ONDEX = [(0, 4, 2), (1, 2, 4), (0, 3, 4), (1, 4, 3), (0, 2, 5), (1, 5, 2), (0, 5, 3), (1, 3, 5)]

_X, _Z = .525731112119133606, .850650808352039932
_IDATA = np.array([[-_X, 0, _Z], [_X, 0, _Z], [-_X, 0, -_Z], [_X, 0, -_Z], [0, _Z, _X], [0, _Z, -_X],
                   [0, -_Z, _X], [0, -_Z, -_X], [_Z, _X, 0], [-_Z, _X, 0], [_Z, -_X, 0], [-_Z, -_X, 0]], _f)
_INDEX = [(0, 4, 1), (0, 9, 4), (9, 5, 4), (4, 5, 8), (4, 8, 1), (8, 10, 1), (8, 3, 10), (5, 3, 8),
          (5, 2, 3), (2, 7, 3), (7, 10, 3), (7, 6, 10), (7, 11, 6), (11, 0, 6), (0, 1, 6), (6, 1, 10),
          (9, 0, 11), (9, 11, 2), (9, 2, 5), (7, 2, 11)]

_T = 1.73205080756887729
_TDATA = np.array([[_T, _T, _T], [_T, -_T, -_T], [-_T, _T, -_T], [-_T, -_T, _T]], _f)
_TNDEX = [(0, 1, 3), (2, 1, 0), (3, 2, 0), (1, 2, 3)]


def glutWireOctahedron():
    for i in range(7, -1, -1):
        _drawtriangle(i, _ODATA, _ONDEX, E.GL_LINE_LOOP)


def glutSolidOctahedron():
    for i in range(7, -1, -1):
        _drawtriangle(i, _ODATA, _ONDEX, E.GL_TRIANGLES)


def glutWireIcosahedron():
    for i in range(19, -1, -1):
        _drawtriangle(i, _IDATA, _INDEX, E.GL_LINE_LOOP)


def glutSolidIcosahedron():
    for i in range(19, -1, -1):
        _drawtriangle(i, _IDATA, _INDEX, E.GL_TRIANGLES)


def glutWireTetrahedron():
    for i in range(3, -1, -1):
        _drawtriangle(i, _TDATA, _TNDEX, E.GL_LINE_LOOP)


def glutSolidTetrahedron():
    for i in range(3, -1, -1):
        _drawtriangle(i, _TDATA, _TNDEX, E.GL_TRIANGLES)


# ---------------------------------------------------------------- teapot

# Rim, body, lid and bottom are reflected in x and y; handle and spout across y only.
TEAPOT_PATCHES = np.array([
    [102, 103, 104, 105, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],          # rim
    [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27],        # body
    [24, 25, 26, 27, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40],
    [96, 96, 96, 96, 97, 98, 99, 100, 101, 101, 101, 101, 0, 1, 2, 3],       # lid
    [0, 1, 2, 3, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117],
    [118, 118, 118, 118, 124, 122, 119, 121, 123, 126, 125, 120, 40, 39, 38, 37],  # bottom
    [41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56],        # handle
    [53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 28, 65, 66, 67],
    [68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83],        # spout
    [80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95]])

TEAPOT_POINTS = np.array([
    [0.2, 0, 2.7], [0.2, -0.112, 2.7], [0.112, -0.2, 2.7], [0, -0.2, 2.7], [1.3375, 0, 2.53125],
    [1.3375, -0.749, 2.53125], [0.749, -1.3375, 2.53125], [0, -1.3375, 2.53125],
    [1.4375, 0, 2.53125], [1.4375, -0.805, 2.53125], [0.805, -1.4375, 2.53125],
    [0, -1.4375, 2.53125], [1.5, 0, 2.4], [1.5, -0.84, 2.4], [0.84, -1.5, 2.4], [0, -1.5, 2.4],
    [1.75, 0, 1.875], [1.75, -0.98, 1.875], [0.98, -1.75, 1.875], [0, -1.75, 1.875],
    [2, 0, 1.35], [2, -1.12, 1.35], [1.12, -2, 1.35], [0, -2, 1.35], [2, 0, 0.9],
    [2, -1.12, 0.9], [1.12, -2, 0.9], [0, -2, 0.9], [-2, 0, 0.9], [2, 0, 0.45],
    [2, -1.12, 0.45], [1.12, -2, 0.45], [0, -2, 0.45], [1.5, 0, 0.225], [1.5, -0.84, 0.225],
    [0.84, -1.5, 0.225], [0, -1.5, 0.225], [1.5, 0, 0.15], [1.5, -0.84, 0.15],
    [0.84, -1.5, 0.15], [0, -1.5, 0.15], [-1.6, 0, 2.025], [-1.6, -0.3, 2.025],
    [-1.5, -0.3, 2.25], [-1.5, 0, 2.25], [-2.3, 0, 2.025], [-2.3, -0.3, 2.025],
    [-2.5, -0.3, 2.25], [-2.5, 0, 2.25], [-2.7, 0, 2.025], [-2.7, -0.3, 2.025],
    [-3, -0.3, 2.25], [-3, 0, 2.25], [-2.7, 0, 1.8], [-2.7, -0.3, 1.8], [-3, -0.3, 1.8],
    [-3, 0, 1.8], [-2.7, 0, 1.575], [-2.7, -0.3, 1.575], [-3, -0.3, 1.35], [-3, 0, 1.35],
    [-2.5, 0, 1.125], [-2.5, -0.3, 1.125], [-2.65, -0.3, 0.9375], [-2.65, 0, 0.9375],
    [-2, -0.3, 0.9], [-1.9, -0.3, 0.6], [-1.9, 0, 0.6], [1.7, 0, 1.425], [1.7, -0.66, 1.425],
    [1.7, -0.66, 0.6], [1.7, 0, 0.6], [2.6, 0, 1.425], [2.6, -0.66, 1.425], [3.1, -0.66, 0.825],
    [3.1, 0, 0.825], [2.3, 0, 2.1], [2.3, -0.25, 2.1], [2.4, -0.25, 2.025], [2.4, 0, 2.025],
    [2.7, 0, 2.4], [2.7, -0.25, 2.4], [3.3, -0.25, 2.4], [3.3, 0, 2.4], [2.8, 0, 2.475],
    [2.8, -0.25, 2.475], [3.525, -0.25, 2.49375], [3.525, 0, 2.49375], [2.9, 0, 2.475],
    [2.9, -0.15, 2.475], [3.45, -0.15, 2.5125], [3.45, 0, 2.5125], [2.8, 0, 2.4],
    [2.8, -0.15, 2.4], [3.2, -0.15, 2.4], [3.2, 0, 2.4], [0, 0, 3.15], [0.8, 0, 3.15],
    [0.8, -0.45, 3.15], [0.45, -0.8, 3.15], [0, -0.8, 3.15], [0, 0, 2.85], [1.4, 0, 2.4],
    [1.4, -0.784, 2.4], [0.784, -1.4, 2.4], [0, -1.4, 2.4], [0.4, 0, 2.55], [0.4, -0.224, 2.55],
    [0.224, -0.4, 2.55], [0, -0.4, 2.55], [1.3, 0, 2.55], [1.3, -0.728, 2.55],
    [0.728, -1.3, 2.55], [0, -1.3, 2.55], [1.3, 0, 2.4], [1.3, -0.728, 2.4], [0.728, -1.3, 2.4],
    [0, -1.3, 2.4], [0, 0, 0], [1.425, -0.798, 0], [1.5, 0, 0.075], [1.425, 0, 0],
    [0.798, -1.425, 0], [0, -1.5, 0.075], [0, -1.425, 0], [1.5, -0.84, 0.075],
    [0.84, -1.5, 0.075]], _f)


def teapot_control_patches():
    """The control-point grids GLUT hands to glMap2f, in its order: per patch i, p and q,
    and for the first six r and s. Each is (4 v, 4 u, 3) float32: control point p[j][k] is
    at offset j*12 + k*3 (ustride 3, vstride 12), so k runs along u and j along v."""
    out = []
    for i in range(10):
        idx = TEAPOT_PATCHES[i].reshape(4, 4)
        p = TEAPOT_POINTS[idx]
        q = TEAPOT_POINTS[idx[:, ::-1]] * _f([1, -1, 1])
        out += [p, q]
        if i < 6:
            out += [TEAPOT_POINTS[idx[:, ::-1]] * _f([-1, 1, 1]), TEAPOT_POINTS[idx] * _f([-1, -1, 1])]
    return out


def eval_patch_grid(patch, n):
    """Position, normal and texture coordinate at (u, v) = (a/n, b/n), a, b = 0..n, as GL's
    evaluators with GL_AUTO_NORMAL give them: arrays indexed [b (v), a (u)]."""
    from ..evaluators import patch_grid
    g = np.arange(n + 1) / n          # i * du + u1 with u1 = 0, du = 1 / n
    pos, nrm = patch_grid(patch.transpose(1, 0, 2), n)     # GLUT's points are [v][u]
    uu, vv = np.meshgrid(g, g)         # [b, a]: u = a / n, v = b / n
    tex = np.stack([uu, vv], axis=-1)  # GLUT's texture map is the bilinear (0,0),(1,0),(0,1),(1,1)
    return pos.astype(_f), nrm.astype(_f), tex.astype(_f)


def _eval_mesh(patch, n, mode):
    pos, nrm, tex = eval_patch_grid(patch, n)
    if mode == E.GL_FILL:
        for i in range(n):             # rows of v: QUAD_STRIP of (u_j, v_i), (u_j, v_i+1)
            v = np.stack([pos[i], pos[i + 1]], axis=1).reshape(-1, 3)
            nn = np.stack([nrm[i], nrm[i + 1]], axis=1).reshape(-1, 3)
            t = np.stack([tex[i], tex[i + 1]], axis=1).reshape(-1, 2)
            _q._emit(E.GL_QUAD_STRIP, v, nn, t)
    else:                              # GL_LINE: every row, then every column
        for i in range(n + 1):
            _q._emit(E.GL_LINE_STRIP, pos[i], nrm[i], tex[i])
        for j in range(n + 1):
            _q._emit(E.GL_LINE_STRIP, pos[:, j], nrm[:, j], tex[:, j])


def _teapot(grid, scale, mode):
    normalize_was = bool(_gl.glIsEnabled(E.GL_NORMALIZE))
    _gl.glEnable(E.GL_NORMALIZE)
    _gl.glPushMatrix()
    _gl.glRotatef(270.0, 1.0, 0.0, 0.0)
    _gl.glScalef(0.5 * scale, 0.5 * scale, 0.5 * scale)
    _gl.glTranslatef(0.0, 0.0, -1.5)
    for patch in teapot_control_patches():
        _eval_mesh(patch, grid, mode)
    _gl.glPopMatrix()
    if not normalize_was:
        _gl.glDisable(E.GL_NORMALIZE)


def glutSolidTeapot(scale):
    _teapot(7, float(scale), E.GL_FILL)


def glutWireTeapot(scale):
    _teapot(10, float(scale), E.GL_LINE)


__all__ = sorted(n for n in dir() if n.startswith("glut"))
