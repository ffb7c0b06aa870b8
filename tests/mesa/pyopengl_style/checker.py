"""A checkerboard texture on a tilted quad, in the style of PyOpenGL-Demo's NeHe lessons:
the image is numpy bytes, its size checked against glGetIntegerv(GL_MAX_TEXTURE_SIZE) (a
number a program compares and formats with %d), the texture name from glGenTextures(1).
Written for stencilemu's tests; runs on PyOpenGL as it stands:
    python checker.py
"""
import sys

import numpy

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

texture = 0


def make_image(size):
    i, j = numpy.indices((size, size))
    on = ((i // 4 + j // 4) % 2).astype(numpy.uint8)
    image = numpy.zeros((size, size, 3), numpy.uint8)
    image[..., 0] = 255 * on
    image[..., 1] = 64 + 128 * on
    image[..., 2] = 255 - 255 * on
    return image


def init():
    global texture
    size = 32
    max_size = glGetIntegerv(GL_MAX_TEXTURE_SIZE)
    if size > max_size:
        raise RuntimeError("Texture image (%d) is larger than supported by GL %d." % (size, max_size))
    image = make_image(size).tobytes()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, texture)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 0.0)
    glEnd()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(width) / float(height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"checker")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
