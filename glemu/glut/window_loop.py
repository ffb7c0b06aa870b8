"""glutMainLoop in a real window: the headless loop's passes (window work, window-system
events, timers, idle), with the window system's own events (keys, mouse, resizes, closes,
menus) delivered in the events step, the real clock, and a wait for the next event or timer
instead of returning when there is nothing to do."""
from .enums import (GLUT_ACTION_CONTINUE_EXECUTION, GLUT_ACTION_GLUTMAINLOOP_RETURNS,
                    GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_DOWN, GLUT_KEY_REPEAT_OFF,
                    GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE, GLUT_UP)
from .events import _deliver, _input, _menu_chosen, _menu_status
from .menus import _menu_by_id
from .state import _StopLoop, _call, _elapsed_ms
from .window_system import _process_system_events, _process_window_work
from .windows import glutDestroyWindow


def run_window_loop(st, system, ready_for_event, handle_timeouts):
    """Run until the program exits, its windows close, glutLeaveMainLoop, or (when asked
    for explicitly) `frames` frames were shown."""
    st.menu_in_use = None
    while True:
        if not any(st.windows):
            raise _StopLoop("no_windows")
        st.run.ticks += 1
        system.pump()
        _sync_clock(st)
        _process_window_work(st)
        _process_system_events(st)
        _process_window_events(st, system)
        if st.cfg.events and ready_for_event(st):
            st.event_mark = len(st.run.frames)
            _deliver(st, st.cfg.events.pop(0))
        _sync_clock(st)
        handle_timeouts(st)
        if st.idle is not None:
            _call(None, st.idle)
        busy = (st.idle is not None or st.work_list or st.system_events or system.events
                or st.cfg.events)
        if not st.real_clock:
            # The virtual clock as headless (GLEMU_CLOCK=virtual): runs replay exactly.
            if busy:
                st.clock_ms += st.cfg.tick_ms
            elif st.timers:
                st.clock_ms = max(st.clock_ms, min(t.due for t in st.timers))
            else:
                system.wait()
        elif not busy:
            due = min((t.due for t in st.timers), default=None)
            system.wait(None if due is None else max(0, due - _elapsed_ms()))


def _sync_clock(st):
    if st.real_clock:
        st.clock_ms = _elapsed_ms()


def _process_window_events(st, system):
    """Everything the window system queued since the last pass, in arrival order (GLUT
    handles all pending X events before it redisplays, so redisplays coalesce)."""
    events, system.events = system.events, []
    for event in events:
        kind, win = event[0], event[1]
        if not win.alive:
            continue
        if kind in ("configure", "status"):
            st.system_events.append(event)
            _process_system_events(st)
        elif kind == "moved":
            win.x, win.y = event[2], event[3]
        elif kind in ("key", "special"):
            _, _, key, state, mods, x, y, repeat = event
            st.pointer = (x, y)
            if repeat and _ignore_repeat(st, win):
                continue
            name = ("keyboard" if kind == "key" else "special") + (
                "" if state == GLUT_DOWN else "_up")
            _input(win, name, mods, key, x, y)
        elif kind == "mouse":
            _mouse(st, system, win, *event[2:])
        elif kind == "motion":
            st.pointer = (event[2], event[3])
            _input(win, "motion" if st.buttons_down else "passive", None, event[2], event[3])
        elif kind == "entry":
            _input(win, "entry", None, event[2])
        elif kind == "menu_pick":
            _menu_done(st, win)
            menu, value = event[2], event[3]
            if _menu_by_id(menu.num) is menu:  # not destroyed while it was up
                _menu_chosen(win, menu, value)
        elif kind == "menu_done":
            _menu_done(st, win)
        elif kind == "close":
            _close(st, win)


def _ignore_repeat(st, win):
    """glutIgnoreKeyRepeat for the window, or glutSetKeyRepeat(GLUT_KEY_REPEAT_OFF) (GLUT
    turns X's auto-repeat off; here its repeats are dropped, which the program cannot tell
    apart)."""
    return bool(win.ignore_key_repeat) or st.options.get("key_repeat") == GLUT_KEY_REPEAT_OFF


def _mouse(st, system, win, button, state, x, y, mods, x_root, y_root):
    st.pointer = (x, y)
    if button in win.menus:
        # A button with a menu attached pops it up and is never seen by the mouse callback.
        menu = _menu_by_id(win.menus[button])
        if state == GLUT_DOWN and menu is not None and st.menu_in_use is None:
            st.menu_in_use = win
            _menu_status(st, win, GLUT_MENU_IN_USE)
            system.popup_menu(win, menu, _menu_by_id, x_root, y_root)
        return
    if state == GLUT_DOWN:
        st.buttons_down.add(button)
    elif state == GLUT_UP:
        st.buttons_down.discard(button)
    _input(win, "mouse", mods, button, state, x, y)


def _menu_done(st, win):
    if st.menu_in_use is not None:
        st.menu_in_use = None
        _menu_status(st, win, GLUT_MENU_NOT_IN_USE)


def _close(st, win):
    """The window manager's close button: GLUT 3.7 exits; freeglut's
    GLUT_ACTION_ON_WINDOW_CLOSE may instead return from the loop or close only the window."""
    action = st.options.get(GLUT_ACTION_ON_WINDOW_CLOSE)
    if action == GLUT_ACTION_GLUTMAINLOOP_RETURNS:
        raise _StopLoop("closed")
    if action == GLUT_ACTION_CONTINUE_EXECUTION:
        glutDestroyWindow(win.num)
        return
    raise SystemExit(0)
