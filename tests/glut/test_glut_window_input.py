"""GLUT input, menus and window calls in a real window: tests/glut/window_probe.py runs on a
private Xvfb, xdotool types, clicks and drags, and the probe's log says which callbacks GLUT
called with what (coordinates in GLUT's convention: pixels from the window's top left)."""
import time

import numpy as np
import pytest

from xdisplay import ROOT, WindowedProgram, requires_x

PROBE = ROOT / "tests" / "glut" / "window_probe.py"
pytestmark = requires_x


class Probe(WindowedProgram):
    def __init__(self, server, tmp_path):
        self.log = tmp_path / "probe.log"
        super().__init__(server, PROBE, "Probe", cwd=tmp_path, PROBE_LOG=self.log)
        self.seen = 0
        self.expect("display 320 240")
        # The pointer inside the window: without a window manager the keyboard focus
        # follows it.
        self.do("mousemove", 700, 600, "mousemove", "--window", self.window, 300, 230)
        self.expect("passive 300 230")

    def lines(self):
        return self.log.read_text().splitlines() if self.log.exists() else []

    def expect(self, line, timeout=15):
        """Wait for `line` after the lines already matched; returns the lines in between."""
        deadline = time.monotonic() + timeout
        while True:
            lines = self.lines()
            if line in lines[self.seen:]:
                at = lines.index(line, self.seen)
                between, self.seen = lines[self.seen:at], at + 1
                return between
            if time.monotonic() > deadline or self.proc.poll() is not None:
                raise AssertionError(f"no {line!r} in the probe's log after line {self.seen}:\n"
                                     + "\n".join(lines[self.seen:]))
            time.sleep(0.05)

    def do(self, *args):
        self.server.xdotool(*args)


def probe_picture(width, height, rgb=(0, 0, 0)):
    """What the probe draws: its colour, and the white pixel two rows above the bottom."""
    picture = np.empty((height, width, 3), np.uint8)
    picture[...] = rgb
    picture[height - 2, 1] = 255
    return picture


@pytest.fixture
def probe(xserver, tmp_path):
    prog = Probe(xserver, tmp_path)
    yield prog
    prog.kill()


def test_keys_with_modifiers_and_key_up(probe):
    probe.do("key", "--delay", 40, "a", "shift+b", "ctrl+c", "alt+x", "Return", "BackSpace")
    probe.expect("key 61 300 230 mods 0")
    probe.expect("keyup 61 300 230")
    probe.expect("key 42 300 230 mods 1")          # shift+b gives "B"
    probe.expect("key 03 300 230 mods 2")          # ctrl+c gives ^C, as X gives it
    probe.expect("key 78 300 230 mods 4")          # alt is GLUT_ACTIVE_ALT
    probe.expect("key 0d 300 230 mods 0")
    probe.expect("key 08 300 230 mods 0")


def test_held_keys_repeat_unless_glutIgnoreKeyRepeat(probe):
    # Xvfb repeats a held key after 660 ms, 25 times a second.
    probe.do("keydown", "z", "sleep", 1.2, "keyup", "z", "key", "m")
    between = probe.expect("key 6d 300 230 mods 0")
    presses = [line for line in between if line.startswith("key 7a")]
    assert len(presses) >= 5 and between.count("keyup 7a 300 230") == len(presses), between
    probe.do("key", "k", "keydown", "z", "sleep", 1.2, "keyup", "z", "key", "m")
    probe.expect("key 6b 300 230 mods 0")
    between = probe.expect("key 6d 300 230 mods 0")
    assert [line.split()[0] for line in between if "7a" in line] == ["key", "keyup"], between


def test_special_keys(probe):
    keys = {"Left": 100, "Up": 101, "Right": 102, "Down": 103, "Prior": 104, "Next": 105,
            "Home": 106, "End": 107, "Insert": 108, "F1": 1, "F12": 12}
    probe.do("key", "--delay", 40, *keys, "shift+F5")
    for code in keys.values():
        probe.expect(f"special {code} 300 230 mods 0")
        probe.expect(f"specialup {code} 300 230")
    probe.expect("special 5 300 230 mods 1")


def test_mouse_buttons_motion_and_passive_motion_in_glut_coordinates(probe):
    probe.do("mousemove", "--window", probe.window, 10, 20, "click", 1)
    probe.expect("mouse 0 0 10 20 mods 0")         # GLUT_LEFT_BUTTON, GLUT_DOWN
    probe.expect("mouse 0 1 10 20 mods 0")         # GLUT_UP
    probe.do("mousemove", "--window", probe.window, 30, 200, "click", 2)
    probe.expect("mouse 1 0 30 200 mods 0")        # the middle button
    probe.do("keydown", "shift", "click", 1, "keyup", "shift")
    probe.expect("mouse 0 0 30 200 mods 1")
    probe.do("mousemove", "--window", probe.window, 50, 50, "mousedown", 1,
             "mousemove", "--window", probe.window, 60, 70, "mouseup", 1)
    probe.expect("motion 60 70")                   # a button is down: motion
    probe.do("mousemove", "--window", probe.window, 80, 90)
    probe.expect("passive 80 90")                  # none is: passive motion


def test_y_runs_down_from_the_top_as_in_glut(probe):
    # The probe draws a white pixel at GL (1, 1): in GLUT's mouse coordinates (1, h - 2).
    expected = probe_picture(320, 240)
    assert np.array_equal(probe.wait_for_picture(expected), expected)
    probe.do("mousemove", "--window", probe.window, 1, 238, "click", 1)
    probe.expect("mouse 0 0 1 238 mods 0")


def test_leaving_and_entering_the_window(probe):
    probe.do("mousemove", 1000, 760)
    probe.expect("entry 0")
    probe.do("mousemove", "--window", probe.window, 5, 5)
    probe.expect("entry 1")


def test_menu_with_submenu_calls_back_with_menu_and_window_current(probe):
    # A menu dismissed with Escape (the menu has the keyboard: the program does not exit).
    probe.do("mousemove", "--window", probe.window, 100, 100, "click", 3)
    probe.expect("menustatus 1")
    probe.do("sleep", 0.3, "key", "Escape")
    assert not any(line.startswith("menu ") for line in probe.expect("menustatus 0"))
    assert probe.proc.poll() is None
    probe.do("mousemove", "--window", probe.window, 100, 100, "click", 3)
    probe.expect("menustatus 1")                   # GLUT_MENU_IN_USE
    # Into "More" (the third entry; Right opens it on its first entry), then its second
    # entry, "White".
    probe.do("sleep", 0.3, "key", "--delay", 60, "Down", "Down", "Down", "Right", "Down",
             "Return")
    probe.expect("menustatus 0")                   # GLUT_MENU_NOT_IN_USE, then the choice
    probe.expect("menu 4 menu 1 window 1")         # the submenu was created first: id 1
    expected = probe_picture(320, 240, (255, 255, 255))
    assert np.array_equal(probe.wait_for_picture(expected), expected)


def test_menu_edits_show_in_the_next_pop_up_and_detach_frees_the_button(probe):
    probe.do("key", "c", "key", "x")               # Red -> Yellow (5); Green removed
    probe.expect("key 78 300 230 mods 0")
    probe.do("mousemove", "--window", probe.window, 100, 100, "click", 3)
    probe.expect("menustatus 1")
    probe.do("sleep", 0.3, "key", "--delay", 60, "Down", "Return")
    probe.expect("menu 5 menu 2 window 1")
    expected = probe_picture(320, 240, (255, 255, 0))
    assert np.array_equal(probe.wait_for_picture(expected), expected)
    probe.do("mousemove", "--window", probe.window, 300, 230, "key", "d")
    probe.expect("key 64 300 230 mods 0")
    probe.do("mousemove", "--window", probe.window, 100, 100, "click", 3)
    probe.expect("mouse 2 0 100 100 mods 0")       # now the mouse callback sees it


def test_redisplays_posted_together_draw_once(probe):
    probe.do("key", "--delay", 300, "r", "m")
    probe.expect("key 72 300 230 mods 0")
    between = probe.expect("key 6d 300 230 mods 0")
    assert [line for line in between if line.startswith("display")] == ["display 320 240"]


def test_reshape_window_and_full_screen_reallocate_the_framebuffer(probe):
    probe.do("key", "w")
    probe.expect("reshape 200 150")
    probe.expect("display 200 150")
    expected = probe_picture(200, 150)
    assert np.array_equal(probe.wait_for_picture(expected), expected)
    probe.do("mousemove", "--window", probe.window, 100, 100, "key", "f")
    probe.expect("reshape 1024 768")
    probe.expect("display 1024 768")
    expected = probe_picture(1024, 768)
    assert np.array_equal(probe.wait_for_picture(expected), expected)


def test_title_visibility_timer_and_escape(probe):
    probe.do("key", "t")
    deadline = time.monotonic() + 10
    name = probe.server.xdotool("getwindowname", probe.window).strip()
    while name != "Probe Renamed" and time.monotonic() < deadline:
        time.sleep(0.1)
        name = probe.server.xdotool("getwindowname", probe.window).strip()
    assert name == "Probe Renamed"
    probe.do("windowunmap", probe.window)
    probe.expect("visible 0")                      # GLUT_NOT_VISIBLE
    probe.do("windowmap", probe.window)
    probe.expect("visible 1")
    lines = probe.lines()
    set_at = int(next(l for l in lines if l.startswith("timer-set")).split()[-1])
    fired = [l for l in lines if l.startswith("timer 7")]
    assert fired, lines
    assert int(fired[0].split()[-1]) - set_at >= 300   # on the real clock
    probe.do("mousemove", "--window", probe.window, 10, 10, "key", "Escape")
    assert probe.wait(10) == 0
