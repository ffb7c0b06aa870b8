"""Frames: capturing the displayed picture of a window and writing it as a PNG."""
from dataclasses import dataclass

from core.frames import frame_path, report as write_report, write_png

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
    path = frame_path(st.cfg.output, win.num, win.frames)
    if path is not None:
        write_png(path, rgba)
    st.run.frames.append(Frame(win.num, win.frames, st.clock_ms, path))
    st.run.images[win.num] = rgba
    win.frames += 1
    if len(st.run.frames) >= st.cfg.frames:
        st.stop_reason = st.stop_reason or "frames"


def _report(run, cfg):
    write_report("glemu.glut", [f.path for f in run.frames if f.path], cfg is None or cfg.quiet)
