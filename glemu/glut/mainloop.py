"""glutMainLoop: headless, passes of window work, window-system events, one scripted event,
timers and idle on a virtual clock (in a real window: window_loop); the record of the last
run and its frame-time summary; reset for tests."""
import os
import sys
from dataclasses import dataclass, field

from core.planes import parse_planes
from core.steps import StepRecorder

from .. import context as _context
from . import settings as _settings
from .capture import _report
from .events import _deliver, _parse_event
from .frame_stats import FrameClock
from .settings import _overrides, _setting
from .state import _StopLoop, _call, _fatal_usage, _state
from .window_loop import run_window_loop
from .window_system import _process_system_events, _process_window_work

_last_run = None


@dataclass
class HeadlessRun:
    """What the last glutMainLoop did. `reason`: frames, quiescent, leave, exit, max_ticks
    or no_windows. `images` holds the last captured picture of each window."""
    reason: str = ""
    exit_code: object = None
    ticks: int = 0
    time_ms: int = 0
    frames: list = field(default_factory=list)
    images: dict = field(default_factory=dict)


def reset():
    """Forget all GLUT state (windows, callbacks, timers, menus, configure_headless overrides)."""
    global _last_run
    if _state.current is not None:
        _context.make_current(None)
    _close_window_system()
    _state.__init__()  # in place: every module of the package holds this one object
    _overrides.clear()
    _last_run = None


def _close_window_system():
    if _state.window_system is not None:
        _state.window_system.close()
        _state.window_system = None
        _settings._real_screen = None


def last_run():
    """The HeadlessRun of the last glutMainLoop, or None."""
    return _last_run


@dataclass
class _Config:
    frames: int
    events: list
    output: str | None
    tick_ms: int
    max_ticks: int
    quiet: bool
    planes: tuple = ()
    steps: int = 0          # record the stencil after each draw of this frame (1: the first)


def _resolve_config():
    keys = _setting("keys", "GLEMU_KEYS", str, [])
    if isinstance(keys, str):
        keys = keys.split()
    elif isinstance(keys, (bytes, bytearray)):
        keys = [keys]
    events = []
    for k in keys:
        events += _parse_event(k)
    frames = _setting("frames", "GLEMU_FRAMES", int, None)
    windowed = _state.window_system is not None
    if frames is None:
        # A window runs until the program ends it, unless a frame count is asked for.
        frames = sys.maxsize if windowed else 1 + len(events)
    default_output = None if windowed else os.path.join(
        "out", _default_stem() + (".png" if frames == 1 else "_%03d.png"))
    if "output" in _overrides:
        output = _overrides["output"]
    else:
        output = os.environ.get("GLEMU_OUTPUT", default_output)
        if output is not None and output.strip().lower() in ("", "none"):
            output = None
    quiet = _setting("quiet", "GLEMU_QUIET", lambda s: s not in ("0", "no", "false"), False)
    planes = parse_planes(_setting("planes", "GLEMU_PLANES", str, None))
    steps = _setting("steps", "GLEMU_STEPS", int, 0)
    return _Config(int(frames), events, output, int(_setting("tick_ms", "GLEMU_TICK_MS", int, 16)),
                   int(_setting("max_ticks", "GLEMU_MAX_TICKS", int, 10000)), bool(quiet),
                   planes, int(steps))


def _default_stem():
    name = _state.program_name or os.path.basename(sys.argv[0] if sys.argv else "") or "glut"
    stem = os.path.splitext(name)[0]
    return stem or "glut"


def glutMainLoop():
    """Run the main loop: headless (see the glemu.glut docstring), returning when it is
    done, or in real windows (window_loop), until the program exits or they close."""
    global _last_run
    st = _state
    if not any(st.windows):
        _fatal_usage("main loop entered with no windows created.")
    st.cfg = _resolve_config()
    st.run = HeadlessRun()
    st.stop_reason = None
    st.event_mark = 0
    st.in_main_loop = True
    system = st.window_system
    st.frame_clock = FrameClock(None if st.cfg.frames == sys.maxsize else st.cfg.frames,
                                progress=system is None and not st.cfg.quiet)
    if st.cfg.steps > 0 and st.cfg.output is not None:
        # One recorder for the wanted frame, shared by every window's context.
        shown = [win for win in st.windows if win is not None]
        recorder = StepRecorder(shown[0].ctx.fb.stencil_values()[::-1])
        for win in shown:
            win.ctx.state.steps = recorder
    try:
        if system is not None:
            run_window_loop(st, system, _ready_for_event, _handle_timeouts)
        else:
            _run_loop(st)
    except _StopLoop as stop:
        st.run.reason = stop.reason
    except SystemExit as exc:  # ESC -> exit(0) in classic samples: frames are kept
        st.run.reason, st.run.exit_code = "exit", exc.code
    finally:
        st.in_main_loop = False
        st.in_display = None
        st.modifiers = None
        st.run.time_ms = st.clock_ms
        _last_run = st.run
        clock, st.frame_clock = st.frame_clock, None
        clock.close()
        _report(st.run, st.cfg)
        if not st.cfg.quiet:
            sys.stderr.write(clock.summary("glemu.glut") + "\n")
    if system is not None and st.run.reason == "exit":
        # In a window, exit() ends the program as in C: the windows close first.
        _close_window_system()
        raise SystemExit(st.run.exit_code)


def _run_loop(st):
    while True:
        if st.run.ticks >= st.cfg.max_ticks:
            raise _StopLoop("max_ticks")
        if not any(st.windows):
            raise _StopLoop("no_windows")
        st.run.ticks += 1
        _process_window_work(st)
        _process_system_events(st)
        if st.cfg.events and _ready_for_event(st):
            st.event_mark = len(st.run.frames)
            _deliver(st, st.cfg.events.pop(0))
        _handle_timeouts(st)
        if st.idle is not None:
            _call(None, st.idle)
        # The virtual clock: a pass with work takes tick_ms; with only timers pending,
        # wait for the first of them; with nothing at all, real GLUT would block forever.
        if st.idle is not None or st.work_list or st.system_events or st.cfg.events:
            st.clock_ms += st.cfg.tick_ms
        elif st.timers:
            st.clock_ms = max(st.clock_ms, min(t.due for t in st.timers))
        else:
            raise _StopLoop("quiescent")


def _ready_for_event(st):
    """Scripted events come between frames: after the first frame, then after each frame
    the previous event led to (or at once, when it led to no redisplay)."""
    if len(st.run.frames) > st.event_mark:
        return True
    shown_once = any(w is not None and w.frames for w in st.windows)
    return shown_once and not st.work_list and not st.system_events


def _handle_timeouts(st):
    # Only timers registered before this pass may fire in it, so a timer that registers
    # a zero-delay timer cannot spin the loop.
    limit = st.timer_seq
    while True:
        due = [t for t in st.timers if t.due <= st.clock_ms and t.seq <= limit]
        if not due:
            return
        timer = min(due, key=lambda t: (t.due, t.seq))
        st.timers.remove(timer)
        _call(None, timer.func, timer.value)


__all__ = [n for n in dir() if n.startswith("glut")]
