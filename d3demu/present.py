"""Presenting without a screen: a Flip of the primary chain, or a Blt onto the primary
surface, captures a frame and writes it as a PNG, as glemu's GLUT does at glutSwapBuffers.

Settings, as GLUT's: `configure_headless(...)` wins over the environment.

| argument  | environment    | default                                                   |
|-----------|----------------|-----------------------------------------------------------|
| `frames=` | `GLEMU_FRAMES` | 1: frames to capture (a program's message loop then sees WM_QUIT, win32.py) |
| `output=` | `GLEMU_OUTPUT` | `out/<program>.png`, or `out/<program>_%03d.png` for more frames; `none` writes nothing |
| `quiet=`  | `GLEMU_QUIET=1`| off: print `d3demu: wrote <path>` on stderr when the program ends |
"""
import atexit
import os
import sys

from core.frames import frame_path, report, write_png

_overrides = {}


class _Run:
    def __init__(self):
        self.frames = []        # (index, path)
        self.images = []        # the captured pictures while frames are wanted, (h, w, 4) uint8
        self.last = None        # the last picture presented
        self.reported = False


_run = _Run()


def configure_headless(**settings):
    """frames: int, output: PNG path pattern or None, quiet: bool."""
    unknown = set(settings) - {"frames", "output", "quiet"}
    if unknown:
        raise TypeError(f"unknown headless settings: {sorted(unknown)}")
    _overrides.update(settings)


def reset():
    """Forget the settings and the captured frames (for tests)."""
    global _run
    _overrides.clear()
    _run = _Run()


def frames_wanted():
    if "frames" in _overrides:
        return int(_overrides["frames"])
    text = os.environ.get("GLEMU_FRAMES", "")
    return int(text) if text.strip() else 1


def _output():
    if "output" in _overrides:
        return _overrides["output"]
    stem = os.path.splitext(os.path.basename(sys.argv[0] if sys.argv and sys.argv[0] else "d3d"))[0] or "d3d"
    default = os.path.join("out", stem + (".png" if frames_wanted() == 1 else "_%03d.png"))
    text = os.environ.get("GLEMU_OUTPUT", default)
    return None if text.strip().lower() in ("", "none") else text


def _quiet():
    if "quiet" in _overrides:
        return bool(_overrides["quiet"])
    return os.environ.get("GLEMU_QUIET", "0") not in ("0", "no", "false", "")


def captured():
    """The pictures of the wanted frames presented so far, oldest first, top row first."""
    return list(_run.images)


def last_presented():
    """The last picture presented, or None."""
    return _run.last


def done():
    """True once the wanted number of frames has been presented."""
    return len(_run.frames) >= frames_wanted()


def capture(rgba):
    """Record one presented picture (h, w, 4) uint8, top row first; write its PNG while
    frames are still wanted."""
    index = len(_run.frames)
    wanted = index < frames_wanted()
    path = frame_path(_output(), 1, index) if wanted else None
    if path is not None:
        write_png(path, rgba)
    _run.frames.append((index, path))
    _run.last = rgba.copy()
    if wanted:
        _run.images.append(_run.last)


@atexit.register
def _report_at_exit():
    report("d3demu", [p for _, p in _run.frames if p], _quiet())
