"""How glutMainLoop chooses between a real window and headless, the frame-time summary on
stderr, and the progress bar of long headless runs (on a terminal only)."""
import fcntl
import os
import pty
import re
import struct
import subprocess
import sys
import termios
import textwrap

import pytest

from glemu import glut
from glemu.glut import (GLUTError, glutCreateWindow, glutDisplayFunc, glutInit, glutMainLoop,
                        glutPostRedisplay, glutSwapBuffers, glutIdleFunc, glutInitDisplayMode,
                        glutLeaveMainLoop, glutTimerFunc, GLUT_DOUBLE, GLUT_RGB)
from glemu import glClear, GL_COLOR_BUFFER_BIT
from xdisplay import ROOT

SUMMARY = re.compile(r"^glemu\.glut: (\d+) frames?, [\d.]+ ms per frame "
                     r"\(min [\d.]+, max [\d.]+\)(, showing [\d.]+ ms per frame)?$")


@pytest.fixture
def no_mode_env(monkeypatch):
    for name in ("GLEMU_HEADLESS", "GLEMU_WINDOW"):
        monkeypatch.delenv(name, raising=False)


def start_program():
    glutInit(["modes"])
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutCreateWindow("modes")
    glutDisplayFunc(lambda: (glClear(GL_COLOR_BUFFER_BIT), glutSwapBuffers()))


def test_without_a_display_auto_runs_headless(no_mode_env, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    start_program()
    glutMainLoop()
    assert glut._state.window_system is None
    assert glut.last_run().reason == "frames" and len(glut.last_run().frames) == 1


def test_a_display_tk_cannot_open_also_means_headless(no_mode_env, monkeypatch):
    monkeypatch.setenv("DISPLAY", ":987")   # no such server
    start_program()
    glutMainLoop()
    assert glut._state.window_system is None and len(glut.last_run().frames) == 1


def test_a_window_asked_for_without_a_display_is_glut_fatal_error(no_mode_env, monkeypatch):
    monkeypatch.setenv("GLEMU_WINDOW", "1")
    monkeypatch.delenv("DISPLAY", raising=False)
    glutInit(["modes"])
    with pytest.raises(GLUTError, match=r"^GLUT: Fatal Error in modes: could not open display"):
        glutCreateWindow("modes")


@pytest.mark.parametrize("env, api", [({"GLEMU_WINDOW": "1", "GLEMU_HEADLESS": "1"}, None),
                                      ({"GLEMU_WINDOW": "1"}, "headless")])
def test_headless_wins_when_both_are_asked_for_and_the_api_wins_over_env(
        no_mode_env, monkeypatch, env, api):
    monkeypatch.setenv("DISPLAY", ":987")
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    if api:
        glut.set_window_mode(api)
    start_program()             # a window would be a fatal error: :987 cannot be opened
    glutMainLoop()
    assert glut._state.window_system is None


def test_a_bad_mode_is_a_value_error():
    with pytest.raises(ValueError, match="window mode"):
        glut.set_window_mode("fullscreen")


def test_the_frame_time_summary_is_one_line_on_stderr(capsys):
    glut.configure_headless(quiet=False, output=None, frames=3)
    start_program()
    glutIdleFunc(glutPostRedisplay)
    glutMainLoop()
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 1 and SUMMARY.match(lines[0]).group(1) == "3", lines


def test_quiet_runs_print_nothing(capsys):
    start_program()
    glutMainLoop()
    assert capsys.readouterr().err == ""


PROGRAM = textwrap.dedent("""
    import time
    from glemu import *
    glutInit(["progress"])
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutCreateWindow("progress")
    def display():
        time.sleep(0.03)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    glutDisplayFunc(display)
    glutIdleFunc(glutPostRedisplay)
    glutMainLoop()
""")


def run_progress_program(tmp_path, on_terminal):
    script = tmp_path / "progress.py"
    script.write_text(PROGRAM)
    env = dict(os.environ, PYTHONPATH=str(ROOT), GLEMU_HEADLESS="1", GLEMU_FRAMES="60",
               GLEMU_OUTPUT="none")
    env.pop("GLEMU_QUIET", None)
    if not on_terminal:
        proc = subprocess.run([sys.executable, str(script)], env=env, capture_output=True,
                              timeout=120)
        return proc.returncode, proc.stderr.decode()
    leader, follower = pty.openpty()
    # A terminal 100 columns wide (a new pty has 0, where tqdm draws an empty bar).
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    proc = subprocess.Popen([sys.executable, str(script)], env=env, stdout=subprocess.DEVNULL,
                            stderr=follower)
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:   # the program closed its end
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    return proc.wait(60), b"".join(chunks).decode(errors="replace")


def test_a_long_headless_run_shows_a_progress_bar_on_a_terminal(tmp_path):
    code, err = run_progress_program(tmp_path, on_terminal=True)
    assert code == 0, err
    assert re.search(r"glemu\.glut:\s+\d+%\|.*\| \d+/60", err), err   # tqdm's bar
    assert SUMMARY.match(err.replace("\r", "\n").strip().splitlines()[-1].strip())


def test_no_progress_bar_when_stderr_is_not_a_terminal(tmp_path):
    code, err = run_progress_program(tmp_path, on_terminal=False)
    assert code == 0, err
    assert err.splitlines() == [next(l for l in err.splitlines() if SUMMARY.match(l))], err
    assert SUMMARY.match(err.strip()).group(1) == "60"


def test_in_a_window_frames_timers_and_leave_main_loop(no_mode_env, monkeypatch, xserver):
    monkeypatch.setenv("DISPLAY", xserver.display)
    glut.set_window_mode("window")
    start_program()
    assert glut._state.window_system is not None
    glutIdleFunc(glutPostRedisplay)
    glut.configure_headless(frames=5)       # an explicit frame count ends a window run too
    glutMainLoop()
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 5 and run.frames[0].path is None
    glutIdleFunc(None)
    glutTimerFunc(150, lambda value: glutLeaveMainLoop(), 0)
    glut.configure_headless(frames=10 ** 6)
    glutMainLoop()
    assert glut.last_run().reason == "leave"
    assert glut.last_run().time_ms - run.time_ms >= 150       # the real clock


def test_exit_in_a_window_closes_it_and_ends_the_program(no_mode_env, monkeypatch, xserver):
    monkeypatch.setenv("DISPLAY", xserver.display)
    glut.set_window_mode("window")
    start_program()
    glutTimerFunc(10, lambda value: sys.exit(3), 0)
    with pytest.raises(SystemExit) as exc:
        glutMainLoop()
    assert exc.value.code == 3 and glut._state.window_system is None
    assert glut.last_run().reason == "exit"


def test_window_calls_reach_the_tk_window(no_mode_env, monkeypatch, xserver):
    monkeypatch.setenv("DISPLAY", xserver.display)
    glut.set_window_mode("window")
    start_program()
    view = glut._state.window_system.views[1]
    glut.glutSetWindowTitle(b"renamed")
    glut.glutSetIconTitle("icon")
    glut.glutSetCursor(glut.GLUT_CURSOR_CROSSHAIR)
    assert (view.top.title(), view.top.iconname(), str(view.canvas.cget("cursor"))) == (
        "renamed", "icon", "crosshair")
    glut.glutSetCursor(glut.GLUT_CURSOR_NONE)
    assert str(view.canvas.cget("cursor")) == "none"
    glut.glutPositionWindow(40, 30)
    glut.glutPopWindow()
    glut.glutPushWindow()
    glut.configure_headless(frames=1)
    glutMainLoop()
    glut._state.window_system.pump()
    assert (view.top.winfo_rootx(), view.top.winfo_rooty()) == (40, 30)
    assert glut.glutGet(glut.GLUT_SCREEN_WIDTH) == 1024         # the real screen's


def test_a_scripted_reshape_resizes_the_real_window(no_mode_env, monkeypatch, xserver):
    monkeypatch.setenv("DISPLAY", xserver.display)
    glut.set_window_mode("window")
    start_program()
    sizes = []
    glut.glutReshapeFunc(lambda w, h: sizes.append((w, h)))
    glut.configure_headless(keys=["reshape:200x120"], frames=2)
    glutMainLoop()
    view = glut._state.window_system.views[1]
    assert sizes[-1] == (200, 120) and glut._state.windows[0].ctx.fb.width == 200
    assert (view.canvas.winfo_width(), view.canvas.winfo_height()) == (200, 120)
