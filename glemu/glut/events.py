"""Scripted events (GLEMU_KEYS / configure_headless(keys=)): parsing the tokens and
delivering them to the program's callbacks between frames."""
import re

from .enums import (GLUT_ACTIVE_ALT, GLUT_ACTIVE_CTRL, GLUT_ACTIVE_SHIFT, GLUT_DOWN,
                    GLUT_KEY_DOWN, GLUT_KEY_END, GLUT_KEY_HOME, GLUT_KEY_INSERT,
                    GLUT_KEY_LEFT, GLUT_KEY_PAGE_DOWN, GLUT_KEY_PAGE_UP, GLUT_KEY_RIGHT,
                    GLUT_KEY_UP, GLUT_LEFT_BUTTON, GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE,
                    GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON, GLUT_UP)
from .menus import _find_menu_item, _menu_by_id
from .state import _call, _state
from .window_system import _configure_notify, _process_system_events

_KEY_NAMES = {"esc": 27, "escape": 27, "space": 32, "enter": 13, "return": 13, "tab": 9,
              "backspace": 8, "delete": 127, "del": 127}
_SPECIAL_NAMES = {f"f{i}": i for i in range(1, 13)}
_SPECIAL_NAMES.update(left=GLUT_KEY_LEFT, up=GLUT_KEY_UP, right=GLUT_KEY_RIGHT,
                      down=GLUT_KEY_DOWN, page_up=GLUT_KEY_PAGE_UP,
                      page_down=GLUT_KEY_PAGE_DOWN, home=GLUT_KEY_HOME, end=GLUT_KEY_END,
                      insert=GLUT_KEY_INSERT)
_MODIFIERS = {"shift": GLUT_ACTIVE_SHIFT, "ctrl": GLUT_ACTIVE_CTRL, "alt": GLUT_ACTIVE_ALT}
_BUTTONS = {"left": GLUT_LEFT_BUTTON, "middle": GLUT_MIDDLE_BUTTON, "right": GLUT_RIGHT_BUTTON,
            "0": 0, "1": 1, "2": 2}


def _parse_event(token):
    """A scripted event token (str) or bytes (one key press per byte) -> list of events."""
    if isinstance(token, (bytes, bytearray)):
        return [("key", bytes([b]), GLUT_ACTIVE_SHIFT if chr(b).isupper() else 0) for b in token]
    token = str(token)
    low = token.lower()
    if token in (".", "wait"):
        return [("none",)]
    if len(token) == 1:
        return [("key", token.encode("latin-1"), GLUT_ACTIVE_SHIFT if token.isupper() else 0)]
    head, _, rest = low.partition(":")
    if rest:
        parts = rest.split(":")
        try:
            if head == "menu":
                value = token.partition(":")[2]
                return [("menu", int(value) if re.fullmatch(r"[+-]?\d+", value) else value)]
            if head == "click" and len(parts) == 3:
                return [("click", _BUTTONS[parts[0]], int(parts[1]), int(parts[2]))]
            if head == "mouse" and len(parts) == 4:
                state = {"down": GLUT_DOWN, "up": GLUT_UP}[parts[1]]
                return [("mouse", _BUTTONS[parts[0]], state, int(parts[2]), int(parts[3]))]
            if head == "motion" and len(parts) == 2:
                return [("motion", int(parts[0]), int(parts[1]))]
            if head == "reshape" and len(parts) == 1:
                w, _, h = parts[0].partition("x")
                return [("reshape", int(w), int(h))]
        except (KeyError, ValueError):
            pass
        raise ValueError(f"bad scripted event {token!r}")
    mods, name = 0, low
    if "+" in low[:-1]:
        *mod_names, name = low.split("+")
        for m in mod_names:
            if m not in _MODIFIERS:
                raise ValueError(f"bad scripted event {token!r}: unknown modifier {m!r}")
            mods |= _MODIFIERS[m]
        key_text = token.split("+")[-1]
        if len(key_text) == 1:
            ch = key_text
            if mods & GLUT_ACTIVE_CTRL and ch.isalpha():
                ch = chr(ord(ch.lower()) - 96)  # X maps ctrl+letter to the control code
            elif mods & GLUT_ACTIVE_SHIFT:
                ch = ch.upper()
            return [("key", ch.encode("latin-1"), mods)]
    name = name.removeprefix("glut_").removeprefix("key_")
    if name in _KEY_NAMES:
        return [("key", bytes([_KEY_NAMES[name]]), mods)]
    if name in _SPECIAL_NAMES:
        return [("special", _SPECIAL_NAMES[name], mods)]
    if re.fullmatch(r"0x[0-9a-f]{1,2}", name):
        return [("key", bytes([int(name, 16)]), mods)]
    raise ValueError(f"bad scripted event {token!r}")


def _event_window(st):
    live = [w for w in st.windows if w is not None]
    shown = [w for w in live if w.shown]
    return (shown or live)[0]


def _deliver(st, event):
    kind = event[0]
    if kind == "none":
        return
    win = _event_window(st)
    if st.pointer is None:
        st.pointer = (win.width // 2, win.height // 2)
    x, y = st.pointer
    if kind == "key":
        _input(win, "keyboard", event[2], event[1], x, y)
        _input(win, "keyboard_up", event[2], event[1], x, y)
    elif kind == "special":
        _input(win, "special", event[2], event[1], x, y)
        _input(win, "special_up", event[2], event[1], x, y)
    elif kind == "click":
        _mouse(st, win, event[1], GLUT_DOWN, event[2], event[3])
        _mouse(st, win, event[1], GLUT_UP, event[2], event[3])
    elif kind == "mouse":
        _mouse(st, win, *event[1:])
    elif kind == "motion":
        st.pointer = (event[1], event[2])
        _input(win, "motion" if st.buttons_down else "passive", None, event[1], event[2])
    elif kind == "menu":
        _choose_menu(st, win, event[1])
    elif kind == "reshape":
        if st.window_system is not None:  # a real window: resize it, its Configure follows
            st.window_system.configure(win, {"width": event[1], "height": event[2]})
            return
        _configure_notify(st, win, event[1], event[2])
        _process_system_events(st)


def _mouse(st, win, button, state, x, y):
    st.pointer = (x, y)
    if button in win.menus:
        return  # that button pops up the attached menu instead
    if state == GLUT_DOWN:
        st.buttons_down.add(button)
    else:
        st.buttons_down.discard(button)
    _input(win, "mouse", 0, button, state, x, y)


def _input(win, name, modifiers, *args):
    func = win.callbacks.get(name)
    if func is None:
        return
    _state.modifiers = modifiers
    try:
        _call(win, func, *args)
    finally:
        _state.modifiers = None


def _choose_menu(st, win, wanted):
    for button in (GLUT_RIGHT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_LEFT_BUTTON):
        menu = _menu_by_id(win.menus[button]) if button in win.menus else None
        hit = menu and _find_menu_item(menu, wanted)
        if hit:
            break
    else:
        raise ValueError(f"scripted menu choice {wanted!r}: no such entry in a menu attached "
                         f"to window {win.num}")
    chosen_menu, value = hit
    _menu_status(st, win, GLUT_MENU_IN_USE)
    _menu_status(st, win, GLUT_MENU_NOT_IN_USE)
    _menu_chosen(win, chosen_menu, value)


def _menu_status(st, win, status):
    if st.menu_status is not None:
        func, with_position = st.menu_status
        x, y = st.pointer
        _call(win, func, *((status, x, y) if with_position else (status,)))


def _menu_chosen(win, menu, value):
    """The menu's callback with the entry's value; GLUT makes the menu holding the entry
    and the window it popped up on current for it."""
    _state.current_menu = menu
    _call(win, menu.func, value)
