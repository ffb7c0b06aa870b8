"""The seed's techniques in miniature: a reflection masked by a stencilled floor, a planar
shadow blended once per pixel (GL_LESS 2 + REPLACE), shadow volumes counted with INCR/DECR
and face culling. Each also runs its "bad" variant on Mesa to prove the scene shows the
artefact the stencil removes."""
import numpy as np

from diffutil import compare, mesa_only

W, H = 160, 120

# a closed box: six quads, counter-clockwise seen from outside
BOX = [
    [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
    [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)],
    [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)],
    [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
    [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)],
    [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
]
BOX_COLOURS = [(0.9, 0.2, 0.2), (0.2, 0.9, 0.2), (0.2, 0.2, 0.9), (0.9, 0.9, 0.2), (0.9, 0.2, 0.9), (0.2, 0.9, 0.9)]


def camera(gl, eye=(0.0, 4.0, 9.0), centre=(0.0, 0.3, 0.0)):
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, W / H, 1.0, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, *centre, 0.0, 1.0, 0.0)


def draw_box(gl, colours=True):
    gl.glBegin(gl.GL_QUADS)
    for face, c in zip(BOX, BOX_COLOURS):
        if colours:
            gl.glColor3f(*c)
        for v in face:
            gl.glVertex3f(*v)
    gl.glEnd()


def draw_object(gl, colours=True):
    """A tilted box standing above the floor, partly beyond the floor's edge."""
    gl.glPushMatrix()
    gl.glTranslatef(1.9, 1.6, 0.5)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.9, 0.7, 0.8)
    draw_box(gl, colours)
    gl.glPopMatrix()


def draw_floor(gl, colour=(0.7, 0.7, 0.7, 1.0), size=2.5):
    gl.glColor4f(*colour)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-size, 0.0, size)
    gl.glVertex3f(size, 0.0, size)
    gl.glVertex3f(size, 0.0, -size)
    gl.glVertex3f(-size, 0.0, -size)
    gl.glEnd()


def clear(gl):
    gl.glClearColor(0.1, 0.1, 0.2, 0.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def reflection_scene(use_stencil):
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_CULL_FACE)
        # 1. the floor into the stencil buffer only
        gl.glColorMask(False, False, False, False)
        gl.glDepthMask(False)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFFFFFFFF)
        gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        draw_floor(gl)
        gl.glColorMask(True, True, True, True)
        gl.glDepthMask(True)
        # 2. the reflection, only where the floor is (the "bad" variant leaves the test off)
        if use_stencil:
            gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFFFFFFFF)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        else:
            gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glPushMatrix()
        gl.glScalef(1.0, -1.0, 1.0)
        gl.glFrontFace(gl.GL_CW)          # mirroring flips the winding
        draw_object(gl)
        gl.glFrontFace(gl.GL_CCW)
        gl.glPopMatrix()
        gl.glDisable(gl.GL_STENCIL_TEST)
        # 3. the floor, blended over the reflection
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        draw_floor(gl, (0.7, 0.7, 0.7, 0.6))
        gl.glDisable(gl.GL_BLEND)
        # 4. the object itself
        draw_object(gl)
    return scene


def test_reflection_masked_by_stencil_floor():
    mesa, ours = compare(reflection_scene(True), width=W, height=H, color_levels=10, depth_levels=50)
    # the reflection never leaves the floor: outside the stencil mask and the object itself,
    # only the clear colour remains
    bad = mesa_only(reflection_scene(False), width=W, height=H)
    leaked = (bad.color != mesa.color).any(axis=2)
    assert leaked.sum() > 20, "scene too weak: the unmasked reflection does not fall off the floor"
    assert (mesa.stencil[leaked] == 0).all()


SHADOW_PLANE = (0.0, 1.0, 0.0, -0.001)   # y = 0.001: just above the floor
LIGHT = (2.5, 6.0, 1.5, 1.0)


def shadow_matrix(plane, light):
    """The seed's planar projected shadow matrix (column-major for glMultMatrixf)."""
    p, l = np.array(plane), np.array(light)
    dot = p @ l
    m = dot * np.eye(4) - np.outer(l, p)       # row-major: m[i][j] = dot*delta - l[i]*p[j]
    return [float(x) for x in m.T.reshape(-1)]


def shadow_scene(use_stencil):
    def scene(gl):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_DEPTH_TEST)
        # floor tagged with stencil 3
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 3, 0xFFFFFFFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        draw_floor(gl, size=4.0)
        # projected shadow: 50% black, each floor pixel at most once (GL_LESS 2 + REPLACE)
        if use_stencil:
            gl.glStencilFunc(gl.GL_LESS, 2, 0xFFFFFFFF)
            gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
        else:
            gl.glDisable(gl.GL_STENCIL_TEST)
        gl.glDisable(gl.GL_DEPTH_TEST)     # the shadow lies on the floor plane
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glPushMatrix()
        gl.glMultMatrixf(shadow_matrix(SHADOW_PLANE, LIGHT))
        gl.glColor4f(0.0, 0.0, 0.0, 0.5)
        draw_object(gl, colours=False)      # overlapping faces: double blending without stencil
        gl.glPopMatrix()
        gl.glDisable(gl.GL_BLEND)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)    # the object tags its pixels 5
        gl.glStencilFunc(gl.GL_ALWAYS, 5, 0xFFFFFFFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        draw_object(gl)
        gl.glDisable(gl.GL_STENCIL_TEST)
    return scene


def test_shadow_blended_once():
    mesa, ours = compare(shadow_scene(True), width=W, height=H, stencil_levels=4, color_levels=8,
                         depth_levels=50)
    shadowed = mesa.stencil == 2
    assert shadowed.sum() > 50
    # every shadow pixel got exactly one 50% blend: one colour (give or take the 1-step
    # colour tolerance: a flat 0.7 grey sits on a rounding boundary, 0.7 * 255 = 178.5 - 3e-6,
    # and may come out 178 or 179); a second blend would take ~45 steps off
    for name, buf in (("mesa", mesa), ("glemu", ours)):
        if buf is not None:
            sh = buf.color[buf.stencil == 2][:, :3].astype(int)
            assert sh.max() - sh.min() <= 1, f"{name}: shadow pixels blended more than once"
    bad = mesa_only(shadow_scene(False), width=W, height=H)
    darker = (bad.color[..., :3].astype(int).sum(axis=2) < mesa.color[..., :3].astype(int).sum(axis=2) - 10)
    assert darker.sum() > 20, "scene too weak: no double-blended spots without the stencil"


def volume_prism(tri, light, depth):
    """Closed shadow volume of a triangle lit by a point light: the triangle (cap), its
    extrusion away from the light to distance `depth`, and three sides; outward winding."""
    t = np.array(tri, float)
    l = np.array(light[:3], float)
    far = [tuple(v + (v - l) / np.linalg.norm(v - l) * depth) for v in t]
    near = [tuple(v) for v in t]
    faces = [near[::-1], far]                            # caps: near cap faces the light
    for i in range(3):
        j = (i + 1) % 3
        faces.append([near[i], near[j], far[j], far[i]])
    return faces


OCCLUDER = [(-0.8, 2.0, 1.2), (1.2, 2.2, 0.8), (0.1, 1.8, -1.0)]
VOL_LIGHT = (0.3, 6.0, 0.5, 1.0)


def orient_outward(faces):
    """Make every face's winding point away from the volume's centroid."""
    pts = np.array([v for f in faces for v in f])
    c = pts.mean(axis=0)
    out = []
    for f in faces:
        a, b, d = (np.array(v) for v in f[:3])
        n = np.cross(b - a, d - a)
        out.append(f if n @ (np.mean(f, axis=0) - c) > 0 else f[::-1])
    return out


def shadow_volume_scene(use_counting=True):
    faces = orient_outward(volume_prism(OCCLUDER, VOL_LIGHT, 8.0))

    def draw_volume(gl):
        for f in faces:
            gl.glBegin(gl.GL_POLYGON)
            for v in f:
                gl.glVertex3f(*v)
            gl.glEnd()

    def scene(gl):
        clear(gl)
        camera(gl, eye=(1.0, 7.0, 10.0))
        gl.glEnable(gl.GL_DEPTH_TEST)
        draw_floor(gl, size=4.0)
        gl.glColor3f(0.9, 0.5, 0.1)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in OCCLUDER[::-1]:
            gl.glVertex3f(*v)
        gl.glEnd()
        # count: front faces INCR (back culled), back faces DECR (front culled)
        gl.glColorMask(False, False, False, False)
        gl.glDepthMask(False)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFFFFFFFF)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(gl.GL_BACK)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
        draw_volume(gl)
        if use_counting:
            gl.glCullFace(gl.GL_FRONT)
            gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR)
            draw_volume(gl)
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glColorMask(True, True, True, True)
        gl.glDepthMask(True)
        # darken where the count is non-zero
        gl.glStencilFunc(gl.GL_NOTEQUAL, 0, 0xFFFFFFFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ZERO, gl.GL_SRC_COLOR)
        gl.glColor3f(0.4, 0.4, 0.4)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPushMatrix()
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        gl.glLoadIdentity()
        gl.glRectf(-1, -1, 1, 1)
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_STENCIL_TEST)
    return scene


def test_shadow_volume_counting():
    mesa, ours = compare(shadow_volume_scene(), width=W, height=H, stencil_levels=2, color_levels=4,
                         depth_levels=50)
    # the shadow lands on the floor: a solid region of count 1, no negative counts (255)
    assert (mesa.stencil == 1).sum() > 100
    assert set(np.unique(mesa.stencil)) <= {0, 1}
    # INCR alone (no DECR pass) marks far more than the shadow: the scene exercises both
    bad = mesa_only(shadow_volume_scene(False), width=W, height=H)
    assert (bad.stencil > 0).sum() > (mesa.stencil > 0).sum() + 100
