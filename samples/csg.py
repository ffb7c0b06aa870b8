"""csg.py: GLUT 3.7.6's progs/advanced/csg.c (Tom McReynolds, SGI) ported from C, function
for function.

Source: GLUT 3.7.6, progs/advanced/csg.c, read in mavlink/qgroundcontrol, lib/glut-3.7.6/.

Constructive solid geometry of a cone (A) and a sphere (B) with the stencil buffer: for
A and B and A - B, the faces of one object inside the other are found by counting, per
pixel, the other object's front faces (INCR, back faces culled) and back faces (DECR, front
faces culled) in front of them, then drawn where the count is odd (GL_NOTEQUAL 0 against
bit 0) or even (GL_EQUAL); the depth buffer is repaired in between with the other object
drawn with glDepthFunc(GL_ALWAYS) and colour writes off.

Differences from the C program, forced by Python:
  - `or` and `and` are Python keywords: the functions are or_ and and_.
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/csg.py (writes out/csg.png, "A only", the cone); GLEMU_KEYS="menu:4"
shows A sub B, "a"/"s" turn the view by 10 degrees, LEFT/RIGHT animate (see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import sys
from math import cos, sin

from glemu import *

CSG_A, CSG_B, CSG_A_OR_B, CSG_A_AND_B, CSG_A_SUB_B, CSG_B_SUB_A = range(6)


def one(a):
    """just draw single object"""
    glEnable(GL_DEPTH_TEST)
    a()
    glDisable(GL_DEPTH_TEST)


def or_(a, b):
    """"or" is easy; simply draw both objects with depth buffering on"""
    glEnable(GL_DEPTH_TEST)
    a()
    b()
    glDisable(GL_DEPTH_TEST)


def firstInsideSecond(a, b, face, test):
    """Set stencil buffer to show the part of a (front or back face) that's
    inside b's volume. Requirements: GL_CULL_FACE enabled, depth func GL_LESS
    Side effects: depth test, stencil func, stencil op"""
    glEnable(GL_DEPTH_TEST)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glCullFace(face)  # controls which face of a to use
    a()  # draw a face of a into depth buffer

    # use stencil plane to find parts of a in b
    glDepthMask(GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glCullFace(GL_BACK)
    b()  # increment the stencil where the front face of b is drawn
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR)
    glCullFace(GL_FRONT)
    b()  # decrement the stencil buffer where the back face of b is drawn
    glDepthMask(GL_TRUE)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)

    glStencilFunc(test, 0, 1)
    glDisable(GL_DEPTH_TEST)

    glCullFace(face)
    a()  # draw the part of a that's in b


def fixDepth(a):
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glEnable(GL_DEPTH_TEST)
    glDisable(GL_STENCIL_TEST)
    glDepthFunc(GL_ALWAYS)
    a()  # draw the front face of a, fixing the depth buffer
    glDepthFunc(GL_LESS)


def and_(a, b):
    """"and" two objects together"""
    firstInsideSecond(a, b, GL_BACK, GL_NOTEQUAL)

    fixDepth(b)

    firstInsideSecond(b, a, GL_BACK, GL_NOTEQUAL)

    glDisable(GL_STENCIL_TEST)  # reset things


def sub(a, b):
    """subtract b from a"""
    firstInsideSecond(a, b, GL_FRONT, GL_NOTEQUAL)

    fixDepth(b)

    firstInsideSecond(b, a, GL_BACK, GL_EQUAL)

    glDisable(GL_STENCIL_TEST)  # reset things


SPHERE, CONE = 1, 2

# Draw a cone
coneX, coneY, coneZ = 0., 0., 0.


def cone():
    glPushMatrix()
    glTranslatef(coneX, coneY, coneZ)
    glTranslatef(0., 0., -30.)
    glCallList(CONE)
    glPopMatrix()


# Draw a sphere
sphereX, sphereY, sphereZ = 0., 0., 0.


def sphere():
    glPushMatrix()
    glTranslatef(sphereX, sphereY, sphereZ)
    glCallList(SPHERE)
    glPopMatrix()


csg_op = CSG_A


def menu(csgop):
    """add menu callback"""
    global csg_op
    csg_op = csgop
    glutPostRedisplay()


viewangle = 0.


def redraw():
    # clear stencil each time
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

    glPushMatrix()
    glRotatef(viewangle, 0., 1., 0.)

    if csg_op == CSG_A:
        one(cone)
    elif csg_op == CSG_B:
        one(sphere)
    elif csg_op == CSG_A_OR_B:
        or_(cone, sphere)
    elif csg_op == CSG_A_AND_B:
        and_(cone, sphere)
    elif csg_op == CSG_A_SUB_B:
        sub(cone, sphere)
    elif csg_op == CSG_B_SUB_A:
        sub(sphere, cone)
    glPopMatrix()
    glutSwapBuffers()


# animate scene by rotating
ANIM_LEFT, ANIM_RIGHT = range(2)
animDirection = ANIM_LEFT


def anim():
    global viewangle
    if animDirection == ANIM_LEFT:
        viewangle -= 3.
    else:
        viewangle += 3.
    glutPostRedisplay()


def special(key, x, y):
    """special keys, like array and F keys"""
    global animDirection
    if key == GLUT_KEY_LEFT:
        glutIdleFunc(anim)
        animDirection = ANIM_LEFT
    elif key == GLUT_KEY_RIGHT:
        glutIdleFunc(anim)
        animDirection = ANIM_RIGHT
    elif key in (GLUT_KEY_UP, GLUT_KEY_DOWN):
        glutIdleFunc(None)


def key(key, x, y):
    global viewangle
    if key == b'a':
        viewangle -= 10.
        glutPostRedisplay()
    elif key == b's':
        viewangle += 10.
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


picked_object = 0
xpos, ypos = 0, 0
newxpos, newypos = 0, 0
startx, starty = 0, 0


def mouse(button, state, x, y):
    global picked_object, xpos, ypos, newxpos, newypos, startx, starty
    if state == GLUT_UP:
        picked_object = button
        xpos += newxpos
        ypos += newypos
        newxpos = 0
        newypos = 0
    else:  # GLUT_DOWN
        startx = x
        starty = y


DEGTORAD = (2 * 3.1415 / 360)


def motion(x, y):
    global newxpos, newypos, coneX, coneY, coneZ, sphereX, sphereY, sphereZ
    newxpos = x - startx
    newypos = starty - y

    r = (newxpos + xpos) * 50. / 512.
    objx = r * cos(viewangle * DEGTORAD)
    objy = (newypos + ypos) * 50. / 512.
    objz = r * sin(viewangle * DEGTORAD)

    if picked_object == CSG_A:
        coneX = objx
        coneY = objy
        coneZ = objz
    elif picked_object == CSG_B:
        sphereX = objx
        sphereY = objy
        sphereZ = objz
    glutPostRedisplay()


def main(argv):
    lightpos = [25., 50., -50., 1.]
    sphere_mat = [1., .5, 0., 1.]
    cone_mat = [0., .5, 1., 1.]

    glutInit(argv)
    glutInitWindowSize(512, 512)
    glutInitDisplayMode(GLUT_STENCIL | GLUT_DEPTH | GLUT_DOUBLE)
    glutCreateWindow("csg")
    glutDisplayFunc(redraw)
    glutKeyboardFunc(key)
    glutSpecialFunc(special)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)

    glutCreateMenu(menu)
    glutAddMenuEntry("A only", CSG_A)
    glutAddMenuEntry("B only", CSG_B)
    glutAddMenuEntry("A or B", CSG_A_OR_B)
    glutAddMenuEntry("A and B", CSG_A_AND_B)
    glutAddMenuEntry("A sub B", CSG_A_SUB_B)
    glutAddMenuEntry("B sub A", CSG_B_SUB_A)
    glutAttachMenu(GLUT_RIGHT_BUTTON)

    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)

    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)

    # make display lists for sphere and cone; for efficiency

    glNewList(SPHERE, GL_COMPILE)
    sphere = gluNewQuadric()
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, sphere_mat)
    gluSphere(sphere, 20., 64, 64)
    gluDeleteQuadric(sphere)
    glEndList()

    glNewList(CONE, GL_COMPILE)
    cone = gluNewQuadric()
    base = gluNewQuadric()
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, cone_mat)
    gluQuadricOrientation(base, GLU_INSIDE)
    gluDisk(base, 0., 15., 64, 1)
    gluCylinder(cone, 15., 0., 60., 64, 64)
    gluDeleteQuadric(cone)
    gluDeleteQuadric(base)
    glEndList()

    glMatrixMode(GL_PROJECTION)
    glOrtho(-50., 50., -50., 50., -50., 50.)
    glMatrixMode(GL_MODELVIEW)
    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
