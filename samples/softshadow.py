"""softshadow.py: GLUT 3.7.6's progs/advanced/softshadow.c (Tom McReynolds, SGI) ported from
C, function for function.

Source: GLUT 3.7.6, progs/advanced/softshadow.c, read in mavlink/qgroundcontrol,
lib/glut-3.7.6/.

Soft shadows with the accumulation buffer: the scene (a textured floor, walls, a cone and a
sphere) is rendered 25 times with the projected shadows of the objects moved over a 5 x 5
grid around the light, each pass added with glAccum(GL_ACCUM, 1/25), the average returned
with glAccum(GL_RETURN, 1). The shadows on the floor are projected with a shadow matrix and
drawn without depth test; the cone's shadow on the left wall is limited to the wall with
the stencil buffer.

Differences from the C program, forced by Python:
  - make_texture returns a Python list of floats (no malloc/free).
  - Escape raises SystemExit (exit(0)); PyOpenGL passes keys as one-byte bytes.

Run: python samples/softshadow.py (writes out/softshadow.png, no shadows: the menu starts
with "No Shadows"); GLEMU_KEYS="menu:Shadows" shows the soft shadows (see docs/glut.md).
Uses only GL, GLU and GLUT names: with `from OpenGL.GL import *`, `from OpenGL.GLU
import *`, `from OpenGL.GLUT import *` instead of `from glemu import *` it runs on PyOpenGL.
"""
import sys

from glemu import *

# Demonstrate the use of accumulation buffer to create soft shadows


def make_texture(maxs, maxt):
    """Create a single component texture map"""
    texture = [0.0] * (maxs * maxt)
    for t in range(maxt):
        for s in range(maxs):
            texture[s + maxs * t] = float(((s >> 4) & 0x1) ^ ((t >> 4) & 0x1))
    return texture


SPHERE, CONE, LIGHT, LEFTWALL, FLOOR = range(1, 6)


def shadowmatrix(shadowMat, groundplane, lightpos):
    """create a matrix that will project the desired shadow"""
    # find dot product between light position vector and ground plane normal
    dot = (groundplane[0] * lightpos[0] +
           groundplane[1] * lightpos[1] +
           groundplane[2] * lightpos[2] +
           groundplane[3] * lightpos[3])

    shadowMat[0][0] = dot - lightpos[0] * groundplane[0]
    shadowMat[1][0] = 0. - lightpos[0] * groundplane[1]
    shadowMat[2][0] = 0. - lightpos[0] * groundplane[2]
    shadowMat[3][0] = 0. - lightpos[0] * groundplane[3]

    shadowMat[0][1] = 0. - lightpos[1] * groundplane[0]
    shadowMat[1][1] = dot - lightpos[1] * groundplane[1]
    shadowMat[2][1] = 0. - lightpos[1] * groundplane[2]
    shadowMat[3][1] = 0. - lightpos[1] * groundplane[3]

    shadowMat[0][2] = 0. - lightpos[2] * groundplane[0]
    shadowMat[1][2] = 0. - lightpos[2] * groundplane[1]
    shadowMat[2][2] = dot - lightpos[2] * groundplane[2]
    shadowMat[3][2] = 0. - lightpos[2] * groundplane[3]

    shadowMat[0][3] = 0. - lightpos[3] * groundplane[0]
    shadowMat[1][3] = 0. - lightpos[3] * groundplane[1]
    shadowMat[2][3] = 0. - lightpos[3] * groundplane[2]
    shadowMat[3][3] = dot - lightpos[3] * groundplane[3]


X, Y, Z = range(3)
A, B, C, D = range(4)


def findplane(plane, v0, v1, v2):
    """find the plane equation given 3 points"""
    vec0 = [0.0] * 3
    vec1 = [0.0] * 3

    # need 2 vectors to find cross product
    vec0[X] = v1[X] - v0[X]
    vec0[Y] = v1[Y] - v0[Y]
    vec0[Z] = v1[Z] - v0[Z]

    vec1[X] = v2[X] - v0[X]
    vec1[Y] = v2[Y] - v0[Y]
    vec1[Z] = v2[Z] - v0[Z]

    # find cross product to get A, B, and C of plane equation
    plane[A] = vec0[Y] * vec1[Z] - vec0[Z] * vec1[Y]
    plane[B] = -(vec0[X] * vec1[Z] - vec0[Z] * vec1[X])
    plane[C] = vec0[X] * vec1[Y] - vec0[Y] * vec1[X]

    plane[D] = -(plane[A] * v0[X] + plane[B] * v0[Y] + plane[C] * v0[Z])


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


NONE, SHADOW = range(2)

rendermode = NONE


def menu(mode):
    global rendermode
    rendermode = mode
    glutPostRedisplay()


leftwallshadow = [[0.0] * 4 for _ in range(4)]
floorshadow = [[0.0] * 4 for _ in range(4)]

lightpos = [50., 50., -320., 1.]


def render(dx, dy, dz):
    """render while jittering the shadows"""
    # material properties for objects in scene
    wall_mat = [1., 1., 1., 1.]
    sphere_mat = [1., .5, 0., 1.]
    cone_mat = [0., .5, 1., 1.]

    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)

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

    if rendermode == SHADOW:
        glDisable(GL_DEPTH_TEST)
        glDisable(GL_LIGHTING)
        glColor3f(0., 0., 0.)  # shadow color

        glPushMatrix()
        glMultMatrixf(floorshadow)
        glTranslatef(dx, dy, dz)
        cone()
        glPopMatrix()

        glPushMatrix()
        glMultMatrixf(floorshadow)
        glTranslatef(dx, dy, dz)
        sphere()
        glPopMatrix()
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
    # walls

    if rendermode == SHADOW:
        glEnable(GL_STENCIL_TEST)
        glStencilFunc(GL_ALWAYS, 1, 0)
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glBegin(GL_QUADS)
    # left wall
    glNormal3f(1., 0., 0.)
    glVertex3f(-100., -100., -320.)
    glVertex3f(-100., -100., -520.)
    glVertex3f(-100., 100., -520.)
    glVertex3f(-100., 100., -320.)
    glEnd()

    if rendermode == SHADOW:
        glStencilFunc(GL_EQUAL, 1, 1)
        glDisable(GL_DEPTH_TEST)
        glDisable(GL_LIGHTING)
        glColor3f(0., 0., 0.)  # shadow color
        glDisable(GL_DEPTH_TEST)
        glPushMatrix()
        glMultMatrixf(leftwallshadow)
        glTranslatef(dx, dy, dz)
        cone()
        glPopMatrix()
        glEnable(GL_DEPTH_TEST)
        glDisable(GL_STENCIL_TEST)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
    glBegin(GL_QUADS)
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
    glTranslatef(lightpos[X], lightpos[Y], lightpos[Z])
    glDisable(GL_LIGHTING)
    glColor3f(1., 1., .7)
    glCallList(LIGHT)
    glEnable(GL_LIGHTING)
    glPopMatrix()

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cone_mat)
    cone()

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_mat)
    sphere()


def redraw():
    dy = 0
    # jitter the light around
    if rendermode == SHADOW:
        glClear(GL_ACCUM_BUFFER_BIT)
        for dz in range(-4, 5, 2):
            for dx in range(-4, 5, 2):
                render(float(dx), float(dy), float(dz))
                glAccum(GL_ACCUM, 1. / 25)
        glAccum(GL_RETURN, 1.)
    else:
        render(0., 0., 0.)

    glutSwapBuffers()


def key(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


TEXDIM = 256


def main(argv):
    """Parse arguments, and set up interface between OpenGL and window system"""
    plane = [0.0] * 4
    v0, v1, v2 = [0.0] * 3, [0.0] * 3, [0.0] * 3

    glutInit(argv)
    glutInitWindowSize(512, 512)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL | GLUT_DOUBLE | GLUT_ACCUM)
    glutCreateWindow("soft shadows")
    glutDisplayFunc(redraw)
    glutKeyboardFunc(key)

    glutCreateMenu(menu)
    glutAddMenuEntry("No Shadows", NONE)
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

    # make shadow matricies

    # 3 points on floor
    v0[X] = -100.
    v0[Y] = -100.
    v0[Z] = -320.
    v1[X] = 100.
    v1[Y] = -100.
    v1[Z] = -320.
    v2[X] = 100.
    v2[Y] = -100.
    v2[Z] = -520.

    findplane(plane, v0, v1, v2)
    shadowmatrix(floorshadow, plane, lightpos)

    # 3 points on left wall
    v0[X] = -100.
    v0[Y] = -100.
    v0[Z] = -320.
    v1[X] = -100.
    v1[Y] = -100.
    v1[Z] = -520.
    v2[X] = -100.
    v2[Y] = 100.
    v2[Z] = -520.

    findplane(plane, v0, v1, v2)
    shadowmatrix(leftwallshadow, plane, lightpos)

    # place light 0 in the right place
    glLightfv(GL_LIGHT0, GL_POSITION, lightpos)

    # remove back faces to speed things up
    glCullFace(GL_BACK)

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)

    # make display lists for sphere and cone; for efficiency

    glNewList(SPHERE, GL_COMPILE)
    sphere = gluNewQuadric()
    gluSphere(sphere, 20., 20, 20)
    gluDeleteQuadric(sphere)
    glEndList()

    glNewList(LIGHT, GL_COMPILE)
    sphere = gluNewQuadric()
    gluSphere(sphere, 5., 20, 20)
    gluDeleteQuadric(sphere)
    glEndList()

    glNewList(CONE, GL_COMPILE)
    cone = gluNewQuadric()
    base = gluNewQuadric()
    glRotatef(-90., 1., 0., 0.)
    gluDisk(base, 0., 20., 20, 1)
    gluCylinder(cone, 20., 0., 60., 20, 20)
    gluDeleteQuadric(cone)
    gluDeleteQuadric(base)
    glEndList()

    glNewList(FLOOR, GL_COMPILE)
    glEndList()

    glNewList(LEFTWALL, GL_COMPILE)
    glEndList()

    # load pattern for current 2d texture
    tex = make_texture(TEXDIM, TEXDIM)
    glTexImage2D(GL_TEXTURE_2D, 0, 1, TEXDIM, TEXDIM, 0, GL_RED, GL_FLOAT, tex)

    glutMainLoop()
    return 0  # ANSI C requires main to return int.


if __name__ == "__main__":
    main(sys.argv)
