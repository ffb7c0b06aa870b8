"""glDrawBuffer(mode) and glReadBuffer(mode) (GL 1.5 4.2.1, 4.3.2).

Draw: NONE (colour writes off), FRONT, BACK, LEFT, FRONT_LEFT, BACK_LEFT, FRONT_AND_BACK;
read: FRONT, BACK, LEFT, FRONT_LEFT, BACK_LEFT. A name that is not a colour buffer is
INVALID_ENUM (NONE and FRONT_AND_BACK for glReadBuffer too, in GL 1.x); a buffer the
context lacks is INVALID_OPERATION (BACK without double buffering, RIGHT without stereo,
AUXi without auxiliary buffers). Initial values: BACK when double-buffered, else FRONT.
FRONT_AND_BACK (and LEFT, which names both left buffers) in a double-buffered context
draw into both: each buffer gets the fragments that pass, blended with its own colours,
and depth/stencil are updated once."""
import numpy as np
import pytest

from glemu import *  # noqa: F401,F403

from glhelpers import assert_raises_gl, new_ctx, read_rgba


def _clear(r, g, b):
    glClearColor(r, g, b, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)


def test_initial_values():
    new_ctx(4, 4)
    assert int(glGetIntegerv(GL_DRAW_BUFFER)) == GL_FRONT and int(glGetIntegerv(GL_READ_BUFFER)) == GL_FRONT
    new_ctx(4, 4, double=True)
    assert int(glGetIntegerv(GL_DRAW_BUFFER)) == GL_BACK and int(glGetIntegerv(GL_READ_BUFFER)) == GL_BACK


def test_front_and_back_are_separate_buffers():
    c = new_ctx(4, 4, double=True)
    _clear(1, 0, 0)                      # back
    glDrawBuffer(GL_FRONT)
    _clear(0, 1, 0)
    glReadBuffer(GL_BACK)
    assert (read_rgba()[..., :3] == [255, 0, 0]).all()
    glReadBuffer(GL_FRONT)
    assert (read_rgba()[..., :3] == [0, 255, 0]).all()
    assert (c.front_rgba()[..., :3] == [0, 255, 0]).all()
    glReadBuffer(GL_LEFT)                # LEFT reads FRONT_LEFT
    assert (read_rgba()[..., :3] == [0, 255, 0]).all()
    glDrawBuffer(GL_BACK_LEFT)
    glWindowPos2i(0, 0)
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, np.array([0, 0, 255, 255], np.uint8))
    glReadBuffer(GL_BACK_LEFT)
    assert read_rgba(0, 0, 1, 1)[0, 0].tolist() == [0, 0, 255, 255]
    assert glGetIntegerv(GL_READ_BUFFER) == GL_BACK_LEFT


def test_copy_pixels_from_read_to_draw_buffer():
    new_ctx(4, 4, double=True)
    _clear(1, 0, 0)
    glDrawBuffer(GL_FRONT)
    _clear(0, 0, 0)
    glReadBuffer(GL_BACK)
    glWindowPos2i(0, 0)
    glCopyPixels(0, 0, 2, 2, GL_COLOR)
    glReadBuffer(GL_FRONT)
    got = read_rgba()
    assert (got[:2, :2, :3] == [255, 0, 0]).all() and (got[2:, :, :3] == 0).all()


def test_none_writes_no_colour():
    new_ctx(4, 4)
    _clear(0, 0, 1)
    glDrawBuffer(GL_NONE)
    _clear(1, 1, 1)
    glWindowPos2i(0, 0)
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, np.array([255, 0, 0, 255], np.uint8))
    assert (read_rgba()[..., :3] == [0, 0, 255]).all()


def test_single_buffered_front_names():
    new_ctx(4, 4)
    for mode in (GL_FRONT, GL_LEFT, GL_FRONT_LEFT, GL_FRONT_AND_BACK):
        glDrawBuffer(mode)
        _clear(0, 1, 0)
        assert (read_rgba()[..., :3] == [0, 255, 0]).all()
        _clear(0, 0, 0)


@pytest.mark.parametrize("mode", [GL_BACK, GL_BACK_LEFT, GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0])
def test_missing_buffers_are_invalid_operation(mode):
    new_ctx(4, 4)
    assert_raises_gl(GL_INVALID_OPERATION, glDrawBuffer, mode)
    assert_raises_gl(GL_INVALID_OPERATION, glReadBuffer, mode)
    assert int(glGetIntegerv(GL_DRAW_BUFFER)) == GL_FRONT


def test_invalid_enums():
    new_ctx(4, 4)
    assert_raises_gl(GL_INVALID_ENUM, glDrawBuffer, GL_RGBA)
    assert_raises_gl(GL_INVALID_ENUM, glReadBuffer, GL_NONE)
    assert_raises_gl(GL_INVALID_ENUM, glReadBuffer, GL_FRONT_AND_BACK)


@pytest.mark.parametrize("mode", [GL_FRONT_AND_BACK, GL_LEFT])
def test_both_buffers_at_once(mode):
    c = new_ctx(4, 4, double=True)
    _clear(1, 0, 0)                      # back red
    glDrawBuffer(GL_FRONT)
    _clear(0, 0, 1)                      # front blue
    glDrawBuffer(mode)
    assert int(glGetIntegerv(GL_DRAW_BUFFER)) == mode
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 4, 0, 4, -1, 1)
    glColor3f(0, 1, 0)
    glRectf(0, 0, 2, 4)                  # green added to the left half of both buffers
    glReadBuffer(GL_BACK)
    assert read_rgba()[0, 0, :3].tolist() == [255, 255, 0] and read_rgba()[0, 3, :3].tolist() == [255, 0, 0]
    glReadBuffer(GL_FRONT)
    assert read_rgba()[0, 0, :3].tolist() == [0, 255, 255] and read_rgba()[0, 3, :3].tolist() == [0, 0, 255]
    s = np.asarray(glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)).reshape(4, 4)
    assert (s[:, :2] == 1).all() and (s[:, 2:] == 0).all()   # one INCR, not two
    _clear(1, 1, 1)                      # glClear clears both
    assert (c.fb.colors[0][..., :3] == 255).all() and (c.fb.colors[1][..., :3] == 255).all()
