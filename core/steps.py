"""The stencil after every draw: a record of the plane after each operation that can
change it, for the first captured frame, written as a contact sheet and a log.

A façade that records keeps one StepRecorder and calls `record` after each such
operation; with recording off it holds None and pays one test per call.
"""
import os

import numpy as np

from .planes import stencil_picture

CELL_CAPTION = 26     # pixels of caption under each picture in the contact sheet
MAX_COLUMNS = 4
MAX_CELL_WIDTH = 256


class Step:
    __slots__ = ("call", "state", "changed", "histogram")

    def __init__(self, call, state, changed, histogram):
        self.call = call
        self.state = state
        self.changed = changed
        self.histogram = histogram


class StepRecorder:
    def __init__(self, stencil=None):
        """stencil: the plane before the first step, which its changes count against."""
        self.restart(stencil)

    def restart(self, stencil=None):
        """Forget the steps so far (a frame before the one wanted ended)."""
        self.steps = []
        self.planes = []
        self._last = None if stencil is None else np.array(stencil, np.uint32, copy=True)

    def record(self, call, state, stencil):
        """After `call` (its name, with arguments if wanted) under `state` (a short text:
        func, ref, masks, ops): the stencil plane (h, w) of integers, rows top first."""
        plane = np.array(stencil, np.uint32, copy=True)
        before = self._last if self._last is not None and self._last.shape == plane.shape else None
        changed = int(np.count_nonzero(plane != before)) if before is not None else int(plane.size)
        values, counts = np.unique(plane, return_counts=True)
        self.steps.append(Step(call, state, changed, dict(zip(values.tolist(), counts.tolist()))))
        self.planes.append(plane)
        self._last = plane

    def write(self, frame_png):
        """`<frame>_steps.png`, `<frame>_steps.txt` and `<frame>_steps.npy` beside frame_png."""
        root, _ = os.path.splitext(frame_png)
        with open(root + "_steps.txt", "w") as f:
            for n, s in enumerate(self.steps):
                hist = " ".join(f"{v}:{c}" for v, c in sorted(s.histogram.items()))
                f.write(f"{n}\t{s.call}\t{s.state}\tchanged={s.changed}\t{hist}\n")
        if self.planes and len({p.shape for p in self.planes}) == 1:
            np.save(root + "_steps.npy", np.stack(self.planes))
        self._contact_sheet(root + "_steps.png")
        return root + "_steps.png"

    def _contact_sheet(self, path):
        from PIL import Image, ImageDraw    # Pillow only when a sheet is written
        if not self.planes:
            return
        # Large planes are shown at a fraction of their size (every n-th pixel).
        every = max(1, -(-max(p.shape[1] for p in self.planes) // MAX_CELL_WIDTH))
        shown = [p[::every, ::every] for p in self.planes]
        h = max(p.shape[0] for p in shown)
        w = max(p.shape[1] for p in shown)
        cols = min(MAX_COLUMNS, len(shown))
        rows = (len(shown) + cols - 1) // cols
        cw, ch = max(w, 160) + 4, h + CELL_CAPTION + 4
        sheet = Image.new("RGB", (cols * cw, rows * ch), (48, 48, 48))
        draw = ImageDraw.Draw(sheet)
        for n, (plane, step) in enumerate(zip(shown, self.steps)):
            x, y = (n % cols) * cw + 2, (n // cols) * ch + 2
            rgb, _ = stencil_picture(plane)
            sheet.paste(Image.fromarray(rgb, "RGB"), (x, y))
            draw.text((x, y + plane.shape[0] + 1), f"{n} {step.call} ({step.changed} changed)",
                      fill=(255, 255, 255))
            draw.text((x, y + plane.shape[0] + 13), step.state[:48], fill=(200, 200, 200))
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        sheet.save(path)
