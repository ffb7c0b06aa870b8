"""hybrid.py: the seed's "Hybrid Shadows": projected planar shadows on the floor, shadow
volumes on the other objects, in one picture.

No C original exists: the seed's talk only names the technique (a page "Hybrid Shadows:
planar projected shadows, shadow volumes"). This program is written in the style of the
GLUT 3.7 examples (GL, GLU and GLUT calls only, C-style functions and globals, a keyboard
callback); its planar shadow follows dinoshade.c (shadow matrix, 50% black, stencil so
each pixel is blended once, polygon offset) and its volumes robustvol.py (depth fail,
capped volumes, an infinite far plane, wrapping ops, two-sided stencil).

What it draws: a grey floor, a wide blue pedestal standing on it and a red box floating
above, lit by a point light from the upper left, so that the box's shadow falls partly on
the floor and partly on the pedestal. The stencil's top bit marks where the floor is the
visible surface (written with the scene); its low seven bits count the boxes' shadow
volumes (glStencilMask(0x7f)) on every pixel where that bit is clear, so the volumes
shadow the boxes only; where a count is non-zero the boxes are drawn again unlit. Then
both boxes are flattened onto the floor with a shadow matrix and drawn 50% black, blended,
only where the floor bit is set, and the bit is cleared as they go (GL_ZERO), so each
floor pixel is darkened once however many projected faces cover it (the shadows of the
two boxes overlap).

Keys: 's' stencil for the projected shadows on / off (off is the bad version: the
flattened faces overlap, and their pixels are blended two or three times, 25% or 12.5%
of the floor left); 'p' projected floor shadows on / off; 'v' shadow volumes on / off;
Escape quits. The same from the command line: -nostencil, -noplanar, -novolumes.

Telling views: the default (one even floor shadow continuing as a volume shadow on the
pedestal), 's' (dark double-blended patches in the floor shadow), 'v' (the pedestal loses
its shadow while the floor keeps it).

Run: python samples/hybrid.py [-geometry WxH] [-nostencil] [-noplanar] [-novolumes]
(writes out/hybrid.png; GLEMU_KEYS="s" shows the double blending, see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on
PyOpenGL.
"""

import sys
from math import tan, pi as M_PI

from glemu import *

FLOOR, BOXES, VOLUMES = 1, 2, 10   # display lists; VOLUMES + box
FLOOR_BIT, COUNT_BITS = 0x80, 0x7f

renderPlanar = 1
renderVolumes = 1
stencilPlanar = 1

lightPosition = [-2.5, 6.5, -1.0, 1.0]
floorColor = [0.7, 0.7, 0.7, 1.0]
floorPlane = [0.0, 1.0, 0.0, 0.0]   # y = 0
floorShadow = [[0.0] * 4 for _ in range(4)]

# Boxes: centre, half sizes along x, y, z, colour: the pedestal on the floor, the box above.
boxes = [
    [[2.7, 0.5, 0.4], [1.0, 0.5, 1.3], [0.2, 0.3, 0.9, 1.0]],
    [[0.0, 2.6, 0.0], [0.6, 0.6, 0.6], [0.9, 0.2, 0.1, 1.0]],
]
NBOXES = 2
# Faces wound counter-clockwise seen from outside, corners named by bits (4 +x, 2 +y, 1 +z).
boxFaces = [
    [0, 1, 3, 2], [4, 6, 7, 5],   # -x, +x
    [0, 4, 5, 1], [2, 3, 7, 6],   # -y, +y
    [0, 2, 6, 4], [1, 5, 7, 3],   # -z, +z
]
boxNormals = [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]]

eye = [-1.5, 6.0, 8.0, 1.5, 0.5, 0.0]
fovy, zNear = 50.0, 0.5


def boxCorner(b, i):
    c, h = boxes[b][0], boxes[b][1]
    return [c[0] + (h[0] if i & 4 else -h[0]),
            c[1] + (h[1] if i & 2 else -h[1]),
            c[2] + (h[2] if i & 1 else -h[2])]


def shadowMatrix(shadowMat, groundplane, lightpos):
    """The matrix flattening everything onto groundplane as seen from lightpos
    (shadowMat[i][j] is column i, row j, as glMultMatrixf reads a C float[4][4])."""
    dot = sum(groundplane[k] * lightpos[k] for k in range(4))
    for i in range(4):
        for j in range(4):
            shadowMat[i][j] = (dot if i == j else 0.0) - lightpos[j] * groundplane[i]


def drawFloor():
    """The floor y = 0, -6..6 in x and z, as 1x1 quads so that the light varies across it."""
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floorColor)
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-6, 6):
        for j in range(-6, 6):
            glVertex3f(i, 0.0, j)
            glVertex3f(i, 0.0, j + 1)
            glVertex3f(i + 1, 0.0, j + 1)
            glVertex3f(i + 1, 0.0, j)
    glEnd()


def drawBoxes():
    for b in range(NBOXES):
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, boxes[b][2])
        glBegin(GL_QUADS)
        for f in range(6):
            glNormal3fv(boxNormals[f])
            for v in boxFaces[f]:
                glVertex3fv(boxCorner(b, v))
        glEnd()


def facesLight(b, f, light):
    p = boxCorner(b, boxFaces[f][0])
    n = boxNormals[f]
    return (n[0] * (light[0] - p[0]) + n[1] * (light[1] - p[1]) +
            n[2] * (light[2] - p[2])) > 0


def extruded(c, light):
    """Corner c seen from the light at infinity: the direction c - light, w = 0."""
    glVertex4f(c[0] - light[0], c[1] - light[1], c[2] - light[2], 0.0)


def makeShadowVolume(b, light, dlist):
    """Box b's closed shadow volume from a point light: the light-facing faces (near cap),
    the other faces at infinity (far cap), each silhouette edge extruded to infinity; all
    wound to face out of the volume."""
    lit = [facesLight(b, f, light) for f in range(6)]
    across = {}
    for f in range(6):
        face = boxFaces[f]
        for k in range(4):
            across.setdefault(frozenset((face[k], face[(k + 1) % 4])), []).append(f)

    glNewList(dlist, GL_COMPILE)
    glBegin(GL_QUADS)
    for f in range(6):
        for v in boxFaces[f]:
            if lit[f]:
                glVertex4f(*boxCorner(b, v), 1.0)
            else:
                extruded(boxCorner(b, v), light)
    for f in range(6):
        if not lit[f]:
            continue
        face = boxFaces[f]
        for k in range(4):
            a, c = face[k], face[(k + 1) % 4]
            other = [g for g in across[frozenset((a, c))] if g != f][0]
            if lit[other]:
                continue
            glVertex4f(*boxCorner(b, c), 1.0)
            glVertex4f(*boxCorner(b, a), 1.0)
            extruded(boxCorner(b, a), light)
            extruded(boxCorner(b, c), light)
    glEnd()
    glEndList()


def infinitePerspective(fovy, aspect, zNear):
    """gluPerspective's matrix with the far plane at infinity (column-major)."""
    f = 1.0 / tan(fovy * M_PI / 360.0)
    m = [0.0] * 16
    m[0] = f / aspect
    m[5] = f
    m[10] = -1.0
    m[11] = -1.0
    m[14] = -2.0 * zNear
    return m


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(eye[0], eye[1], eye[2], eye[3], eye[4], eye[5], 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightPosition)

    # 1. The scene, lit. The floor sets FLOOR_BIT where it is the visible surface; the
    # boxes clear it where they cover the floor.
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glStencilFunc(GL_ALWAYS, FLOOR_BIT, 0xff)
    glCallList(FLOOR)
    glStencilFunc(GL_ALWAYS, 0, 0xff)
    glCallList(BOXES)

    if renderVolumes:
        # 2. The boxes' shadow volumes counted in the low bits (depth fail, both faces in
        # one pass), where the floor bit is clear: the floor's shadow is the planar one's.
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glDepthMask(GL_FALSE)
        glStencilMask(COUNT_BITS)
        glStencilFunc(GL_EQUAL, 0, FLOOR_BIT)
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP)
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP)
        glDisable(GL_CULL_FACE)
        for b in range(NBOXES):
            glCallList(VOLUMES + b)
        glEnable(GL_CULL_FACE)
        glStencilMask(0xff)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)

        # 3. Where a volume holds the pixel, the boxes again without the light.
        glDepthFunc(GL_EQUAL)
        glStencilFunc(GL_NOTEQUAL, 0, COUNT_BITS)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glDisable(GL_LIGHT0)
        glCallList(BOXES)
        glEnable(GL_LIGHT0)
        glDepthFunc(GL_LESS)
        glDepthMask(GL_TRUE)

    if renderPlanar:
        # 4. The boxes flattened onto the floor, 50% black. With the stencil: only on
        # visible floor, and each pixel once (its floor bit is cleared by the first
        # fragment). Depth writes off, so a second fragment is stopped by nothing else.
        if stencilPlanar:
            glStencilFunc(GL_EQUAL, FLOOR_BIT, FLOOR_BIT)
            glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO)
        else:
            glDisable(GL_STENCIL_TEST)
        glDisable(GL_LIGHTING)
        glDisable(GL_CULL_FACE)
        glDepthMask(GL_FALSE)
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(-2.0, -4.0)
        glEnable(GL_BLEND)
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        glColor4f(0.0, 0.0, 0.0, 0.5)
        glPushMatrix()
        glMultMatrixf(floorShadow)
        glCallList(BOXES)
        glPopMatrix()
        glDisable(GL_BLEND)
        glDisable(GL_POLYGON_OFFSET_FILL)
        glDepthMask(GL_TRUE)
        glEnable(GL_CULL_FACE)
        glEnable(GL_LIGHTING)

    glDisable(GL_STENCIL_TEST)
    glutSwapBuffers()


def keyboard(c, x, y):
    global renderPlanar, renderVolumes, stencilPlanar
    # PyOpenGL passes the key as a one-byte bytes object.
    if c == b"\033":
        sys.exit(0)
    elif c == b"s":
        stencilPlanar = 1 - stencilPlanar
    elif c == b"p":
        renderPlanar = 1 - renderPlanar
    elif c == b"v":
        renderVolumes = 1 - renderVolumes
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadMatrixf(infinitePerspective(fovy, w / float(h), zNear))
    glMatrixMode(GL_MODELVIEW)


def main(argv):
    global renderPlanar, renderVolumes, stencilPlanar

    argv = glutInit(argv)  # like PyOpenGL: returns argv (as bytes) without GLUT's options
    for arg in argv[1:]:
        if arg == b"-nostencil":
            stencilPlanar = 0
        elif arg == b"-noplanar":
            renderPlanar = 0
        elif arg == b"-novolumes":
            renderVolumes = 0

    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
    glutCreateWindow("hybrid shadows")
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)

    reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)

    shadowMatrix(floorShadow, floorPlane, lightPosition)
    glNewList(FLOOR, GL_COMPILE)
    drawFloor()
    glEndList()
    glNewList(BOXES, GL_COMPILE)
    drawBoxes()
    glEndList()
    for b in range(NBOXES):
        makeShadowVolume(b, lightPosition, VOLUMES + b)

    glutMainLoop()
    return 0


if __name__ == "__main__":
    main(sys.argv)
