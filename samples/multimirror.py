"""multimirror.py: GLUT 3.7.6's progs/advanced97/multimirror.c ported from C, function for
function.

Source: GLUT 3.7.6, progs/advanced97/multimirror.c (SIGGRAPH 97 course "Programming with
OpenGL: Advanced Rendering"), read in mavlink/qgroundcontrol, lib/glut-3.7.6/.

Two facing mirrors on the left and right walls of a room, reflected into each other: each
mirror is drawn into the stencil buffer only (INCR where the stencil holds the current
level), then the scene is drawn again through the mirror's reflection (a scale and a
translation on the projection matrix) where the stencil holds the next level, recursively,
until the passes are used up.

Differences from the C program, forced by Python:
  - The Mirror struct is a small class; `(unsigned)-1` (no mirror yet) is 0xffffffff.
  - `trunc` is C's non-SGI fallback, (double)(int)x.
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.
  - The __main__ block sets two GLEMU_* defaults (see there) so that the headless GLUT
    keeps a frame drawn after the first reshape.

Run: python samples/multimirror.py [single]   (any argument: single buffered, as in C)
(writes out/multimirror.png, 256 x 256: glutInitWindowSize comes after glutInit, so, as
in GLUT, it wins over -geometry; keys: + / - change the number of passes, h heads-up view,
for example GLEMU_KEYS="h" GLEMU_FRAMES=3; see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import os
import sys
from math import pi as M_PI, tan

from glemu import *

cone = base = qsphere = None


def trunc(x):
    return float(int(x))


draw_passes = 8

headsUp = 0


class Mirror:
    def __init__(self, verts, scale, trans):
        self.verts = verts
        self.scale = scale
        self.trans = trans


mirrors = [
    # mirror on the left wall
    Mirror([[-1., -.75, -.75], [-1., .75, -.75], [-1., .75, .75], [-1, -.75, .75]],
           [-1, 1, 1], [2, 0, 0]),

    # mirror on right wall
    Mirror([[1., -.75, .75], [1., .75, .75], [1., .75, -.75], [1., -.75, -.75]],
           [-1, 1, 1], [-2, 0, 0]),
]
nMirrors = 2


def init():
    global cone, qsphere
    lightpos = [.5, .75, 1.5, 1]

    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)

    glEnable(GL_CULL_FACE)

    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

    cone = gluNewQuadric()
    qsphere = gluNewQuadric()


def make_viewpoint():
    if headsUp:
        width = (1 + 2 * (draw_passes // nMirrors)) * 1.25
        height = (width / tan((30. / 360.) * (2. * M_PI))) + 1

        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(60, 1, height - 3, height + 3)
        gluLookAt(0, height, 0,
                  0, 0, 0,
                  0, 0, 1)
    else:
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(60, 1, .01, 4 + 2 * (draw_passes // nMirrors))
        gluLookAt(-2, 0, .75,
                  0, 0, 0,
                  0, 1, 0)

    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def reshape(w, h):
    glViewport(0, 0, w, h)
    make_viewpoint()


def draw_room():
    # material for the walls, floor, ceiling
    wall_mat = [1., 1., 1., 1.]

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wall_mat)

    glBegin(GL_QUADS)

    # floor
    glNormal3f(0, 1, 0)
    glVertex3f(-1, -1, 1)
    glVertex3f(1, -1, 1)
    glVertex3f(1, -1, -1)
    glVertex3f(-1, -1, -1)

    # ceiling
    glNormal3f(0, -1, 0)
    glVertex3f(-1, 1, -1)
    glVertex3f(1, 1, -1)
    glVertex3f(1, 1, 1)
    glVertex3f(-1, 1, 1)

    # left wall
    glNormal3f(1, 0, 0)
    glVertex3f(-1, -1, -1)
    glVertex3f(-1, 1, -1)
    glVertex3f(-1, 1, 1)
    glVertex3f(-1, -1, 1)

    # right wall
    glNormal3f(-1, 0, 0)
    glVertex3f(1, -1, 1)
    glVertex3f(1, 1, 1)
    glVertex3f(1, 1, -1)
    glVertex3f(1, -1, -1)

    # far wall
    glNormal3f(0, 0, 1)
    glVertex3f(-1, -1, -1)
    glVertex3f(1, -1, -1)
    glVertex3f(1, 1, -1)
    glVertex3f(-1, 1, -1)

    # back wall
    glNormal3f(0, 0, -1)
    glVertex3f(-1, 1, 1)
    glVertex3f(1, 1, 1)
    glVertex3f(1, -1, 1)
    glVertex3f(-1, -1, 1)
    glEnd()


def draw_cone():
    cone_mat = [0., .5, 1., 1.]

    glPushMatrix()
    glTranslatef(0, -1, 0)
    glRotatef(-90, 1, 0, 0)

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cone_mat)

    gluCylinder(cone, .3, 0, 1.25, 20, 1)

    glPopMatrix()


def draw_sphere(secs):
    sphere_mat = [1., .5, 0., 1.]

    # one revolution every 10 seconds...
    secs = secs - 10. * trunc(secs / 10.)
    angle = (secs / 10.) * (360.)

    glPushMatrix()
    glTranslatef(0, -.3, 0)
    glRotatef(angle, 0, 1, 0)
    glTranslatef(.6, 0, 0)

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_mat)
    gluSphere(qsphere, .3, 20, 20)

    glPopMatrix()


def get_secs():
    return glutGet(GLUT_ELAPSED_TIME) / 1000.0


def draw_mirror(m):
    glBegin(GL_QUADS)
    glVertex3fv(m.verts[0])
    glVertex3fv(m.verts[1])
    glVertex3fv(m.verts[2])
    glVertex3fv(m.verts[3])
    glEnd()


# A note on matrix management:  it would be easier to use push and
# pop to save and restore the matrices, but the projection matrix stack
# is very shallow, so we just undo what we did.  In the extreme this
# could lead to mathematic error.

def reflect_through_mirror(m, cullFace):
    newCullFace = GL_BACK if cullFace == GL_FRONT else GL_FRONT

    glMatrixMode(GL_PROJECTION)
    glScalef(m.scale[0], m.scale[1], m.scale[2])
    glTranslatef(m.trans[0], m.trans[1], m.trans[2])
    glMatrixMode(GL_MODELVIEW)

    # must flip the cull face since reflection reverses the orientation
    # of the polygons
    glCullFace(newCullFace)

    return newCullFace


def undo_reflect_through_mirror(m, cullFace):
    glMatrixMode(GL_PROJECTION)
    glTranslatef(-m.trans[0], -m.trans[1], -m.trans[2])
    glScalef(1. / m.scale[0], 1. / m.scale[1], 1. / m.scale[2])
    glMatrixMode(GL_MODELVIEW)

    glCullFace(cullFace)


def draw_scene(secs, passes, cullFace, stencilVal, mirror):
    # one pass to draw the real scene
    passes -= 1

    # only draw in my designated locations
    glStencilFunc(GL_EQUAL, stencilVal, 0xffffffff)

    # draw things which may obscure the mirrors first
    draw_sphere(secs)
    draw_cone()

    # now draw the appropriate number of mirror reflections.  for
    # best results, we perform a depth-first traversal by allocating
    # a number of passes for each of the mirrors.
    if mirror != 0xffffffff:
        passesPerMirror = passes // (nMirrors - 1)
        passesPerMirrorRem = passes % (nMirrors - 1)
        if passes > nMirrors - 1:
            drawMirrors = nMirrors - 1
        else:
            drawMirrors = passes
    else:
        # mirror == -1 means that this is the initial scene (there was no
        # mirror)
        passesPerMirror = passes // nMirrors
        passesPerMirrorRem = passes % nMirrors
        if passes > nMirrors:
            drawMirrors = nMirrors
        else:
            drawMirrors = passes
    i = 0
    while drawMirrors > 0:
        curMirror = i % nMirrors
        i += 1
        if curMirror == mirror:
            continue
        drawMirrors -= 1

        # draw mirror into stencil buffer but not color or depth buffers
        glColorMask(0, 0, 0, 0)
        glDepthMask(0)
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
        draw_mirror(mirrors[curMirror])
        glColorMask(1, 1, 1, 1)
        glDepthMask(1)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

        # draw reflected scene
        newCullFace = reflect_through_mirror(mirrors[curMirror], cullFace)
        if passesPerMirrorRem:
            draw_scene(secs, passesPerMirror + 1, newCullFace, stencilVal + 1,
                       curMirror)
            passesPerMirrorRem -= 1
        else:
            draw_scene(secs, passesPerMirror, newCullFace, stencilVal + 1,
                       curMirror)
        undo_reflect_through_mirror(mirrors[curMirror], cullFace)

        # back to our stencil value
        glStencilFunc(GL_EQUAL, stencilVal, 0xffffffff)

    draw_room()


def draw():
    secs = get_secs()

    glDisable(GL_STENCIL_TEST)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

    if not headsUp:
        glEnable(GL_STENCIL_TEST)
    draw_scene(secs, draw_passes, GL_BACK, 0, 0xffffffff)
    glDisable(GL_STENCIL_TEST)

    if headsUp:
        # draw a red floor on the original scene
        glDisable(GL_LIGHTING)
        glBegin(GL_QUADS)
        glColor3f(1, 0, 0)
        glVertex3f(-1, -.95, 1)
        glVertex3f(1, -.95, 1)
        glVertex3f(1, -.95, -1)
        glVertex3f(-1, -.95, -1)
        glEnd()
        glEnable(GL_LIGHTING)

    err = glGetError()
    if err != GL_NO_ERROR:
        print("Error:  %s" % gluErrorString(err))

    glutSwapBuffers()


def key(key, x, y):
    global draw_passes, headsUp
    if key in (b'.', b'>', b'+', b'='):
        draw_passes += 1
        print("Passes = %d" % draw_passes)
        make_viewpoint()
    elif key in (b',', b'<', b'-', b'_'):
        draw_passes -= 1
        if draw_passes < 1:
            draw_passes = 1
        print("Passes = %d" % draw_passes)
        make_viewpoint()
    elif key in (b'h', b'H'):
        # heads up mode
        headsUp = (headsUp == 0)
        make_viewpoint()
    elif key == b'\x1b':
        sys.exit(0)


MIN_COLOR_BITS = 4
MIN_DEPTH_BITS = 8


def main(argv):
    argv = glutInit(argv)
    glutInitWindowSize(256, 256)
    glutInitWindowPosition(0, 0)
    if len(argv) > 1:
        glutInitDisplayString("samples stencil>=3 rgb depth")
    else:
        glutInitDisplayString("samples stencil>=3 rgb double depth")
    glutCreateWindow(argv[0])
    glutDisplayFunc(draw)
    glutIdleFunc(draw)
    glutKeyboardFunc(key)
    glutReshapeFunc(reshape)
    init()

    glutMainLoop()
    return 0


if __name__ == "__main__":
    # Not in the C program: the idle callback draws once before GLUT's first reshape (the
    # window's expose comes later, in GLUT 3.7 too) and swaps, which shows a frame in a
    # double buffered window; so the headless GLUT is asked to keep the second frame as
    # the picture (other GL bindings ignore these). Single buffered ("single"), idle
    # drawing shows no frame of its own: the first frame is the display callback's.
    if len(sys.argv) <= 1:
        os.environ.setdefault("GLEMU_FRAMES", "2")
        os.environ.setdefault("GLEMU_OUTPUT", "out/multimirror.png")
    main(sys.argv)
