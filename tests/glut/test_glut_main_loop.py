"""The headless glutMainLoop: callback order, redisplay, timers, idle, scripted events,
frames written to PNG, leaving the loop."""
import sys

import numpy as np
import pytest
from PIL import Image

from glemu import glut
from glemu import *  # noqa: F401,F403


def window(mode=GLUT_RGB | GLUT_SINGLE, size=(32, 24), name="looptest"):
    glutInit([name])
    glutInitDisplayMode(mode)
    glutInitWindowSize(*size)
    return glutCreateWindow(name)


def test_first_map_calls_visibility_then_reshape_then_display_once():
    window()
    log = []
    glutVisibilityFunc(lambda state: log.append(("visibility", state)))
    glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    glutDisplayFunc(lambda: log.append(("display", glutGetWindow())))
    glutMainLoop()
    assert log == [("visibility", GLUT_VISIBLE), ("reshape", 32, 24), ("display", 1)]
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 1  # by default one frame is wanted


def test_default_reshape_sets_the_viewport_to_the_new_size():
    window(size=(32, 24))
    glutDisplayFunc(lambda: None)
    glViewport(1, 2, 3, 4)
    glutReshapeWindow(40, 30)  # applied by the loop, as a window system would
    glutMainLoop()
    assert list(glGetIntegerv(GL_VIEWPORT)) == [0, 0, 40, 30]
    ctx = glut._state.current.ctx
    assert (ctx.fb.width, ctx.fb.height) == (40, 30)
    assert (glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)) == (40, 30)
    assert glut.last_run().images[1].shape == (30, 40, 4)


def test_redisplay_only_when_posted():
    window()
    shown = []
    idle_calls = []

    def display():
        shown.append(len(idle_calls))

    def idle():
        idle_calls.append(1)
        if len(idle_calls) in (3, 5):
            glutPostRedisplay()
        if len(idle_calls) == 8:
            glutIdleFunc(None)

    glutDisplayFunc(display)
    glutIdleFunc(idle)
    glut.configure_headless(frames=10)
    glutMainLoop()
    # GLUT calls idle once before the first expose is handled; then a display follows
    # each posted redisplay and nothing else.
    assert shown == [1, 3, 5]
    assert len(idle_calls) == 8 and glut.last_run().reason == "quiescent"


def test_frames_bound_an_animation_and_time_is_virtual():
    window()
    times = []
    glutDisplayFunc(lambda: times.append(glutGet(GLUT_ELAPSED_TIME)))
    glutIdleFunc(glutPostRedisplay)
    glut.configure_headless(frames=4, tick_ms=10)
    glutMainLoop()
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 4
    assert times == [10, 20, 30, 40]
    assert [f.time_ms for f in run.frames] == times


def test_timers_fire_in_due_order_on_the_virtual_clock():
    window()
    fired = []

    def timer(value):
        fired.append((value, glutGet(GLUT_ELAPSED_TIME)))
        if value == 2:
            glutTimerFunc(5, timer, 20)  # 5 ms after 300 ms

    glutDisplayFunc(lambda: None)
    glutTimerFunc(300, timer, 2)
    glutTimerFunc(100, timer, 1)
    glutTimerFunc(300, timer, 3)  # same due time as value 2: registration order
    glutTimerFunc(1000, None, 9)  # no function: GLUT ignores it
    glut.configure_headless(frames=100)
    glutMainLoop()
    assert fired == [(1, 100), (2, 300), (3, 300), (20, 305)]
    assert glut.last_run().reason == "quiescent"


def test_zero_delay_timer_chain_is_bounded_by_max_ticks():
    window()
    count = []

    def timer(value):
        count.append(value)
        glutTimerFunc(0, timer, value + 1)

    glutDisplayFunc(lambda: None)
    glutTimerFunc(0, timer, 0)
    glut.configure_headless(max_ticks=50, frames=100)
    glutMainLoop()
    run = glut.last_run()
    assert run.reason == "max_ticks" and run.ticks == 50
    assert count == list(range(len(count))) and 40 <= len(count) <= 50  # one per pass


def test_scripted_keys_reach_keyboard_special_and_up_callbacks():
    window(size=(32, 24))
    got = []
    glutDisplayFunc(lambda: got.append("display"))
    glutKeyboardFunc(lambda k, x, y: (got.append(("key", k, x, y, glutGetModifiers())),
                                      glutPostRedisplay()))
    glutKeyboardUpFunc(lambda k, x, y: got.append(("up", k)))
    glutSpecialFunc(lambda k, x, y: got.append(("special", k, x, y)))
    glut.configure_headless(keys=["a", "A", "ctrl+c", "SPACE", "LEFT", "F5", "0x7f"])
    glutMainLoop()
    assert got == [
        "display",
        ("key", b"a", 16, 12, 0), ("up", b"a"), "display",
        ("key", b"A", 16, 12, GLUT_ACTIVE_SHIFT), ("up", b"A"), "display",
        ("key", b"\x03", 16, 12, GLUT_ACTIVE_CTRL), ("up", b"\x03"), "display",
        ("key", b" ", 16, 12, 0), ("up", b" "), "display",
        ("special", GLUT_KEY_LEFT, 16, 12),  # no redisplay posted: the next event follows
        ("special", GLUT_KEY_F5, 16, 12),
        ("key", b"\x7f", 16, 12, 0), ("up", b"\x7f"), "display",
    ]


def test_keys_from_environment_and_api_wins(monkeypatch):
    window()
    keys = []
    glutDisplayFunc(lambda: None)
    glutKeyboardFunc(lambda k, x, y: keys.append(k))
    monkeypatch.setenv("GLEMU_KEYS", "x y z")
    glutMainLoop()
    assert keys == [b"x", b"y", b"z"]
    keys.clear()
    glut.configure_headless(keys=[b"pq"])  # bytes: one press per byte
    glutMainLoop()
    assert keys == [b"p", b"q"]


def test_bad_scripted_event_is_rejected_before_running():
    window()
    glutDisplayFunc(lambda: None)
    glut.configure_headless(keys=["NOSUCHKEY"])
    with pytest.raises(ValueError, match="NOSUCHKEY"):
        glutMainLoop()


def test_scripted_menu_choices_and_mouse():
    window()
    chosen = []
    status = []
    glutDisplayFunc(lambda: None)
    sub = glutCreateMenu(lambda v: chosen.append(("sub", v, glutGetMenu())))
    glutAddMenuEntry("Deep", 7)
    top = glutCreateMenu(lambda v: chosen.append(("top", v, glutGetMenu())))
    glutAddMenuEntry("Toggle", 1)
    glutAddSubMenu("More", sub)
    glutAddMenuEntry("Quit", 27)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    assert glutGet(GLUT_MENU_NUM_ITEMS) == 3
    glutMenuStatusFunc(lambda s, x, y: status.append(s))
    mouse = []
    glutMouseFunc(lambda b, s, x, y: mouse.append((b, s, x, y)))
    glut.configure_headless(keys=["menu:1", "menu:Deep", "menu:Quit", "click:left:3:4",
                                  "click:right:5:6"])
    glutMainLoop()
    assert chosen == [("top", 1, top), ("sub", 7, sub), ("top", 27, top)]
    assert status == [GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE] * 3
    # The right button has the menu attached: GLUT pops the menu, no mouse callback.
    assert mouse == [(GLUT_LEFT_BUTTON, GLUT_DOWN, 3, 4), (GLUT_LEFT_BUTTON, GLUT_UP, 3, 4)]


def test_menu_choice_without_such_entry_fails():
    window()
    glutDisplayFunc(lambda: None)
    glutCreateMenu(lambda v: None)
    glutAddMenuEntry("One", 1)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    glut.configure_headless(keys=["menu:2"])
    with pytest.raises(ValueError, match="no such entry"):
        glutMainLoop()


def test_png_written_is_the_displayed_front_buffer(tmp_path):
    window(GLUT_RGB | GLUT_SINGLE, size=(20, 10))

    def display():
        glClearColor(0.0, 0.0, 1.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_SCISSOR_TEST)
        glScissor(0, 0, 5, 3)  # bottom-left corner in GL window coordinates
        glClearColor(1.0, 0.0, 0.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glDisable(GL_SCISSOR_TEST)
        glFlush()

    glutDisplayFunc(display)
    glut.configure_headless(output=str(tmp_path / "shot.png"))
    glutMainLoop()
    png = np.asarray(Image.open(tmp_path / "shot.png"))
    front = glut._state.current.ctx.front_rgba()
    assert png.shape == (10, 20, 3)
    np.testing.assert_array_equal(png, front[..., :3])
    np.testing.assert_array_equal(glut.last_run().images[1], front)
    # Top row first: the red corner is at the bottom-left of the picture.
    assert tuple(png[9, 0]) == (255, 0, 0) and tuple(png[0, 0]) == (0, 0, 255)
    assert tuple(png[6, 4]) == (0, 0, 255) and tuple(png[7, 4]) == (255, 0, 0)


def test_double_buffered_frame_is_what_the_swap_showed(tmp_path):
    window(GLUT_RGB | GLUT_DOUBLE, size=(8, 8))
    colors = iter([(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)])
    swap = {"on": True}

    def display():
        glClearColor(*next(colors), 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        if swap["on"]:
            glutSwapBuffers()

    def key(k, x, y):
        swap["on"] = k == b"s"
        glutPostRedisplay()

    glutDisplayFunc(display)
    glutKeyboardFunc(key)
    glut.configure_headless(keys=["s", "n"], output=str(tmp_path / "f%d.png"))
    glutMainLoop()
    shots = [tuple(np.asarray(Image.open(tmp_path / f"f{i}.png"))[4, 4]) for i in range(3)]
    # Frame 2 cleared the back buffer to blue but did not swap: the screen still shows green.
    assert shots == [(255, 0, 0), (0, 255, 0), (0, 255, 0)]


def test_swap_outside_display_is_a_frame(tmp_path):
    window(GLUT_RGB | GLUT_DOUBLE, size=(4, 4))
    n = []

    def idle():
        n.append(1)
        glClearColor(0.1 * len(n), 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()

    glutDisplayFunc(lambda: None)
    glutIdleFunc(idle)
    glut.configure_headless(frames=4, output=str(tmp_path / "{frame}.png"))
    glutMainLoop()
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 4
    reds = [int(np.asarray(Image.open(tmp_path / f"{i}.png"))[0, 0, 0]) for i in range(4)]
    # GLUT runs idle once before the first expose: its swap is frame 0; the first display
    # (drawing nothing) shows the same picture again; then one frame per idle swap.
    # (0.3 becomes 76, as on Mesa: float32 0.3 * 255 is 76.5, rounded to even.)
    assert reds == [26, 26, 51, 76]


def test_flush_outside_display_is_a_frame_of_a_single_buffered_window(tmp_path):
    window(GLUT_RGB | GLUT_SINGLE, size=(4, 4))
    n = []

    def idle():
        n.append(1)
        glClearColor(0.1 * len(n), 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glFlush() if len(n) % 2 else glFinish()

    def display():
        glFlush()        # inside the display callback: the frame is taken when it returns

    glutDisplayFunc(display)
    glutIdleFunc(idle)
    glut.configure_headless(frames=4, output=str(tmp_path / "{frame}.png"))
    glutMainLoop()
    run = glut.last_run()
    assert run.reason == "frames" and len(run.frames) == 4 and run.ticks < 10
    reds = [int(np.asarray(Image.open(tmp_path / f"{i}.png"))[0, 0, 0]) for i in range(4)]
    # As test_swap_outside_display_is_a_frame: idle's flush, the first display, then idle's.
    assert reds == [26, 26, 51, 76]


def test_flush_of_a_double_buffered_window_is_not_a_frame(tmp_path):
    window(GLUT_RGB | GLUT_DOUBLE, size=(4, 4))
    glutDisplayFunc(lambda: glutSwapBuffers())
    glutIdleFunc(lambda: glFlush())
    glut.configure_headless(frames=2, output=None, max_ticks=50)
    glutMainLoop()
    run = glut.last_run()
    # Only the first display shows a picture: the back buffer's flushes are not seen.
    assert run.reason == "max_ticks" and len(run.frames) == 1


def test_default_output_name_and_environment_config(monkeypatch, tmp_path):
    window(name="/some/dir/prog.py")
    glutDisplayFunc(lambda: None)
    glutIdleFunc(glutPostRedisplay)
    monkeypatch.setenv("GLEMU_FRAMES", "3")
    glutMainLoop()
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "prog_000.png", "prog_001.png", "prog_002.png"]
    monkeypatch.setenv("GLEMU_OUTPUT", "none")
    glutMainLoop()
    assert [f.path for f in glut.last_run().frames] == [None] * 3


def test_single_frame_default_path_is_printed(capsys, tmp_path):
    glut.configure_headless(quiet=False)
    window(name="hello")
    glutDisplayFunc(lambda: None)
    glutMainLoop()
    assert (tmp_path / "out" / "hello.png").is_file()
    assert "glemu.glut: wrote out/hello.png" in capsys.readouterr().err


def test_leave_main_loop_returns_at_once():
    window()
    calls = []

    def idle():
        calls.append(1)
        if len(calls) == 5:
            glutLeaveMainLoop()

    glutDisplayFunc(lambda: None)
    glutIdleFunc(idle)
    glut.configure_headless(frames=100)
    glutMainLoop()
    assert len(calls) == 5 and glut.last_run().reason == "leave"
    assert glutGetWindow() == 1  # windows survive for inspection


def test_sys_exit_in_keyboard_callback_ends_the_loop_cleanly(tmp_path):
    window()
    after = []

    def key(k, x, y):
        if k == b"\x1b":
            sys.exit(0)
        after.append(k)
        glutPostRedisplay()

    glutDisplayFunc(lambda: None)
    glutKeyboardFunc(key)
    glut.configure_headless(keys=["q", "ESC", "w"], output=str(tmp_path / "e%d.png"))
    glutMainLoop()  # returns instead of exiting the test process
    run = glut.last_run()
    assert (run.reason, run.exit_code) == ("exit", 0)
    assert after == [b"q"] and len(run.frames) == 2
    assert (tmp_path / "e0.png").is_file() and (tmp_path / "e1.png").is_file()


def test_callbacks_are_per_window_and_files_per_window(tmp_path):
    glutInit(["two"])
    glutInitDisplayMode(GLUT_RGB)
    shown = []
    first = glutCreateWindow("first")
    glutDisplayFunc(lambda: shown.append(("first", glutGetWindow())))
    second = glutCreateWindow("second")
    glutDisplayFunc(lambda: shown.append(("second", glutGetWindow())))
    glutKeyboardFunc(lambda k, x, y: shown.append(("key", glutGetWindow())))
    glut.configure_headless(output=str(tmp_path / "w.png"), frames=2)
    glutMainLoop()
    assert shown == [("first", first), ("second", second)]
    assert (tmp_path / "w.png").is_file() and (tmp_path / "w_w2.png").is_file()


def test_glut_misuse_follows_glut_37():
    with pytest.raises(glut.GLUTError, match="main loop entered with no windows created"):
        glutMainLoop()
    window(name="misuse")
    with pytest.raises(glut.GLUTError, match=r"Fatal Error in misuse: NULL display callback "
                                             r"not allowed in GLUT 3\.0; update your code\."):
        glutDisplayFunc(None)
    with pytest.raises(glut.GLUTError, match="redisplay needed for window 1, but no display "
                                             "callback"):
        glutMainLoop()


def test_glut_init_returns_argv_without_glut_options(capsys):
    argv = glutInit(["prog", "-geometry", "64x48+7+9", "-iconic", "-db", "-sync"])
    assert argv == [b"prog", b"-db", b"-sync"]  # GLUT stops at the first unknown option
    assert (glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT)) == (64, 48)
    assert (glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y)) == (7, 9)
    assert glutInit(["again"]) == [b"again"]
    assert "glutInit being called a second time" in capsys.readouterr().err
    glutInitDisplayMode(GLUT_RGB)
    glutCreateWindow("geometry")
    assert (glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y), glutGet(GLUT_WINDOW_WIDTH)) == (7, 9, 64)


def test_fullscreen_takes_the_screen_size():
    glut.configure_headless(screen=(160, 120))
    window(size=(10, 10))
    sizes = []
    glutReshapeFunc(lambda w, h: sizes.append((w, h)))
    glutDisplayFunc(lambda: None)
    glutFullScreen()
    glutMainLoop()
    assert sizes == [(160, 120)]  # the resize counts as the first reshape
    assert (glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT)) == (160, 120)
    assert glut._state.current.ctx.fb.width == 160


def test_scripted_reshape_event():
    window(size=(10, 10))
    log = []
    glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    glutDisplayFunc(lambda: log.append(("display", glutGet(GLUT_WINDOW_WIDTH))))
    glut.configure_headless(keys=["reshape:30x20"])
    glutMainLoop()
    assert log == [("reshape", 10, 10), ("display", 10), ("reshape", 30, 20), ("display", 30)]
