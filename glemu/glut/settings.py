"""Headless settings: configure_headless() arguments win over GLEMU_* environment variables."""
import os

_overrides = {}


def configure_headless(**settings):
    """Set headless options; they win over GLEMU_* environment variables.

    frames: int, keys: list of event tokens (str) or bytes (one key press per byte),
    output: PNG path pattern or None (write nothing), tick_ms: int, max_ticks: int,
    screen: (width, height), quiet: bool, planes: "stencil,depth" or a list of those words
    (the planes written beside each frame), steps: int (record the stencil after each draw
    of this frame, 1 the first; 0 off).
    """
    allowed = {"frames", "keys", "output", "tick_ms", "max_ticks", "screen", "quiet", "planes", "steps"}
    unknown = set(settings) - allowed
    if unknown:
        raise TypeError(f"unknown headless settings: {sorted(unknown)}")
    _overrides.update(settings)


def _screen_size():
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
