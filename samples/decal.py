"""decal.py: GLUT 3.7.6's progs/advanced/decal.c (Tom McReynolds, SGI) ported from C,
function for function.

Source: GLUT 3.7.6, progs/advanced/decal.c, read in mavlink/qgroundcontrol, lib/glut-3.7.6/.

Co-planar decals with the stencil buffer: the base (a red dodecahedron) writes stencil 1
where it is drawn, then the decal (a green "T" lying in the plane of one face) is drawn
with the depth test passing always, only where the stencil is 1: no z-fighting with the
face under it, and nothing outside the base.

decal.c puts the T 7.265 from the centre, but the face of GLUT's dodecahedron scaled by 5
lies at 5 x 1.37638 = 6.882: the decal floats 0.38 in front of its face, so drawn without
the stencil (depth-tested as any polygon) it looks the same. Two keys, not in decal.c,
show what the technique is for:
  - 'c' lays the decal exactly in its face's plane (coplanar, as a decal is meant to be);
  - 's' draws the decal without the stencil, depth-tested with the base's GL_LESS: on a
    coplanar decal the face wins wherever their depths tie or round its way (z-fighting).

Differences from the C program, forced by Python:
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/decal.py (writes out/decal.png: the first frames show the decal's
face turned away, culled); GLEMU_FRAMES=123 GLEMU_OUTPUT=out/decal.png shows frame 123,
angle 122, the decal facing the eye (see docs/glut.md); GLEMU_KEYS="c s" adds the
coplanar decal without stencil.
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import sys

from glemu import *


# Additions (see above): the decal without stencil, and in its face's plane.
useStencil = 1
coplanar = 0
FACE_DISTANCE = 6.8819   # 5 x the inradius of GLUT's dodecahedron (circumradius sqrt(3))


def key(key, x, y):
    global useStencil, coplanar
    if key == b'\x1b':
        sys.exit(0)
    elif key == b's':
        useStencil = 1 - useStencil
        glutPostRedisplay()
    elif key == b'c':
        coplanar = 1 - coplanar
        glutPostRedisplay()


def decal_poly():
    """decal shape polygon onto base"""
    glBegin(GL_QUADS)
    glNormal3f(0., 0., -1.)
    glVertex3i(-2, 2, 0)
    glVertex3i(-2, 3, 0)
    glVertex3i(2, 3, 0)
    glVertex3i(2, 2, 0)

    glVertex3f(-.5, -3., 0)
    glVertex3f(-.5, 2., 0)
    glVertex3f(.5, 2., 0)
    glVertex3f(.5, -3., 0)
    glEnd()


angle = 0


def redraw():
    # clear stencil each time
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 1)
    glStencilOp(GL_KEEP, GL_REPLACE, GL_REPLACE)
    glDepthFunc(GL_LESS)

    glPushMatrix()
    glColor3f(1., 0., 0.)
    glTranslatef(0., 0., -10.)
    glScalef(5., 5., 5.)
    glRotatef(float(angle), 0., 1., 0.)
    glEnable(GL_NORMALIZE)
    glutSolidDodecahedron()
    glDisable(GL_NORMALIZE)
    glPopMatrix()

    if useStencil:
        glStencilFunc(GL_EQUAL, 1, 1)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glDepthFunc(GL_ALWAYS)
    else:
        glDisable(GL_STENCIL_TEST)

    glPushMatrix()
    glTranslatef(0., 0., -10.)
    glRotatef(float(angle), 0., 1., 0.)
    glRotatef(58.285, 0., 1., 0.)
    if coplanar:
        glTranslatef(0., 0., -FACE_DISTANCE)
    else:
        glTranslatef(0., 0., -7.265)
    glColor3f(0., 1., 0.)
    decal_poly()
    glPopMatrix()

    glDisable(GL_STENCIL_TEST)

    glutSwapBuffers()


def anim():
    global angle
    angle = (angle + 1) % 360
    glutPostRedisplay()


def visible(vis):
    if vis == GLUT_VISIBLE:
        glutIdleFunc(anim)
    else:
        glutIdleFunc(None)


def main(argv):
    lightpos = [10., 5., 0., 1.]

    glutInit(argv)
    glutInitWindowSize(512, 512)
    glutInitDisplayMode(GLUT_STENCIL | GLUT_DEPTH | GLUT_DOUBLE)
    glutCreateWindow("decal")
    glutDisplayFunc(redraw)
    glutKeyboardFunc(key)
    glutVisibilityFunc(visible)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-10., 10., -10., 10., 0., 20.)
    glMatrixMode(GL_MODELVIEW)

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)

    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)

    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
