"""samples/stencil.py in a real window (Tk on a private Xvfb): the window shows exactly the
headless frame, a resize reallocates the framebuffer and calls the reshape func (the
window then shows the headless frame of the same resize), Escape and the window manager's
close end the program with status 0."""
import pytest

from xdisplay import SAMPLES, WindowedProgram, headless_frames, requires_x, send_wm_delete

STENCIL = SAMPLES / "stencil.py"
pytestmark = requires_x


@pytest.fixture
def program(xserver, tmp_path):
    started = []

    def start(script=STENCIL, title="Stencil Test", args=(), **env):
        prog = WindowedProgram(xserver, script, title, args, cwd=tmp_path, **env)
        started.append(prog)
        return prog
    yield start
    for prog in started:
        prog.kill()


@pytest.mark.parametrize("buffering", ["-sb", "-db"])
def test_the_window_shows_the_headless_frame(program, tmp_path, buffering):
    expected = headless_frames(STENCIL, tmp_path, args=[buffering])[-1]
    prog = program(args=[buffering])
    shot = prog.wait_for_picture(expected)
    assert shot.shape == (300, 300, 3)
    assert (shot != expected).any(axis=2).sum() == 0
    # The picture is the stencil's: red, green and blue regions, not a blank window.
    assert len({tuple(p) for p in shot.reshape(-1, 3)}) == 4


def test_escape_quits_with_status_zero(program):
    prog = program()
    prog.server.xdotool("mousemove", "--window", prog.window, 150, 150, "key", "Escape")
    assert prog.wait(10) == 0


def test_a_resize_reshapes_and_shows_the_headless_frame_of_that_size(program, tmp_path):
    expected = headless_frames(STENCIL, tmp_path, keys="reshape:420x260")[-1]
    assert expected.shape == (260, 420, 3)
    prog = program()
    prog.wait_for_picture(headless_frames(STENCIL, tmp_path)[-1])
    prog.server.xdotool("windowsize", prog.window, 420, 260)
    shot = prog.wait_for_picture(expected)
    assert shot.shape == expected.shape
    assert (shot != expected).any(axis=2).sum() == 0


def test_closing_the_window_ends_the_program(program):
    prog = program()
    send_wm_delete(prog.server.display, prog.window)
    assert prog.wait(10) == 0
