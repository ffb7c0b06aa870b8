"""samples/dinoshade.py in a real window on a private Xvfb, driven with xdotool: its GLUT
menu is a real pop-up on the right button, a choice made in it changes the window's picture
exactly as the same choice made headless, a left-button drag turns the scene as the same
drag scripted headless, and Escape quits with status 0.

The run uses the virtual clock (GLEMU_CLOCK=virtual) and stops the animation with the
scripted choice "menu:1" right after the first frame, in both runs: the dinosaur's jump and
the light's angle follow GLUT_ELAPSED_TIME and the count of idle calls, which real time
would make different in every run."""

from xdisplay import SAMPLES, WindowedProgram, headless_frames, requires_x

DINOSHADE = SAMPLES / "dinoshade.py"
TITLE = "Shadowy Leapin' Lizards"
DRAG = "mouse:left:down:100:100 motion:140:120 mouse:left:up:140:120"
pytestmark = requires_x


def differing(a, b):
    return int((a != b).any(axis=2).sum()) if a.shape == b.shape else -1


def test_menu_choice_drag_and_escape_match_headless(xserver, tmp_path):
    # Headless: frame 1 after menu:1 (motion off), 2 after menu:4 (shadows off), the last
    # after the drag's motion.
    frames = headless_frames(DINOSHADE, tmp_path, keys=f"menu:1 menu:4 {DRAG}")
    still, no_shadow, turned = frames[1], frames[2], frames[-1]
    assert differing(still, no_shadow) > 100     # the choice shows
    assert differing(no_shadow, turned) > 1000   # so does the drag

    prog = WindowedProgram(xserver, DINOSHADE, TITLE, cwd=tmp_path, GLEMU_CLOCK="virtual",
                           GLEMU_KEYS="menu:1")
    try:
        assert differing(prog.wait_for_picture(still), still) == 0

        # Right button: GLUT's menu pops up; the fifth entry is "Toggle shadows".
        xserver.xdotool("mousemove", "--window", prog.window, 150, 150, "click", 3)
        xserver.xdotool("sleep", 0.5, "key", "--delay", 50, *["Down"] * 5, "Return")
        assert differing(prog.wait_for_picture(no_shadow), no_shadow) == 0

        # A left-button drag of (+40, +20) in GLUT window coordinates (y down).
        xserver.xdotool("mousemove", "--window", prog.window, 100, 100, "mousedown", 1,
                        "mousemove", "--window", prog.window, 140, 120, "mouseup", 1)
        assert differing(prog.wait_for_picture(turned), turned) == 0

        xserver.xdotool("key", "Escape")
        assert prog.wait(10) == 0
    finally:
        prog.kill()
