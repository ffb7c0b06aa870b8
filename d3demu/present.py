"""Presenting without a screen: a Flip of the primary chain, or a Blt onto the primary
surface, captures a frame and writes it as a PNG, as glemu's GLUT does at glutSwapBuffers.

Settings, as GLUT's: `configure_headless(...)` wins over the environment.

| argument  | environment    | default                                                   |
|-----------|----------------|-----------------------------------------------------------|
| `frames=` | `GLEMU_FRAMES` | 1: frames to capture (a program's message loop then sees WM_QUIT, win32.py) |
| `output=` | `GLEMU_OUTPUT` | `out/<program>.png`, or `out/<program>_%03d.png` for more frames; `none` writes nothing |
| `quiet=`  | `GLEMU_QUIET=1`| off: print `d3demu: wrote <path>` on stderr when the program ends |
| `planes=` | `GLEMU_PLANES` | none: `stencil,depth` writes those planes of the presented target's Z surface beside each frame (core/planes.py) |
| `steps=`  | `GLEMU_STEPS`  | 0: N records the stencil after each draw, clear and Z write of frame N (1: the first) |
"""
import atexit
import os
import sys

from core.frames import frame_path, report, write_png
from core.planes import parse_planes, write_planes
from core.steps import StepRecorder

_overrides = {}


class _Run:
    def __init__(self):
        self.frames = []        # (index, path)
        self.images = []        # the captured pictures while frames are wanted, (h, w, 4) uint8
        self.last = None        # the last picture presented
        self.steps = None       # the StepRecorder while GLEMU_STEPS records
        self.reported = False


_run = _Run()


def configure_headless(**settings):
    """frames: int, output: PNG path pattern or None, quiet: bool, planes: "stencil,depth"
    or a list of those words, steps: int (the frame whose steps are recorded, 0 off)."""
    unknown = set(settings) - {"frames", "output", "quiet", "planes", "steps"}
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


def quiet():
    """Whether the program's end says nothing on stderr (quiet= or GLEMU_QUIET)."""
    if "quiet" in _overrides:
        return bool(_overrides["quiet"])
    return os.environ.get("GLEMU_QUIET", "0") not in ("0", "no", "false", "")


def _planes():
    if "planes" in _overrides:
        return parse_planes(_overrides["planes"])
    return parse_planes(os.environ.get("GLEMU_PLANES"))


def _steps_frame():
    if "steps" in _overrides:
        return int(_overrides["steps"])
    text = os.environ.get("GLEMU_STEPS", "")
    return int(text) if text.strip() else 0


def start_steps(stencil):
    """Called as a device is created: begin recording if GLEMU_STEPS asks and nobody does.
    stencil: a callable giving the stencil plane the device draws into."""
    if _run.steps is None and _steps_frame() > 0 and len(_run.frames) < _steps_frame():
        _run.steps = StepRecorder(stencil())


def recording_steps():
    return _run.steps is not None


def record_step(call, state, stencil):
    """After an operation that can change a stencil plane (h, w), rows top first."""
    if _run.steps is not None:
        _run.steps.record(call, state, stencil)


def captured():
    """The pictures of the wanted frames presented so far, oldest first, top row first."""
    return list(_run.images)


def last_presented():
    """The last picture presented, or None."""
    return _run.last


def done():
    """True once the wanted number of frames has been presented."""
    return len(_run.frames) >= frames_wanted()


def capture(rgba, fb=None, cleared_depth=None):
    """Record one presented picture (h, w, 4) uint8, top row first; write its PNG while
    frames are still wanted. fb: core's view of the surface presented and its Z surface
    (for GLEMU_PLANES and GLEMU_STEPS), cleared_depth: the depth value its last clear wrote."""
    index = len(_run.frames)
    wanted = index < frames_wanted()
    path = frame_path(_output(), 1, index) if wanted else None
    if path is not None:
        write_png(path, rgba)
        _write_invisible_planes(path, index, fb, cleared_depth)
    _run.frames.append((index, path))
    _run.last = rgba.copy()
    if wanted:
        _run.images.append(_run.last)


def _write_invisible_planes(path, index, fb, cleared_depth):
    planes = _planes()
    if planes and fb is not None:
        write_planes(path, planes, stencil=fb.stencil_values() if fb.stencil_bits else None,
                     depth=fb.depth_values() if fb.depth_bits else None, depth_max=fb.ds_format.depth_max,
                     cleared=cleared_depth, quiet=quiet(), prefix="d3demu")
    if _run.steps is not None:
        if index + 1 < _steps_frame():
            _run.steps.restart(fb.stencil_values() if fb is not None else None)
        else:
            _run.steps.write(path)
            _run.steps = None


@atexit.register
def _report_at_exit():
    report("d3demu", [p for _, p in _run.frames if p], quiet())
