"""Two flat-shaded gear rings in display lists, turned from the keyboard, in the style of
PyOpenGL-Demo's GLUT/gears.py: tuple light and material vectors, and a keyboard callback
that compares its bytes key with as_8_bit("z") (a name OpenGL.GL and OpenGL.GLUT export).
Written for stencilemu's tests; runs on PyOpenGL as it stands:
    python gears.py
"""
import sys
from math import cos, pi, sin

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

view_rotz = 0.0
gear1 = gear2 = 0
LC_Z = as_8_bit("z")
UC_Z = as_8_bit("Z")


def gear(inner_radius, outer_radius, width, teeth):
    """A toothed ring: its front face as a quad strip, the teeth as quads."""
    da = 2.0 * pi / teeth / 4.0
    glNormal3f(0.0, 0.0, 1.0)
    glBegin(GL_QUAD_STRIP)
    for i in range(teeth + 1):
        angle = i * 2.0 * pi / teeth
        glVertex3f(inner_radius * cos(angle), inner_radius * sin(angle), width * 0.5)
        glVertex3f(outer_radius * cos(angle), outer_radius * sin(angle), width * 0.5)
    glEnd()
    glBegin(GL_QUADS)
    for i in range(teeth):
        angle = i * 2.0 * pi / teeth
        glVertex3f(outer_radius * cos(angle), outer_radius * sin(angle), width * 0.5)
        glVertex3f((outer_radius + 0.5) * cos(angle + da), (outer_radius + 0.5) * sin(angle + da), width * 0.5)
        glVertex3f((outer_radius + 0.5) * cos(angle + 2 * da), (outer_radius + 0.5) * sin(angle + 2 * da),
                   width * 0.5)
        glVertex3f(outer_radius * cos(angle + 3 * da), outer_radius * sin(angle + 3 * da), width * 0.5)
    glEnd()


def init():
    global gear1, gear2
    glLightfv(GL_LIGHT0, GL_POSITION, (5.0, 5.0, 10.0, 0.0))
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    gear1 = glGenLists(1)
    glNewList(gear1, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.1, 0.0, 1.0))
    gear(1.0, 3.0, 1.0, 12)
    glEndList()
    gear2 = glGenLists(1)
    glNewList(gear2, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.0, 0.8, 0.2, 1.0])
    gear(0.5, 1.5, 2.0, 8)
    glEndList()
    glEnable(GL_NORMALIZE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(view_rotz, 0.0, 0.0, 1.0)
    glPushMatrix()
    glTranslatef(-2.0, -1.5, 0.0)
    glCallList(gear1)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(3.2, 1.8, 0.0)
    glRotatef(9.0, 0.0, 0.0, 1.0)
    glCallList(gear2)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def keyboard(k, x, y):
    global view_rotz
    if k == LC_Z:
        view_rotz += 5.0
    elif k == UC_Z:
        view_rotz -= 5.0
    elif k == b"\033":
        sys.exit(0)
    else:
        return
    glutPostRedisplay()


def reshape(width, height):
    h = float(height) / float(width)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -40.0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutCreateWindow(b"gears")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
