"""Frames: capturing the displayed picture of a window and writing it as a PNG."""
from dataclasses import dataclass

from core.frames import frame_path, report as write_report, write_png
from core.planes import write_planes

from .state import _state


@dataclass
class Frame:
    """One captured frame: which window, its frame number, the virtual time, the PNG path."""
    window: int
    index: int
    time_ms: int
    path: str | None


def _capture(win):
    """Record the displayed picture of `win` as the next frame and write its PNG."""
    st = _state
    rgba = win.ctx.front_rgba()
    shown = None
    if st.window_system is not None:
        shown = st.window_system.present(win, rgba)
    if st.frame_clock is not None:
        st.frame_clock.frame_shown(shown)
    path = frame_path(st.cfg.output, win.num, win.frames)
    if path is not None:
        write_png(path, rgba)
        _write_invisible_planes(st, win, path)
    st.run.frames.append(Frame(win.num, win.frames, st.clock_ms, path))
    st.run.images[win.num] = rgba
    win.frames += 1
    if len(st.run.frames) >= st.cfg.frames:
        st.stop_reason = st.stop_reason or "frames"


def _write_invisible_planes(st, win, path):
    """GLEMU_PLANES and GLEMU_STEPS: the stencil and depth planes beside the frame, and
    the step record of frame GLEMU_STEPS (1: the first; then recording stops)."""
    fb = win.ctx.fb
    if st.cfg.planes:
        # The frame's planes as the screen shows them: rows top first.
        write_planes(path, st.cfg.planes,
                     stencil=fb.stencil_values()[::-1] if fb.stencil_bits else None,
                     depth=fb.depth_values()[::-1] if fb.depth_bits else None,
                     depth_max=fb.ds_format.depth_max,
                     cleared=int(round(win.ctx.state.clear_depth * fb.ds_format.depth_max)),
                     quiet=st.cfg.quiet, prefix="glemu.glut")
    recorder = win.ctx.state.steps
    if recorder is None:
        return
    if len(st.run.frames) + 1 < st.cfg.steps:
        recorder.restart(fb.stencil_values()[::-1])     # steps of a frame before the wanted one
        return
    recorder.write(path)
    for w in st.windows:
        if w is not None:
            w.ctx.state.steps = None


def _report(run, cfg):
    write_report("glemu.glut", [f.path for f in run.frames if f.path], cfg is None or cfg.quiet)
