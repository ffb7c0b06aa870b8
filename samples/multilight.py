"""multilight.py: several objects, several lights, stenciled shadow volumes per light and
additive lit passes.

No C original fits: GLUT's shadowvol.c and shadowfun.c have one light and one occluder,
and the seed only names the technique ("multiple objects and lights": one volume pass per
light, additive lit passes). This program is written in the style of the GLUT 3.7
examples (GL, GLU and GLUT calls only, C-style functions and globals, a keyboard
callback), with the volumes built and counted as in robustvol.py (depth fail, capped
volumes, an infinite far plane, wrapping ops, two-sided stencil).

What it draws: three boxes of different heights on a white floor, lit by three coloured
point lights (reddish, greenish, bluish). First the scene with ambient light only fills
the depth buffer; then for each light: the stencil is cleared, the shadow volumes of all
boxes from that light are counted into it, and the scene lit by that light alone (no
ambient) is ADDED to the picture (glBlendFunc(GL_ONE, GL_ONE), glDepthFunc(GL_EQUAL))
where the count is 0. Where shadows of different lights overlap, the pixel keeps only the
lights that reach it: coloured penumbra-like regions, black-ish (ambient) where every
light is blocked.

Keys: '1', '2', '3' toggle each light; 's' shadows on / off (off: every light added
everywhere); 'c' clearing the stencil between lights on / off (off is the bad version:
the counts of earlier lights stay, so a pixel in the shadow of light 1 also loses lights 2
and 3); Escape quits. The same from the command line: -noshadows, -noclear, -light1
(light 1 only; likewise -light2, -light3).

Telling views: the default (overlapping coloured shadows), 'c' (the shadows of light 1
wrongly black out the other lights too), 's' (no shadows at all).

Run: python samples/multilight.py [-geometry WxH] [-noshadows] [-noclear] [-lightN]
(writes out/multilight.png; GLEMU_KEYS="c" shows the uncleared stencil, see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on
PyOpenGL.
"""

import sys
from math import tan, pi as M_PI

from glemu import *

FLOOR, BOXES, VOLUMES = 1, 2, 10   # display lists; VOLUMES + light * NBOXES + box

renderShadows = 1
clearBetweenLights = 1

lightSwitch = [1, 1, 1]
lightPositions = [[-3.0, 7.0, 3.0, 1.0], [4.0, 6.0, 2.0, 1.0], [0.5, 8.0, -4.0, 1.0]]
lightColors = [[0.5, 0.15, 0.15, 1.0], [0.15, 0.5, 0.15, 1.0], [0.15, 0.15, 0.5, 1.0]]
NLIGHTS = 3
black = [0.0, 0.0, 0.0, 1.0]
sceneAmbient = [0.2, 0.2, 0.2, 1.0]
floorColor = [0.8, 0.8, 0.8, 1.0]

# Boxes: centre and half sizes along x, y, z; and colour.
boxes = [
    [[-1.5, 1.0, 0.0], [0.6, 1.0, 0.6], [0.9, 0.9, 0.9, 1.0]],
    [[1.2, 2.2, 0.5], [0.5, 0.5, 0.5], [0.9, 0.9, 0.9, 1.0]],
    [[0.0, 0.4, -1.5], [1.2, 0.4, 0.4], [0.9, 0.9, 0.9, 1.0]],
]
NBOXES = 3
# Faces wound counter-clockwise seen from outside, corners named by bits (4 +x, 2 +y, 1 +z).
boxFaces = [
    [0, 1, 3, 2], [4, 6, 7, 5],   # -x, +x
    [0, 4, 5, 1], [2, 3, 7, 6],   # -y, +y
    [0, 2, 6, 4], [1, 5, 7, 3],   # -z, +z
]
boxNormals = [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]]

eye = [0.0, 7.0, 9.0, 0.0, 0.5, 0.0]
fovy, zNear = 55.0, 0.5


def boxCorner(b, i):
    c, h = boxes[b][0], boxes[b][1]
    return [c[0] + (h[0] if i & 4 else -h[0]),
            c[1] + (h[1] if i & 2 else -h[1]),
            c[2] + (h[2] if i & 1 else -h[2])]


def drawFloor():
    """The floor y = 0, -7..7 in x and z, as 1x1 quads so that the lights vary across it."""
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floorColor)
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-7, 7):
        for j in range(-7, 7):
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


def drawScene():
    glCallList(FLOOR)
    glCallList(BOXES)


def countShadowVolumes(light):
    """Depth fail, both faces in one pass: back faces behind the scene INCR_WRAP, front
    faces behind it DECR_WRAP; colour and depth writes off."""
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    glDepthFunc(GL_LESS)
    glDisable(GL_BLEND)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xff)
    glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP)
    glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP)
    glDisable(GL_CULL_FACE)
    for b in range(NBOXES):
        glCallList(VOLUMES + light * NBOXES + b)
    glEnable(GL_CULL_FACE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(eye[0], eye[1], eye[2], eye[3], eye[4], eye[5], 0.0, 1.0, 0.0)
    for i in range(NLIGHTS):
        glLightfv(GL_LIGHT0 + i, GL_POSITION, lightPositions[i])

    # The scene with ambient light only: the depth buffer, and the picture's base.
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, sceneAmbient)
    for i in range(NLIGHTS):
        glDisable(GL_LIGHT0 + i)
    drawScene()

    # Each light's own shadow volumes and its light added where they leave the pixel.
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black)
    for i in range(NLIGHTS):
        if not lightSwitch[i]:
            continue
        if renderShadows:
            if clearBetweenLights:
                glClear(GL_STENCIL_BUFFER_BIT)
            countShadowVolumes(i)
            glStencilFunc(GL_EQUAL, 0, 0xff)
        glDepthMask(GL_FALSE)
        glDepthFunc(GL_EQUAL)
        glEnable(GL_BLEND)
        glBlendFunc(GL_ONE, GL_ONE)
        glEnable(GL_LIGHT0 + i)
        drawScene()
        glDisable(GL_LIGHT0 + i)
        glDisable(GL_BLEND)
        glDisable(GL_STENCIL_TEST)

    glDepthFunc(GL_LESS)
    glDepthMask(GL_TRUE)
    glutSwapBuffers()


def keyboard(c, x, y):
    global renderShadows, clearBetweenLights
    # PyOpenGL passes the key as a one-byte bytes object.
    if c == b"\033":
        sys.exit(0)
    elif c in (b"1", b"2", b"3"):
        i = int(c) - 1
        lightSwitch[i] = 1 - lightSwitch[i]
    elif c == b"s":
        renderShadows = 1 - renderShadows
    elif c == b"c":
        clearBetweenLights = 1 - clearBetweenLights
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadMatrixf(infinitePerspective(fovy, w / float(h), zNear))
    glMatrixMode(GL_MODELVIEW)


def main(argv):
    global renderShadows, clearBetweenLights

    argv = glutInit(argv)  # like PyOpenGL: returns argv (as bytes) without GLUT's options
    for arg in argv[1:]:
        if arg == b"-noshadows":
            renderShadows = 0
        elif arg == b"-noclear":
            clearBetweenLights = 0
        elif arg in (b"-light1", b"-light2", b"-light3"):
            for i in range(NLIGHTS):
                lightSwitch[i] = int(arg == b"-light%d" % (i + 1))

    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
    glutCreateWindow("multiple lights, multiple shadow volumes")
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)

    reshape(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    for i in range(NLIGHTS):
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, lightColors[i])
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, black)

    glNewList(FLOOR, GL_COMPILE)
    drawFloor()
    glEndList()
    glNewList(BOXES, GL_COMPILE)
    drawBoxes()
    glEndList()
    for i in range(NLIGHTS):
        for b in range(NBOXES):
            makeShadowVolume(b, lightPositions[i], VOLUMES + i * NBOXES + b)

    glutMainLoop()
    return 0


if __name__ == "__main__":
    main(sys.argv)
