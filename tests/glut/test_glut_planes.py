"""GLEMU_PLANES and GLEMU_STEPS in the headless GLUT: the stencil and depth beside each
frame, and the stencil after every draw of one frame."""
import numpy as np
import pytest
from PIL import Image

from glemu import glut
from glemu import *  # noqa: F401,F403

W, H = 32, 24


def _program(frames=1):
    glutInit(["planes"])
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH | GLUT_STENCIL)
    glutInitWindowSize(W, H)
    glutCreateWindow("planes")
    count = {"n": 0}

    def display():
        count["n"] += 1
        glClearStencil(0)
        glClearDepth(1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        glEnable(GL_STENCIL_TEST)
        glEnable(GL_DEPTH_TEST)
        glStencilFunc(GL_ALWAYS, 0, ~0)
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(0, W, 0, H, -1, 1)
        for x0, z in ((2, 0.0), (10, 0.5)):
            glBegin(GL_QUADS)
            for x, y in ((x0, 2), (x0 + 16, 2), (x0 + 16, 20), (x0, 20)):
                glVertex3f(x, y, z)
            glEnd()
        glFlush()
        if count["n"] < frames:
            glutPostRedisplay()

    glutDisplayFunc(display)


def _read_gl_planes():
    s = np.asarray(glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)).reshape(H, W)[::-1]
    return s


def _same_partition(rgb, values):
    codes = rgb[..., 0].astype(np.int64) << 16 | rgb[..., 1].astype(np.int64) << 8 | rgb[..., 2]
    pairs = np.unique(np.stack([codes.reshape(-1), values.reshape(-1)]), axis=1).shape[1]
    return pairs == len(np.unique(codes)) == len(np.unique(values))


def test_planes_are_written_beside_the_frame(tmp_path):
    glut.configure_headless(output=str(tmp_path / "f.png"), planes="stencil,depth")
    _program()
    glutMainLoop()
    stencil = _read_gl_planes()
    assert set(np.unique(stencil)) == {0, 1, 2}
    png = np.asarray(Image.open(tmp_path / "f_stencil.png"))
    assert png.shape == (H, W, 3)
    assert _same_partition(png, stencil)
    assert np.array_equal(np.load(tmp_path / "f_stencil.npy"), stencil)
    depth = np.load(tmp_path / "f_depth.npy")
    dpng = np.asarray(Image.open(tmp_path / "f_depth.png"))
    # The cleared pixels are marked apart; z 0 (window depth 0.5) is mid grey.
    assert tuple(dpng[0, 0]) == (0, 0, 96) and depth[0, 0] == 0xFFFFFF
    assert abs(int(dpng[H - 5, 5, 0]) - 128) <= 1


def test_no_planes_unless_asked(tmp_path):
    glut.configure_headless(output=str(tmp_path / "f.png"))
    _program()
    glutMainLoop()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png"]


def test_steps_of_the_wanted_frame(tmp_path):
    glut.configure_headless(output=str(tmp_path / "f%d.png"), frames=2, steps=2)
    _program(frames=2)
    glutMainLoop()
    assert not (tmp_path / "f0_steps.txt").exists()
    lines = (tmp_path / "f1_steps.txt").read_text().splitlines()
    assert [line.split("\t")[1] for line in lines] == ["glClear", "glEnd", "glEnd"]
    planes = np.load(tmp_path / "f1_steps.npy")
    # Each step's count of changed pixels is the difference between successive planes;
    # the clear changed every pixel frame 0 had drawn: the union of two 16x18 quads.
    changed = [int(line.split("\t")[3].split("=")[1]) for line in lines]
    assert changed[1:] == [int((planes[k] != planes[k - 1]).sum()) for k in (1, 2)]
    assert changed[0] == 288 + 288 - 144
    assert "ops=KEEP/KEEP/INCR" in lines[1]
    assert np.array_equal(planes[-1], _read_gl_planes())
    assert (tmp_path / "f1_steps.png").exists()


def test_a_bad_plane_name_fails_at_the_main_loop():
    glut.configure_headless(planes="stencil,colour", output=None)
    _program()
    with pytest.raises(ValueError):
        glutMainLoop()
