"""Windows: creating, choosing, moving and showing them, posting redisplays, swapping."""
from .. import context as _context
from .capture import _capture
from .enums import GLUT_CURSOR_INHERIT, GLUT_FULLY_COVERED, GLUT_HIDDEN
from . import settings as _settings
from .settings import _screen_size
from .state import (_current_window, _fatal, _free_slot, _set_window, _state, _text,
                    _warning)
from .visuals import _determine_visual


class _Window:
    def __init__(self, num, title, x, y, width, height, visual, treat_as_single, ctx):
        self.num = num
        self.title = self.icon_title = title
        self.x, self.y = x, y
        self.width, self.height = width, height
        self.visual = visual
        self.treat_as_single = treat_as_single
        self.ctx = ctx
        self.callbacks = {}
        self.alive = True
        self.shown = False
        self.vis_state = -1  # unknown until a window status callback learns it
        self.desired_map = "normal"
        self.desired = {}
        self.force_reshape = True  # a reshape must precede the first display
        self.work = set()
        self.menus = {}
        self.cursor = GLUT_CURSOR_INHERIT
        self.ignore_key_repeat = 0
        self.frames = 0

    @property
    def double(self):
        return bool(self.visual.double) and not self.treat_as_single


def glutCreateWindow(title):
    """Create a window with the planes the display mode asks for; returns its id (1, 2, ...)."""
    visual, treat_as_single = _determine_visual()
    if visual is None:
        _fatal("visual with necessary capabilities not found.")
    width, height = _state.init_width, _state.init_height
    if width <= 0 or height <= 0:
        width, height = 300, 300  # GLUT: no size hint, the window manager picks one
    ds = visual.ds_format
    ctx = _context.create_context(
        width, height, double=visual.double and not treat_as_single, alpha_bits=visual.alpha,
        depth_bits=ds.depth_bits, stencil_bits=ds.stencil_bits, accum_bits=visual.accum,
        ds_format=ds)
    slot = _free_slot(_state.windows)
    x = _state.init_x if _state.init_x >= 0 else 0
    y = _state.init_y if _state.init_y >= 0 else 0
    win = _Window(slot + 1, _text(title), x, y, width, height, visual, treat_as_single, ctx)
    _state.windows[slot] = win
    ctx.on_flush = lambda: _flushed(win)
    ctx.on_accum = _accumulated
    system = _window_system()
    if system is not None:
        system.create(win)
    _put_work(win, "map")
    _set_window(win)
    return win.num


def _window_system():
    """The real window system, opened with the first window when the mode asks for one
    (settings.set_window_mode); None when running headless."""
    st = _state
    if st.window_system is not None or st.window_mode_chosen:
        return st.window_system
    st.window_mode_chosen = True
    mode = _settings._window_mode()
    if mode == "headless":
        return None
    from .tk_window import open_window_system
    system, why = open_window_system()
    if system is None:
        if mode == "window":
            _fatal(f"could not open display: {why}")
        return None
    st.window_system = system
    st.real_clock = _settings._setting("clock", "GLEMU_CLOCK", str, "real") != "virtual"
    _settings._real_screen = system.screen_size
    return system


def _accumulated():
    if _state.frame_clock is not None:
        _state.frame_clock.accumulated()


def glutDestroyWindow(win):
    window = _window_by_id(win)
    if window is None:
        _warning("glutDestroyWindow attempted on bogus window.")
        return
    if _state.window_system is not None:
        _state.window_system.destroy(window)
    window.alive = False
    _state.windows[window.num - 1] = None
    if window in _state.work_list:
        _state.work_list.remove(window)
    if _state.current is window:
        _state.current = None
        _context.make_current(None)


def _window_by_id(win):
    try:
        win = int(win)
    except (TypeError, ValueError):
        return None
    if 1 <= win <= len(_state.windows):
        return _state.windows[win - 1]
    return None


def glutSetWindow(win):
    window = _window_by_id(win)
    if window is None:
        _warning("glutSetWindow attempted on bogus window.")
        return
    _set_window(window)


def glutGetWindow():
    return _state.current.num if _state.current is not None else 0


def glutSetWindowTitle(title):
    win = _current_window("glutSetWindowTitle")
    win.title = _text(title)
    if _state.window_system is not None:
        _state.window_system.set_title(win)


def glutSetIconTitle(title):
    win = _current_window("glutSetIconTitle")
    win.icon_title = _text(title)
    if _state.window_system is not None:
        _state.window_system.set_title(win)


def glutPositionWindow(x, y):
    win = _current_window("glutPositionWindow")
    win.desired.update(x=int(x), y=int(y))
    _put_work(win, "configure")


def glutReshapeWindow(width, height):
    if width <= 0 or height <= 0:
        _warning("glutReshapeWindow: non-positive width or height not allowed")
    win = _current_window("glutReshapeWindow")
    win.desired.update(width=int(width), height=int(height))
    _put_work(win, "configure")


def glutFullScreen():
    win = _current_window("glutFullScreen")
    w, h = _screen_size()
    win.desired.update(x=0, y=0, width=w, height=h, fullscreen=True)
    _put_work(win, "configure")


def _request_map(call, desired_map):
    win = _current_window(call)
    win.desired_map = desired_map
    _put_work(win, "map")


def glutShowWindow():
    _request_map("glutShowWindow", "normal")


def glutHideWindow():
    _request_map("glutHideWindow", "withdrawn")


def glutIconifyWindow():
    _request_map("glutIconifyWindow", "iconic")


def glutPopWindow():
    win = _current_window("glutPopWindow")
    if _state.window_system is not None:
        _state.window_system.restack(win, on_top=True)


def glutPushWindow():
    win = _current_window("glutPushWindow")
    if _state.window_system is not None:
        _state.window_system.restack(win, on_top=False)


def glutSetCursor(cursor):
    win = _current_window("glutSetCursor")
    win.cursor = int(cursor)
    if _state.window_system is not None:
        _state.window_system.set_cursor(win)


def glutWarpPointer(x, y):
    win = _current_window("glutWarpPointer")
    _state.pointer = (int(x), int(y))
    if _state.window_system is not None:
        _state.window_system.warp_pointer(win, int(x), int(y))


def _put_work(win, what):
    win.work.add(what)
    if win not in _state.work_list:
        _state.work_list.append(win)


def _post_redisplay(win, what="redisplay"):
    # GLUT posts only to a shown window not known to be hidden or fully covered.
    if win.shown and win.vis_state not in (GLUT_HIDDEN, GLUT_FULLY_COVERED):
        _put_work(win, what)


def glutPostRedisplay():
    _post_redisplay(_current_window("glutPostRedisplay"))


def glutPostWindowRedisplay(win):
    window = _window_by_id(win)
    if window is None:
        _fatal("glutPostWindowRedisplay called with bogus window.")
    _post_redisplay(window)


def _flushed(win):
    # A single-buffered window shows what is drawn as it is drawn: a glFlush or glFinish
    # outside its display callback (a program drawing from idle or a timer) shows a frame,
    # as a swap does for a double-buffered one.
    if not win.double and _state.in_main_loop and _state.in_display is not win and win.alive:
        _capture(win)


def glutSwapBuffers():
    win = _current_window("glutSwapBuffers")
    if not win.double:
        return  # glXSwapBuffers has no effect on a single buffered window
    win.ctx.swap_buffers()
    if _state.in_main_loop and _state.in_display is not win:
        _capture(win)  # a swap outside the display callback also shows a new frame


__all__ = [n for n in dir() if n.startswith("glut")]
