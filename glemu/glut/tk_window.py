"""The real window system: each GLUT window a Tk toplevel whose whole client area is one
canvas showing the window's frames, its X events queued for glutMainLoop, and GLUT's
pop-up menus as Tk menus.

Tk handlers never call the program: they append plain tuples to `events`, which the main
loop drains in order at its window-system step, so callbacks run where GLUT runs them and a
callback's SystemExit reaches glutMainLoop instead of Tk's error printer.

A frame is shown by feeding the canvas's PhotoImage a binary PPM built from the RGB bytes of
the displayed buffer (one numpy copy, one Tk image decode, one X PutImage). Tk keeps the
picture and repaints exposed parts itself, so the window is retained (GLUT_FULLY_RETAINED)
and an X expose needs no redisplay.
"""
import os
import time

import numpy as np

from .enums import (GLUT_DOWN, GLUT_ENTERED, GLUT_FULLY_COVERED, GLUT_FULLY_RETAINED,
                    GLUT_HIDDEN, GLUT_KEY_DOWN, GLUT_KEY_END, GLUT_KEY_HOME, GLUT_KEY_INSERT,
                    GLUT_KEY_LEFT, GLUT_KEY_PAGE_DOWN, GLUT_KEY_PAGE_UP, GLUT_KEY_RIGHT,
                    GLUT_KEY_UP, GLUT_LEFT, GLUT_PARTIALLY_RETAINED, GLUT_UP,
                    GLUT_ACTIVE_ALT, GLUT_ACTIVE_CTRL, GLUT_ACTIVE_SHIFT)

# X keysyms of GLUT's special keys (glut_event.c maps exactly these).
_SPECIAL_KEYSYMS = {f"F{i}": i for i in range(1, 13)}
_SPECIAL_KEYSYMS.update(Left=GLUT_KEY_LEFT, Up=GLUT_KEY_UP, Right=GLUT_KEY_RIGHT,
                        Down=GLUT_KEY_DOWN, Prior=GLUT_KEY_PAGE_UP, Next=GLUT_KEY_PAGE_DOWN,
                        Home=GLUT_KEY_HOME, End=GLUT_KEY_END, Insert=GLUT_KEY_INSERT)
# X modifier bits in an event's state: ShiftMask, ControlMask, Mod1Mask (Alt).
_X_MODIFIERS = ((0x1, GLUT_ACTIVE_SHIFT), (0x4, GLUT_ACTIVE_CTRL), (0x8, GLUT_ACTIVE_ALT))
_VISIBILITY = {"VisibilityUnobscured": GLUT_FULLY_RETAINED,
               "VisibilityPartiallyObscured": GLUT_PARTIALLY_RETAINED,
               "VisibilityFullyObscured": GLUT_FULLY_COVERED}
# GLUT cursor shapes as X cursor font names (GLUT 3.7 glut_cursor.c's choices).
_CURSORS = {0: "right_ptr", 1: "left_ptr", 2: "hand1", 3: "pirate", 4: "question_arrow",
            5: "exchange", 6: "spraycan", 7: "watch", 8: "xterm", 9: "crosshair",
            10: "sb_v_double_arrow", 11: "sb_h_double_arrow", 12: "top_side",
            13: "bottom_side", 14: "left_side", 15: "right_side", 16: "top_left_corner",
            17: "top_right_corner", 18: "bottom_right_corner", 19: "bottom_left_corner",
            100: "", 101: "none", 102: "crosshair"}


def open_window_system():
    """(TkWindowSystem, None) connected to $DISPLAY, or (None, why not)."""
    if not os.environ.get("DISPLAY"):
        return None, "DISPLAY is not set"
    try:
        import tkinter
    except ImportError as exc:
        return None, f"tkinter is missing ({exc})"
    try:
        root = tkinter.Tk(className="glemu")
    except tkinter.TclError as exc:
        return None, str(exc)
    return TkWindowSystem(root), None


def glut_modifiers(x_state):
    return sum(glut for bit, glut in _X_MODIFIERS if x_state & bit)


class _View:
    """The Tk side of one GLUT window."""

    def __init__(self, top, canvas, photo):
        self.top, self.canvas, self.photo = top, canvas, photo
        self.size = None            # (width, height) of the picture last shown
        self.menu_widgets = []      # the Tk menus of the last pop-up, destroyed on the next


class TkWindowSystem:
    def __init__(self, root):
        import tkinter
        self._tk = tkinter
        self.root = root
        root.withdraw()             # every GLUT window is a toplevel of its own
        self.events = []
        self.views = {}
        self._pressed = {}          # keycode -> the key bytes its press reported
        self._last_release = None   # (event, keycode, X time) of the last key release

    # -- the display -------------------------------------------------------------------
    def screen_size(self):
        return self.root.winfo_screenwidth(), self.root.winfo_screenheight()

    def close(self):
        for num in list(self.views):
            self._drop(num)
        try:
            self.root.destroy()
        except self._tk.TclError:
            pass

    def pump(self):
        """Handle every pending Tk event and idle task (redraws) without waiting."""
        self.root.update()

    def wait(self, timeout_ms=None):
        """Sleep until a Tk event arrives, or at most timeout_ms. Never more than 100 ms:
        Python handles signals (Ctrl-C on the terminal) only between Tcl calls."""
        limit = 100 if timeout_ms is None else min(100, timeout_ms)
        wake = self.root.after(max(1, int(limit)), lambda: None)
        self.root.tk.dooneevent(0)
        self.root.after_cancel(wake)

    # -- windows -------------------------------------------------------------------------
    def create(self, win):
        tk = self._tk
        top = tk.Toplevel(self.root, borderwidth=0, highlightthickness=0)
        top.withdraw()
        top.title(win.title)
        top.iconname(win.icon_title)
        top.geometry(f"{win.width}x{win.height}+{win.x}+{win.y}")
        canvas = tk.Canvas(top, width=win.width, height=win.height, borderwidth=0,
                           highlightthickness=0, background="black", takefocus=1)
        canvas.pack(fill="both", expand=True)
        photo = tk.PhotoImage(master=top, width=win.width, height=win.height)
        canvas.create_image(0, 0, image=photo, anchor="nw")
        self.views[win.num] = _View(top, canvas, photo)
        self._bind(win, top, canvas)

    def _bind(self, win, top, canvas):
        put = self._put
        canvas.bind("<KeyPress>", lambda e: self._key(win, e, GLUT_DOWN))
        canvas.bind("<KeyRelease>", lambda e: self._key(win, e, GLUT_UP))
        canvas.bind("<ButtonPress>", lambda e: put(
            ("mouse", win, e.num - 1, GLUT_DOWN, e.x, e.y, glut_modifiers(e.state),
             e.x_root, e.y_root)))
        canvas.bind("<ButtonRelease>", lambda e: put(
            ("mouse", win, e.num - 1, GLUT_UP, e.x, e.y, glut_modifiers(e.state),
             e.x_root, e.y_root)))
        canvas.bind("<Motion>", lambda e: put(("motion", win, e.x, e.y)))
        canvas.bind("<Enter>", lambda e: put(("entry", win, GLUT_ENTERED)))
        canvas.bind("<Leave>", lambda e: put(("entry", win, GLUT_LEFT)))
        canvas.bind("<Configure>", lambda e: put(("configure", win, e.width, e.height)))
        canvas.bind("<Visibility>", lambda e: put(
            ("status", win, _VISIBILITY.get(str(e.state), GLUT_FULLY_RETAINED))))
        # <Map>/<Unmap> of the toplevel itself (its bindings also see its children's).
        top.bind("<Map>", lambda e: e.widget is top and self._mapped(win, top))
        top.bind("<Unmap>", lambda e: e.widget is top and put(("status", win, GLUT_HIDDEN)))
        top.bind("<Configure>", lambda e: e.widget is top and put(
            ("moved", win, top.winfo_rootx(), top.winfo_rooty())))
        top.protocol("WM_DELETE_WINDOW", lambda: put(("close", win)))

    def _put(self, event):
        self.events.append(event)  # looked up each time: the main loop swaps the list

    def _mapped(self, win, top):
        view = self.views.get(win.num)
        if view is not None:
            view.canvas.focus_set()
        self.events.append(("status", win, GLUT_FULLY_RETAINED))

    def _key(self, win, e, state):
        mods = glut_modifiers(e.state)
        if e.keysym in _SPECIAL_KEYSYMS:
            kind, key = "special", _SPECIAL_KEYSYMS[e.keysym]
        else:
            kind = "key"
            # Tk gives no character with a release: it is the one its press gave.
            if state == GLUT_DOWN:
                key = e.char.encode("latin-1") if len(e.char) == 1 and ord(e.char) < 256 else None
                self._pressed[e.keycode] = key  # GLUT keys are Latin-1 bytes
            else:
                key = self._pressed.get(e.keycode)
            if key is None:
                return
        # X's auto-repeat: a release and a press of the same key at the same time (as
        # GLUT 3.7 tells them apart); both are marked, for glutIgnoreKeyRepeat.
        repeat = False
        if state == GLUT_DOWN:
            last = self._last_release
            if (last is not None and self.events and last[0] is self.events[-1]
                    and last[1:] == (e.keycode, e.time)):
                self.events[-1] = self.events[-1][:-1] + (True,)
                repeat = True
        event = (kind, win, key, state, mods, e.x, e.y, repeat)
        self._last_release = (event, e.keycode, e.time) if state == GLUT_UP else None
        self.events.append(event)

    def destroy(self, win):
        self._drop(win.num)

    def _drop(self, num):
        view = self.views.pop(num, None)
        if view is not None:
            for menu in view.menu_widgets:
                menu.destroy()
            view.top.destroy()

    def set_title(self, win):
        view = self.views.get(win.num)
        if view is not None:
            view.top.title(win.title)
            view.top.iconname(win.icon_title)

    def set_cursor(self, win):
        view = self.views.get(win.num)
        if view is not None:
            view.canvas.configure(cursor=_CURSORS.get(win.cursor, ""))

    def restack(self, win, on_top):
        view = self.views.get(win.num)
        if view is not None:
            (view.top.lift if on_top else view.top.lower)()

    def warp_pointer(self, win, x, y):
        view = self.views.get(win.num)
        if view is not None:
            view.canvas.event_generate("<Motion>", warp=True, x=x, y=y)

    def map(self, win, how):
        view = self.views[win.num]
        if how == "normal":
            view.top.deiconify()
        elif how == "iconic":
            view.top.iconify()
        else:
            view.top.withdraw()

    def configure(self, win, desired):
        """Ask for a new position or size; the window system answers with a Configure."""
        view = self.views[win.num]
        geometry = ""
        if "width" in desired:
            geometry = f"{max(1, desired['width'])}x{max(1, desired['height'])}"
        if "x" in desired:
            geometry += f"+{desired['x']}+{desired['y']}"
        if desired.get("fullscreen"):
            try:
                view.top.attributes("-fullscreen", True)  # honoured where a WM runs
            except self._tk.TclError:
                pass
        if geometry:
            view.top.geometry(geometry)

    # -- frames ---------------------------------------------------------------------------
    def present(self, win, rgba):
        """Show an (h, w, 4) uint8 picture, top row first; returns the seconds it took."""
        start = time.perf_counter()
        view = self.views.get(win.num)
        if view is None:
            return 0.0
        h, w = rgba.shape[:2]
        if view.size != (w, h):
            view.photo.configure(width=w, height=h)
            view.size = (w, h)
        ppm = b"P6 %d %d 255\n" % (w, h) + np.ascontiguousarray(rgba[..., :3]).tobytes()
        view.photo.configure(data=ppm, format="PPM")
        self.root.update_idletasks()  # the canvas repaints now, not at the next pump
        return time.perf_counter() - start

    # -- menus ----------------------------------------------------------------------------
    def popup_menu(self, win, menu, menu_by_id, x_root, y_root):
        """Post `menu` (a menus._Menu, submenus looked up with menu_by_id) at the pointer.
        A chosen entry queues ("menu_pick", win, menu, value); the menu going away queues
        ("menu_done", win)."""
        view = self.views.get(win.num)
        if view is None:
            return
        for old in view.menu_widgets:
            old.destroy()
        view.menu_widgets = []
        top = self._build_menu(view, menu, menu_by_id, (), win)
        top.bind("<Unmap>", lambda e: e.widget is top and self.events.append(("menu_done", win)))
        # One pixel off the pointer, so the release of the button that posted it does not
        # land on the first entry.
        top.tk_popup(x_root + 1, y_root + 1)

    def _build_menu(self, view, menu, menu_by_id, seen, win):
        widget = self._tk.Menu(view.top, tearoff=0)
        view.menu_widgets.append(widget)
        for label, value, is_sub in menu.items:
            sub = menu_by_id(value) if is_sub else None
            if is_sub:
                if sub is None or sub.num in seen + (menu.num,):
                    continue  # a destroyed or recursive submenu shows nothing
                widget.add_cascade(label=label, menu=self._build_menu(
                    view, sub, menu_by_id, seen + (menu.num,), win))
            else:
                widget.add_command(label=label, command=lambda m=menu, v=value: self.events.append(
                    ("menu_pick", win, m, v)))
        return widget
