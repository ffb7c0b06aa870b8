"""Frames: capturing the displayed picture of a window and writing it as a PNG."""
import os
import sys
from dataclasses import dataclass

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
    path = _frame_path(st.cfg.output, win.num, win.frames)
    if path is not None:
        _write_png(path, rgba)
    st.run.frames.append(Frame(win.num, win.frames, st.clock_ms, path))
    st.run.images[win.num] = rgba
    win.frames += 1
    if len(st.run.frames) >= st.cfg.frames:
        st.stop_reason = st.stop_reason or "frames"


def _frame_path(pattern, window, index):
    if pattern is None:
        return None
    if "{" in pattern:
        path = pattern.format(frame=index, window=window)
    elif "%" in pattern:
        path = pattern % index
    else:
        path = pattern
    if window != 1 and "{window}" not in pattern:
        root, ext = os.path.splitext(path)
        path = f"{root}_w{window}{ext}"
    return path


def _write_png(path, rgba):
    from PIL import Image
    directory = os.path.dirname(path)
    if directory:
        os.makedirs(directory, exist_ok=True)
    Image.fromarray(rgba[..., :3].copy(), "RGB").save(path)


def _report(run, cfg):
    paths = [f.path for f in run.frames if f.path]
    if cfg is None or cfg.quiet or not paths:
        return
    unique = list(dict.fromkeys(paths))
    shown = unique[0] if len(unique) == 1 else f"{unique[0]} .. {unique[-1]} ({len(unique)} files)"
    sys.stderr.write(f"glemu.glut: wrote {shown}\n")
