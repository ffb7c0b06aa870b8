"""GLU quadrics, emitting what Mesa's libGLU (src/libutil/quad.c, SGI's code) emits.

Every quadric is drawn through the public immediate-mode calls (glBegin, glNormal3f,
glTexCoord2f, glVertex3f, glEnd) in the order the C code makes them, so a display list
being compiled records them and silhouettes match libGLU's pixel for pixel.

Precision: libGLU keeps its caches, radii and products in GLfloat while some
intermediates are double (an angle is computed in double and stored as float; sin/cos of
that float are taken in double). The arrays below are built with numpy in exactly those
types (`_f` rounds to float32 where C assigns to a GLfloat; float32 * float32 products stay
float32 as in C), so the vertices handed to glVertex3f are libGLU's bit for bit.

Where libGLU reads uninitialised memory (normals of GLU_FLAT quadrics drawn as GLU_POINT or
GLU_SILHOUETTE use the "smooth" normal cache that was never filled; the south-pole normal
of a smooth sphere indexes the slice cache with `stacks`), we fill the cache anyway and use
its defined values: those normals are garbage in C and implementation-defined here.

Errors go, as in libGLU, only to the GLU_ERROR callback of the quadric (never to
glGetError): GLU_INVALID_ENUM for a bad style/normal/orientation, GLU_INVALID_VALUE for a
negative radius or too few slices/stacks/loops, and the call then draws nothing.
"""
import math

import numpy as np

from . import enums as E
from . import gl as _gl

GLU_SMOOTH = 100000
GLU_FLAT = 100001
GLU_NONE = 100002
GLU_POINT = 100010
GLU_LINE = 100011
GLU_FILL = 100012
GLU_SILHOUETTE = 100013
GLU_OUTSIDE = 100020
GLU_INSIDE = 100021
GLU_ERROR = 100103
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_OUT_OF_MEMORY = 100902

_CACHE_SIZE = 240      # libGLU clamps slices (and a sphere's stacks) to CACHE_SIZE - 1
_PI = 3.14159265358979323846
_f = np.float32
_d = np.float64


class GLUquadric:
    """libGLU's `struct GLUquadric`, with its defaults from gluNewQuadric."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.textureCoords = False
        self.orientation = GLU_OUTSIDE
        self.drawStyle = GLU_FILL
        self.errorCallback = None


GLUquadricObj = GLUquadric


def gluNewQuadric():
    return GLUquadric()


def gluDeleteQuadric(qobj):
    pass  # garbage collection frees it


def _error(qobj, which):
    if qobj.errorCallback is not None:
        qobj.errorCallback(which)


def gluQuadricCallback(qobj, which, fn):
    if which != GLU_ERROR:
        _error(qobj, GLU_INVALID_ENUM)
        return
    qobj.errorCallback = fn


def gluQuadricNormals(qobj, normals):
    if normals not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        _error(qobj, GLU_INVALID_ENUM)
        return
    qobj.normals = normals


def gluQuadricTexture(qobj, textureCoords):
    qobj.textureCoords = bool(textureCoords)


def gluQuadricOrientation(qobj, orientation):
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        _error(qobj, GLU_INVALID_ENUM)
        return
    qobj.orientation = orientation


def gluQuadricDrawStyle(qobj, drawStyle):
    if drawStyle not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        _error(qobj, GLU_INVALID_ENUM)
        return
    qobj.drawStyle = drawStyle


# ---------------------------------------------------------------- emission

def _emit(mode, verts, normals=None, texcoords=None, nmask=None, begin=True):
    """One glBegin(mode) .. glEnd() block: before vertex k, glNormal3f(normals[k]) (if
    normals is given and nmask[k]), then glTexCoord2f(texcoords[k]) (if given), then
    glVertex3f(verts[k]). Arrays are float32 (n, 3) / (n, 2); values go to GL as floats."""
    v = np.asarray(verts, _f).astype(float).tolist()
    n = None if normals is None else np.asarray(normals, _f).astype(float).tolist()
    t = None if texcoords is None else np.asarray(texcoords, _f).astype(float).tolist()
    m = None if nmask is None else list(nmask)
    glNormal3f, glTexCoord2f, glVertex3f = _gl.glNormal3f, _gl.glTexCoord2f, _gl.glVertex3f
    if begin:
        _gl.glBegin(mode)
    for k, p in enumerate(v):
        if n is not None and (m is None or m[k]):
            glNormal3f(*n[k])
        if t is not None:
            glTexCoord2f(*t[k])
        glVertex3f(*p)
    if begin:
        _gl.glEnd()


def _sincos(angles):
    """float32 sin and cos of float32 angles, taken in double as libGLU's SIN/COS are."""
    a = [float(x) for x in angles]
    return (np.array([math.sin(x) for x in a], _d), np.array([math.cos(x) for x in a], _d))


def _ratio(num, den):
    """C's `(float) num / den` with int den: a float32 division."""
    return _f(num) / _f(den)


def _xyz(x, y, z):
    n = max(np.size(x), np.size(y), np.size(z))
    out = np.empty((n, 3), _f)
    out[:, 0], out[:, 1], out[:, 2] = x, y, z
    return out


def _st(s, t):
    n = max(np.size(s), np.size(t))
    out = np.empty((n, 2), _f)
    out[:, 0], out[:, 1] = s, t
    return out


# ---------------------------------------------------------------- gluCylinder

def gluCylinder(qobj, baseRadius, topRadius, height, slices, stacks):
    slices, stacks = int(slices), int(stacks)
    baseRadius, topRadius, height = float(baseRadius), float(topRadius), float(height)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or baseRadius < 0.0 or topRadius < 0.0 or height < 0.0:
        _error(qobj, GLU_INVALID_VALUE)
        return
    deltaRadius = _f(baseRadius - topRadius)
    length = _f(math.sqrt(float(deltaRadius * deltaRadius) + height * height))
    if length == 0.0:
        _error(qobj, GLU_INVALID_VALUE)
        return
    zNormal = deltaRadius / length
    xyNormalRatio = float(_f(height / float(length)))
    sign = 1.0 if qobj.orientation == GLU_OUTSIDE else -1.0

    i = np.arange(slices, dtype=_d)
    s, c = _sincos(_f(2 * _PI * i / slices))
    sinCache = np.append(_f(s), _f(s[0]))
    cosCache = np.append(_f(c), _f(c[0]))
    sinCache2 = np.append(_f(sign * xyNormalRatio * s), _f(sign * xyNormalRatio * s[0]))
    cosCache2 = np.append(_f(sign * xyNormalRatio * c), _f(sign * xyNormalRatio * c[0]))
    s3, c3 = _sincos(_f(2 * _PI * (i - 0.5) / slices))
    sinCache3 = np.append(_f(sign * xyNormalRatio * s3), _f(sign * xyNormalRatio * s3[0]))
    cosCache3 = np.append(_f(sign * xyNormalRatio * c3), _f(sign * xyNormalRatio * c3[0]))

    normals, style, tex = qobj.normals, qobj.drawStyle, qobj.textureCoords
    outside = qobj.orientation == GLU_OUTSIDE
    ii = np.arange(slices + 1)
    s_tex = _f(1) - _ratio(ii, slices)            # 1 - (float) i / slices

    def ring_z(j):                                # zLow and radiusLow of stack line j
        z = _f(j * height / stacks)
        r = _f(baseRadius - float(deltaRadius * _ratio(j, stacks)))
        return z, r

    def face_normals(z):                          # the normal of a ring, per vertex
        if normals == GLU_FLAT:
            return _xyz(sinCache3, cosCache3, z)
        if normals == GLU_SMOOTH:
            return _xyz(sinCache2, cosCache2, z)
        return None

    if style == GLU_FILL:
        for j in range(stacks):
            zLow, radiusLow = ring_z(j)
            zHigh, radiusHigh = ring_z(j + 1)
            low = _xyz(radiusLow * sinCache, radiusLow * cosCache, zLow)
            high = _xyz(radiusHigh * sinCache, radiusHigh * cosCache, zHigh)
            t_low = _st(s_tex, _ratio(j, stacks))
            t_high = _st(s_tex, _ratio(j + 1, stacks))
            first, second = (low, high) if outside else (high, low)
            tf, ts = (t_low, t_high) if outside else (t_high, t_low)
            v = np.stack([first, second], axis=1).reshape(-1, 3)
            t = np.stack([tf, ts], axis=1).reshape(-1, 2) if tex else None
            n = face_normals(zNormal)
            nm = None
            if n is not None:
                n = np.repeat(n, 2, axis=0)
                nm = np.tile([True, False], slices + 1)   # one glNormal per pair
            _emit(E.GL_QUAD_STRIP, v, n, t, nm)
    elif style == GLU_POINT:
        _gl.glBegin(E.GL_POINTS)
        jj = np.arange(stacks + 1)
        zs = _f(jj * height / stacks)
        rs = _f(baseRadius - (deltaRadius * _ratio(jj, stacks)).astype(_d))
        for k in range(slices):
            v = _xyz(rs * sinCache[k], rs * cosCache[k], zs)
            n = None
            if normals in (GLU_FLAT, GLU_SMOOTH):
                n = np.repeat(_xyz(sinCache2[k], cosCache2[k], zNormal), stacks + 1, axis=0)
            nm = np.arange(stacks + 1) == 0
            t = _st(s_tex[k], _ratio(jj, stacks)) if tex else None
            _emit(None, v, n, t, nm, begin=False)
        _gl.glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += list(range(0, stacks + 1, stacks))      # SILHOUETTE part (LINE falls through)
        for j in rings:
            zLow, radiusLow = ring_z(j)
            v = _xyz(radiusLow * sinCache, radiusLow * cosCache, zLow)
            t = _st(s_tex, _ratio(j, stacks)) if tex else None
            _emit(E.GL_LINE_STRIP, v, face_normals(zNormal), t)
        jj = np.arange(stacks + 1)
        zs = _f(jj * height / stacks)
        rs = _f(baseRadius - (deltaRadius * _ratio(jj, stacks)).astype(_d))
        for k in range(slices):
            if normals in (GLU_FLAT, GLU_SMOOTH):
                _gl.glNormal3f(float(sinCache2[k]), float(cosCache2[k]), 0.0)
            v = _xyz(rs * sinCache[k], rs * cosCache[k], zs)
            t = _st(s_tex[k], _ratio(jj, stacks)) if tex else None
            _emit(E.GL_LINE_STRIP, v, None, t)


# ---------------------------------------------------------------- gluDisk, gluPartialDisk

def gluDisk(qobj, innerRadius, outerRadius, slices, loops):
    gluPartialDisk(qobj, innerRadius, outerRadius, slices, loops, 0.0, 360.0)


def gluPartialDisk(qobj, innerRadius, outerRadius, slices, loops, startAngle, sweepAngle):
    slices, loops = int(slices), int(loops)
    innerRadius, outerRadius = float(innerRadius), float(outerRadius)
    startAngle, sweepAngle = float(startAngle), float(sweepAngle)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outerRadius <= 0.0 or innerRadius < 0.0 or innerRadius > outerRadius:
        _error(qobj, GLU_INVALID_VALUE)
        return
    if sweepAngle < -360.0:
        sweepAngle = 360.0
    if sweepAngle > 360.0:
        sweepAngle = 360.0
    if sweepAngle < 0:
        startAngle += sweepAngle
        sweepAngle = -sweepAngle
    full = sweepAngle == 360.0
    slices2 = slices if full else slices + 1
    deltaRadius = _f(outerRadius - innerRadius)

    angleOffset = float(_f(startAngle / 180.0 * _PI))
    i = np.arange(slices + 1, dtype=_d)
    s, c = _sincos(_f(angleOffset + ((_PI * sweepAngle) / 180.0) * i / slices))
    sinCache, cosCache = _f(s), _f(c)
    if full:
        sinCache[slices], cosCache[slices] = sinCache[0], cosCache[0]

    outside = qobj.orientation == GLU_OUTSIDE
    tex = qobj.textureCoords
    if qobj.normals in (GLU_FLAT, GLU_SMOOTH):
        _gl.glNormal3f(0.0, 0.0, 1.0 if outside else -1.0)

    def radius(j):                                # radiusLow of loop j (j may be an array)
        return _f(outerRadius - (deltaRadius * _ratio(j, loops)).astype(_d))

    def texr(r):                                  # texLow = radiusLow / outerRadius / 2
        return _f(np.asarray(r, _d) / outerRadius / 2)

    def tc(tr, k=slice(None)):                    # texLow * sinCache[i] + 0.5
        return _st(_f((tr * sinCache[k]).astype(_d) + 0.5), _f((tr * cosCache[k]).astype(_d) + 0.5))

    ring = np.zeros(slices + 1, _f)
    style = qobj.drawStyle
    if style == GLU_FILL:
        if innerRadius == 0.0:
            finish = loops - 1
            radiusLow = radius(loops - 1)
            texLow = texr(radiusLow)
            v = _xyz(radiusLow * sinCache, radiusLow * cosCache, ring)
            t = tc(texLow)
            if outside:
                v, t = v[::-1], t[::-1]
            v = np.vstack([np.zeros((1, 3), _f), v])
            t = np.vstack([np.full((1, 2), 0.5, _f), t]) if tex else None
            _emit(E.GL_TRIANGLE_FAN, v, None, t)
        else:
            finish = loops
        for j in range(finish):
            radiusLow, radiusHigh = radius(j), radius(j + 1)
            texLow, texHigh = texr(radiusLow), texr(radiusHigh)
            low = _xyz(radiusLow * sinCache, radiusLow * cosCache, ring)
            high = _xyz(radiusHigh * sinCache, radiusHigh * cosCache, ring)
            tl, th = tc(texLow), tc(texHigh)
            first, second = (low, high) if outside else (high, low)
            tf, ts = (tl, th) if outside else (th, tl)
            v = np.stack([first, second], axis=1).reshape(-1, 3)
            t = np.stack([tf, ts], axis=1).reshape(-1, 2) if tex else None
            _emit(E.GL_QUAD_STRIP, v, None, t)
    elif style == GLU_POINT:
        jj = np.arange(loops + 1)
        rs = radius(jj)
        trs = texr(rs)
        _gl.glBegin(E.GL_POINTS)
        for k in range(slices2):
            v = _xyz(rs * sinCache[k], rs * cosCache[k], 0.0)
            t = _st(_f((trs * sinCache[k]).astype(_d) + 0.5), _f((trs * cosCache[k]).astype(_d) + 0.5)) \
                if tex else None
            _emit(None, v, None, t, begin=False)
        _gl.glEnd()
    elif style == GLU_LINE:
        if innerRadius == outerRadius:
            v = _xyz(_f(innerRadius * sinCache.astype(_d)), _f(innerRadius * cosCache.astype(_d)), ring)
            t = _st(_f((sinCache / _f(2)).astype(_d) + 0.5), _f((cosCache / _f(2)).astype(_d) + 0.5)) \
                if tex else None
            _emit(E.GL_LINE_STRIP, v, None, t)
            return
        for j in range(loops + 1):
            radiusLow = radius(j)
            v = _xyz(radiusLow * sinCache, radiusLow * cosCache, ring)
            _emit(E.GL_LINE_STRIP, v, None, tc(texr(radiusLow)) if tex else None)
        _radial_lines(range(slices2), radius, texr, sinCache, cosCache, loops, tex)
    elif style == GLU_SILHOUETTE:
        if sweepAngle < 360.0:
            _radial_lines(range(0, slices + 1, slices), radius, texr, sinCache, cosCache, loops, tex)
        for j in range(0, loops + 1, loops):
            radiusLow = radius(j)
            v = _xyz(radiusLow * sinCache, radiusLow * cosCache, ring)
            _emit(E.GL_LINE_STRIP, v, None, tc(texr(radiusLow)) if tex else None)
            if innerRadius == outerRadius:
                break


def _radial_lines(which, radius, texr, sinCache, cosCache, loops, tex):
    """The line strips from the outer to the inner radius along slice angle k."""
    rs = radius(np.arange(loops + 1))
    trs = texr(rs)
    for k in which:
        v = _xyz(rs * sinCache[k], rs * cosCache[k], 0.0)
        t = _st(_f((trs * sinCache[k]).astype(_d) + 0.5), _f((trs * cosCache[k]).astype(_d) + 0.5)) \
            if tex else None
        _emit(E.GL_LINE_STRIP, v, None, t)


# ---------------------------------------------------------------- gluSphere

def gluSphere(qobj, radius, slices, stacks):
    slices, stacks, radius = int(slices), int(stacks), float(radius)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        _error(qobj, GLU_INVALID_VALUE)
        return
    sign = 1.0 if qobj.orientation == GLU_OUTSIDE else -1.0
    outside = qobj.orientation == GLU_OUTSIDE
    normals, tex, style = qobj.normals, qobj.textureCoords, qobj.drawStyle

    i = np.arange(slices, dtype=_d)
    s, c = _sincos(_f(2 * _PI * i / slices))
    sin1a = np.append(_f(s), _f(s[0]))
    cos1a = np.append(_f(c), _f(c[0]))
    sin2a, cos2a = sin1a, cos1a
    jb = np.arange(stacks + 1, dtype=_d)
    s, c = _sincos(_f(_PI * jb / stacks))
    sin2b, cos2b = _f(sign * s), _f(sign * c)
    sin1b, cos1b = _f(radius * s), _f(radius * c)
    sin1b[0] = 0          # "Make sure it comes to a point"
    sin1b[stacks] = 0
    s, c = _sincos(_f(2 * _PI * (i - 0.5) / slices))
    sin3a = np.append(_f(s), _f(s[0]))
    cos3a = np.append(_f(c), _f(c[0]))
    s, c = _sincos(_f(_PI * (jb - 0.5) / stacks))
    sin3b, cos3b = _f(sign * s), _f(sign * c)

    ii = np.arange(slices + 1)
    s_tex = _f(1) - _ratio(ii, slices)

    if style == GLU_FILL:
        if not tex:
            start, finish = 1, stacks - 1
            # North cap (the j == 0 iteration) as a fan.
            sintemp2, zHigh = sin1b[1], cos1b[1]
            s3 = c3 = _f(0)
            if normals == GLU_FLAT:
                s3, c3 = sin3b[1], cos3b[1]
            elif normals == GLU_SMOOTH:
                s3, c3 = sin2b[1], cos2b[1]
                _gl.glNormal3f(float(sin2a[0] * sin2b[0]), float(cos2a[0] * sin2b[0]), float(cos2b[0]))
            _cap(radius, sintemp2, zHigh, s3, c3, normals, outside, sin1a, cos1a, sin2a, cos2a,
                 sin3a, cos3a, slices)
            # South cap (the j == stacks - 1 iteration).
            sintemp2, zHigh = sin1b[stacks - 1], cos1b[stacks - 1]
            if normals == GLU_FLAT:
                s3, c3 = sin3b[stacks], cos3b[stacks]
            elif normals == GLU_SMOOTH:
                s3, c3 = sin2b[stacks - 1], cos2b[stacks - 1]
                # libGLU indexes the slice cache with `stacks` (out of range if stacks > slices).
                k = stacks if stacks <= slices else 0
                _gl.glNormal3f(float(sin2a[k] * sin2b[stacks]), float(cos2a[k] * sin2b[stacks]),
                               float(cos2b[stacks]))
            _cap(-radius, sintemp2, zHigh, s3, c3, normals, not outside, sin1a, cos1a, sin2a, cos2a,
                 sin3a, cos3a, slices)
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            zLow, zHigh = cos1b[j], cos1b[j + 1]
            sintemp1, sintemp2 = sin1b[j], sin1b[j + 1]
            hi = _xyz(sintemp2 * sin1a, sintemp2 * cos1a, zHigh)
            lo = _xyz(sintemp1 * sin1a, sintemp1 * cos1a, zLow)
            t_hi = _st(s_tex, _f(1) - _ratio(j + 1, stacks))
            t_lo = _st(s_tex, _f(1) - _ratio(j, stacks))
            first, second = (hi, lo) if outside else (lo, hi)
            tf, ts = (t_hi, t_lo) if outside else (t_lo, t_hi)
            n = nm = None
            if normals == GLU_SMOOTH:
                if outside:
                    s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
                n = np.stack([_xyz(sin2a * s3, cos2a * s3, c3), _xyz(sin2a * s4, cos2a * s4, c4)],
                             axis=1).reshape(-1, 3)
            elif normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
                n = np.repeat(_xyz(sin3a * s4, cos3a * s4, c4), 2, axis=0)
                nm = np.tile([False, True], slices + 1)    # only the second vertex of a pair
            v = np.stack([first, second], axis=1).reshape(-1, 3)
            t = np.stack([tf, ts], axis=1).reshape(-1, 2) if tex else None
            _emit(E.GL_QUAD_STRIP, v, n, t, nm)
    elif style == GLU_POINT:
        _gl.glBegin(E.GL_POINTS)
        for j in range(stacks + 1):
            sintemp1, costemp1 = sin1b[j], cos1b[j]
            v = _xyz(sintemp1 * sin1a[:slices], sintemp1 * cos1a[:slices], costemp1)
            n = None
            if normals in (GLU_FLAT, GLU_SMOOTH):
                n = _xyz(sin2a[:slices] * sin2b[j], cos2a[:slices] * sin2b[j], cos2b[j])
            t = _st(s_tex[:slices], _f(1) - _ratio(j, stacks)) if tex else None
            _emit(None, v, n, t, begin=False)
        _gl.glEnd()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            sintemp1, costemp1 = sin1b[j], cos1b[j]
            n = None
            if normals == GLU_FLAT:
                n = _xyz(sin3a * sin2b[j], cos3a * sin2b[j], cos2b[j])
            elif normals == GLU_SMOOTH:
                n = _xyz(sin2a * sin2b[j], cos2a * sin2b[j], cos2b[j])
            t = _st(s_tex, _f(1) - _ratio(j, stacks)) if tex else None
            _emit(E.GL_LINE_STRIP, _xyz(sintemp1 * sin1a, sintemp1 * cos1a, costemp1), n, t)
        jj = np.arange(stacks + 1)
        for k in range(slices):
            sintemp1, costemp1 = sin1a[k], cos1a[k]
            n = None
            if normals == GLU_FLAT:
                n = _xyz(sin2a[k] * sin3b, cos2a[k] * sin3b, cos3b)
            elif normals == GLU_SMOOTH:
                n = _xyz(sin2a[k] * sin2b, cos2a[k] * sin2b, cos2b)
            t = _st(s_tex[k], _f(1) - _ratio(jj, stacks)) if tex else None
            _emit(E.GL_LINE_STRIP, _xyz(sintemp1 * sin1b, costemp1 * sin1b, cos1b), n, t)


def _cap(apex_z, sintemp2, zHigh, s3, c3, normals, descending, sin1a, cos1a, sin2a, cos2a,
         sin3a, cos3a, slices):
    """A pole of a sphere as a triangle fan. `descending`: the ring runs i = slices .. 0 (the
    north cap outside, the south cap inside); then a flat normal is sinCache3a[i+1] and none
    is given before the first ring vertex, otherwise it is sinCache3a[i]."""
    order = np.arange(slices, -1, -1) if descending else np.arange(slices + 1)
    v = _xyz(sintemp2 * sin1a[order], sintemp2 * cos1a[order], zHigh)
    n = nm = None
    if normals == GLU_SMOOTH:
        n = _xyz(sin2a[order] * s3, cos2a[order] * s3, c3)
    elif normals == GLU_FLAT:
        if descending:
            k = np.minimum(order + 1, slices)
            n = _xyz(sin3a[k] * s3, cos3a[k] * s3, c3)
            nm = order != slices
        else:
            n = _xyz(sin3a[order] * s3, cos3a[order] * s3, c3)
    _gl.glBegin(E.GL_TRIANGLE_FAN)
    _gl.glVertex3f(0.0, 0.0, float(_f(apex_z)))
    _emit(None, v, n, None, nm, begin=False)
    _gl.glEnd()


__all__ = sorted(n for n in dir() if n.startswith(("glu", "GLU_", "GLUquadric")))
