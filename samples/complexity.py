"""complexity.py: GLUT 3.7.6's progs/advanced97/complexity.c ported from C, function for
function.

Source: GLUT 3.7.6, progs/advanced97/complexity.c (SIGGRAPH 97 course "Programming with
OpenGL: Advanced Rendering"), read in mavlink/qgroundcontrol, lib/glut-3.7.6/.

This program demonstrates how to use the stencil buffer to visualize the depth complexity
of a scene: every fragment increments the stencil (glStencilOp(KEEP, KEEP, INCR); with the
depth test on, only the fragments that pass it, or with "Toggle Depth Test" twice only the
ones that fail it), then "Show Stencil" reads the stencil back with
glReadPixels(GL_STENCIL_INDEX) and draws it as colour indices through the
GL_PIXEL_MAP_I_TO_R/G/B maps: black, shades of green, yellow, orange, red for 12 and more.

Differences from the C program, forced by Python:
  - glReadPixels returns the stencil (no realloc'd buffer); resize keeps the size only.
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/complexity.py (writes out/complexity.png, the lit scene);
GLEMU_KEYS="menu:2 menu:1" shows the depth complexity of all surfaces (see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import sys

from glemu import *

# show contents of stencil buffer
winwid = 512
winht = 512
stencil = None


def resize(wid, ht):
    global winwid, winht
    winwid = wid
    winht = ht
    glViewport(0, 0, wid, ht)


def key(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


rotate = 0
udangle = 0.
lrangle = 0.


def motion(x, y):
    global udangle, lrangle
    if rotate:
        udangle = (y - winht / 2) * 360. / winht
        lrangle = (x - winwid / 2) * 360. / winwid
    glutPostRedisplay()


def mouse(button, state, x, y):
    global rotate
    if state == GLUT_DOWN:
        if button in (GLUT_LEFT_BUTTON,     # rotate the scene up and down
                      GLUT_MIDDLE_BUTTON):  # rotate the scene left and right
            rotate = 1
            motion(x, y)
    else:
        rotate = 0  # overkill; cover right button too


def showstencil():
    """read back stencil buffer, store in memory, draw back colorized"""
    global stencil
    stencil = glReadPixels(0, 0, winwid, winht, GL_STENCIL_INDEX,
                           GL_UNSIGNED_BYTE)

    glRasterPos2i(-1, -1)
    glDrawPixels(winwid, winht, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, stencil)


showdepth = 0
depthtest = 1


def redraw():
    """Called when window needs to be redrawn"""
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

    glEnable(GL_STENCIL_TEST)
    if depthtest:
        glEnable(GL_DEPTH_TEST)

    glPushMatrix()
    glRotatef(lrangle, 0., 1., 0.)
    glRotatef(udangle, 1., 0., 0.)
    glCallList(1)  # draw scene
    glPopMatrix()

    glDisable(GL_STENCIL_TEST)
    glFlush()  # high end machines may need this

    if depthtest:
        glDisable(GL_DEPTH_TEST)

    if showdepth:
        showstencil()

    if glGetError():  # to catch programming errors; should never happen
        print("Oops! I screwed up my OpenGL calls somewhere")
    glutSwapBuffers()


# menu entries mapped to actions
RENDER, SHOW_STENCIL, DEPTH_TEST = range(3)


def menu(choice):
    global showdepth, depthtest
    if choice == RENDER:
        showdepth = 0
    elif choice == SHOW_STENCIL:
        showdepth = 1
    elif choice == DEPTH_TEST:
        depthtest = not depthtest
        if depthtest:
            # show how many pixels were discarded by depth test
            glStencilOp(GL_KEEP, GL_INCR, GL_KEEP)
        else:
            # show how many pixels were written to frame buffer
            glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glutPostRedisplay()


# color map to indicate different depth complexities
map = [
    (0., 0., 0.),
    (0., .25, 0.),
    (0., .5, 0.),
    (0., .75, 0.),
    (0., 1., 0.),
    (.25, 1., 0.),
    (.5, 1., 0.),
    (.75, 1., 0.),
    (1., 1., 0.),
    (1., .75, 0.),
    (1., .5, 0.),
    (1., .25, 0.),
    (1., .0, 0.),
    (1., .0, 0.),
    (1., .0, 0.),
    (1., .0, 0.),
]

# mapsize should be a power of two
mapsize = 16
lightpos = [.5, .5, -1., 1.]


def main(argv):
    rmap, gmap, bmap = [0.0] * mapsize, [0.0] * mapsize, [0.0] * mapsize

    glutInit(argv)
    glutInitWindowSize(winwid, winht)
    glutInitDisplayMode(GLUT_RGBA | GLUT_STENCIL | GLUT_DOUBLE | GLUT_DEPTH)
    glutCreateWindow("visualizing depth complexity")
    glutDisplayFunc(redraw)
    glutKeyboardFunc(key)
    glutReshapeFunc(resize)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)

    glutCreateMenu(menu)
    glutAddMenuEntry("Draw Scene", RENDER)
    glutAddMenuEntry("Show Stencil", SHOW_STENCIL)
    glutAddMenuEntry("Toggle Depth Test", DEPTH_TEST)
    glutAttachMenu(GLUT_RIGHT_BUTTON)

    glStencilFunc(GL_ALWAYS, ~0, ~0)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)

    # draw an interesting scene
    glNewList(1, GL_COMPILE)
    # center
    glPushMatrix()
    glScalef(.2, .2, .2)
    glutSolidTetrahedron()
    glPopMatrix()
    # right
    glTranslatef(.4, 0., 0.)
    glutSolidSphere(.25, 8, 8)
    # left
    glTranslatef(-.8, 0., 0.)
    glutSolidSphere(.25, 8, 8)
    # bottom
    glTranslatef(.4, -.4, 0.)
    glutSolidSphere(.25, 8, 8)
    # top
    glTranslatef(0., .8, 0.)
    glutSolidSphere(.25, 8, 8)

    # lefttop
    glTranslatef(-.5, .1, 0.)
    glutSolidCube(.3)
    # righttop
    glTranslatef(1., 0., 0.)
    glutSolidCube(.3)
    # rightbot
    glTranslatef(0., -1., 0.)
    glutSolidCube(.3)
    # rightbot
    glTranslatef(-1., 0., 0.)
    glutSolidCube(.3)
    glEndList()

    # color ramp to show increasing complexity
    # black shading to green to yellow to red
    for i in range(mapsize):
        rmap[i] = map[i][0]
        gmap[i] = map[i][1]
        bmap[i] = map[i][2]

    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, mapsize, rmap)
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, mapsize, gmap)
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, mapsize, bmap)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)

    glutMainLoop()
    return 0


if __name__ == "__main__":
    main(sys.argv)
