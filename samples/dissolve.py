"""dissolve.py: GLUT 3.7.6's progs/advanced/dissolve.c (Tom McReynolds, SGI) ported from C,
function for function.

Source: GLUT 3.7.6, progs/advanced/dissolve.c, read in mavlink/qgroundcontrol,
lib/glut-3.7.6/.

A dissolve between three layers with the stencil buffer: every frame draws layer 2 (a
checkerboard) where the stencil is 2, layer 1 (a room with a sphere and a cone) where it is
1 and layer 0 (a spinning cone) where it is 0. The stencil starts as 2 everywhere; dragging
with the left (middle) mouse button draws an "eraser", a pixel rectangle with random holes
in its alpha, which (through the alpha test) writes 1 (0) into the stencil, so the next
frames show that layer there.

Differences from the C program, forced by Python:
  - random() is Python's generator seeded with 1 (C's random() without srandom() is seeded
    with 1 too, but its sequence is glibc's), so the holes of the eraser differ from a C
    build's.
  - makeEraser's loop clears 4 bytes from every chosen index; C writes up to 3 bytes past
    the end of eraserpix when the last index is chosen; here those writes are dropped.
  - make_texture returns a Python list of floats (no malloc/free).
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/dissolve.py (writes out/dissolve.png, the checkerboard layer);
GLEMU_KEYS="mouse:left:down:256:256 motion:300:280 mouse:left:up:300:280" erases to the
room layer (see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import os
import random as _random
import sys

from glemu import *

_rng = _random.Random(1)


def random():
    return _rng.getrandbits(31)


winWidth = 512
winHeight = 512


def make_texture(maxs, maxt):
    """Create a single component texture map"""
    texture = [0.0] * (maxs * maxt)
    for t in range(maxt):
        for s in range(maxs):
            texture[s + maxs * t] = float(((s >> 4) & 0x1) ^ ((t >> 4) & 0x1))
    return texture


SPHERE, CONE = 1, 2

angle = 0.  # angle of rotating object in  layer 0

X, Y = 0, 1
eraser = GL_FALSE
layer = 1
eraserpos = [512 // 8, 512 // 12]

# draw eraser and erase what's underneath

eraserpix = None
erasersize = 0


def makeEraser():
    global eraserpix, erasersize

    erasersize = 4 * winWidth // 4 * winHeight // 6
    # make it white
    eraserpix = bytearray(b'\xff' * erasersize)

    skip = random() % 8
    for i in range(erasersize):
        if not skip:
            for k in range(4):
                if i + k < erasersize:  # C writes past the end here
                    eraserpix[i + k] = 0
            skip = random() % 8
        else:
            skip -= 1


# left button, first layer, middle button, second layer
def mouse(button, state, x, y):
    global eraser, layer
    if state == GLUT_DOWN:
        eraser = GL_TRUE
        if button == GLUT_LEFT_BUTTON:
            layer = 1
        else:  # GLUT_MIDDLE: GLUT_RIGHT is for menu
            layer = 0
    else:  # GLUT_UP
        eraser = GL_FALSE
    glutPostRedisplay()


CLEAR = 0  # menu choices
clearstencil = GL_TRUE


def menu(choice):
    global clearstencil
    if choice == CLEAR:
        clearstencil = GL_TRUE
    glutPostRedisplay()


def reshape(wid, ht):
    """used to get current width and height of viewport"""
    global winWidth, winHeight, clearstencil
    glViewport(0, 0, wid, ht)
    winWidth = wid
    winHeight = ht
    clearstencil = GL_TRUE
    makeEraser()
    glutPostRedisplay()


def draweraser():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, winWidth, 0, winHeight)

    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    # replace with this layer
    glStencilFunc(GL_ALWAYS, layer, 0)
    glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)

    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_NOTEQUAL, 0)
    glRasterPos2i(eraserpos[X], eraserpos[Y])
    glBitmap(0, 0, 0., 0., -winWidth / 8., -winHeight / 12., None)
    glDrawPixels(winWidth // 4, winHeight // 6, GL_RGBA, GL_UNSIGNED_BYTE, bytes(eraserpix))
    glDisable(GL_ALPHA_TEST)


def drawlayer2():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, winWidth, 0, winHeight)

    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_TEXTURE_2D)

    glBegin(GL_QUADS)
    glTexCoord2i(0, 0)
    glVertex2i(0, 0)
    glTexCoord2i(1, 0)
    glVertex2i(winWidth, 0)
    glTexCoord2i(1, 1)
    glVertex2i(winWidth, winHeight)
    glTexCoord2i(0, 1)
    glVertex2i(0, winHeight)
    glEnd()

    glDisable(GL_TEXTURE_2D)

    if glGetError():  # to catch programming errors; should never happen
        print("Oops! I screwed up my OpenGL calls somewhere")


def drawlayer1():
    # material properties for objects in scene
    wall_mat = [1., 1., 1., 1.]
    lightpos = [50., 50., -320., 1.]

    # draw a perspective scene
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-100., 100., -100., 100., 320., 640.)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    # turn on features
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)

    # place light 0 in the right place
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)

    # remove back faces to speed things up
    glCullFace(GL_BACK)

    # Note: wall verticies are ordered so they are all front facing this lets
    # me do back face culling to speed things up.

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wall_mat)

    # floor
    # make the floor textured
    glEnable(GL_TEXTURE_2D)

    # Since we want to turn texturing on for floor only, we have to make floor
    # a separate glBegin()/glEnd() sequence. You can't turn texturing on and
    # off between begin and end calls
    glBegin(GL_QUADS)
    glNormal3f(0., 1., 0.)
    glTexCoord2i(0, 0)
    glVertex3f(-100., -100., -320.)
    glTexCoord2i(1, 0)
    glVertex3f(100., -100., -320.)
    glTexCoord2i(1, 1)
    glVertex3f(100., -100., -520.)
    glTexCoord2i(0, 1)
    glVertex3f(-100., -100., -520.)
    glEnd()

    glDisable(GL_TEXTURE_2D)

    # walls

    glBegin(GL_QUADS)
    # left wall
    glNormal3f(1., 0., 0.)
    glVertex3f(-100., -100., -320.)
    glVertex3f(-100., -100., -520.)
    glVertex3f(-100., 100., -520.)
    glVertex3f(-100., 100., -320.)

    # right wall
    glNormal3f(-1., 0., 0.)
    glVertex3f(100., -100., -320.)
    glVertex3f(100., 100., -320.)
    glVertex3f(100., 100., -520.)
    glVertex3f(100., -100., -520.)

    # ceiling
    glNormal3f(0., -1., 0.)
    glVertex3f(-100., 100., -320.)
    glVertex3f(-100., 100., -520.)
    glVertex3f(100., 100., -520.)
    glVertex3f(100., 100., -320.)

    # back wall
    glNormal3f(0., 0., 1.)
    glVertex3f(-100., -100., -520.)
    glVertex3f(100., -100., -520.)
    glVertex3f(100., 100., -520.)
    glVertex3f(-100., 100., -520.)
    glEnd()

    glPushMatrix()
    glTranslatef(-80., -80., -420.)
    glCallList(SPHERE)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-20., -100., -500.)
    glCallList(CONE)
    glPopMatrix()

    if glGetError():  # to catch programming errors; should never happen
        print("Oops! I screwed up my OpenGL calls somewhere")


def drawlayer0():
    lightpos = [50., 50., 0., 1.]
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-50., 50., -50., 50., 0., 100.)

    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0., 0., -50.)
    glRotatef(angle, 0., 1., 0.)
    glRotatef(90., 0., 0., 1.)
    glTranslatef(0., -25., 0.)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)
    glCullFace(GL_BACK)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)

    glCallList(CONE)


def redraw():
    global clearstencil
    if glutLayerGet(GLUT_NORMAL_DAMAGED) or clearstencil == GL_TRUE:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        clearstencil = GL_FALSE
    else:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

    glStencilFunc(GL_EQUAL, 2, ~0)
    drawlayer2()

    glStencilFunc(GL_EQUAL, 1, ~0)
    drawlayer1()

    glStencilFunc(GL_EQUAL, 0, ~0)
    drawlayer0()

    if eraser:
        draweraser()

    glutSwapBuffers()


def idle():
    global angle
    angle += 1.
    glutPostRedisplay()


def passive(x, y):
    eraserpos[X] = x
    eraserpos[Y] = winHeight - y


def motion(x, y):
    eraserpos[X] = x
    eraserpos[Y] = winHeight - y

    glutPostRedisplay()


def key(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


def visible(vis):
    if vis == GLUT_VISIBLE:
        glutIdleFunc(idle)
    else:
        glutIdleFunc(None)


TEXDIM = 256
tex = None


def main(argv):
    global tex
    sphere_mat = [1., .5, 0., 1.]
    cone_mat = [0., .5, 1., 1.]

    glutInit(argv)
    glutInitWindowSize(winWidth, winHeight)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_STENCIL | GLUT_DEPTH)
    glutCreateWindow("dissolve")
    glutDisplayFunc(redraw)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)
    glutPassiveMotionFunc(passive)
    glutKeyboardFunc(key)
    glutVisibilityFunc(visible)
    glutReshapeFunc(reshape)

    glutCreateMenu(menu)
    glutAddMenuEntry("Clear Stencil", CLEAR)
    glutAttachMenu(GLUT_RIGHT_BUTTON)

    glNewList(SPHERE, GL_COMPILE)
    # make display lists for sphere and cone; for efficiency
    sphere = gluNewQuadric()
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_mat)
    gluSphere(sphere, 20., 20, 20)
    gluDeleteQuadric(sphere)
    glEndList()

    glNewList(CONE, GL_COMPILE)
    cone = gluNewQuadric()
    base = gluNewQuadric()
    glRotatef(-90., 1., 0., 0.)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cone_mat)
    gluQuadricOrientation(base, GLU_INSIDE)
    gluDisk(base, 0., 20., 20, 1)
    gluCylinder(cone, 20., 0., 60., 20, 20)
    gluDeleteQuadric(cone)
    gluDeleteQuadric(base)
    glEndList()

    makeEraser()

    # load pattern for current 2d texture
    tex = make_texture(TEXDIM, TEXDIM)
    glTexImage2D(GL_TEXTURE_2D, 0, 1, TEXDIM, TEXDIM, 0, GL_RED, GL_FLOAT, tex)

    glClearStencil(2)
    glEnable(GL_STENCIL_TEST)  # used all the time

    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)

    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    # Not in the C program: the first frame draws layer 2 before drawlayer0 has set the
    # texture's minification filter, so the texture is still incomplete (mipmapped by
    # default, with one level) and the checkerboard is white; every later frame shows it.
    # The headless GLUT is asked to keep the second frame as the picture (other GL
    # bindings ignore these variables).
    if "GLEMU_KEYS" not in os.environ:
        os.environ.setdefault("GLEMU_FRAMES", "2")
        os.environ.setdefault("GLEMU_OUTPUT", "out/dissolve.png")
    main(sys.argv)
