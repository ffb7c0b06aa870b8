"""dinodraw.py: GLUT 3.7's progs/examples/dinodraw.c ported from C, function for function.

Source: GLUT 3.7, progs/examples/dinodraw.c (with trackball.c, here samples/trackball.py).

    Copyright (c) James Bowman 1998, parts (c) Mark J. Kilgard, 1994.
    This program is freely distributable without licensing fees and is provided without
    guarantee or warrantee expressed or implied. This program is -not- in the public
    domain.

Overdraw made visible with the stencil buffer. The left half of the window is the lit,
spinnable dinosaur with "Spin me." stroked beside it in GLUT's Roman font; the right half
draws the same scene again with colour writes off and GL_INCR on both depth outcomes, so
each pixel's stencil counts the fragments that reached it (the depth complexity, text
lines included), then copies stencil bits into colour planes with three full-window
rectangles: bit 0 -> blue, bit 1 -> red, bit 2 -> green, and a count of 8 or more (bits
3..7) -> white.

Differences from the C program, all forced by Python:
  - `sizeof(data)` becomes `len(data)` (the vertex count) in extrudeSolidFromPolygon.
  - showMessage passes each character's code (ord) to glutStrokeCharacter, as C passes
    a char (PyOpenGL takes only an int there).
  - The GL_MULTISAMPLE_SGIS menu case is compiled out in C without that extension's
    header; glemu has no multisampling, so case 3 is left out (its menu entry is only
    added when glutGet(GLUT_WINDOW_NUM_SAMPLES) > 0, which is never here).
  - W / 2 is W // 2 (C's integer division); Quit raises SystemExit (exit(0)).

Run: python samples/dinodraw.py (writes out/dinodraw.png; the window is 600x300: main()
calls glutInitWindowSize after glutInit, which overrides -geometry in GLUT 3.7 too, so
GLEMU_KEYS="reshape:300x150" resizes it instead; menu values: 1 toggle right light, 2 toggle left light, 4 full screen, 5 quit;
a left-button drag spins the dinosaur, with shift it scales:
GLEMU_KEYS="mouse:left:down:100:150 motion:130:150 mouse:left:up:130:150" starts a spin,
see docs/glut.md). Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`,
`from OpenGL.GLU import *`, `from OpenGL.GLUT import *` instead of `from glemu import *`
it runs on PyOpenGL.
"""

# Modified version of Mark J. Kilgard's dinospin that demontrates use of
# stencil buffer to interactively view overdraw.

import sys
from math import sqrt

from glemu import *
from trackball import add_quats, build_rotmatrix, trackball

(RESERVED, BODY_SIDE, BODY_EDGE, BODY_WHOLE, ARM_SIDE, ARM_EDGE, ARM_WHOLE,
 LEG_SIDE, LEG_EDGE, LEG_WHOLE, EYE_SIDE, EYE_EDGE, EYE_WHOLE, DINOSAUR) = range(14)

angle = -150   # in degrees
doubleBuffer, iconic, keepAspect = GL_TRUE, GL_FALSE, GL_FALSE
spinning, moving = 0, 0
beginx, beginy = 0, 0
W, H = 300, 300
curquat = [0.0] * 4
lastquat = [0.0] * 4
bodyWidth = 2.0
newModel = 1
scaling = 0
scalefactor = 1.0
body = [[0, 3], [1, 1], [5, 1], [8, 4], [10, 4], [11, 5],
        [11, 11.5], [13, 12], [13, 13], [10, 13.5], [13, 14], [13, 15], [11, 16],
        [8, 16], [7, 15], [7, 13], [8, 12], [7, 11], [6, 6], [4, 3], [3, 2],
        [1, 2]]
arm = [[8, 10], [9, 9], [10, 9], [13, 8], [14, 9], [16, 9],
       [15, 9.5], [16, 10], [15, 10], [15.5, 11], [14.5, 10], [14, 11], [14, 10],
       [13, 9], [11, 11], [9, 11]]
leg = [[8, 6], [8, 4], [9, 3], [9, 2], [8, 1], [8, 0.5], [9, 0],
       [12, 0], [10, 1], [10, 2], [12, 4], [11, 6], [10, 7], [9, 7]]
eye = [[8.75, 15], [9, 14.7], [9.6, 14.7], [10.1, 15],
       [9.6, 15.25], [9, 15.25]]
lightZeroPosition = [10.0, 4.0, 10.0, 1.0]
lightZeroColor = [0.8, 1.0, 0.8, 1.0]  # green-tinted
lightOnePosition = [-1.0, -2.0, 1.0, 0.0]
lightOneColor = [0.6, 0.3, 0.2, 1.0]  # red-tinted
skinColor, eyeColor = [0.1, 1.0, 0.1, 1.0], [1.0, 0.2, 0.2, 1.0]

tobj = None


def extrudeSolidFromPolygon(data, dataSize, thickness, side, edge, whole):
    global tobj
    vertex = [0.0] * 3
    count = dataSize  # C: dataSize / (2 * sizeof(GLfloat)); here the vertex count

    if tobj is None:
        tobj = gluNewTess()  # create and initialize a GLU polygon tesselation object
        gluTessCallback(tobj, GLU_BEGIN, glBegin)
        gluTessCallback(tobj, GLU_VERTEX, glVertex2fv)  # semi-tricky
        gluTessCallback(tobj, GLU_END, glEnd)
    glNewList(side, GL_COMPILE)
    glShadeModel(GL_SMOOTH)  # smooth minimizes seeing tessellation
    gluBeginPolygon(tobj)
    for i in range(count):
        vertex[0] = data[i][0]
        vertex[1] = data[i][1]
        vertex[2] = 0
        gluTessVertex(tobj, vertex, data[i])
    gluEndPolygon(tobj)
    glEndList()
    glNewList(edge, GL_COMPILE)
    glShadeModel(GL_FLAT)  # flat shade keeps angular hands from being "smoothed"
    glBegin(GL_QUAD_STRIP)
    for i in range(count + 1):
        # mod function handles closing the edge
        glVertex3f(data[i % count][0], data[i % count][1], 0.0)
        glVertex3f(data[i % count][0], data[i % count][1], thickness)
        # Calculate a unit normal by dividing by Euclidean
        # distance. We * could be lazy and use
        # glEnable(GL_NORMALIZE) so we could pass in * arbitrary
        # normals for a very slight performance hit.
        dx = data[(i + 1) % count][1] - data[i % count][1]
        dy = data[i % count][0] - data[(i + 1) % count][0]
        len_ = sqrt(dx * dx + dy * dy)
        glNormal3f(dx / len_, dy / len_, 0.0)
    glEnd()
    glEndList()
    glNewList(whole, GL_COMPILE)
    glFrontFace(GL_CW)
    glCallList(edge)
    glNormal3f(0.0, 0.0, -1.0)  # constant normal for side
    glCallList(side)
    glPushMatrix()
    glTranslatef(0.0, 0.0, thickness)
    glFrontFace(GL_CCW)
    glNormal3f(0.0, 0.0, 1.0)  # opposite normal for other side
    glCallList(side)
    glPopMatrix()
    glEndList()


def makeDinosaur():
    bodyWidth = 3.0

    extrudeSolidFromPolygon(body, len(body), bodyWidth,
                            BODY_SIDE, BODY_EDGE, BODY_WHOLE)
    extrudeSolidFromPolygon(arm, len(arm), bodyWidth / 4,
                            ARM_SIDE, ARM_EDGE, ARM_WHOLE)
    extrudeSolidFromPolygon(leg, len(leg), bodyWidth / 2,
                            LEG_SIDE, LEG_EDGE, LEG_WHOLE)
    extrudeSolidFromPolygon(eye, len(eye), bodyWidth + 0.2,
                            EYE_SIDE, EYE_EDGE, EYE_WHOLE)
    glNewList(DINOSAUR, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, skinColor)
    glCallList(BODY_WHOLE)
    glPushMatrix()
    glTranslatef(0.0, 0.0, bodyWidth)
    glCallList(ARM_WHOLE)
    glCallList(LEG_WHOLE)
    glTranslatef(0.0, 0.0, -bodyWidth - bodyWidth / 4)
    glCallList(ARM_WHOLE)
    glTranslatef(0.0, 0.0, -bodyWidth / 4)
    glCallList(LEG_WHOLE)
    glTranslatef(0.0, 0.0, bodyWidth / 2 - 0.1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, eyeColor)
    glCallList(EYE_WHOLE)
    glPopMatrix()
    glEndList()


def recalcModelView():
    global newModel
    m = [[0.0] * 4 for _ in range(4)]

    glPopMatrix()
    glPushMatrix()
    build_rotmatrix(m, curquat)
    glMultMatrixf([m[i][j] for i in range(4) for j in range(4)])  # &m[0][0]
    glScalef(scalefactor, scalefactor, scalefactor)
    glTranslatef(-8, -8, -bodyWidth / 2)
    newModel = 0


def showMessage(x, y, z, message):
    glPushMatrix()
    glDisable(GL_LIGHTING)
    glTranslatef(x, y, z)
    glScalef(.02, .02, .02)
    for c in message:
        glutStrokeCharacter(GLUT_STROKE_ROMAN, ord(c))
    glEnable(GL_LIGHTING)
    glPopMatrix()


def redraw():
    if newModel:
        recalcModelView()

    glClear(GL_COLOR_BUFFER_BIT |
            GL_DEPTH_BUFFER_BIT |
            GL_STENCIL_BUFFER_BIT)

    # Draw the real scene in the left viewport...
    glViewport(0, 0, W // 2, H)

    glDisable(GL_STENCIL_TEST)
    glCallList(DINOSAUR)
    showMessage(2, 7.1, 4.1, "Spin me.")

    # ...and the overdraw indicator in the right viewport
    glViewport(W // 2, 0, W // 2, H)

    # First draw the scene again, this time without color updates,
    # just counting pixels drawn in the stencil buffer.
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0)
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glCallList(DINOSAUR)
    showMessage(2, 7.1, 4.1, "Spin me.")

    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)

    glColor3f(1.0, 1.0, 1.0)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

    # Copy bit 0 into the blue plane
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE)
    glStencilFunc(GL_NOTEQUAL, 0, 0xf8 | 0x01)
    glRectf(-1.0, -1.0, 1.0, 1.0)

    # Copy bit 1 into the red plane
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE)
    glStencilFunc(GL_NOTEQUAL, 0, 0xf8 | 0x02)
    glRectf(-1.0, -1.0, 1.0, 1.0)

    # Copy bit 2 into the green plane
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE)
    glStencilFunc(GL_NOTEQUAL, 0, 0xf8 | 0x04)
    glRectf(-1.0, -1.0, 1.0, 1.0)

    # Note that anything greater than 7 will have one of  bits 3-7 set,
    # hence will be drawn on all three planes by the mask with 0xf8 above.
    # So anything overdrawn 7 or more times will be drawn in white.

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glPopMatrix()

    glutSwapBuffers()


def myReshape(w, h):
    global W, H
    glViewport(0, 0, w // 2, h)
    W = w
    H = h


def mouse(button, state, x, y):
    global spinning, moving, beginx, beginy, scaling
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        spinning = 0
        glutIdleFunc(None)
        moving = 1
        beginx = x
        beginy = y
        if glutGetModifiers() & GLUT_ACTIVE_SHIFT:
            scaling = 1
        else:
            scaling = 0
    if button == GLUT_LEFT_BUTTON and state == GLUT_UP:
        moving = 0


def animate():
    global newModel
    add_quats(lastquat, curquat, curquat)
    newModel = 1
    glutPostRedisplay()


def motion(x, y):
    global scalefactor, beginx, beginy, newModel, spinning
    if scaling:
        scalefactor = scalefactor * (1.0 + ((float(beginy - y)) / H))
        beginx = x
        beginy = y
        newModel = 1
        glutPostRedisplay()
        return
    if moving:
        trackball(lastquat,
                  (2.0 * beginx - W) / W,
                  (H - 2.0 * beginy) / H,
                  (2.0 * x - W) / W,
                  (H - 2.0 * y) / H
                  )
        beginx = x
        beginy = y
        spinning = 1
        glutIdleFunc(animate)


lightZeroSwitch, lightOneSwitch = GL_TRUE, GL_TRUE


def controlLights(value):
    global lightZeroSwitch, lightOneSwitch
    if value == 1:
        lightZeroSwitch = not lightZeroSwitch
        if lightZeroSwitch:
            glEnable(GL_LIGHT0)
        else:
            glDisable(GL_LIGHT0)
    elif value == 2:
        lightOneSwitch = not lightOneSwitch
        if lightOneSwitch:
            glEnable(GL_LIGHT1)
        else:
            glDisable(GL_LIGHT1)
    elif value == 4:
        glutFullScreen()
    elif value == 5:
        sys.exit(0)
    glutPostRedisplay()


def vis(visible):
    if visible == GLUT_VISIBLE:
        if spinning:
            glutIdleFunc(animate)
    else:
        if spinning:
            glutIdleFunc(None)


def main(argv):
    glutInit(argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
    trackball(curquat, 0.0, 0.0, 0.0, 0.0)
    glutInitWindowSize(600, 300)
    glutCreateWindow("dinodraw")
    glutDisplayFunc(redraw)
    glutReshapeFunc(myReshape)
    glutVisibilityFunc(vis)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)
    glutCreateMenu(controlLights)
    glutAddMenuEntry("Toggle right light", 1)
    glutAddMenuEntry("Toggle left light", 2)
    if glutGet(GLUT_WINDOW_NUM_SAMPLES) > 0:
        glutAddMenuEntry("Toggle multisampling", 3)
        glutSetWindowTitle("dinospin (multisample capable)")
    glutAddMenuEntry("Full screen", 4)
    glutAddMenuEntry("Quit", 5)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    makeDinosaur()
    glEnable(GL_CULL_FACE)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(40.0,  # field of view in degree
                   1.0,  # aspect ratio
                   1.0, 40.0)  # Z near, Z far
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0.0, 0.0, 30.0,  # eye is at (0,0,30)
              0.0, 0.0, 0.0,  # center is at (0,0,0)
              0.0, 1.0, 0.)  # up is in positive Y direction
    glPushMatrix()  # dummy push so we can pop on model recalc
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    glLightfv(GL_LIGHT0, GL_POSITION, lightZeroPosition)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, lightZeroColor)
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.1)
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05)
    glLightfv(GL_LIGHT1, GL_POSITION, lightOnePosition)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, lightOneColor)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLineWidth(2.0)
    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
