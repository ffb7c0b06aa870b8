"""The state all GLUT calls share (current window and menu, callbacks, the virtual clock),
GLUT's warning and fatal error messages, and calling the program back."""
import sys
import time

from .. import context as _context
from .enums import (GLUT_ACTION_EXIT, GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_DEPTH, GLUT_RGB,
                    GLUT_SINGLE)


class GLUTError(RuntimeError):
    """A GLUT fatal error; the message is GLUT 3.7's text ("GLUT: Fatal Error in ...")."""


class _State:
    def __init__(self):
        self.initialized = False
        self.program_name = None
        self.display_mode = GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH  # GLUT 3.7's default
        self.display_string = None
        self.init_x = self.init_y = -1
        self.init_width = self.init_height = 300
        self.windows = []  # slot i holds window i + 1, or None
        self.current = None
        self.menus = []
        self.current_menu = None
        self.idle = None
        self.timers = []
        self.timer_seq = 0
        self.menu_status = None  # (func, takes_position)
        self.clock_ms = 0
        self.work_list = []
        self.system_events = []
        self.modifiers = None  # set only inside input callbacks
        self.damaged = 0
        self.in_display = None
        self.in_main_loop = False
        self.stop_reason = None
        self.options = {GLUT_ACTION_ON_WINDOW_CLOSE: GLUT_ACTION_EXIT}
        self.run = None
        self.cfg = None
        self.pointer = None
        self.buttons_down = set()
        self.event_mark = 0
        self.start_time = time.perf_counter()  # glutInit's moment, for the real clock
        self.real_clock = False     # GLUT_ELAPSED_TIME and timers on wall time (a window)
        self.window_system = None   # the open real window system (tk_window), or None
        self.window_mode_chosen = False
        self.menu_in_use = None     # the window whose real pop-up menu is up
        self.frame_clock = None     # frame_stats.FrameClock of the running main loop


_state = _State()


def _program():
    return _state.program_name or "(unamed)"  # GLUT's own spelling


def _warning(msg):
    sys.stderr.write(f"GLUT: Warning in {_program()}: {msg}\n")


def _fatal(msg):
    raise GLUTError(f"GLUT: Fatal Error in {_program()}: {msg}")


def _fatal_usage(msg):
    raise GLUTError(f"GLUT: Fatal API Usage in {_program()}: {msg}")


def _current_window(call):
    win = _state.current
    if win is None:
        _fatal(f"{call} called with no current window defined.")
    return win


def _current_menu(call):
    menu = _state.current_menu
    if menu is None:
        _fatal(f"{call} called with no current menu defined.")
    return menu


def _text(s):
    return s.decode("latin-1") if isinstance(s, (bytes, bytearray)) else str(s)


def _free_slot(slots):
    """The index of the first None in `slots` (window and menu ids are reused), appending
    one if there is none."""
    try:
        return slots.index(None)
    except ValueError:
        slots.append(None)
        return len(slots) - 1


def _set_window(win):
    _state.current = win
    _context.make_current(win.ctx)


class _StopLoop(Exception):
    def __init__(self, reason):
        super().__init__(reason)
        self.reason = reason


def _elapsed_ms():
    """GLUT_ELAPSED_TIME: the virtual clock, or wall time since glutInit on the real one."""
    if _state.real_clock:
        return int((time.perf_counter() - _state.start_time) * 1000)
    return _state.clock_ms


def _call(win, func, *args):
    """Run one callback with `win` current; stop the loop afterwards if asked to."""
    if win is not None:
        _set_window(win)
    if _state.frame_clock is not None:
        _state.frame_clock.callback_started()
    func(*args)
    _stop_if_asked()


def _stop_if_asked():
    if _state.stop_reason:
        raise _StopLoop(_state.stop_reason)
