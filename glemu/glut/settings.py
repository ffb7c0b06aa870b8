"""Settings: configure_headless() and set_window_mode() arguments win over GLEMU_*
environment variables."""
import os

_overrides = {}
_WINDOW_MODES = ("auto", "window", "headless")
_real_screen = None   # set while a real window system is open: () -> (width, height)


def configure_headless(**settings):
    """Set headless options; they win over GLEMU_* environment variables.

    frames: int, keys: list of event tokens (str) or bytes (one key press per byte),
    output: PNG path pattern or None (write nothing), tick_ms: int, max_ticks: int,
    screen: (width, height), quiet: bool (no file names, no frame-time summary, no progress
    bar on stderr), clock: "virtual" or "real" (GLUT_ELAPSED_TIME and timers; a window
    runs on the real clock unless "virtual" is asked for, headless always on the virtual
    one), planes: "stencil,depth" or a list of those words
    (the planes written beside each frame), steps: int (record the stencil after each draw
    of this frame, 1 the first; 0 off).
    """
    allowed = {"frames", "keys", "output", "tick_ms", "max_ticks", "screen", "quiet", "planes", "steps",
               "clock"}
    unknown = set(settings) - allowed
    if unknown:
        raise TypeError(f"unknown headless settings: {sorted(unknown)}")
    _overrides.update(settings)


def set_window_mode(mode="auto"):
    """Choose where glutMainLoop runs: "window" (a real Tk window; a fatal GLUT error when
    no display can be opened), "headless" (PNG frames, scripted input) or "auto" (a window
    when $DISPLAY names a display Tk can open, else headless). Wins over GLEMU_HEADLESS=1
    and GLEMU_WINDOW=1; read when the first window is created."""
    if mode not in _WINDOW_MODES:
        raise ValueError(f"window mode must be one of {_WINDOW_MODES}, not {mode!r}")
    _overrides["window_mode"] = mode


def _window_mode():
    """The mode asked for: an API choice, else GLEMU_HEADLESS=1 (wins), GLEMU_WINDOW=1, auto."""
    if "window_mode" in _overrides:
        return _overrides["window_mode"]
    if _env_flag("GLEMU_HEADLESS"):
        return "headless"
    if _env_flag("GLEMU_WINDOW"):
        return "window"
    return "auto"


def _env_flag(name):
    return os.environ.get(name, "").strip().lower() not in ("", "0", "no", "false", "off")


def _screen_size():
    if _real_screen is not None:
        return _real_screen()
    screen = _overrides.get("screen")
    if screen is None:
        w, _, h = os.environ.get("GLEMU_SCREEN", "1280x1024").lower().partition("x")
        screen = (int(w), int(h))
    return int(screen[0]), int(screen[1])


def _setting(name, env, convert, default):
    if name in _overrides:
        return _overrides[name]
    text = os.environ.get(env)
    if text is None or text == "":
        return default
    return convert(text)
