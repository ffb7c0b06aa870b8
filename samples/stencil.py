"""stencil.py: the "Stencil Test" sample (stencil.c) ported from C, function for function.

Source: SGI's OpenGL sample programs, samples/stencil.c (as shipped in SGI's ogl-sample
tree, with -sb/-db options; Mesa's progs/samples/stencil.c is the same program in
single-buffer mode). No GL_LIGHTING, texturing or display lists: nothing was substituted.

    Copyright (c) 1991, 1992, 1993 Silicon Graphics, Inc.
    Permission to use, copy, modify, distribute, and sell this software and its
    documentation for any purpose is hereby granted without fee, provided that (i) the
    above copyright notices and this permission notice appear in all copies of the
    software and related documentation, and (ii) the name of Silicon Graphics may not be
    used in any advertising or publicity relating to the software without the specific,
    prior written permission of Silicon Graphics.
    THE SOFTWARE IS PROVIDED "AS-IS" AND WITHOUT WARRANTY OF ANY KIND.

What it draws, with a one-bit stencil write mask:
  1. a red triangle, writing stencil 1 where it covers (ALWAYS, REPLACE);
  2. a green square where the stencil is 1 (EQUAL 1). Inside the triangle the test
     passes and the stencil is decremented to 0; outside it fails and the stencil is
     incremented to 1;
  3. a blue square where the stencil is 1: exactly the part of the square outside the
     triangle.
So the stencil ends as 1 on (triangle XOR square) and the picture shows red, green and
blue regions.

Run: python samples/stencil.py [-sb | -db]      (writes out/stencil.png)
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLUT
import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import sys

from glemu import *

doubleBuffer = GL_FALSE


def Init():
    glClearColor(0.0, 0.0, 0.0, 0.0)

    glClearStencil(0)
    glStencilMask(1)
    glEnable(GL_STENCIL_TEST)


def Reshape(width, height):
    glViewport(0, 0, width, height)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)


def Key(key, x, y):
    # PyOpenGL passes the key as a one-byte bytes object.
    if key == b"\x1b":  # 27, Escape
        sys.exit(0)


def Draw():
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

    glStencilFunc(GL_ALWAYS, 1, 1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)

    glColor3ub(200, 0, 0)
    glBegin(GL_POLYGON)
    glVertex3i(-4, -4, 0)
    glVertex3i(4, -4, 0)
    glVertex3i(0, 4, 0)
    glEnd()

    glStencilFunc(GL_EQUAL, 1, 1)
    glStencilOp(GL_INCR, GL_KEEP, GL_DECR)

    glColor3ub(0, 200, 0)
    glBegin(GL_POLYGON)
    glVertex3i(3, 3, 0)
    glVertex3i(-3, 3, 0)
    glVertex3i(-3, -3, 0)
    glVertex3i(3, -3, 0)
    glEnd()

    glStencilFunc(GL_EQUAL, 1, 1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

    glColor3ub(0, 0, 200)
    glBegin(GL_POLYGON)
    glVertex3i(3, 3, 0)
    glVertex3i(-3, 3, 0)
    glVertex3i(-3, -3, 0)
    glVertex3i(3, -3, 0)
    glEnd()

    if doubleBuffer:
        glutSwapBuffers()
    else:
        glFlush()


def Args(argv):
    global doubleBuffer

    doubleBuffer = GL_FALSE

    for arg in argv[1:]:
        if arg == b"-sb":
            doubleBuffer = GL_FALSE
        elif arg == b"-db":
            doubleBuffer = GL_TRUE


def main(argv):
    argv = glutInit(argv)  # like PyOpenGL: returns argv (as bytes) without GLUT's options
    Args(argv)

    type = GLUT_RGB | GLUT_STENCIL
    type |= GLUT_DOUBLE if doubleBuffer else GLUT_SINGLE
    glutInitDisplayMode(type)
    glutInitWindowSize(300, 300)
    glutCreateWindow("Stencil Test")

    Init()

    glutReshapeFunc(Reshape)
    glutKeyboardFunc(Key)
    glutDisplayFunc(Draw)
    glutMainLoop()


if __name__ == "__main__":
    main(sys.argv)
