"""shadowfun.py: GLUT 3.7.6's progs/advanced/shadowfun.c ported from C, function for function.

Source: GLUT 3.7.6 progs/advanced/shadowfun.c, as kept in mavlink/qgroundcontrol,
lib/glut-3.7.6/progs/advanced/shadowfun.c.

    Copyright (c) Mark J. Kilgard, 1997.
    This program is freely distributable without licensing fees and is provided without
    guarantee or warrantee expressed or implied. This program is -not- in the public
    domain.

The seed's stenciled shadow volume with a silhouette: the shadowing object is rendered in
GL_FEEDBACK mode from the light; the GLU 1.2 tessellator (GLU_TESS_BOUNDARY_ONLY, nonzero
winding) merges the returned polygons into the outline loops of the object's shadow; each
loop becomes a fan from the light, and the stencil bit is INVERTed by every volume face in
front of the scene (parity), so the scene is drawn again without the light where it is odd.

Differences from the C program, all forced by Python:
  - The memory pool of the combine callback (combineList, excessList, malloc/realloc) is
    not needed: combine returns a new [x, y] list, which the tessellator keeps alive.
    ShadowVolumeMemoryPool and ShadowVolumeState keep the fields that carry meaning
    (refcnt, tess, viewScale, combineNext; shadowProjectionDistance, extentScale, saveFirst,
    firstVertex).
  - Feedback follows PyOpenGL: glFeedbackBuffer(size, GL_2D) returns the buffer,
    glRenderMode(GL_RENDER) returns the parsed records, (token, vertex, ...) with
    vertex.vertex the window x and y, and an overflow raises GLError(GL_STACK_OVERFLOW)
    where C gets -1. processFeedback(records, svs) therefore walks records, not floats.
    The "RealityEngine workaround" (retry when exactly the guessed size came back) needs
    the value count, which the records do not carry; it is left out.
  - The static locals of svsGenerateShadowVolume (feedbackBuffer, bufferSize) and of
    renderShadowingObject (the display list names) are module globals.
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/shadowfun.py [-geometry WxH]   (writes out/shadowfun.png). The object
spins and the light swings in the idle callback; menu values: 0 torus, 1 cube, 2 sphere,
3 icosahedron, 4 double torus, 5 step rotate, 6 2D shadow boundary, 7 without shadow,
8 without light, 9 front shadow volume, 10 back shadow volume, 11 with shadow,
12 light source view, 13 normal view, 14 spin, 15 swing, 16 stop, 666 quit;
GLEMU_KEYS="menu:16 menu:6" stops the motion and shows the silhouette (docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""

# THIS PROGRAM REQUIRES GLU 1.2. If you have IRIX 5.3, you need patch 1449
# (the IRIX 5.3 GLU 1.2 functionality patch) or its successor to use this
# program.  GLU 1.2 is standard on IRIX 6.2 and later.

# This program demonstrates a light source and object of arbitrary geometry
# casing a shadow on arbitary geometry.  The program uses OpenGL's feedback,
# stencil, and boundary tessellation support.

import sys
from math import acos, asin, cos, pi as M_PI, sqrt

from glemu import *

uniquePassThroughValue = 34567.0


def SmallerOf(a, b):
    return a if a < b else b


stencilBits = 0

# Display list names.
# Display lists should start at 1, not 0.
(DL_BALL, DL_CONE, DL_LIGHT, DL_SHADOW_VOLUME, DL_SPHERE,
 DL_ICO, DL_TORUS, DL_CUBE, DL_SHADOW_VOLUME_TOP, DL_BASE_SHADOW_VOLUME) = range(1, 11)

# Menu option names.
# Important for objectMaxRadius array that the shape enums appear first in
# this list.
(M_TORUS, M_CUBE, M_SPHERE, M_ICO, M_DOUBLE_TORUS, M_ANGLE, M_BOUNDARY,
 M_NO_SHADOW, M_NO_LIGHT, M_FRONT_VOLUME, M_BACK_VOLUME, M_SHADOW,
 M_LIGHT_SOURCE_VIEW, M_NORMAL_VIEW, M_SPIN, M_SWING, M_STOP) = range(17)

# Coordinates.
X, Y, Z = range(3)

TEXDIM = 64

shape = 0
maxRadius = 0.0
renderMode = M_SHADOW
view = M_NORMAL_VIEW
renderBoundary = 0
angle = 0.0
frontFace = 1
rotatingObject = 1
swingingLight = 1
swingTime = M_PI / 2.0

lightDiffuse = [1.0, 0.0, 0.0, 1.0]
lightPos = [60.0, 50.0, -350.0, 1.0]
objectPos = [40.0, 30.0, -360.0, 1.0]
sceneEyePos = [0.0, 0.0, 0.0, 0.0]


class ShadowVolumeMemoryPool:
    def __init__(self):
        # Reference count because ShadowVolumeMemoryPool's can be shared between
        # multiple ShadowVolumeState's.
        self.refcnt = 0
        self.tess = None
        self.viewScale = 0.0
        # Vertices made by the GLU tessellator's combine callback in this polygon.
        self.combineNext = 0


class ShadowVolumeState:
    def __init__(self):
        self.pool = None
        self.shadowProjectionDistance = 0.0
        self.extentScale = 0.0
        # Scratch variables used during GLU tessellator callbacks.
        self.saveFirst = 0
        self.firstVertex = None


svs = None


def begin(type, svs):
    assert type == GL_LINE_LOOP
    if renderBoundary:
        glBegin(type)
    else:
        svs.saveFirst = 1
        glBegin(GL_TRIANGLE_FAN)
        glColor3f(0, 1, 0)
        glVertex3f(0.0, 0.0, 0.0)


def vertex(data, svs):
    v = data

    if renderBoundary:
        glVertex2fv(v)
    else:
        if svs.saveFirst:
            svs.firstVertex = v
            svs.saveFirst = 0
        glColor3f(0, 0, 1)
        glVertex3f(svs.extentScale * v[X], svs.extentScale * v[Y],
                   svs.shadowProjectionDistance)


def end(svs):
    if not renderBoundary:
        glColor3f(0, 0, 1)
        glVertex3f(svs.extentScale * svs.firstVertex[X], svs.extentScale * svs.firstVertex[Y],
                   svs.shadowProjectionDistance)
    glEnd()


def combine(coords, d, w, svs):
    pool = svs.pool
    newCoords = [coords[0], coords[1]]
    pool.combineNext += 1
    return newCoords


def error(errno):
    print("ERROR: %s" % gluErrorString(errno))


def processFeedback(records, svs):
    pool = svs.pool

    pool.combineNext = 0

    watchingForEyePos = 0
    eyeLoc = None

    glColor3f(1, 1, 1)
    gluTessBeginPolygon(pool.tess, svs)
    for record in records:
        token = record[0]
        if token == GL_POLYGON_TOKEN:
            vertices = record[1:]
            nvertices = len(vertices)
            assert nvertices >= 3
            gluTessBeginContour(pool.tess)
            for loc in vertices:
                v = [float(loc.vertex[0]), float(loc.vertex[1]), 0.0]
                gluTessVertex(pool.tess, v, loc.vertex)
            gluTessEndContour(pool.tess)
        elif token == GL_PASS_THROUGH_TOKEN:
            passThroughToken = record[1]
            if passThroughToken == uniquePassThroughValue:
                watchingForEyePos = not watchingForEyePos
            else:
                # Ignore everything else.
                print("ERROR: Unexpected feedback token 0x%x (%d)." % (token, token), file=sys.stderr)
        elif token == GL_POINT_TOKEN:
            if watchingForEyePos:
                print("WARNING: Eye point possibly within the shadow volume.", file=sys.stderr)
                print("         Program should be improved to handle this.", file=sys.stderr)
                # XXX Write code to handle this case.  You would need to determine
                # if the point was instead any of the returned boundary polyons.
                # Once you found that you were really in the clipping volume, then I
                # haven't quite thought about what you do.
                eyeLoc = record[1].vertex
                watchingForEyePos = 0
            else:
                # Ignore everything else.
                print("ERROR: Unexpected feedback token 0x%x (%d)." % (token, token), file=sys.stderr)
        else:
            # Ignore everything else.
            print("ERROR: Unexpected feedback token 0x%x (%d)." % (token, token), file=sys.stderr)
    gluTessEndPolygon(pool.tess)

    if eyeLoc is not None and renderBoundary:
        glColor3f(0, 1, 0)
        glPointSize(7.0)
        glBegin(GL_POINTS)
        glVertex2fv(eyeLoc)
        glEnd()


def vdot(v1, v2):
    """Three element vector dot product."""
    return v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2]


def vcross(v1, v2, cross):
    """Three element vector cross product."""
    assert v1 is not cross and v2 is not cross
    cross[0] = (v1[1] * v2[2]) - (v1[2] * v2[1])
    cross[1] = (v1[2] * v2[0]) - (v1[0] * v2[2])
    cross[2] = (v1[0] * v2[1]) - (v1[1] * v2[0])


def svsFreeShadowVolumeState(svs):
    if svs.pool:
        svs.pool.refcnt -= 1
        if svs.pool.refcnt == 0:
            if svs.pool.tess:
                gluDeleteTess(svs.pool.tess)
                svs.pool.tess = None


def svsCreateShadowVolumeState(shadowProjectionDistance, shareSVS):
    svs = ShadowVolumeState()
    svs.pool = None

    if shareSVS is None:
        pool = ShadowVolumeMemoryPool()
        pool.refcnt = 1
        pool.combineNext = 0
        pool.tess = None
        svs.pool = pool

        tess = gluNewTess()
        if tess is None:
            svsFreeShadowVolumeState(svs)
            return None
        gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE)
        gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO)
        gluTessCallback(tess, GLU_TESS_BEGIN_DATA, begin)
        gluTessCallback(tess, GLU_TESS_VERTEX_DATA, vertex)
        gluTessCallback(tess, GLU_TESS_COMBINE_DATA, combine)
        gluTessCallback(tess, GLU_TESS_END_DATA, end)
        gluTessCallback(tess, GLU_TESS_ERROR, error)
        pool.tess = tess
    else:
        pool = shareSVS.pool
        pool.refcnt += 1

    svs.pool = pool
    svs.shadowProjectionDistance = shadowProjectionDistance

    return svs


_unit = [0.0, 0.0, 1.0]   # svsGenerateShadowVolume's static locals
feedbackBuffer = None
bufferSize = 0


def svsGenerateShadowVolume(svs, renderFunc, feedbackBufferSizeGuess, maxRadius,
                            lightPos, objectPos, eyePos):
    global feedbackBuffer, bufferSize
    unit = _unit
    axis, lightDelta, eyeDelta = [0.0] * 3, [0.0] * 3, [0.0] * 3

    if svs.pool.viewScale == 0.0:
        maxViewSize = glGetFloatv(GL_MAX_VIEWPORT_DIMS)
        print("max viewport = %gx%g" % (maxViewSize[0], maxViewSize[1]))
        svs.pool.viewScale = SmallerOf(maxViewSize[0], maxViewSize[1]) / 2.0
    viewScale = svs.pool.viewScale

    if bufferSize > feedbackBufferSizeGuess:
        feedbackBufferSizeGuess = bufferSize
    # Calculate the light's distance from the object being shadowed.
    lightDelta[X] = objectPos[X] - lightPos[X]
    lightDelta[Y] = objectPos[Y] - lightPos[Y]
    lightDelta[Z] = objectPos[Z] - lightPos[Z]
    lightDistance = sqrt(lightDelta[X] * lightDelta[X] +
                         lightDelta[Y] * lightDelta[Y] + lightDelta[Z] * lightDelta[Z])

    # Determine the appropriate field of view.  We want to use as narrow a
    # field of view as possible to not waste resolution, but not narrower than
    # the object.  Add 50% extra slop.
    fieldOfViewRatio = maxRadius / lightDistance
    if fieldOfViewRatio > 0.99:
        print("WARNING: Clamping FOV to 164 degrees for determining shadow boundary.", file=sys.stderr)
        print("         Light distance = %g, object maxmium radius = %g" % (lightDistance, maxRadius),
              file=sys.stderr)

        # 2*asin(0.99) ~= 164 degrees.
        fieldOfViewRatio = 0.99
    # Pre-compute scaling factors for the near and far extent of the shadow
    # volume.
    svs.extentScale = svs.shadowProjectionDistance * fieldOfViewRatio / viewScale

    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()

    nnear = 0.5 * (lightDistance - maxRadius)
    if nnear < 0.0001:
        print("WARNING: Clamping near clip plane to 0.0001 because light source too near.", file=sys.stderr)
        print("         Light distance = %g, object maxmium radius = %g" % (lightDistance, maxRadius),
              file=sys.stderr)
        nnear = 0.0001
    ffar = 2.0 * (lightDistance + maxRadius)
    if eyePos:
        eyeDelta[X] = eyePos[X] - lightPos[X]
        eyeDelta[Y] = eyePos[Y] - lightPos[Y]
        eyeDelta[Z] = eyePos[Z] - lightPos[Z]
        eyeDistance = 1.05 * sqrt(eyeDelta[X] * eyeDelta[X] + eyeDelta[Y] * eyeDelta[Y] +
                                  eyeDelta[Z] * eyeDelta[Z])
        if eyeDistance > ffar:
            ffar = eyeDistance
    fieldOfViewAngle = 2.0 * asin(fieldOfViewRatio) * 180 / M_PI
    gluPerspective(fieldOfViewAngle, 1.0, nnear, ffar)

    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    # XXX Need to update "up vector".  Degenerate when light directly above or
    # below the object.
    gluLookAt(lightPos[X], lightPos[Y], lightPos[Z],
              objectPos[X], objectPos[Y], objectPos[Z],
              0.0, 1.0, 0.0)  # up is in positive Y direction

    glPushAttrib(GL_VIEWPORT_BIT)
    # (C converts the GLfloat arguments to GLint.)
    glViewport(int(-viewScale), int(-viewScale), int(2 * viewScale), int(2 * viewScale))

    while True:  # doFeedback:
        if bufferSize < feedbackBufferSizeGuess:
            bufferSize = feedbackBufferSizeGuess
        feedbackBuffer = glFeedbackBuffer(bufferSize, GL_2D)

        glRenderMode(GL_FEEDBACK)

        renderFunc()

        # Render the eye position.  The eye position is "bracketed" by unique pass
        # through tokens.  These bracketing pass through tokens let us determine
        # if the eye position was clipped or not.  This helps us determine whether
        # the eye position is possibly within the shadow volume or not.  If the
        # point is clipped, the eye position is not in the shadow volume.  If the
        # point is not clipped, a more complicated test is necessary to determine
        # if the eye position is really in the shadow volume or not.  See
        # processFeedback.
        if eyePos:
            glPassThrough(uniquePassThroughValue)
            glBegin(GL_POINTS)
            glVertex3fv(eyePos[:3])
            glEnd()
            glPassThrough(uniquePassThroughValue)
        try:
            returned = glRenderMode(GL_RENDER)
        except GLError:
            returned = -1  # the feedback buffer overflowed
        if returned == -1:
            feedbackBufferSizeGuess = feedbackBufferSizeGuess + (feedbackBufferSizeGuess >> 1)
            continue  # Try again with larger feedback buffer.
        break
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()
    glPopAttrib()  # Restore viewport.

    if renderBoundary:
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluOrtho2D(-viewScale, viewScale, -viewScale, viewScale)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        processFeedback(returned, svs)
    else:
        glNewList(DL_BASE_SHADOW_VOLUME, GL_COMPILE)
        vcross(unit, lightDelta, axis)
        angle = acos(vdot(unit, lightDelta) / lightDistance) * 180.0 / M_PI
        glRotatef(angle, axis[X], axis[Y], axis[Z])
        processFeedback(returned, svs)
        glEndList()

        glNewList(DL_SHADOW_VOLUME, GL_COMPILE)
        glPushMatrix()
        glTranslatef(lightPos[X], lightPos[Y], lightPos[Z])
        glCallList(DL_BASE_SHADOW_VOLUME)
        glPopMatrix()
        glEndList()

        glNewList(DL_SHADOW_VOLUME_TOP, GL_COMPILE)
        glPushMatrix()
        glTranslatef(lightPos[X], lightPos[Y], lightPos[Z])
        topScale = (lightDistance + maxRadius) / svs.shadowProjectionDistance
        glScalef(topScale, topScale, topScale)
        glCallList(DL_BASE_SHADOW_VOLUME)
        glPopMatrix()
        glEndList()
    return returned


objectMaxRadius = [
    8.0 + 2.0,  # M_TORUS
    12.0 / 2.0 * 1.142,  # M_CUBE
    8.0,  # M_SPHERE
    8.0,  # M_ICO
    8.0 + 2.0,  # M_DOUBLE_TORUS
]

torusList, cubeList, sphereList, icoList = 0, 0, 0, 0   # renderShadowingObject's statics


def renderShadowingObject():
    global torusList, cubeList, sphereList, icoList

    glPushMatrix()
    glTranslatef(objectPos[X], objectPos[Y], objectPos[Z])
    glRotatef(angle, 1.0, 0.3, 0.0)
    if shape == M_TORUS:
        if torusList:
            glCallList(torusList)
        else:
            torusList = DL_TORUS
            glNewList(torusList, GL_COMPILE_AND_EXECUTE)
            glutSolidTorus(2.0, 8.0, 8, 15)
            glEndList()
    elif shape == M_CUBE:
        if cubeList:
            glCallList(cubeList)
        else:
            cubeList = DL_CUBE
            glNewList(cubeList, GL_COMPILE_AND_EXECUTE)
            glutSolidCube(12.0)
            glEndList()
    elif shape == M_SPHERE:
        if sphereList:
            glCallList(sphereList)
        else:
            sphereList = DL_SPHERE
            glNewList(sphereList, GL_COMPILE_AND_EXECUTE)
            glutSolidSphere(8.0, 10, 10)
            glEndList()
    elif shape == M_ICO:
        if icoList:
            glCallList(icoList)
        else:
            icoList = DL_ICO
            glNewList(icoList, GL_COMPILE_AND_EXECUTE)
            glEnable(GL_NORMALIZE)
            glPushMatrix()
            glScalef(8.0, 8.0, 8.0)
            glutSolidIcosahedron()
            glPopMatrix()
            glDisable(GL_NORMALIZE)
            glEndList()
    elif shape == M_DOUBLE_TORUS:
        if torusList:
            glCallList(torusList)
        else:
            torusList = DL_TORUS
            glNewList(torusList, GL_COMPILE_AND_EXECUTE)
            glutSolidTorus(2.0, 8.0, 8, 15)
            glEndList()
        glRotatef(90, 0, 1, 0)
        glCallList(torusList)
    glPopMatrix()


def sphere():
    glPushMatrix()
    glTranslatef(60.0, -50.0, -400.0)
    glCallList(DL_BALL)
    glPopMatrix()


def cone():
    glPushMatrix()
    glTranslatef(-40.0, -40.0, -400.0)
    glCallList(DL_CONE)
    glPopMatrix()


# scene()'s static materials for objects in scene
wall_mat = [1.0, 1.0, 1.0, 1.0]
shad_mat = [1.0, 0.1, 0.1, 1.0]


def scene():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if view == M_LIGHT_SOURCE_VIEW:
        gluPerspective(45.0, 1.0, 0.5, 600.0)
    else:
        gluPerspective(33.0, 1.0, 10.0, 600.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    if view == M_LIGHT_SOURCE_VIEW:
        gluLookAt(lightPos[X], lightPos[Y], lightPos[Z],
                  objectPos[X], objectPos[Y], objectPos[Z],
                  0.0, 1.0, 0.)  # up is in positive Y direction
    else:
        gluLookAt(0.0, 0.0, 0.0,
                  0.0, 0.0, -100.0,
                  0.0, 1.0, 0.)  # up is in positive Y direction
    # Place light 0 in the right place.
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos)

    # Note: wall verticies are ordered so they are all front facing this lets
    # me do back face culling to speed things up.

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wall_mat)

    # Floor with checkerboard texture.
    glEnable(GL_TEXTURE_2D)

    glColor3f(0, 0, 0)

    # Since we want to turn texturing on for floor only, we have to make floor
    # a separate glBegin()/glEnd() sequence. You can't turn texturing on and
    # off between begin and end calls
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    glTexCoord2i(0, 0)
    glVertex3f(-100.0, -100.0, -320.0)
    glTexCoord2i(4, 0)
    glVertex3f(100.0, -100.0, -320.0)
    glTexCoord2i(4, 4)
    glVertex3f(100.0, -100.0, -520.0)
    glTexCoord2i(0, 4)
    glVertex3f(-100.0, -100.0, -520.0)
    glEnd()

    glDisable(GL_TEXTURE_2D)

    # Walls.

    glBegin(GL_QUADS)
    # Left wall.
    glNormal3f(1.0, 0.0, 0.0)
    glVertex3f(-100.0, -100.0, -320.0)
    glVertex3f(-100.0, -100.0, -520.0)
    glVertex3f(-100.0, 100.0, -520.0)
    glVertex3f(-100.0, 100.0, -320.0)

    # Right wall.
    glNormal3f(-1.0, 0.0, 0.0)
    glVertex3f(100.0, -100.0, -320.0)
    glVertex3f(100.0, 100.0, -320.0)
    glVertex3f(100.0, 100.0, -520.0)
    glVertex3f(100.0, -100.0, -520.0)

    # Ceiling.
    glNormal3f(0.0, -1.0, 0.0)
    glVertex3f(-100.0, 100.0, -320.0)
    glVertex3f(-100.0, 100.0, -520.0)
    glVertex3f(100.0, 100.0, -520.0)
    glVertex3f(100.0, 100.0, -320.0)

    # Back wall.
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(-100.0, -100.0, -520.0)
    glVertex3f(100.0, -100.0, -520.0)
    glVertex3f(100.0, 100.0, -520.0)
    glVertex3f(-100.0, 100.0, -520.0)
    glEnd()

    cone()

    sphere()

    glPushMatrix()
    glTranslatef(lightPos[X], lightPos[Y], lightPos[Z])
    glCallList(DL_LIGHT)
    glPopMatrix()

    # Draw shadowing object.
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, shad_mat)

    renderShadowingObject()


def generateShadowVolume():
    if view == M_LIGHT_SOURCE_VIEW:
        eyePos = lightPos
    else:
        eyePos = sceneEyePos
    # XXX The 2048 feedbackBufferGuessSize is large enough to
    # workaround the Octane/Impact bug where if the feedback
    # buffer is under 2048 entries, a buggy hardware feedback
    # path is used.  2048 forces the (bug free) software path.
    # This bug is fixed in IRIX 6.5.
    svsGenerateShadowVolume(svs, renderShadowingObject, 2048, maxRadius,
                            lightPos, objectPos, eyePos)


def display():
    if renderBoundary:
        glClear(GL_COLOR_BUFFER_BIT)
        glDisable(GL_LIGHTING)
        glDisable(GL_DEPTH_TEST)
        generateShadowVolume()
        glEnable(GL_LIGHTING)
    else:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        if renderMode == M_NO_SHADOW:
            glEnable(GL_DEPTH_TEST)
            glEnable(GL_LIGHT0)
            scene()
        elif renderMode == M_NO_LIGHT:
            # Render scene without the light source enabled (conceptually, the
            # entire scene is "in the shadow").
            glEnable(GL_DEPTH_TEST)
            glDisable(GL_LIGHT0)
            scene()
        elif renderMode in (M_FRONT_VOLUME, M_BACK_VOLUME):
            generateShadowVolume()

            glEnable(GL_DEPTH_TEST)
            glEnable(GL_LIGHT0)
            scene()
            if frontFace:
                glFrontFace(GL_CW)
            else:
                glFrontFace(GL_CCW)
            glCallList(DL_SHADOW_VOLUME)
            glFrontFace(GL_CCW)
        elif renderMode == M_SHADOW:
            # Construct DL_SHADOW_VOLUME display list for the scene's current
            # shadow volume.
            generateShadowVolume()

            # 1st scene pass.
            glEnable(GL_DEPTH_TEST)
            glEnable(GL_LIGHT0)
            scene()

            # 1st shadow volume pass:  Enable stencil to increment the stencil
            # value of pixels that pass the depth test when drawing the front
            # facing polygons of the shadow volume.  Do not update the depth
            # buffer while rendering the shadow volume.
            glDisable(GL_LIGHTING)
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
            glEnable(GL_STENCIL_TEST)
            glDepthMask(GL_FALSE)
            glStencilFunc(GL_ALWAYS, 0, 0)
            glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT)
            glCullFace(GL_FRONT)
            glCallList(DL_SHADOW_VOLUME)

            # 2nd shadow volume pass:  Now, draw the back facing polygons of the
            # shadow volume except decrement pixels that pass the depth test.
            # Again, do not update the depth buffer.
            glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT)
            glCullFace(GL_BACK)
            glCallList(DL_SHADOW_VOLUME)

            glDisable(GL_CULL_FACE)
            glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO)
            glCallList(DL_SHADOW_VOLUME_TOP)
            glEnable(GL_CULL_FACE)

            # Now, pixels that lie within the shadow volume are tagged with a one
            # stencil value.  Empty shadowed regions of the shadow volume get
            # incremented, then decremented, to resolve to a net zero stencil
            # value.

            # 2nd scene pass (render shadowed region):  Re-enable update of the
            # depth and color buffer (use GL_LEQUAL for depth buffer so we can
            # over-write depth values again with color.  Switch back to backface
            # culling and disable the light source.  Only update pixels with a
            # stencil value of one (shadowed).
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
            glDepthMask(GL_TRUE)
            glDepthFunc(GL_LEQUAL)
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
            glStencilFunc(GL_EQUAL, 1, 1)
            glDisable(GL_LIGHT0)
            glEnable(GL_LIGHTING)
            scene()

            # Put state back to sane modes.
            glDepthMask(GL_TRUE)
            glDepthFunc(GL_LESS)
            glDisable(GL_STENCIL_TEST)
    glutSwapBuffers()


def idle():
    global angle, swingTime
    if rotatingObject:
        angle += 10.0
    if swingingLight:
        swingTime += 0.05
        lightPos[X] += 2 * cos(swingTime)
    glutPostRedisplay()


def menu(value):
    global shape, maxRadius, angle, renderBoundary, frontFace, renderMode, view
    global swingingLight, rotatingObject
    if value in (M_TORUS, M_CUBE, M_SPHERE, M_ICO, M_DOUBLE_TORUS):
        shape = value
        maxRadius = objectMaxRadius[value]
        glutPostRedisplay()
    elif value == M_ANGLE:
        angle += 10.0
        glutPostRedisplay()
    elif value == M_BOUNDARY:
        renderBoundary = 1
        glutPostRedisplay()
    elif value in (M_FRONT_VOLUME, M_BACK_VOLUME, M_NO_SHADOW, M_NO_LIGHT, M_SHADOW):
        if value in (M_FRONT_VOLUME, M_BACK_VOLUME):
            frontFace = (value == M_FRONT_VOLUME)
            # FALLTHROUGH
        renderBoundary = 0
        renderMode = value
        glutPostRedisplay()
    elif value in (M_LIGHT_SOURCE_VIEW, M_NORMAL_VIEW):
        view = value
        glutPostRedisplay()
    elif value == M_STOP:
        swingingLight = 0
        rotatingObject = 0
        glutIdleFunc(None)
    elif value == M_SPIN:
        rotatingObject = 1
        glutIdleFunc(idle)
    elif value == M_SWING:
        swingingLight = 1
        glutIdleFunc(idle)
    elif value == 666:
        svsFreeShadowVolumeState(svs)
        sys.exit(0)
        # NOTREACHED


def visible(vis):
    if vis == GLUT_VISIBLE and swingingLight and rotatingObject:
        glutIdleFunc(idle)
    else:
        glutIdleFunc(None)


def key(c, x, y):
    global swingingLight, swingTime, rotatingObject
    # PyOpenGL passes the key as a one-byte bytes object.
    if c == b"\x1b":  # Escape.
        svsFreeShadowVolumeState(svs)
        sys.exit(0)
    elif c == b"\r":  # Return.
        swingingLight = not swingingLight
        swingTime = M_PI / 2.0
    elif c == b" ":  # Space.
        if rotatingObject or swingingLight:
            rotatingObject = 0
            swingingLight = 0
            glutIdleFunc(None)
        else:
            rotatingObject = 1
            swingingLight = 1
            glutIdleFunc(idle)


def special(key, x, y):
    global frontFace
    if key == GLUT_KEY_HOME:
        frontFace = not frontFace
        glutPostRedisplay()
    elif key == GLUT_KEY_UP:
        lightPos[Y] += 10.0
        glutPostRedisplay()
    elif key == GLUT_KEY_DOWN:
        lightPos[Y] -= 10.0
        glutPostRedisplay()
    elif key == GLUT_KEY_PAGE_UP:
        lightPos[Z] += 10.0
        glutPostRedisplay()
    elif key == GLUT_KEY_PAGE_DOWN:
        lightPos[Z] -= 10.0
        glutPostRedisplay()
    elif key == GLUT_KEY_RIGHT:
        lightPos[X] += 10.0
        glutPostRedisplay()
    elif key == GLUT_KEY_LEFT:
        lightPos[X] -= 10.0
        glutPostRedisplay()


def makeTexture(maxs, maxt):
    """Create a single component checkboard texture map."""
    texture = [0.0] * (maxs * maxt)
    for t in range(maxt):
        for s in range(maxs):
            texture[s + maxs * t] = float(((s >> 4) & 0x1) ^ ((t >> 4) & 0x1))
    return texture


def initScene():
    sphere_mat = [1.0, 0.5, 0.0, 1.0]
    cone_mat = [0.0, 0.5, 1.0, 1.0]

    # Turn on features.
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_CULL_FACE)

    # remove back faces to speed things up
    glCullFace(GL_BACK)

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)

    # Make display lists for sphere and cone; for efficiency.

    qobj = gluNewQuadric()

    glNewList(DL_BALL, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_mat)
    gluSphere(qobj, 20.0, 20, 20)
    glEndList()

    glNewList(DL_CONE, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cone_mat)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    gluDisk(qobj, 0.0, 20.0, 20, 1)
    gluCylinder(qobj, 20.0, 0.0, 60.0, 20, 20)
    glEndList()

    glNewList(DL_LIGHT, GL_COMPILE)
    glDisable(GL_LIGHTING)
    glColor3f(0.9, 0.9, 0.6)
    gluSphere(qobj, 5.0, 20, 20)
    glEnable(GL_LIGHTING)
    glEndList()

    gluDeleteQuadric(qobj)

    # load pattern for current 2d texture
    tex = makeTexture(TEXDIM, TEXDIM)
    glTexImage2D(GL_TEXTURE_2D, 0, 1, TEXDIM, TEXDIM, 0, GL_RED, GL_FLOAT, tex)
    del tex


def main(argv):
    global svs, stencilBits

    svs = svsCreateShadowVolumeState(1000.0, None)

    glutInitDisplayString("stencil>=1 rgb double depth samples")
    glutInit(argv)

    glutCreateWindow("shadowfun")

    stencilBits = glutGet(GLUT_WINDOW_STENCIL_SIZE)
    print("bits of stencil = %d" % stencilBits)

    glutDisplayFunc(display)
    glutVisibilityFunc(visible)
    glutSpecialFunc(special)
    glutKeyboardFunc(key)

    initScene()

    shapeMenu = glutCreateMenu(menu)
    glutAddMenuEntry("Torus", M_TORUS)
    glutAddMenuEntry("Cube", M_CUBE)
    glutAddMenuEntry("Sphere", M_SPHERE)
    glutAddMenuEntry("Icosahedron", M_ICO)
    glutAddMenuEntry("Double Torus", M_DOUBLE_TORUS)

    viewMenu = glutCreateMenu(menu)
    glutAddMenuEntry("Normal view", M_NORMAL_VIEW)
    glutAddMenuEntry("Light source view", M_LIGHT_SOURCE_VIEW)

    renderModeMenu = glutCreateMenu(menu)
    glutAddMenuEntry("With shadow", M_SHADOW)
    glutAddMenuEntry("With front shadow volume", M_FRONT_VOLUME)
    glutAddMenuEntry("With back shadow volume", M_BACK_VOLUME)
    glutAddMenuEntry("Without shadow", M_NO_SHADOW)
    glutAddMenuEntry("Without light", M_NO_LIGHT)
    glutAddMenuEntry("2D shadow boundary", M_BOUNDARY)

    actionMenu = glutCreateMenu(menu)
    glutAddMenuEntry("Spin object", M_SPIN)
    glutAddMenuEntry("Swing light", M_SWING)
    glutAddMenuEntry("Stop", M_STOP)

    glutCreateMenu(menu)
    glutAddSubMenu("Object shape", shapeMenu)
    glutAddSubMenu("Viewpoint", viewMenu)
    glutAddSubMenu("Render mode", renderModeMenu)
    glutAddSubMenu("Action", actionMenu)
    glutAddMenuEntry("Step rotate", M_ANGLE)
    glutAddMenuEntry("Quit", 666)
    glutAttachMenu(GLUT_RIGHT_BUTTON)

    menu(M_DOUBLE_TORUS)

    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
