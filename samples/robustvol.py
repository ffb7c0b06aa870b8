"""robustvol.py: robust stenciled shadow volumes (Everitt and Kilgard, "Practical and Robust
Stenciled Shadow Volumes for Hardware-Accelerated Rendering", NVIDIA, 2002).

No C original exists for this program: it is written in the style of the GLUT 3.7
examples (GL, GLU and GLUT calls only, C-style functions and globals, a keyboard
callback), following the paper's recipe, as the step beyond the seed's shadowvol.c.

What it draws: a red box floating above a grey floor, lit by a point light, the box's
shadow found with a stenciled shadow volume: (1) the scene with the light off (ambient
only) fills the depth buffer; (2) the box's shadow volume (its light-facing faces as the
near cap, the silhouette edges extruded to infinity as w = 0 vertices, the faces turned
away from the light projected to infinity as the far cap) is counted into the stencil
with colour and depth writes off; (3) the scene with the light on is drawn again with
GL_EQUAL depth where the stencil count is 0 (outside every volume).

The seed counts on depth pass (front faces INCR, back faces DECR where the volume is in
front of the scene). That breaks when the eye is inside a volume, or the near plane cuts
one: the count starts one short. Key 'z' counts so (with the wrapping ops, as every mode
here): with the eye inside, the true shadow counts 0 and the lit floor -1 (255), so the
shadow turns inside out. The robust recipe, and this program's default:
  - depth-fail counting (back faces INCR where the volume lies BEHIND the scene, front
    faces DECR), which needs closed (capped) volumes and does not care where the eye is;
  - a projection with the far plane at infinity (or, key 'f', an ordinary frustum with
    GL_DEPTH_CLAMP), so the far cap at infinity is never clipped away;
  - the wrapping ops GL_INCR_WRAP / GL_DECR_WRAP, so the count does not depend on the
    order in which the faces arrive;
  - two-sided stencil: both faces counted in one pass (glStencilOpSeparate for front and
    back faces, culling off) instead of two culled passes.

Keys: 'z' depth-fail (robust) / depth-pass (the seed's) counting; '2' one two-sided pass /
two culled passes; 'e' eye inside the shadow volume (under the box) / outside (above the
scene); 'f' far plane: infinite / finite with GL_DEPTH_CLAMP / finite without it (the far
cap is clipped: broken); 'v' also show the volume (blended, yellow); Escape quits.
The same from the command line: -zpass, -twopass, -outside, -clamp, -finite.

Telling views: the default (eye inside, depth-fail) shows the shadow right; 'z' (depth
pass with the eye inside) shows it inside out; "-outside" shows both methods agree.

Run: python samples/robustvol.py [-geometry WxH] [-zpass] [-twopass] [-outside]
[-clamp | -finite]   (writes out/robustvol.png; GLEMU_KEYS="z" shows the seed's
depth-pass counting failing with the eye inside the volume, see docs/glut.md).
Uses only GL, GLU and GLUT names (GL 2.0's glStencilOpSeparate, GL 1.4's wrapping ops,
GL_DEPTH_CLAMP of GL_ARB_depth_clamp): with `from OpenGL.GL import *`,
`from OpenGL.GLU import *`, `from OpenGL.GLUT import *` instead of `from glemu import *`
it runs on PyOpenGL.
"""

import sys
from math import tan, pi as M_PI

from glemu import *

FLOOR, BOX, SHADOW_VOLUME = range(1, 4)
INFINITE, CLAMPED, FINITE = range(3)

zfail = 1          # depth-fail counting (else the seed's depth pass)
twoSided = 1       # both faces in one pass with glStencilOpSeparate
eyeInside = 1      # the eye inside the box's shadow volume
farMode = INFINITE
showVolume = 0

lightPosition = [1.0, 5.0, 0.8, 1.0]
lightDiffuse = [0.8, 0.8, 0.8, 1.0]
floorColor = [0.7, 0.7, 0.7, 1.0]
boxColor = [0.9, 0.2, 0.1, 1.0]

# Eye, centre of view: above and in front of the scene, or under the box (inside its
# shadow volume) looking down at the shadow.
outsideEye = [0.0, 6.0, 10.0, 0.0, 0.5, 0.0]
insideEye = [-0.3, 0.8, -0.3, 1.2, 0.0, 0.9]
fovy, zNear, zFar = 60.0, 0.1, 30.0

# The box: 8 corners, 6 faces wound counter-clockwise seen from outside.
boxCenter, boxHalf = [0.0, 2.0, 0.0], 0.75
boxFaces = [
    [0, 1, 3, 2], [4, 6, 7, 5],   # -x, +x
    [0, 4, 5, 1], [2, 3, 7, 6],   # -y, +y
    [0, 2, 6, 4], [1, 5, 7, 3],   # -z, +z
]
boxNormals = [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]]


def boxCorner(i):
    """Corner i: bit 2 picks +x, bit 1 +y, bit 0 +z."""
    return [boxCenter[0] + (boxHalf if i & 4 else -boxHalf),
            boxCenter[1] + (boxHalf if i & 2 else -boxHalf),
            boxCenter[2] + (boxHalf if i & 1 else -boxHalf)]


def drawFloor():
    """The floor y = 0, -8..8 in x and z, as 1x1 quads so that the light varies across it."""
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floorColor)
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for i in range(-8, 8):
        for j in range(-8, 8):
            glVertex3f(i, 0.0, j)
            glVertex3f(i, 0.0, j + 1)
            glVertex3f(i + 1, 0.0, j + 1)
            glVertex3f(i + 1, 0.0, j)
    glEnd()


def drawBox():
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, boxColor)
    glBegin(GL_QUADS)
    for f in range(6):
        glNormal3fv(boxNormals[f])
        for v in boxFaces[f]:
            glVertex3fv(boxCorner(v))
    glEnd()


def facesLight(f):
    p = boxCorner(boxFaces[f][0])
    n = boxNormals[f]
    return (n[0] * (lightPosition[0] - p[0]) + n[1] * (lightPosition[1] - p[1]) +
            n[2] * (lightPosition[2] - p[2])) > 0


def makeShadowVolume():
    """The box's shadow volume from the point light, closed: near cap, far cap at infinity,
    and the sides (each silhouette edge extruded to infinity); every face wound to face
    out of the volume."""
    lit = [facesLight(f) for f in range(6)]
    # Which face lies across each edge, the edge named by its two corners.
    across = {}
    for f in range(6):
        face = boxFaces[f]
        for k in range(4):
            across.setdefault(frozenset((face[k], face[(k + 1) % 4])), []).append(f)

    glNewList(SHADOW_VOLUME, GL_COMPILE)
    # The near cap is the box's own light-facing faces, the very same quads, so that
    # their depths equal the box's (and GL_LESS fails on them).
    glBegin(GL_QUADS)
    for f in range(6):
        if lit[f]:
            for v in boxFaces[f]:
                glVertex4f(*boxCorner(v), 1.0)
    # The far cap: the faces turned away from the light, seen from the light at infinity
    # (direction corner - light, w = 0); projected through the light, they keep their
    # winding, so they face away from it: out of the volume.
    for f in range(6):
        if not lit[f]:
            for v in boxFaces[f]:
                c = boxCorner(v)
                glVertex4f(c[0] - lightPosition[0], c[1] - lightPosition[1],
                           c[2] - lightPosition[2], 0.0)
    # The sides: an edge a -> b of a light-facing face whose other face is turned away is
    # on the silhouette; the quad b, a, a at infinity, b at infinity faces outward.
    for f in range(6):
        if not lit[f]:
            continue
        face = boxFaces[f]
        for k in range(4):
            a, b = face[k], face[(k + 1) % 4]
            other = [g for g in across[frozenset((a, b))] if g != f][0]
            if lit[other]:
                continue
            ca, cb = boxCorner(a), boxCorner(b)
            glVertex4f(*cb, 1.0)
            glVertex4f(*ca, 1.0)
            glVertex4f(ca[0] - lightPosition[0], ca[1] - lightPosition[1],
                       ca[2] - lightPosition[2], 0.0)
            glVertex4f(cb[0] - lightPosition[0], cb[1] - lightPosition[1],
                       cb[2] - lightPosition[2], 0.0)
    glEnd()
    glEndList()


def infinitePerspective(fovy, aspect, zNear):
    """gluPerspective's matrix with the far plane moved to infinity (the limit of zFar ->
    infinity): points at infinity (w = 0) get depth 1 and are never clipped by the far
    plane. Column-major, as glLoadMatrixf reads it."""
    f = 1.0 / tan(fovy * M_PI / 360.0)
    m = [0.0] * 16
    m[0] = f / aspect
    m[5] = f
    m[10] = -1.0
    m[11] = -1.0
    m[14] = -2.0 * zNear
    return m


def setProjection():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = glutGet(GLUT_WINDOW_WIDTH) / float(glutGet(GLUT_WINDOW_HEIGHT))
    if farMode == INFINITE:
        glLoadMatrixf(infinitePerspective(fovy, aspect, zNear))
    else:
        gluPerspective(fovy, aspect, zNear, zFar)
    glMatrixMode(GL_MODELVIEW)


def drawScene():
    glCallList(FLOOR)
    glCallList(BOX)


def countShadowVolume():
    """Count the volume into the stencil: colour and depth writes off, the scene's depth
    already in place. Depth fail: back faces behind the scene enter, front faces behind it
    leave. Depth pass: front faces in front of the scene enter, back faces leave."""
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xff)
    if farMode == CLAMPED:
        glEnable(GL_DEPTH_CLAMP)
    if twoSided:
        glDisable(GL_CULL_FACE)
        if zfail:
            glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP)
            glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP)
        else:
            glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP)
            glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP)
        glCallList(SHADOW_VOLUME)
        glEnable(GL_CULL_FACE)
    else:
        if zfail:
            glCullFace(GL_FRONT)
            glStencilOp(GL_KEEP, GL_INCR_WRAP, GL_KEEP)
            glCallList(SHADOW_VOLUME)
            glCullFace(GL_BACK)
            glStencilOp(GL_KEEP, GL_DECR_WRAP, GL_KEEP)
            glCallList(SHADOW_VOLUME)
        else:
            glCullFace(GL_BACK)
            glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP)
            glCallList(SHADOW_VOLUME)
            glCullFace(GL_FRONT)
            glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP)
            glCallList(SHADOW_VOLUME)
            glCullFace(GL_BACK)
    glDisable(GL_DEPTH_CLAMP)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)  # both faces
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)


def drawVolume():
    """The volume itself, yellow and 25% opaque over the picture (key 'v')."""
    glDisable(GL_LIGHTING)
    glDisable(GL_CULL_FACE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(1.0, 1.0, 0.0, 0.25)
    if farMode == CLAMPED:
        glEnable(GL_DEPTH_CLAMP)
    glCallList(SHADOW_VOLUME)
    glDisable(GL_DEPTH_CLAMP)
    glDisable(GL_BLEND)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    setProjection()
    glLoadIdentity()
    e = insideEye if eyeInside else outsideEye
    gluLookAt(e[0], e[1], e[2], e[3], e[4], e[5], 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightPosition)

    # 1. The scene unlit (ambient light only), filling the depth buffer.
    glDisable(GL_LIGHT0)
    drawScene()

    # 2. The shadow volume counted into the stencil.
    countShadowVolume()

    # 3. The scene lit, on the same depths, where no volume holds the pixel.
    glDepthFunc(GL_EQUAL)
    glStencilFunc(GL_EQUAL, 0, 0xff)
    glEnable(GL_LIGHT0)
    drawScene()
    glDepthFunc(GL_LESS)
    glDepthMask(GL_TRUE)
    glDisable(GL_STENCIL_TEST)

    if showVolume:
        drawVolume()

    glutSwapBuffers()


def keyboard(c, x, y):
    global zfail, twoSided, eyeInside, farMode, showVolume
    # PyOpenGL passes the key as a one-byte bytes object.
    if c == b"\033":
        sys.exit(0)
    elif c == b"z":
        zfail = 1 - zfail
    elif c == b"2":
        twoSided = 1 - twoSided
    elif c == b"e":
        eyeInside = 1 - eyeInside
    elif c == b"f":
        farMode = (farMode + 1) % 3
    elif c == b"v":
        showVolume = 1 - showVolume
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)


def main(argv):
    global zfail, twoSided, eyeInside, farMode

    argv = glutInit(argv)  # like PyOpenGL: returns argv (as bytes) without GLUT's options
    for arg in argv[1:]:
        if arg == b"-zpass":
            zfail = 0
        elif arg == b"-twopass":
            twoSided = 0
        elif arg == b"-outside":
            eyeInside = 0
        elif arg == b"-clamp":
            farMode = CLAMPED
        elif arg == b"-finite":
            farMode = FINITE

    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
    glutCreateWindow("robust shadow volumes")
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)

    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, lightDiffuse)

    glNewList(FLOOR, GL_COMPILE)
    drawFloor()
    glEndList()
    glNewList(BOX, GL_COMPILE)
    drawBox()
    glEndList()
    makeShadowVolume()

    glutMainLoop()
    return 0


if __name__ == "__main__":
    main(sys.argv)
