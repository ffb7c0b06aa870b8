"""Headless GLUT 3.7 on glemu: PyOpenGL's `OpenGL.GLUT` names and calling conventions.

A PyOpenGL GLUT program runs by changing its imports to `from glemu import *`. Enum values
are GLUT 3.7's `glut.h`; callbacks are stored per window and called in GLUT 3.7's order;
misuse fails the way GLUT 3.7 fails (see "Errors" below).

Window creation
    `glutCreateWindow` picks a "visual" (a set of framebuffer planes) and creates a glemu
    context with exactly those planes. `glutInitDisplayMode` follows a fixed policy, like
    glXChooseVisual on a 32-bit-mode card of the time: GLUT_DEPTH -> D24X8, GLUT_DEPTH |
    GLUT_STENCIL -> D24S8, GLUT_STENCIL alone -> S8 (no depth asked, none given), GLUT_ALPHA
    -> 8 alpha bits (else none), GLUT_ACCUM -> 16-bit accumulation (alpha accumulation only
    with GLUT_ALPHA). `glutInitDisplayString` runs GLUT 3.7's own criteria matcher
    (glut_dstr.c: `~` means ">= preferring fewer bits", `>=` ">= preferring more", words
    compared in the order written) over a visual list built from every depth/stencil
    format of core.formats x single/double x alpha 0/8 x accumulation none/rgb/rgba.
    Colour index, luminance, stereo, aux buffers and multisample visuals do not exist
    (multisample in a mode mask is dropped as GLUT does when the extension is missing).

Headless main loop
    There is no window system. `glutMainLoop` runs GLUT 3.7's loop in passes ("ticks"):
      1. window work: map a new window, apply glutReshapeWindow/glutPositionWindow/
         glutFullScreen, and for a window with a redisplay posted: reshape first if it was
         never reshaped, then display;
      2. window-system events: a newly mapped window gets its visibility callback
         (GLUT_VISIBLE) and an expose (a redisplay), a resize gets the reshape callback (the
         default one calls glViewport(0, 0, w, h)) and a redisplay; then at most one
         scripted event (key, special key, menu choice, mouse, resize);
      3. timers whose due time has come, in order of due time (ties: registration order);
      4. the idle callback.
    So the first frame is always drawn (the expose of the first map) and later frames only
    when a redisplay is posted, as in real GLUT. Time is a virtual clock that starts at 0
    at glutInit: a tick that had work to do takes `tick_ms` (default 16); when only timers
    are pending the clock jumps to the next due time. GLUT_ELAPSED_TIME reads this clock,
    so runs are deterministic.

    A frame is captured when a display callback returns (the front buffer: for a single
    buffered window that is what was drawn, glFlush semantics; for a double buffered one
    what the last glutSwapBuffers showed) and when glutSwapBuffers is called outside a
    display callback. Each frame is written to a PNG (RGB: a screen shows no alpha).

    glutMainLoop returns (unlike GLUT) when: `frames` frames were captured; the program
    is idle with nothing scripted left (real GLUT would wait for input forever);
    glutLeaveMainLoop was called; a callback raised SystemExit (ESC -> sys.exit(0) in
    classic samples; frames already written stay); or `max_ticks` passes ran. Windows and
    their contexts stay alive after it returns, so buffers can be inspected;
    `glemu.glut.last_run()` describes the run.

A real window
    Where there is a display (or GLEMU_WINDOW=1 / set_window_mode("window")), windows are Tk
    toplevels and glutMainLoop runs the same passes on real input and the real clock until
    the program exits (tk_window, window_loop; GLEMU_HEADLESS=1 / set_window_mode
    ("headless") forces headless). See docs/glut.md, "A real window".

Configuration (API arguments win over environment variables)
    configure_headless(frames=, keys=, output=, tick_ms=, max_ticks=, screen=, quiet=)
    GLEMU_FRAMES      frames to capture before returning (default 1 + number of events)
    GLEMU_KEYS        scripted events, whitespace separated (see docs/glut.md):
                      `a`, `ESC`, `SPACE`, `ENTER`, `0x1b`, `shift+a`, `ctrl+c`, `F1`,
                      `LEFT`, `PAGE_UP`, `menu:3`, `menu:Quit`, `click:left:10:20`,
                      `mouse:right:down:5:5`, `motion:7:9`, `reshape:200x100`, `.` (none)
    GLEMU_OUTPUT      PNG path; `%03d` or `{frame}` is the frame number, `{window}` the
                      window id; `none` writes nothing. Default out/<program>.png for one
                      frame, out/<program>_%03d.png for more.
    GLEMU_TICK_MS, GLEMU_MAX_TICKS (default 10000), GLEMU_SCREEN (default 1280x1024),
    GLEMU_QUIET=1 (do not print the written paths on stderr).

Errors
    A GLUT fatal error raises GLUTError (a RuntimeError) whose text is GLUT's own,
    "GLUT: Fatal Error in <program>: visual with necessary capabilities not found.",
    instead of exit(1). Warnings print "GLUT: Warning in <program>: ..." on stderr.
    Where GLUT 3.7 would dereference a null window or menu, a fatal error names the call.
"""
from .callbacks import *  # noqa: F401,F403
from .capture import Frame  # noqa: F401
from .enums import *  # noqa: F401,F403
# Bitmap and stroke fonts: handles and the glutBitmap*/glutStroke* calls.
from .fonts import *  # noqa: F401,F403
from .fonts import BitmapFont, StrokeFont  # noqa: F401
from .initialization import *  # noqa: F401,F403
from .mainloop import *  # noqa: F401,F403
from .mainloop import HeadlessRun, last_run, reset  # noqa: F401
from .menus import *  # noqa: F401,F403
from .queries import *  # noqa: F401,F403
from .settings import configure_headless, set_window_mode  # noqa: F401
from .shapes import *  # noqa: F401,F403
from .state import GLUTError, _state  # noqa: F401
from .visuals import (ACCUM_BITS, COLOR_BITS, EQ, GT, GTE, LT, LTE, MIN, NEQ,  # noqa: F401
                      VISUALS, Visual, _parse_mode_string, find_match, visual_for_mode,
                      visual_for_string)
from .windows import *  # noqa: F401,F403

GLUTerror = GLUTError      # PyOpenGL's second spelling

__all__ = sorted(name for name in globals() if name.startswith(("glut", "GLUT_")))
