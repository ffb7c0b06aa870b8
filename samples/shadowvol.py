"""shadowvol.py: GLUT 3.7.6's progs/advanced/shadowvol.c ported from C, function for function.

Source: GLUT 3.7.6 progs/advanced/shadowvol.c ("shadowvol.c - by Tom McReynolds, SGI"),
as kept in mavlink/qgroundcontrol, lib/glut-3.7.6/progs/advanced/shadowvol.c.

The seed's "counting enters & leaves": the scene is drawn into the depth buffer only; the
shadow volume of a triangle (quads from its edges away from the light) increments the
stencil where its front faces pass the depth test (glCullFace(GL_BACK), GL_INCR) and
decrements it where its back faces do (glCullFace(GL_FRONT), GL_DECR); then the scene is
drawn twice with GL_LEQUAL: without the light where the stencil is odd (inside the volume)
and with it where the stencil is even.

Differences from the C program, all forced by Python:
  - make_texture returns a Python list of floats (the C malloc'ed GLfloat array); the
    ShadObj struct becomes a small class holding a flat list and an index count.
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/shadowvol.py   (writes out/shadowvol.png; the window is 512x512, as
glutInitWindowSize asks after glutInit; menu values 0 no shadows, 1 no light, 2 show
volume, 3 shadows: GLEMU_KEYS="menu:3" shows the shadows, see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""

# Shadows: Shadow maps

import sys

from glemu import *

# Demonstrate shadow volumes


def make_texture(maxs, maxt):
    """Create a single component texture map"""
    texture = [0.0] * (maxs * maxt)
    for t in range(maxt):
        for s in range(maxs):
            texture[s + maxs * t] = float(((s >> 4) & 0x1) ^ ((t >> 4) & 0x1))
    return texture


SPHERE, CONE, LIGHT, SHADOWVOL = range(1, 5)


class ShadObj:
    def __init__(self):
        self.verticies = None
        self.normal = None
        self.n = 0  # number of verticies


shadVerts = [30., 30., -350.,
             60., 20., -340.,
             40., 40., -400.]

shadNormal = [1., 1., 1.]
shadower = ShadObj()

X, Y, Z = range(3)


def extend(new, light, vertex, t):
    """simple way to extend a point to build shadow volume"""
    delta = [0.0] * 3

    delta[X] = vertex[X] - light[X]
    delta[Y] = vertex[Y] - light[Y]
    delta[Z] = vertex[Z] - light[Z]

    new[X] = light[X] + delta[X] * t
    new[Y] = light[Y] + delta[Y] * t
    new[Z] = light[Z] + delta[Z] * t


def makeShadowVolume(shadower, light, t, dlist):
    """Create a shadow volume in a display list"""
    # XXX light should have 4 compoents
    newv = [0.0] * 3
    v = shadower.verticies

    glNewList(dlist, GL_COMPILE)
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    # for debugging
    glColor3f(.2, .8, .4)
    for i in range(shadower.n):
        glVertex3fv(v[i * 3:i * 3 + 3])
        extend(newv, light, v[i * 3:i * 3 + 3], t)
        glVertex3fv(newv)
        j = (i + 1) % shadower.n
        extend(newv, light, v[j * 3:j * 3 + 3], t)
        glVertex3fv(newv)
        glVertex3fv(v[j * 3:j * 3 + 3])
    glEnd()
    glEnable(GL_LIGHTING)
    glEndList()


def sphere():
    glPushMatrix()
    glTranslatef(60., -50., -360.)
    glCallList(SPHERE)
    glPopMatrix()


def cone():
    glPushMatrix()
    glTranslatef(-40., -40., -400.)
    glCallList(CONE)
    glPopMatrix()


NONE, NOLIGHT, VOLUME, SHADOW = range(4)

rendermode = NONE


def menu(mode):
    global rendermode
    rendermode = mode
    glutPostRedisplay()


leftwallshadow = [[0.0] * 4 for _ in range(4)]
floorshadow = [[0.0] * 4 for _ in range(4)]

lightpos = [50., 50., -340., 1.]

# render()'s static materials
shad_mat = [1., .1, .1, 1.]
# material properties for objects in scene
wall_mat = [1., 1., 1., 1.]


def render(obj):
    """render while jittering the shadows"""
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

    cone()

    sphere()

    glCallList(LIGHT)

    # draw shadowing object
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, shad_mat)
    glBegin(GL_POLYGON)
    glNormal3fv(obj.normal)
    v = obj.verticies
    for i in range(obj.n):
        glVertex3fv(v[i * 3:i * 3 + 3])
    glEnd()


def redraw():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    if rendermode == NONE:
        render(shadower)
    elif rendermode == NOLIGHT:
        glDisable(GL_LIGHT0)
        render(shadower)
        glEnable(GL_LIGHT0)
    elif rendermode == VOLUME:
        render(shadower)
        glCallList(SHADOWVOL)
    elif rendermode == SHADOW:
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        render(shadower)  # render scene in depth buffer

        glEnable(GL_STENCIL_TEST)
        glDepthMask(GL_FALSE)
        glStencilFunc(GL_ALWAYS, 0, 0)

        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
        glCullFace(GL_BACK)  # increment using front face of shadow volume
        glCallList(SHADOWVOL)

        glStencilOp(GL_KEEP, GL_KEEP, GL_DECR)
        glCullFace(GL_FRONT)  # increment using front face of shadow volume
        glCallList(SHADOWVOL)

        glDepthMask(GL_TRUE)
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glCullFace(GL_BACK)
        glDepthFunc(GL_LEQUAL)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)

        glStencilFunc(GL_EQUAL, 1, 1)  # draw shadowed part
        glDisable(GL_LIGHT0)
        render(shadower)

        glStencilFunc(GL_EQUAL, 0, 1)  # draw lit part
        glEnable(GL_LIGHT0)
        render(shadower)

        glDepthFunc(GL_LESS)
        glDisable(GL_STENCIL_TEST)

    glutSwapBuffers()  # high end machines may need this


def key(key, x, y):
    # PyOpenGL passes the key as a one-byte bytes object.
    if key == b"\033":
        sys.exit(0)


TEXDIM = 256


def main(argv):
    """Parse arguments, and set up interface between OpenGL and window system"""
    spheremat = [1., .5, 0., 1.]
    conemat = [0., .5, 1., 1.]

    glutInit(argv)
    glutInitWindowSize(512, 512)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL | GLUT_DOUBLE)
    glutCreateWindow("shadow volumes")
    glutDisplayFunc(redraw)
    glutKeyboardFunc(key)

    glutCreateMenu(menu)
    glutAddMenuEntry("No Shadows", NONE)
    glutAddMenuEntry("No Light", NOLIGHT)
    glutAddMenuEntry("Show Volume", VOLUME)
    glutAddMenuEntry("Shadows", SHADOW)
    glutAttachMenu(GLUT_RIGHT_BUTTON)

    # draw a perspective scene
    glMatrixMode(GL_PROJECTION)
    glFrustum(-100., 100., -100., 100., 320., 640.)
    glMatrixMode(GL_MODELVIEW)

    # turn on features
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_CULL_FACE)

    # place light 0 in the right place
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)

    # remove back faces to speed things up
    glCullFace(GL_BACK)

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)

    # make display lists for sphere and cone; for efficiency

    glNewList(SPHERE, GL_COMPILE)
    sphere = gluNewQuadric()
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, spheremat)
    gluSphere(sphere, 20., 20, 20)
    gluDeleteQuadric(sphere)
    glEndList()

    glNewList(CONE, GL_COMPILE)
    cone = gluNewQuadric()
    base = gluNewQuadric()
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, conemat)
    glRotatef(-90., 1., 0., 0.)
    gluDisk(base, 0., 20., 20, 1)
    gluCylinder(cone, 20., 0., 60., 20, 20)
    gluDeleteQuadric(cone)
    gluDeleteQuadric(base)
    glEndList()

    glNewList(LIGHT, GL_COMPILE)
    sphere = gluNewQuadric()
    glPushMatrix()
    glTranslatef(lightpos[X], lightpos[Y], lightpos[Z])
    glDisable(GL_LIGHTING)
    glColor3f(.9, .9, .6)
    gluSphere(sphere, 5., 20, 20)
    glEnable(GL_LIGHTING)
    glPopMatrix()
    gluDeleteQuadric(sphere)
    glEndList()

    # load pattern for current 2d texture
    tex = make_texture(TEXDIM, TEXDIM)
    glTexImage2D(GL_TEXTURE_2D, 0, 1, TEXDIM, TEXDIM, 0, GL_RED, GL_FLOAT, tex)
    del tex

    shadower.verticies = shadVerts
    shadower.normal = shadNormal
    shadower.n = len(shadVerts) // 3

    makeShadowVolume(shadower, lightpos, 10., SHADOWVOL)

    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
