"""Callback registration: per window callbacks as GLUT stores them, the idle callback,
timers, menu status, key repeat and freeglut's glutSetOption / glutLeaveMainLoop."""
from .enums import GLUT_FULLY_COVERED, GLUT_HIDDEN, GLUT_NOT_VISIBLE, GLUT_VISIBLE
from .state import _current_window, _elapsed_ms, _fatal, _state


class _Timer:
    def __init__(self, due, seq, func, value):
        self.due, self.seq, self.func, self.value = due, seq, func, value


def _set_callback(call, name, func):
    _current_window(call).callbacks[name] = func


def glutDisplayFunc(func):
    if func is None:
        _fatal("NULL display callback not allowed in GLUT 3.0; update your code.")
    _set_callback("glutDisplayFunc", "display", func)


def glutReshapeFunc(func):
    _set_callback("glutReshapeFunc", "reshape", func)  # None restores the default reshape


def glutKeyboardFunc(func):
    _set_callback("glutKeyboardFunc", "keyboard", func)


def glutKeyboardUpFunc(func):
    _set_callback("glutKeyboardUpFunc", "keyboard_up", func)


def glutSpecialFunc(func):
    _set_callback("glutSpecialFunc", "special", func)


def glutSpecialUpFunc(func):
    _set_callback("glutSpecialUpFunc", "special_up", func)


def glutMouseFunc(func):
    _set_callback("glutMouseFunc", "mouse", func)


def glutMotionFunc(func):
    _set_callback("glutMotionFunc", "motion", func)


def glutPassiveMotionFunc(func):
    _set_callback("glutPassiveMotionFunc", "passive", func)


def glutEntryFunc(func):
    _set_callback("glutEntryFunc", "entry", func)


def glutWindowStatusFunc(func):
    win = _current_window("glutWindowStatusFunc")
    win.callbacks["window_status"] = func
    if func is None:
        win.vis_state = -1


def glutVisibilityFunc(func):
    """GLUT 3.7 implements visibility on top of the window status callback."""
    win = _current_window("glutVisibilityFunc")
    win.callbacks["visibility"] = func
    if func is None:
        glutWindowStatusFunc(None)
        return

    def visibility_helper(status):
        visible = status not in (GLUT_HIDDEN, GLUT_FULLY_COVERED)
        func(GLUT_VISIBLE if visible else GLUT_NOT_VISIBLE)

    glutWindowStatusFunc(visibility_helper)


def glutOverlayDisplayFunc(func):
    _set_callback("glutOverlayDisplayFunc", "overlay_display", func)


def _accept_callback(call, name):
    def register(func):
        _set_callback(call, name, func)
    register.__name__ = call
    register.__doc__ = "Accepted and stored; the headless loop has no such device."
    return register


glutSpaceballMotionFunc = _accept_callback("glutSpaceballMotionFunc", "spaceball_motion")
glutSpaceballRotateFunc = _accept_callback("glutSpaceballRotateFunc", "spaceball_rotate")
glutSpaceballButtonFunc = _accept_callback("glutSpaceballButtonFunc", "spaceball_button")
glutButtonBoxFunc = _accept_callback("glutButtonBoxFunc", "button_box")
glutDialsFunc = _accept_callback("glutDialsFunc", "dials")
glutTabletMotionFunc = _accept_callback("glutTabletMotionFunc", "tablet_motion")
glutTabletButtonFunc = _accept_callback("glutTabletButtonFunc", "tablet_button")


def glutJoystickFunc(func, poll_interval):
    _set_callback("glutJoystickFunc", "joystick", func)


def glutIdleFunc(func):
    _state.idle = func


def glutTimerFunc(millis, func, value):
    """Call func(value) once, `millis` milliseconds from now (on the loop's clock)."""
    if func is None:
        return
    _state.timer_seq += 1
    _state.timers.append(_Timer(_elapsed_ms() + int(millis), _state.timer_seq, func, int(value)))


def glutMenuStatusFunc(func):
    _state.menu_status = None if func is None else (func, True)


def glutMenuStateFunc(func):
    _state.menu_status = None if func is None else (func, False)


def glutIgnoreKeyRepeat(ignore):
    _current_window("glutIgnoreKeyRepeat").ignore_key_repeat = int(bool(ignore))


def glutSetKeyRepeat(mode):
    _state.options["key_repeat"] = int(mode)


def glutSetOption(option, value):
    _state.options[int(option)] = int(value)


def glutLeaveMainLoop():
    """freeglut: make glutMainLoop return once the current callback returns."""
    if _state.in_main_loop:
        _state.stop_reason = _state.stop_reason or "leave"


__all__ = [n for n in dir() if n.startswith("glut")]
