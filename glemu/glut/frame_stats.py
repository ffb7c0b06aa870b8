"""Frame times of a main loop run (the one-line summary on stderr at its end) and the
progress bar of a long headless run (tqdm, only when stderr is a terminal)."""
import sys
import time

_BAR_DELAY = 1.0   # seconds: a run shorter than this never shows a bar


class FrameClock:
    """Times each frame from the start of the callback that drew it (the display callback,
    or the idle or timer callback that swapped or flushed) to the moment it was shown, and
    separately the cost of showing it in a real window."""

    def __init__(self, total_frames=None, progress=False):
        self.frame_ms = []
        self.show_ms = []
        self.accum_passes = 0       # in the frame being drawn
        self._started = time.perf_counter()
        self._bar = _progress_bar(total_frames) if progress else None
        self._bar_start = self._bar_drawn = time.perf_counter()

    def callback_started(self):
        self._started = time.perf_counter()

    def frame_shown(self, show_seconds=None):
        now = time.perf_counter()
        self.frame_ms.append((now - self._started) * 1000.0)
        if show_seconds is not None:
            self.show_ms.append(show_seconds * 1000.0)
        self._started = now
        self.accum_passes = 0
        if self._bar is not None:
            self._bar.set_postfix_str("", refresh=False)
            self._bar.update(1)

    def accumulated(self):
        """A glAccum pass: long accumulation frames move the bar's pass count."""
        self.accum_passes += 1
        if self._bar is not None:
            n = self.accum_passes
            self._bar.set_postfix_str(f"{n} accumulation pass{'es' if n != 1 else ''}",
                                      refresh=False)
            # tqdm redraws only on progress; passes are not frames, so redraw here, at
            # most 5 times a second and not before the bar's own delay.
            now = time.perf_counter()
            if now - self._bar_start >= _BAR_DELAY and now - self._bar_drawn >= 0.2:
                self._bar.refresh()
                self._bar_drawn = now

    def summary(self, prefix):
        """One line: frames, mean/min/max milliseconds per frame (and per show, windowed)."""
        n = len(self.frame_ms)
        if n == 0:
            return f"{prefix}: no frames"
        ms = self.frame_ms
        line = (f"{prefix}: {n} frame{'s' if n != 1 else ''}, {sum(ms) / n:.1f} ms per frame "
                f"(min {min(ms):.1f}, max {max(ms):.1f})")
        if self.show_ms:
            line += f", showing {sum(self.show_ms) / len(self.show_ms):.2f} ms per frame"
        return line

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _progress_bar(total_frames):
    """A tqdm bar on stderr that appears only once a run has lasted a second, and never
    when stderr is not a terminal (CI logs, pipes, tests)."""
    if not _stderr_is_terminal():
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # a declared dependency; a broken install loses only the bar
        return None
    return tqdm(total=total_frames, unit="frame", file=sys.stderr, delay=_BAR_DELAY, leave=False,
                desc="glemu.glut", dynamic_ncols=True)


def _stderr_is_terminal():
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False
