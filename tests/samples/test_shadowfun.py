"""samples/shadowfun.py (GLUT 3.7.6 progs/advanced/shadowfun.c) end to end through the
headless GLUT: the silhouette (feedback + GLU 1.2 boundary tessellation) and the parity
shadow volume checked on the buffers against the scene's geometry, and its display() run on
Mesa (PyOpenGL + OSMesa) from the same source for comparison.

The program spins the object and swings the light in its idle callback; a scripted run
starts with "menu:16" (Stop: no redisplay, so the next event follows at once), then picks
render modes (7 without shadow, 8 without light, 11 with shadow, 6 2D boundary, 9/10 front
or back shadow volume). Frames go to PNG files in tmp_path and are read back (rows flipped
to GL's bottom-up order); depth and stencil are read after glutMainLoop returns."""
import math
import pathlib
import runpy

import numpy as np
import pytest
from PIL import Image

import glemu
from glemu import glut
import samplehelp
from oracle import requires_mesa, run_glemu, run_mesa

SAMPLE = pathlib.Path(__file__).resolve().parents[2] / "samples" / "shadowfun.py"
SIZE = 150
STOP = ["menu:16"]


def run_modes(monkeypatch, tmp_path, keys, frames):
    """(frames rgb bottom-up, depth, stencil, the program's globals at the end)."""
    monkeypatch.setattr("sys.argv", [str(SAMPLE), "-geometry", f"{SIZE}x{SIZE}"])
    glut.configure_headless(keys=list(keys), frames=frames, output=str(tmp_path / "f_%03d.png"))
    program = runpy.run_path(str(SAMPLE), run_name="__main__")
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == frames
    images = [np.asarray(Image.open(f.path))[::-1].astype(np.int16) for f in run.frames]
    depth = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_DEPTH_COMPONENT,
                                          glemu.GL_FLOAT), np.float64).reshape(SIZE, SIZE)
    stencil = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_STENCIL_INDEX,
                                            glemu.GL_UNSIGNED_BYTE)).astype(np.int16)
    return images, depth, stencil, program


def changed(a, b):
    return (a != b).any(axis=-1)


# ------------------------------------------------------------------ geometry of the scene
def eye_points(depth, fovy=33.0, near=10.0, far=600.0):
    """Eye-space points of the pixel centres (gluPerspective(33, 1, 10, 600) inverted; the
    normal view's gluLookAt is the identity)."""
    n = depth.shape[0]
    c = (np.arange(n) + 0.5) / n * 2 - 1
    xn, yn = np.meshgrid(c, c)
    zn = 2 * depth - 1
    ze = 2 * far * near / ((far - near) * zn - (far + near))
    f = 1 / math.tan(math.radians(fovy) / 2)
    return np.stack([xn * -ze / f, yn * -ze / f, ze], axis=-1)


def rotation(angle_deg, axis):
    """glRotatef's matrix (3x3)."""
    x, y, z = np.asarray(axis, float) / np.linalg.norm(axis)
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    return np.array([[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, z * z * (1 - c) + c]])


def double_torus_distance(points, program):
    """Signed distance to the union of the two ideal tori of renderShadowingObject
    (glutSolidTorus(2, 8, ...) lies around its z axis; the second is turned 90 degrees about
    y). glutSolidTorus's facets lie inside the ideal torus, at most ~0.35 from it."""
    r1 = rotation(program["angle"], (1.0, 0.3, 0.0))
    r2 = r1 @ rotation(90.0, (0.0, 1.0, 0.0))
    rel = points - np.asarray(program["objectPos"][:3])
    out = np.inf
    for rot in (r1, r2):
        p = rel @ rot           # rot^T applied to each row: world -> object coordinates
        ring = np.hypot(p[..., 0], p[..., 1]) - 8.0
        out = np.minimum(out, np.hypot(ring, p[..., 2]) - 2.0)
    return out


def program_volume_distance(points, program, step=0.1):
    """For each point: the least distance to the tori along the ray from the light that the
    program's shadow volume sends through the point, sampled every `step` where the ray
    passes the object's bounding sphere (radius 10.5 about objectPos). Negative: the point
    lies inside the volume.

    The volume is modelled as svsGenerateShadowVolume builds it, not as the ideal shadow:
    a silhouette point seen from the light at (x_e, y_e, z_e) (gluLookAt frame s, u, f)
    becomes the fan vertex (k x_e / -z_e, k y_e / -z_e, 1) * 1000, rotated by R (the
    rotation taking +z to the light direction f about z x f). k = sqrt(1 - ratio^2), ratio =
    maxRadius / lightDistance, because extentScale uses the sine of the half field of view
    where the projection has its tangent; and R's x and y axes are not s and u. So the C
    program's shadow is a few per cent narrower than the object's and turned slightly about
    the light direction; the port keeps that."""
    light = np.asarray(program["lightPos"][:3], float)
    centre = np.asarray(program["objectPos"][:3], float)
    delta = centre - light
    distance = np.linalg.norm(delta)
    f = delta / distance
    s = np.cross(f, (0.0, 1.0, 0.0))
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    axis = np.cross((0.0, 0.0, 1.0), delta)
    rot = rotation(math.degrees(math.acos(f[2])), axis)
    k = math.sqrt(1 - (program["maxRadius"] / distance) ** 2)
    q = (points - light) @ rot          # rot^T (p - light): the fan's own frame
    with np.errstate(divide="ignore", invalid="ignore"):
        ex, ey = q[..., 0] / (q[..., 2] * k), q[..., 1] / (q[..., 2] * k)
    ray = ex[..., None] * s + ey[..., None] * u + f
    ray /= np.linalg.norm(ray, axis=-1, keepdims=True)
    best = np.full(points.shape[:-1], np.inf)
    for t in np.arange(distance - 10.5, distance + 10.5 + step, step):
        best = np.minimum(best, double_torus_distance(light + t * ray, program))
    best[~(q[..., 2] > 0)] = np.inf
    return best


# ------------------------------------------------------------------ the program as such
def test_default_frame_writes_png(monkeypatch, tmp_path):
    monkeypatch.setattr("sys.argv", [str(SAMPLE), "-geometry", f"{SIZE}x{SIZE}"])
    glut.configure_headless()
    runpy.run_path(str(SAMPLE), run_name="__main__")
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 1
    png = np.asarray(Image.open(tmp_path / "out" / "shadowfun.png"))
    assert png.shape == (SIZE, SIZE, 3)
    stencil = np.asarray(glemu.glReadPixels(0, 0, SIZE, SIZE, glemu.GL_STENCIL_INDEX,
                                            glemu.GL_UNSIGNED_BYTE))
    # INVERT flips all 8 bits, ZERO clears them: nothing else can be in the stencil.
    assert set(np.unique(stencil)) == {0, 255}


@pytest.mark.parametrize("moves", [[], ["UP", "UP", "LEFT"], ["menu:5", "menu:5", "menu:5"]],
                         ids=["default", "light_moved", "object_turned"])
def test_parity_shadow_volume(monkeypatch, tmp_path, moves):
    """Special keys move the light (UP: y + 10, LEFT: x - 10), "Step rotate" (menu 5) turns
    the object by 10 degrees; each posts a redisplay (a frame)."""
    frames, depth, stencil, program = run_modes(
        monkeypatch, tmp_path, STOP + moves + ["menu:7", "menu:8", "menu:11"], frames=4 + len(moves))
    lit, unlit, shadowed = frames[-3:]
    assert set(np.unique(stencil)) == {0, 255}
    odd = (stencil & 1) == 1
    assert 300 < odd.sum() < SIZE * SIZE // 4
    # The second pass (light off, GL_LEQUAL) repaints exactly the odd pixels; the others
    # keep the lit first pass.
    assert (shadowed[odd] == unlit[odd]).all()
    assert (shadowed[~odd] == lit[~odd]).all()
    assert changed(shadowed, lit).sum() > 100   # (black checker squares stay black)
    # Against the geometry: where a surface point surely lies inside the program's shadow
    # volume (its ray from the light passes through the double torus), the stencil must be
    # odd; where it surely lies outside, even ("parity even outside the volume"). Left out:
    # points on the object itself (the ZERO pass over the volume's top clears the whole
    # object, so the program never shows the tori shadowing each other) and the light's
    # own sphere.
    points = eye_points(depth)
    near_object = np.linalg.norm(points - np.asarray(program["objectPos"][:3]), axis=-1) < 10.5
    near_light = np.linalg.norm(points - np.asarray(program["lightPos"][:3]), axis=-1) < 5.5
    dist = program_volume_distance(points, program)
    sure_shadow = (dist < -0.4) & ~near_object & ~near_light
    sure_lit = (dist > 0.1) & ~near_object & ~near_light
    assert sure_shadow.sum() > 300 and sure_lit.sum() > SIZE * SIZE // 2
    assert odd[sure_shadow].all()
    assert not odd[sure_lit].any()


def test_boundary_view_draws_the_silhouette(monkeypatch, tmp_path):
    """"2D shadow boundary": the merged outline loops of the object as seen from the light
    (GL_LINE_LOOP from the tessellator's BEGIN callback), white on black, no depth test."""
    (_, boundary), _, _, _ = run_modes(monkeypatch, tmp_path, STOP + ["menu:6"], frames=2)
    colours = {tuple(int(v) for v in c) for c in boundary.reshape(-1, 3)}
    assert colours == {(0, 0, 0), (255, 255, 255)}
    white = (boundary == 255).all(axis=-1)
    assert white.sum() > 300
    # The outline of a torus pair seen from near its axis fills much of the window: the
    # light's field of view is 2 asin(maxRadius / lightDistance), just around the object.
    rows, cols = np.nonzero(white)
    assert rows.max() - rows.min() > SIZE // 2 and cols.max() - cols.min() > SIZE // 2


@pytest.mark.parametrize("mode", [9, 10], ids=["front_volume", "back_volume"])
def test_volume_views_show_the_volume(monkeypatch, tmp_path, mode):
    """"With front/back shadow volume": the lit scene, then the volume's fans with
    glFrontFace(CW) or CCW, so that one side of them is culled. Lighting is still on after
    scene(), so the fans' glColor3f calls do not show: they are lit with the last material
    (shad_mat, red)."""
    (_, lit, volume), _, stencil, _ = run_modes(monkeypatch, tmp_path, STOP + ["menu:7", f"menu:{mode}"],
                                                frames=3)
    shown = changed(volume, lit)
    assert shown.sum() > 500
    assert (volume[shown][:, 0] >= volume[shown][:, 1]).all()   # shad_mat (1, 0.1, 0.1)
    assert (stencil == 0).all()


def test_front_and_back_volumes_differ(monkeypatch, tmp_path):
    (_, front, back), _, _, _ = run_modes(monkeypatch, tmp_path, STOP + ["menu:9", "menu:10"], frames=3)
    assert changed(front, back).sum() > 500


def test_feedback_buffer_grows_until_the_silhouette_fits():
    """svsGenerateShadowVolume's doFeedback loop: an overflowing feedback buffer (PyOpenGL
    and glemu raise GLError(GL_STACK_OVERFLOW) where C gets -1) is enlarged by half and the
    pass repeated, until the records fit; they are then those of a large enough buffer."""
    def run(ns):
        ns["main"](["shadowfun.py"])
        ns.update(rotatingObject=0, swingingLight=0, renderBoundary=1)
        args = (ns["maxRadius"], ns["lightPos"], ns["objectPos"], ns["sceneEyePos"])
        small = ns["svsGenerateShadowVolume"](ns["svs"], ns["renderShadowingObject"], 16, *args)
        grown = ns["bufferSize"]
        ns["bufferSize"] = 0
        large = ns["svsGenerateShadowVolume"](ns["svs"], ns["renderShadowingObject"], 100000, *args)
        result.extend((small, grown, large))
    result = []
    run_glemu(samplehelp.sample_scene(SAMPLE, run, False, window=(64, 64)), 64, 64)
    small, grown, large = result
    values = sum(2 + 2 * (len(r) - 1) if r[0] == glemu.GL_POLYGON_TOKEN else 2 for r in large)
    assert grown >= values > 16
    assert len(small) == len(large) and all(a[0] == b[0] for a, b in zip(small, large))
    assert all((np.asarray(a[1].vertex) == np.asarray(b[1].vertex)).all()
               for a, b in zip(small, large) if a[0] == glemu.GL_POLYGON_TOKEN)


# ------------------------------------------------------------------ the same display() on Mesa
MESA_SIZE = 150


def mesa_feedback():
    """glFeedbackBuffer / glRenderMode as PyOpenGL defines them, over PyOpenGL's raw calls.
    PyOpenGL's own glRenderMode cannot find the feedback buffer on OSMesa: its context data
    is keyed by the ctypes pointer OSMesaGetCurrentContext returns, a new object (hashed by
    identity) at every call. The records are parsed as PyOpenGL's parseFeedback does."""
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw
    from glemu.feedback import parse_feedback
    state = {"mode": GL.GL_RENDER}

    def glFeedbackBuffer(size, type, buffer=None):
        buf = np.zeros(size, np.float32) if buffer is None else buffer
        raw.glFeedbackBuffer(size, type, buf)
        state.update(buffer=buf, type=type)
        return buf

    def glRenderMode(mode):
        old, count = state["mode"], raw.glRenderMode(mode)
        state["mode"] = mode
        if old != GL.GL_FEEDBACK:
            return count
        if count < 0:
            raise GL.GLError(GL.GL_STACK_OVERFLOW, "glRenderMode")
        return parse_feedback(state["buffer"], count, state["type"])

    return {"glFeedbackBuffer": glFeedbackBuffer, "glRenderMode": glRenderMode}


def sample_scene(settings, on_mesa):
    """The sample's own main() (GL setup) and display() with `settings` assigned to its
    globals (tests/samples/samplehelp.py runs the source on glemu or PyOpenGL, here with
    the feedback adapter above on Mesa)."""
    def run(ns):
        if on_mesa:
            ns.update(mesa_feedback())
        ns["main"](["shadowfun.py"])
        ns.update(settings)
        ns["display"]()
    return samplehelp.sample_scene(SAMPLE, run, on_mesa, window=(MESA_SIZE, MESA_SIZE))


@requires_mesa
@pytest.mark.parametrize("settings", [
    {"renderMode": 11},
    {"renderMode": 7},
    {"renderMode": 8},
    {"renderMode": 9, "frontFace": 1},
    {"renderMode": 11, "angle": 40.0},
    {"renderMode": 11, "shape": 1, "maxRadius": 12.0 / 2.0 * 1.142},
    {"renderBoundary": 1},
], ids=["shadow", "no_shadow", "no_light", "front_volume", "shadow_turned", "shadow_cube",
        "boundary"])
def test_display_matches_mesa(settings):
    mesa = run_mesa(sample_scene(settings, True), MESA_SIZE, MESA_SIZE)
    ours = run_glemu(sample_scene(settings, False), MESA_SIZE, MESA_SIZE)
    # The silhouette comes from each side's own GLU tessellator (libGLU's sweep on Mesa,
    # glemu's): the loops must be the same up to where they start, and so the stencil.
    assert (mesa.stencil == ours.stencil).all()
    colour = np.abs(mesa.color[..., :3].astype(int) - ours.color[..., :3].astype(int)).max(axis=-1)
    # The only pixels that differ lie on the floor's left edge, which runs through pixel
    # centres along the window's diagonal: there s = 0 exactly and GL_REPEAT with
    # GL_NEAREST takes texel 0 or texel 63 (the other checker colour) by the last bit of
    # the interpolated s, which the spec leaves to the implementation.
    # Which rows tie depends on the triangles the floor quad is split into (glemu/quads.py).
    rows, cols = np.nonzero(colour > 1)
    assert len(rows) <= MESA_SIZE // 4
    assert (np.abs(rows - cols) <= 1).all()
