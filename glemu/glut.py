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
import os
import re
import sys
from dataclasses import dataclass, field

from core import formats as _formats

from . import context as _context

# ---------------------------------------------------------------------------------------
# glut.h (GLUT 3.7) enums
# ---------------------------------------------------------------------------------------

# Display mode bit masks.
GLUT_RGB = 0
GLUT_RGBA = GLUT_RGB
GLUT_INDEX = 1
GLUT_SINGLE = 0
GLUT_DOUBLE = 2
GLUT_ACCUM = 4
GLUT_ALPHA = 8
GLUT_DEPTH = 16
GLUT_STENCIL = 32
GLUT_MULTISAMPLE = 128
GLUT_STEREO = 256
GLUT_LUMINANCE = 512

# Mouse buttons and button state.
GLUT_LEFT_BUTTON = 0
GLUT_MIDDLE_BUTTON = 1
GLUT_RIGHT_BUTTON = 2
GLUT_DOWN = 0
GLUT_UP = 1

# Special keys.
GLUT_KEY_F1, GLUT_KEY_F2, GLUT_KEY_F3, GLUT_KEY_F4 = 1, 2, 3, 4
GLUT_KEY_F5, GLUT_KEY_F6, GLUT_KEY_F7, GLUT_KEY_F8 = 5, 6, 7, 8
GLUT_KEY_F9, GLUT_KEY_F10, GLUT_KEY_F11, GLUT_KEY_F12 = 9, 10, 11, 12
GLUT_KEY_LEFT = 100
GLUT_KEY_UP = 101
GLUT_KEY_RIGHT = 102
GLUT_KEY_DOWN = 103
GLUT_KEY_PAGE_UP = 104
GLUT_KEY_PAGE_DOWN = 105
GLUT_KEY_HOME = 106
GLUT_KEY_END = 107
GLUT_KEY_INSERT = 108

# Entry/exit, menu usage, visibility and window status states.
GLUT_LEFT = 0
GLUT_ENTERED = 1
GLUT_MENU_NOT_IN_USE = 0
GLUT_MENU_IN_USE = 1
GLUT_NOT_VISIBLE = 0
GLUT_VISIBLE = 1
GLUT_HIDDEN = 0
GLUT_FULLY_RETAINED = 1
GLUT_PARTIALLY_RETAINED = 2
GLUT_FULLY_COVERED = 3

# Colour index component selection.
GLUT_RED = 0
GLUT_GREEN = 1
GLUT_BLUE = 2

# glutGet parameters.
GLUT_WINDOW_X = 100
GLUT_WINDOW_Y = 101
GLUT_WINDOW_WIDTH = 102
GLUT_WINDOW_HEIGHT = 103
GLUT_WINDOW_BUFFER_SIZE = 104
GLUT_WINDOW_STENCIL_SIZE = 105
GLUT_WINDOW_DEPTH_SIZE = 106
GLUT_WINDOW_RED_SIZE = 107
GLUT_WINDOW_GREEN_SIZE = 108
GLUT_WINDOW_BLUE_SIZE = 109
GLUT_WINDOW_ALPHA_SIZE = 110
GLUT_WINDOW_ACCUM_RED_SIZE = 111
GLUT_WINDOW_ACCUM_GREEN_SIZE = 112
GLUT_WINDOW_ACCUM_BLUE_SIZE = 113
GLUT_WINDOW_ACCUM_ALPHA_SIZE = 114
GLUT_WINDOW_DOUBLEBUFFER = 115
GLUT_WINDOW_RGBA = 116
GLUT_WINDOW_PARENT = 117
GLUT_WINDOW_NUM_CHILDREN = 118
GLUT_WINDOW_COLORMAP_SIZE = 119
GLUT_WINDOW_NUM_SAMPLES = 120
GLUT_WINDOW_STEREO = 121
GLUT_WINDOW_CURSOR = 122
GLUT_WINDOW_FORMAT_ID = 123
GLUT_SCREEN_WIDTH = 200
GLUT_SCREEN_HEIGHT = 201
GLUT_SCREEN_WIDTH_MM = 202
GLUT_SCREEN_HEIGHT_MM = 203
GLUT_MENU_NUM_ITEMS = 300
GLUT_DISPLAY_MODE_POSSIBLE = 400
GLUT_INIT_WINDOW_X = 500
GLUT_INIT_WINDOW_Y = 501
GLUT_INIT_WINDOW_WIDTH = 502
GLUT_INIT_WINDOW_HEIGHT = 503
GLUT_INIT_DISPLAY_MODE = 504
GLUT_ELAPSED_TIME = 700

# glutDeviceGet parameters.
GLUT_HAS_KEYBOARD = 600
GLUT_HAS_MOUSE = 601
GLUT_HAS_SPACEBALL = 602
GLUT_HAS_DIAL_AND_BUTTON_BOX = 603
GLUT_HAS_TABLET = 604
GLUT_NUM_MOUSE_BUTTONS = 605
GLUT_NUM_SPACEBALL_BUTTONS = 606
GLUT_NUM_BUTTON_BOX_BUTTONS = 607
GLUT_NUM_DIALS = 608
GLUT_NUM_TABLET_BUTTONS = 609
GLUT_DEVICE_IGNORE_KEY_REPEAT = 610
GLUT_DEVICE_KEY_REPEAT = 611
GLUT_HAS_JOYSTICK = 612
GLUT_OWNS_JOYSTICK = 613
GLUT_JOYSTICK_BUTTONS = 614
GLUT_JOYSTICK_AXES = 615
GLUT_JOYSTICK_POLL_RATE = 616

# glutLayerGet parameters and glutUseLayer layers.
GLUT_OVERLAY_POSSIBLE = 800
GLUT_LAYER_IN_USE = 801
GLUT_HAS_OVERLAY = 802
GLUT_TRANSPARENT_INDEX = 803
GLUT_NORMAL_DAMAGED = 804
GLUT_OVERLAY_DAMAGED = 805
GLUT_NORMAL = 0
GLUT_OVERLAY = 1

# glutGetModifiers mask.
GLUT_ACTIVE_SHIFT = 1
GLUT_ACTIVE_CTRL = 2
GLUT_ACTIVE_ALT = 4

# glutSetKeyRepeat modes.
GLUT_KEY_REPEAT_OFF = 0
GLUT_KEY_REPEAT_ON = 1
GLUT_KEY_REPEAT_DEFAULT = 2

# glutSetCursor shapes.
GLUT_CURSOR_RIGHT_ARROW = 0
GLUT_CURSOR_LEFT_ARROW = 1
GLUT_CURSOR_INFO = 2
GLUT_CURSOR_DESTROY = 3
GLUT_CURSOR_HELP = 4
GLUT_CURSOR_CYCLE = 5
GLUT_CURSOR_SPRAY = 6
GLUT_CURSOR_WAIT = 7
GLUT_CURSOR_TEXT = 8
GLUT_CURSOR_CROSSHAIR = 9
GLUT_CURSOR_UP_DOWN = 10
GLUT_CURSOR_LEFT_RIGHT = 11
GLUT_CURSOR_TOP_SIDE = 12
GLUT_CURSOR_BOTTOM_SIDE = 13
GLUT_CURSOR_LEFT_SIDE = 14
GLUT_CURSOR_RIGHT_SIDE = 15
GLUT_CURSOR_TOP_LEFT_CORNER = 16
GLUT_CURSOR_TOP_RIGHT_CORNER = 17
GLUT_CURSOR_BOTTOM_RIGHT_CORNER = 18
GLUT_CURSOR_BOTTOM_LEFT_CORNER = 19
GLUT_CURSOR_INHERIT = 100
GLUT_CURSOR_NONE = 101
GLUT_CURSOR_FULL_CROSSHAIR = 102

# freeglut additions that PyOpenGL exposes (glutSetOption / glutLeaveMainLoop).
GLUT_ACTION_EXIT = 0
GLUT_ACTION_GLUTMAINLOOP_RETURNS = 1
GLUT_ACTION_CONTINUE_EXECUTION = 2
GLUT_ACTION_ON_WINDOW_CLOSE = 0x01F9


class GLUTError(RuntimeError):
    """A GLUT fatal error; the message is GLUT 3.7's text ("GLUT: Fatal Error in ...")."""


# ---------------------------------------------------------------------------------------
# Visuals: the framebuffer configurations a window can get
# ---------------------------------------------------------------------------------------

COLOR_BITS = 8  # red, green and blue bits of every visual (RGBA8 colour buffers)
ACCUM_BITS = 16  # accumulation bits per channel, when there is an accumulation buffer


@dataclass(frozen=True)
class Visual:
    """One framebuffer configuration, described by GLX visual attributes."""
    id: int
    double: int
    alpha: int
    ds_format: _formats.DepthStencilFormat
    accum: int
    accum_alpha: int

    def cap(self, name):
        """The GLX attribute `name` of this visual (names as in glut_dstr.c's capstr)."""
        return {
            "rgba": 1, "bufsize": 3 * COLOR_BITS + self.alpha, "double": self.double,
            "stereo": 0, "auxbufs": 0, "red": COLOR_BITS, "green": COLOR_BITS,
            "blue": COLOR_BITS, "alpha": self.alpha, "depth": self.ds_format.depth_bits,
            "stencil": self.ds_format.stencil_bits, "acred": self.accum,
            "acgreen": self.accum, "acblue": self.accum, "acalpha": self.accum_alpha,
            "level": 0, "xvisual": self.id, "transparent": 0, "samples": 0,
            "xstaticgray": 0, "xgrayscale": 0, "xstaticcolor": 0, "xpseudocolor": 0,
            "xtruecolor": 1, "xdirectcolor": 0, "slow": 0, "conformant": 1,
        }[name]


def _build_visuals():
    visuals = []
    for double in (0, 1):
        for alpha in (0, COLOR_BITS):
            for ds in _formats.FORMATS.values():
                for accum, accum_alpha in ((0, 0), (ACCUM_BITS, 0), (ACCUM_BITS, ACCUM_BITS)):
                    visuals.append(Visual(0x21 + len(visuals), double, alpha, ds, accum, accum_alpha))
    return tuple(visuals)


VISUALS = _build_visuals()


def _visual_like(double, alpha, ds_format, accum, accum_alpha):
    for v in VISUALS:
        if (v.double, v.alpha, v.ds_format, v.accum, v.accum_alpha) == (
                double, alpha, ds_format, accum, accum_alpha):
            return v
    raise AssertionError("visual list lacks a configuration the mode policy uses")


def visual_for_mode(mode):
    """The visual glutInitDisplayMode(mode) gets, or None. Returns (visual, treat_as_single)."""
    if mode & (GLUT_LUMINANCE | GLUT_INDEX | GLUT_STEREO):
        # No luminance (unimplemented in GLUT 3.7 too), colour index or stereo visuals.
        return None, False
    # GLUT_MULTISAMPLE without multisample visuals: GLUT retries without it.
    depth, stencil = bool(mode & GLUT_DEPTH), bool(mode & GLUT_STENCIL)
    ds = {(False, False): _formats.NONE, (True, False): _formats.D24X8,
          (False, True): _formats.S8, (True, True): _formats.D24S8}[depth, stencil]
    alpha = COLOR_BITS if mode & GLUT_ALPHA else 0
    accum = ACCUM_BITS if mode & GLUT_ACCUM else 0
    # GLUT asks for accumulation alpha only together with GLUT_ALPHA.
    accum_alpha = accum if mode & GLUT_ALPHA else 0
    return _visual_like(1 if mode & GLUT_DOUBLE else 0, alpha, ds, accum, accum_alpha), False


# --- glutInitDisplayString: GLUT 3.7's criteria (glut_dstr.c) ---------------------------

EQ, NEQ, LTE, GTE, GT, LT, MIN = "=", "!=", "<=", ">=", ">", "<", "~"

# Window criteria GLUT always puts first: normal plane, not transparent.
_REQUIRED_WINDOW_CRITERIA = (("level", EQ, 0), ("transparent", EQ, 0))
_REQUIRED_WINDOW_MASK = {"level", "transparent"}

_STRTOL = re.compile(r"[ \t]*[+-]?(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)")


def _strtol(text):
    """C strtol(text, &end, 0): the leading number (decimal, 0x hex, 0 octal), or None."""
    m = _STRTOL.match(text)
    if m is None:
        return None
    digits = m.group(0).strip()
    sign = -1 if digits.startswith("-") else 1
    digits = digits.lstrip("+-")
    if digits[:2].lower() == "0x":
        return sign * int(digits, 16)
    return sign * int(digits, 8 if len(digits) > 1 and digits[0] == "0" else 10)


_OPERATORS = (">=", "<=", "!=", "=", "~", ">", "<")  # longest first, as glut_dstr.c reads them


def _parse_criteria(word, mask):
    """One display-string word -> (criteria, allow_double_as_single), or None if unknown."""
    cut = re.search(r"[=><!~]", word)
    if cut:
        op_text = word[cut.start():]
        op = next((o for o in _OPERATORS if op_text.startswith(o)), None)
        if op is None:  # a lone "!"
            return None
        value = _strtol(op_text[len(op):])
        if value is None:
            return None
        word = word[:cut.start()]
    else:
        op, value = None, 0

    def one(cap, default_op, default_value):
        return [(cap, op or default_op, value if op else default_value)]

    if word == "alpha":
        mask |= {"rgba", "alpha", "RGBA_MODE"}
        return one("alpha", GTE, 1), False
    if word in ("acc", "acca", "accum"):
        # "accum" is not a GLUT 3.7 word (GLUT ignores it); accepted here as "acc".
        cop, cval = (op, value) if op else (GTE, 8)
        crit = [("acred", cop, cval), ("acgreen", cop, cval), ("acblue", cop, cval)]
        crit.append(("acalpha", cop, cval) if word == "acca" else ("acalpha", MIN, 0))
        mask.add("acred")
        return crit, False
    if word == "auxbufs":
        mask.add("auxbufs")
        return one("auxbufs", MIN, 1), False
    if word in ("red", "green", "blue"):
        mask |= {"rgba", "RGBA_MODE"}
        return one(word, GTE, 1), False
    if word == "buffer":
        return one("bufsize", GTE, 1), False
    if word == "conformant":
        mask.add("conformant")
        return one("conformant", EQ, 1), False
    if word == "depth":
        mask.add("depth")
        return one("depth", GTE, 12), False
    if word == "double":
        mask.add("double")
        return one("double", EQ, 1), False
    if word == "index":
        mask |= {"rgba", "CI_MODE"}
        return [("rgba", EQ, 0), ("bufsize", op or GTE, value if op else 1)], False
    if word == "luminance":
        mask |= {"rgba", "RGBA_MODE", "LUMINANCE_MODE"}
        return [("rgba", EQ, 1), ("red", op or GTE, value if op else 1),
                ("green", EQ, 0), ("blue", EQ, 0)], False
    if word == "num":
        return ([("num", op, value)], False) if op else None
    if word in ("rgb", "rgba"):
        cop, cval = (op, value) if op else (GTE, 1)
        crit = [("rgba", EQ, 1), ("red", cop, cval), ("green", cop, cval), ("blue", cop, cval)]
        crit.append(("alpha", cop, cval) if word == "rgba" else ("alpha", MIN, 0))
        mask |= {"rgba", "RGBA_MODE"}
        return crit, False
    if word == "stencil":
        mask.add("stencil")
        return one("stencil", MIN, 1), False
    if word == "single":
        if op:
            return None
        mask.add("double")
        return [("double", EQ, 0)], True
    if word == "stereo":
        mask.add("stereo")
        return one("stereo", EQ, 1), False
    if word == "samples":
        mask.add("samples")
        return one("samples", LTE, 4), False
    if word == "slow":
        mask.add("slow")
        return one("slow", GTE, 0), False
    if word == "xvisual":
        if not op:
            return None
        mask.add("ALL")  # the program wants exactly that visual: no default criteria
        return [("xvisual", op, value)], False
    if word in ("xstaticgray", "xgrayscale", "xstaticcolor", "xpseudocolor", "xtruecolor",
                "xdirectcolor"):
        mask.add("xstaticgray")  # any visual class selected
        return one(word, EQ, 1), False
    return None


def _parse_mode_string(text):
    """The criteria list of a display string, with GLUT's defaults, in GLUT's order."""
    criteria = list(_REQUIRED_WINDOW_CRITERIA)
    mask = set(_REQUIRED_WINDOW_MASK)
    allow_double_as_single = False
    for word in text.replace("\t", " ").split():
        parsed = _parse_criteria(word, mask)
        if parsed is None:
            _warning(f"Unrecognized display string word: {word} (ignoring)")
            continue
        crit, single = parsed
        criteria += crit
        allow_double_as_single |= single

    def default(cap):
        return cap not in mask and "ALL" not in mask

    # Defaults: no accumulation, aux buffers, stereo, depth or stencil unless asked
    # (MIN 0 prefers the fewest bits); RGBA; single buffering (a double buffered visual
    # may stand in).
    if default("acred"):
        criteria += [("acred", MIN, 0), ("acgreen", MIN, 0), ("acblue", MIN, 0), ("acalpha", MIN, 0)]
    if default("auxbufs"):
        criteria.append(("auxbufs", MIN, 0))
    if default("rgba"):
        criteria += [("rgba", EQ, 1), ("red", GTE, 1), ("green", GTE, 1), ("blue", GTE, 1),
                     ("alpha", MIN, 0)]
        mask.add("RGBA_MODE")
    if default("xstaticgray"):
        if "RGBA_MODE" in mask:
            criteria.append(("xstaticgray" if "LUMINANCE_MODE" in mask else "xtruecolor", EQ, 1))
        if "CI_MODE" in mask:
            criteria.append(("xpseudocolor", EQ, 1))
    if default("stereo"):
        criteria.append(("stereo", EQ, 0))
    if default("double"):
        criteria.append(("double", EQ, 0))
        allow_double_as_single = True
    if default("depth"):
        criteria.append(("depth", MIN, 0))
    if default("stencil"):
        criteria.append(("stencil", MIN, 0))
    if default("level"):
        criteria.append(("level", EQ, 0))
    return criteria, allow_double_as_single


def _compare(op, fbvalue, cvalue):
    """(criterion met, score); a higher score is better (glut_dstr.c findMatch)."""
    if op == EQ:
        return fbvalue == cvalue, 1
    if op == NEQ:
        return fbvalue != cvalue, 1
    if op == LT:
        return fbvalue < cvalue, fbvalue - cvalue
    if op == GT:
        return fbvalue > cvalue, fbvalue - cvalue
    if op == LTE:
        return fbvalue <= cvalue, fbvalue - cvalue
    if op == GTE:
        return fbvalue >= cvalue, fbvalue - cvalue  # at least, more is better
    return fbvalue >= cvalue, cvalue - fbvalue  # MIN: at least, fewer is better


def find_match(visuals, criteria):
    """GLUT 3.7's findMatch: criteria compared lexicographically in order; first best wins."""
    found, best = None, [-32768] * len(criteria)
    numok = 1  # the "num" capability counts acceptable visuals from 1
    for v in visuals:
        better = worse = False
        scores = []
        for j, (cap, op, cvalue) in enumerate(criteria):
            ok, score = _compare(op, numok if cap == "num" else v.cap(cap), cvalue)
            scores.append(score)
            if ok:
                if better or score > best[j]:
                    better = True
                elif score < best[j]:
                    break
            elif cap == "num":
                worse = True
            else:
                break
        else:
            if better and not worse:
                found, best = v, scores
            numok += 1
    return found


def visual_for_string(text):
    """The visual glutInitDisplayString(text) gets, or None. Returns (visual, treat_as_single)."""
    criteria, allow_double_as_single = _parse_mode_string(text)
    found = find_match(VISUALS, criteria)
    if found is None and allow_double_as_single:
        # Look for a double buffered visual to use as a single buffered one.
        criteria = [("double", EQ, 1) if c == ("double", EQ, 0) else c for c in criteria]
        found = find_match(VISUALS, criteria)
        return found, found is not None
    return found, False


# ---------------------------------------------------------------------------------------
# GLUT state
# ---------------------------------------------------------------------------------------

@dataclass
class Frame:
    """One captured frame: which window, its frame number, the virtual time, the PNG path."""
    window: int
    index: int
    time_ms: int
    path: str | None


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


class _Window:
    def __init__(self, num, title, x, y, width, height, visual, treat_as_single, ctx):
        self.num = num
        self.title = self.icon_title = title
        self.x, self.y = x, y
        self.width, self.height = width, height
        self.visual = visual
        self.treat_as_single = treat_as_single
        self.ctx = ctx
        self.callbacks = {}
        self.alive = True
        self.shown = False
        self.vis_state = -1  # unknown until a window status callback learns it
        self.desired_map = "normal"
        self.desired = {}
        self.force_reshape = True  # a reshape must precede the first display
        self.work = set()
        self.menus = {}
        self.cursor = GLUT_CURSOR_INHERIT
        self.ignore_key_repeat = 0
        self.frames = 0

    @property
    def double(self):
        return bool(self.visual.double) and not self.treat_as_single


class _Menu:
    def __init__(self, num, func):
        self.num = num
        self.func = func
        self.items = []  # [label, value, is_submenu]


class _Timer:
    def __init__(self, due, seq, func, value):
        self.due, self.seq, self.func, self.value = due, seq, func, value


class _State:
    def __init__(self):
        self.initialized = False
        self.program_name = None
        self.display_mode = GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH  # GLUT 3.7's default
        self.display_string = None
        self.init_x = self.init_y = -1
        self.init_width = self.init_height = 300
        self.windows = []  # slot i holds window i + 1, or None
        self.current = None
        self.menus = []
        self.current_menu = None
        self.idle = None
        self.timers = []
        self.timer_seq = 0
        self.menu_status = None  # (func, takes_position)
        self.clock_ms = 0
        self.work_list = []
        self.system_events = []
        self.modifiers = None  # set only inside input callbacks
        self.damaged = 0
        self.in_display = None
        self.in_main_loop = False
        self.stop_reason = None
        self.options = {GLUT_ACTION_ON_WINDOW_CLOSE: GLUT_ACTION_EXIT}
        self.run = None
        self.cfg = None
        self.pointer = None
        self.buttons_down = set()
        self.event_mark = 0


_state = _State()
_overrides = {}
_last_run = None


def reset():
    """Forget all GLUT state (windows, callbacks, timers, menus, configure_headless overrides)."""
    global _state, _last_run
    if _state.current is not None:
        _context.make_current(None)
    _state = _State()
    _overrides.clear()
    _last_run = None


def configure_headless(**settings):
    """Set headless options; they win over GLEMU_* environment variables.

    frames: int, keys: list of event tokens (str) or bytes (one key press per byte),
    output: PNG path pattern or None (write nothing), tick_ms: int, max_ticks: int,
    screen: (width, height), quiet: bool.
    """
    allowed = {"frames", "keys", "output", "tick_ms", "max_ticks", "screen", "quiet"}
    unknown = set(settings) - allowed
    if unknown:
        raise TypeError(f"unknown headless settings: {sorted(unknown)}")
    _overrides.update(settings)


def last_run():
    """The HeadlessRun of the last glutMainLoop, or None."""
    return _last_run


def _program():
    return _state.program_name or "(unamed)"  # GLUT's own spelling


def _warning(msg):
    sys.stderr.write(f"GLUT: Warning in {_program()}: {msg}\n")


def _fatal(msg):
    raise GLUTError(f"GLUT: Fatal Error in {_program()}: {msg}")


def _fatal_usage(msg):
    raise GLUTError(f"GLUT: Fatal API Usage in {_program()}: {msg}")


def _current_window(call):
    win = _state.current
    if win is None:
        _fatal(f"{call} called with no current window defined.")
    return win


def _current_menu(call):
    menu = _state.current_menu
    if menu is None:
        _fatal(f"{call} called with no current menu defined.")
    return menu


def _text(s):
    return s.decode("latin-1") if isinstance(s, (bytes, bytearray)) else str(s)


def _screen_size():
    screen = _overrides.get("screen")
    if screen is None:
        w, _, h = os.environ.get("GLEMU_SCREEN", "1280x1024").lower().partition("x")
        screen = (int(w), int(h))
    return int(screen[0]), int(screen[1])


# ---------------------------------------------------------------------------------------
# Initialization
# ---------------------------------------------------------------------------------------

_GEOMETRY = re.compile(r"=?(?:(\d+)?(?:[xX](\d+))?)([+-]\d+)?([+-]\d+)?$")


def glutInit(*args):
    """glutInit(sys.argv) -> argv (bytes) with GLUT's own options removed, as PyOpenGL."""
    if args and isinstance(args[0], int):
        count, argv = args[0], list(args[1:])
        if count != len(argv):
            raise ValueError(f"Specified count of {count} does not match length ({len(argv)}) "
                             f"of argument list {argv}")
    elif args and isinstance(args[0], (str, bytes)):
        argv = list(args)
    elif args:
        argv = list(args[0])
    else:
        argv = []
    argv = [a if isinstance(a, bytes) else str(a).encode() for a in argv] or [b"foo"]
    if _state.initialized:
        _warning("glutInit being called a second time.")
        return argv
    _state.initialized = True
    name = argv[0].decode(errors="replace")
    _state.program_name = name.rsplit("/", 1)[-1]
    _state.clock_ms = 0  # GLUT_ELAPSED_TIME counts from glutInit
    kept, i, geometry = [argv[0]], 1, None
    while i < len(argv):
        opt = argv[i]
        if opt in (b"-display", b"-geometry"):
            if i + 1 >= len(argv):
                what = "X display name" if opt == b"-display" else "geometry parameter"
                _fatal(f"follow {opt.decode()} option with {what}.")
            if opt == b"-geometry":
                geometry = argv[i + 1].decode()
            i += 2
        elif opt in (b"-direct", b"-indirect", b"-iconic", b"-gldebug", b"-sync"):
            i += 1  # accepted and ignored headless
        else:
            break  # GLUT stops at the first option it does not know
    kept += argv[i:]
    if geometry:
        _apply_geometry(geometry)
    return kept


def _apply_geometry(geometry):
    m = _GEOMETRY.match(geometry)
    if not m:
        return
    width, height, xoff, yoff = m.groups()
    if width and int(width) > 0:
        _state.init_width = int(width)
    if height and int(height) > 0:
        _state.init_height = int(height)
    screen_w, screen_h = _screen_size()
    if xoff:
        x = screen_w + int(xoff) - _state.init_width if xoff[0] == "-" else int(xoff)
        if x >= 0:
            _state.init_x = x
    if yoff:
        y = screen_h + int(yoff) - _state.init_height if yoff[0] == "-" else int(yoff)
        if y >= 0:
            _state.init_y = y


def glutInitDisplayMode(mode):
    _state.display_mode = int(mode)


def glutInitDisplayString(string):
    _state.display_string = None if string is None else _text(string)


def glutInitWindowPosition(x, y):
    _state.init_x, _state.init_y = int(x), int(y)


def glutInitWindowSize(width, height):
    _state.init_width, _state.init_height = int(width), int(height)


def _determine_visual():
    if _state.display_string is not None:
        return visual_for_string(_state.display_string)
    return visual_for_mode(_state.display_mode)


# ---------------------------------------------------------------------------------------
# Windows
# ---------------------------------------------------------------------------------------

def glutCreateWindow(title):
    """Create a window with the planes the display mode asks for; returns its id (1, 2, ...)."""
    visual, treat_as_single = _determine_visual()
    if visual is None:
        _fatal("visual with necessary capabilities not found.")
    width, height = _state.init_width, _state.init_height
    if width <= 0 or height <= 0:
        width, height = 300, 300  # GLUT: no size hint, the window manager picks one
    ds = visual.ds_format
    ctx = _context.create_context(
        width, height, double=visual.double and not treat_as_single, alpha_bits=visual.alpha,
        depth_bits=ds.depth_bits, stencil_bits=ds.stencil_bits, accum_bits=visual.accum,
        ds_format=ds)
    try:
        slot = _state.windows.index(None)
    except ValueError:
        slot = len(_state.windows)
        _state.windows.append(None)
    x = _state.init_x if _state.init_x >= 0 else 0
    y = _state.init_y if _state.init_y >= 0 else 0
    win = _Window(slot + 1, _text(title), x, y, width, height, visual, treat_as_single, ctx)
    _state.windows[slot] = win
    _put_work(win, "map")
    _set_window(win)
    return win.num


def glutDestroyWindow(win):
    window = _window_by_id(win)
    if window is None:
        _warning("glutDestroyWindow attempted on bogus window.")
        return
    window.alive = False
    _state.windows[window.num - 1] = None
    if window in _state.work_list:
        _state.work_list.remove(window)
    if _state.current is window:
        _state.current = None
        _context.make_current(None)


def _window_by_id(win):
    try:
        win = int(win)
    except (TypeError, ValueError):
        return None
    if 1 <= win <= len(_state.windows):
        return _state.windows[win - 1]
    return None


def _set_window(win):
    _state.current = win
    _context.make_current(win.ctx)


def glutSetWindow(win):
    window = _window_by_id(win)
    if window is None:
        _warning("glutSetWindow attempted on bogus window.")
        return
    _set_window(window)


def glutGetWindow():
    return _state.current.num if _state.current is not None else 0


def glutSetWindowTitle(title):
    _current_window("glutSetWindowTitle").title = _text(title)


def glutSetIconTitle(title):
    _current_window("glutSetIconTitle").icon_title = _text(title)


def glutPositionWindow(x, y):
    win = _current_window("glutPositionWindow")
    win.desired.update(x=int(x), y=int(y))
    _put_work(win, "configure")


def glutReshapeWindow(width, height):
    if width <= 0 or height <= 0:
        _warning("glutReshapeWindow: non-positive width or height not allowed")
    win = _current_window("glutReshapeWindow")
    win.desired.update(width=int(width), height=int(height))
    _put_work(win, "configure")


def glutFullScreen():
    win = _current_window("glutFullScreen")
    w, h = _screen_size()
    win.desired.update(x=0, y=0, width=w, height=h)
    _put_work(win, "configure")


def glutShowWindow():
    win = _current_window("glutShowWindow")
    win.desired_map = "normal"
    _put_work(win, "map")


def glutHideWindow():
    win = _current_window("glutHideWindow")
    win.desired_map = "withdrawn"
    _put_work(win, "map")


def glutIconifyWindow():
    win = _current_window("glutIconifyWindow")
    win.desired_map = "iconic"
    _put_work(win, "map")


def glutPopWindow():
    _current_window("glutPopWindow")


def glutPushWindow():
    _current_window("glutPushWindow")


def glutSetCursor(cursor):
    _current_window("glutSetCursor").cursor = int(cursor)


def glutWarpPointer(x, y):
    _current_window("glutWarpPointer")
    _state.pointer = (int(x), int(y))


def _put_work(win, what):
    win.work.add(what)
    if win not in _state.work_list:
        _state.work_list.append(win)


def _post_redisplay(win, what="redisplay"):
    # GLUT posts only to a shown window not known to be hidden or fully covered.
    if win.shown and win.vis_state not in (GLUT_HIDDEN, GLUT_FULLY_COVERED):
        _put_work(win, what)


def glutPostRedisplay():
    _post_redisplay(_current_window("glutPostRedisplay"))


def glutPostWindowRedisplay(win):
    window = _window_by_id(win)
    if window is None:
        _fatal("glutPostWindowRedisplay called with bogus window.")
    _post_redisplay(window)


def glutSwapBuffers():
    win = _current_window("glutSwapBuffers")
    if not win.double:
        return  # glXSwapBuffers has no effect on a single buffered window
    win.ctx.swap_buffers()
    if _state.in_main_loop and _state.in_display is not win:
        _capture(win)  # a swap outside the display callback also shows a new frame


# ---------------------------------------------------------------------------------------
# Callbacks (stored per window, as GLUT does)
# ---------------------------------------------------------------------------------------

def _set_callback(call, name, func):
    _current_window(call).callbacks[name] = func


def glutDisplayFunc(func):
    if func is None:
        _fatal("NULL display callback not allowed in GLUT 3.0; update your code.")
    _set_callback("glutDisplayFunc", "display", func)


def glutReshapeFunc(func):
    _set_callback("glutReshapeFunc", "reshape", func)  # None restores the default reshape


def glutKeyboardFunc(func):
    _set_callback("glutKeyboardFunc", "keyboard", func)


def glutKeyboardUpFunc(func):
    _set_callback("glutKeyboardUpFunc", "keyboard_up", func)


def glutSpecialFunc(func):
    _set_callback("glutSpecialFunc", "special", func)


def glutSpecialUpFunc(func):
    _set_callback("glutSpecialUpFunc", "special_up", func)


def glutMouseFunc(func):
    _set_callback("glutMouseFunc", "mouse", func)


def glutMotionFunc(func):
    _set_callback("glutMotionFunc", "motion", func)


def glutPassiveMotionFunc(func):
    _set_callback("glutPassiveMotionFunc", "passive", func)


def glutEntryFunc(func):
    _set_callback("glutEntryFunc", "entry", func)


def glutWindowStatusFunc(func):
    win = _current_window("glutWindowStatusFunc")
    win.callbacks["window_status"] = func
    if func is None:
        win.vis_state = -1


def glutVisibilityFunc(func):
    """GLUT 3.7 implements visibility on top of the window status callback."""
    win = _current_window("glutVisibilityFunc")
    win.callbacks["visibility"] = func
    if func is None:
        glutWindowStatusFunc(None)
        return

    def visibility_helper(status):
        visible = status not in (GLUT_HIDDEN, GLUT_FULLY_COVERED)
        func(GLUT_VISIBLE if visible else GLUT_NOT_VISIBLE)

    glutWindowStatusFunc(visibility_helper)


def glutOverlayDisplayFunc(func):
    _set_callback("glutOverlayDisplayFunc", "overlay_display", func)


def _accept_callback(call, name):
    def register(func):
        _set_callback(call, name, func)
    register.__name__ = call
    register.__doc__ = "Accepted and stored; the headless loop has no such device."
    return register


glutSpaceballMotionFunc = _accept_callback("glutSpaceballMotionFunc", "spaceball_motion")
glutSpaceballRotateFunc = _accept_callback("glutSpaceballRotateFunc", "spaceball_rotate")
glutSpaceballButtonFunc = _accept_callback("glutSpaceballButtonFunc", "spaceball_button")
glutButtonBoxFunc = _accept_callback("glutButtonBoxFunc", "button_box")
glutDialsFunc = _accept_callback("glutDialsFunc", "dials")
glutTabletMotionFunc = _accept_callback("glutTabletMotionFunc", "tablet_motion")
glutTabletButtonFunc = _accept_callback("glutTabletButtonFunc", "tablet_button")


def glutJoystickFunc(func, poll_interval):
    _set_callback("glutJoystickFunc", "joystick", func)


def glutIdleFunc(func):
    _state.idle = func


def glutTimerFunc(millis, func, value):
    """Call func(value) once, `millis` virtual milliseconds from now."""
    if func is None:
        return
    _state.timer_seq += 1
    _state.timers.append(_Timer(_state.clock_ms + int(millis), _state.timer_seq, func, int(value)))


def glutMenuStatusFunc(func):
    _state.menu_status = None if func is None else (func, True)


def glutMenuStateFunc(func):
    _state.menu_status = None if func is None else (func, False)


def glutIgnoreKeyRepeat(ignore):
    _current_window("glutIgnoreKeyRepeat").ignore_key_repeat = int(bool(ignore))


def glutSetKeyRepeat(mode):
    _state.options["key_repeat"] = int(mode)


def glutSetOption(option, value):
    _state.options[int(option)] = int(value)


def glutLeaveMainLoop():
    """freeglut: make glutMainLoop return once the current callback returns."""
    if _state.in_main_loop:
        _state.stop_reason = _state.stop_reason or "leave"


# ---------------------------------------------------------------------------------------
# Menus
# ---------------------------------------------------------------------------------------

def glutCreateMenu(func):
    try:
        slot = _state.menus.index(None)
    except ValueError:
        slot = len(_state.menus)
        _state.menus.append(None)
    menu = _Menu(slot + 1, func)
    _state.menus[slot] = menu
    _state.current_menu = menu
    return menu.num


def _menu_by_id(menu):
    if 1 <= int(menu) <= len(_state.menus):
        return _state.menus[int(menu) - 1]
    return None


def glutDestroyMenu(menu):
    m = _menu_by_id(menu)
    if m is None:
        _warning("glutDestroyMenu attempted on bogus menu.")
        return
    _state.menus[m.num - 1] = None
    if _state.current_menu is m:
        _state.current_menu = None


def glutSetMenu(menu):
    m = _menu_by_id(menu)
    if m is None:
        _warning("glutSetMenu attempted on bogus menu.")
        return
    _state.current_menu = m


def glutGetMenu():
    return _state.current_menu.num if _state.current_menu is not None else 0


def glutAddMenuEntry(label, value):
    _current_menu("glutAddMenuEntry").items.append([_text(label), int(value), False])


def glutAddSubMenu(label, submenu):
    _current_menu("glutAddSubMenu").items.append([_text(label), int(submenu), True])


def _menu_item(call, item):
    menu = _current_menu(call)
    if not 1 <= int(item) <= len(menu.items):
        _warning(f"Current menu has no {int(item)} item.")
        return None, None
    return menu, int(item) - 1


def glutChangeToMenuEntry(item, label, value):
    menu, i = _menu_item("glutChangeToMenuEntry", item)
    if menu is not None:
        menu.items[i] = [_text(label), int(value), False]


def glutChangeToSubMenu(item, label, submenu):
    menu, i = _menu_item("glutChangeToSubMenu", item)
    if menu is not None:
        menu.items[i] = [_text(label), int(submenu), True]


def glutRemoveMenuItem(item):
    menu, i = _menu_item("glutRemoveMenuItem", item)
    if menu is not None:
        del menu.items[i]


def glutAttachMenu(button):
    win = _current_window("glutAttachMenu")
    win.menus[int(button)] = _current_menu("glutAttachMenu").num


def glutDetachMenu(button):
    _current_window("glutDetachMenu").menus.pop(int(button), None)


# ---------------------------------------------------------------------------------------
# State retrieval
# ---------------------------------------------------------------------------------------

def glutGet(param):
    param = int(param)
    st = _state
    simple = {
        GLUT_INIT_WINDOW_X: lambda: st.init_x, GLUT_INIT_WINDOW_Y: lambda: st.init_y,
        GLUT_INIT_WINDOW_WIDTH: lambda: st.init_width,
        GLUT_INIT_WINDOW_HEIGHT: lambda: st.init_height,
        GLUT_INIT_DISPLAY_MODE: lambda: st.display_mode,
        GLUT_SCREEN_WIDTH: lambda: _screen_size()[0],
        GLUT_SCREEN_HEIGHT: lambda: _screen_size()[1],
        # A 96 dpi screen.
        GLUT_SCREEN_WIDTH_MM: lambda: round(_screen_size()[0] * 25.4 / 96),
        GLUT_SCREEN_HEIGHT_MM: lambda: round(_screen_size()[1] * 25.4 / 96),
        GLUT_MENU_NUM_ITEMS: lambda: len(_current_menu("glutGet(GLUT_MENU_NUM_ITEMS)").items),
        GLUT_DISPLAY_MODE_POSSIBLE: lambda: int(_determine_visual()[0] is not None),
        GLUT_ELAPSED_TIME: lambda: st.clock_ms,
    }
    if param in simple:
        return simple[param]()
    window_caps = {
        GLUT_WINDOW_BUFFER_SIZE: "bufsize", GLUT_WINDOW_STENCIL_SIZE: "stencil",
        GLUT_WINDOW_DEPTH_SIZE: "depth", GLUT_WINDOW_RED_SIZE: "red",
        GLUT_WINDOW_GREEN_SIZE: "green", GLUT_WINDOW_BLUE_SIZE: "blue",
        GLUT_WINDOW_ALPHA_SIZE: "alpha", GLUT_WINDOW_ACCUM_RED_SIZE: "acred",
        GLUT_WINDOW_ACCUM_GREEN_SIZE: "acgreen", GLUT_WINDOW_ACCUM_BLUE_SIZE: "acblue",
        GLUT_WINDOW_ACCUM_ALPHA_SIZE: "acalpha", GLUT_WINDOW_DOUBLEBUFFER: "double",
        GLUT_WINDOW_RGBA: "rgba", GLUT_WINDOW_NUM_SAMPLES: "samples",
        GLUT_WINDOW_STEREO: "stereo", GLUT_WINDOW_FORMAT_ID: "xvisual",
    }
    window_other = {
        GLUT_WINDOW_X: lambda w: w.x, GLUT_WINDOW_Y: lambda w: w.y,
        GLUT_WINDOW_WIDTH: lambda w: w.width, GLUT_WINDOW_HEIGHT: lambda w: w.height,
        GLUT_WINDOW_PARENT: lambda w: 0, GLUT_WINDOW_NUM_CHILDREN: lambda w: 0,
        GLUT_WINDOW_COLORMAP_SIZE: lambda w: 0,  # RGBA windows have no colormap
        GLUT_WINDOW_CURSOR: lambda w: w.cursor,
    }
    if param in window_caps or param in window_other:
        win = _current_window(f"glutGet({param})")
        if param in window_other:
            return window_other[param](win)
        return win.visual.cap(window_caps[param])
    _warning(f"invalid glutGet parameter: {param}")
    return -1


def glutDeviceGet(param):
    param = int(param)
    values = {GLUT_HAS_KEYBOARD: 1, GLUT_HAS_MOUSE: 1, GLUT_HAS_SPACEBALL: 0,
              GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, GLUT_HAS_TABLET: 0, GLUT_NUM_MOUSE_BUTTONS: 3,
              GLUT_NUM_SPACEBALL_BUTTONS: 0, GLUT_NUM_BUTTON_BOX_BUTTONS: 0, GLUT_NUM_DIALS: 0,
              GLUT_NUM_TABLET_BUTTONS: 0, GLUT_HAS_JOYSTICK: 0, GLUT_OWNS_JOYSTICK: 0,
              GLUT_JOYSTICK_BUTTONS: 0, GLUT_JOYSTICK_AXES: 0, GLUT_JOYSTICK_POLL_RATE: 0,
              GLUT_DEVICE_KEY_REPEAT: _state.options.get("key_repeat", GLUT_KEY_REPEAT_DEFAULT)}
    if param == GLUT_DEVICE_IGNORE_KEY_REPEAT:
        return _current_window("glutDeviceGet").ignore_key_repeat
    if param in values:
        return values[param]
    _warning(f"invalid glutDeviceGet parameter: {param}")
    return -1


def glutLayerGet(param):
    param = int(param)
    values = {GLUT_OVERLAY_POSSIBLE: 0, GLUT_LAYER_IN_USE: GLUT_NORMAL, GLUT_HAS_OVERLAY: 0,
              GLUT_TRANSPARENT_INDEX: -1, GLUT_OVERLAY_DAMAGED: -1}
    if param == GLUT_NORMAL_DAMAGED:
        return int(bool(_state.damaged))
    if param in values:
        return values[param]
    _warning(f"invalid glutLayerGet param: {param}")
    return -1


def glutUseLayer(layer):
    if int(layer) != GLUT_NORMAL:
        _fatal("glutUseLayer: window has no overlay established")


def glutGetModifiers():
    if _state.modifiers is None:
        _warning("glutCurrentModifiers: do not call outside core input callback.")
        return 0
    return _state.modifiers


def glutExtensionSupported(extension):
    """1 if the current window's GL_EXTENSIONS names `extension` (GLUT 3.7 glut_ext.c)."""
    name = _text(extension)
    if not name or " " in name:
        return 0
    from . import gl  # the GL façade, imported when first needed
    exts = gl.glGetString(gl.GL_EXTENSIONS) or b""
    return int(name in _text(exts).split())


def glutReportErrors():
    from . import gl
    while True:
        err = gl.glGetError()
        if not err:
            return
        _warning(f"GL error: 0x{int(err):04X}")


# ---------------------------------------------------------------------------------------
# Headless main loop
# ---------------------------------------------------------------------------------------

class _StopLoop(Exception):
    def __init__(self, reason):
        super().__init__(reason)
        self.reason = reason


@dataclass
class _Config:
    frames: int
    events: list
    output: str | None
    tick_ms: int
    max_ticks: int
    quiet: bool


def _setting(name, env, convert, default):
    if name in _overrides:
        return _overrides[name]
    text = os.environ.get(env)
    if text is None or text == "":
        return default
    return convert(text)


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
    if frames is None:
        frames = 1 + len(events)
    default_output = os.path.join(
        "out", _default_stem() + (".png" if frames == 1 else "_%03d.png"))
    if "output" in _overrides:
        output = _overrides["output"]
    else:
        output = os.environ.get("GLEMU_OUTPUT", default_output)
        if output.strip().lower() in ("", "none"):
            output = None
    quiet = _setting("quiet", "GLEMU_QUIET", lambda s: s not in ("0", "no", "false"), False)
    return _Config(int(frames), events, output, int(_setting("tick_ms", "GLEMU_TICK_MS", int, 16)),
                   int(_setting("max_ticks", "GLEMU_MAX_TICKS", int, 10000)), bool(quiet))


def _default_stem():
    name = _state.program_name or os.path.basename(sys.argv[0] if sys.argv else "") or "glut"
    stem = os.path.splitext(name)[0]
    return stem or "glut"


def glutMainLoop():
    """Run the headless main loop (see the module docstring); returns when it is done."""
    global _last_run
    st = _state
    if not any(st.windows):
        _fatal_usage("main loop entered with no windows created.")
    st.cfg = _resolve_config()
    st.run = HeadlessRun()
    st.stop_reason = None
    st.event_mark = 0
    st.in_main_loop = True
    try:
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
        _report(st.run, st.cfg)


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


def _call(win, func, *args):
    """Run one callback with `win` current; stop the loop afterwards if asked to."""
    if win is not None:
        _set_window(win)
    func(*args)
    if _state.stop_reason:
        raise _StopLoop(_state.stop_reason)


def _process_window_work(st):
    batch, st.work_list = st.work_list, []
    for win in batch:
        if not win.alive:
            continue
        work, win.work = win.work, set()
        if "configure" in work:
            _configure(st, win)
        if "map" in work:
            _map(st, win)
        if work & {"redisplay", "repair"}:
            _display(st, win, work)


def _configure(st, win):
    d, win.desired = win.desired, {}
    win.x, win.y = d.get("x", win.x), d.get("y", win.y)
    if "width" in d:
        # The window system answers the resize with a ConfigureNotify.
        st.system_events.append(("configure", win, max(1, d["width"]), max(1, d["height"])))


def _map(st, win):
    if win.desired_map == "normal":
        if not win.shown:
            win.shown = True
            st.system_events.append(("status", win, GLUT_FULLY_RETAINED))
            st.system_events.append(("expose", win))
    else:
        win.shown = False
        st.system_events.append(("status", win, GLUT_HIDDEN))


def _process_system_events(st):
    events, st.system_events = st.system_events, []
    for event in events:
        kind, win = event[0], event[1]
        if not win.alive:
            continue
        if kind == "status":
            status = win.callbacks.get("window_status")
            if status is not None and event[2] != win.vis_state:
                win.vis_state = event[2]
                _call(win, status, event[2])
        elif kind == "expose":
            _post_redisplay(win, "repair")
        elif kind == "configure":
            width, height = event[2], event[3]
            if (width, height) != (win.width, win.height):
                _resize_framebuffer(win.ctx, width, height)
                win.width, win.height = width, height
                win.force_reshape = False
                _call(win, _reshape_callback(win), width, height)
                _post_redisplay(win, "repair")


def _resize_framebuffer(ctx, width, height):
    if hasattr(ctx, "resize"):
        ctx.resize(width, height)
        return
    from core.framebuffer import Framebuffer
    fb = ctx.fb
    ctx.fb = Framebuffer(width, height, color_buffers=len(fb.colors), alpha_bits=fb.alpha_bits,
                         ds_format=fb.ds_format, accum_bits=fb.accum_bits)


def _default_reshape(width, height):
    from .gl import glViewport  # the GL façade, imported when first needed
    glViewport(0, 0, width, height)


def _reshape_callback(win):
    return win.callbacks.get("reshape") or _default_reshape


def _display(st, win, work):
    if win.force_reshape:
        # GLUT guarantees a reshape before the first display of a window.
        win.force_reshape = False
        _call(win, _reshape_callback(win), win.width, win.height)
    display = win.callbacks.get("display")
    if display is None:
        _warning("The following is a new check for GLUT 3.0; update your code.")
        _fatal(f"redisplay needed for window {win.num}, but no display callback.")
    _set_window(win)
    st.in_display, st.damaged = win, "repair" in work
    try:
        display()
    finally:
        st.in_display, st.damaged = None, 0
    if win.alive:
        _capture(win)
    if st.stop_reason:
        raise _StopLoop(st.stop_reason)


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


# --- scripted events --------------------------------------------------------------------

_KEY_NAMES = {"esc": 27, "escape": 27, "space": 32, "enter": 13, "return": 13, "tab": 9,
              "backspace": 8, "delete": 127, "del": 127}
_SPECIAL_NAMES = {f"f{i}": i for i in range(1, 13)}
_SPECIAL_NAMES.update(left=GLUT_KEY_LEFT, up=GLUT_KEY_UP, right=GLUT_KEY_RIGHT,
                      down=GLUT_KEY_DOWN, page_up=GLUT_KEY_PAGE_UP,
                      page_down=GLUT_KEY_PAGE_DOWN, home=GLUT_KEY_HOME, end=GLUT_KEY_END,
                      insert=GLUT_KEY_INSERT)
_MODIFIERS = {"shift": GLUT_ACTIVE_SHIFT, "ctrl": GLUT_ACTIVE_CTRL, "alt": GLUT_ACTIVE_ALT}
_BUTTONS = {"left": GLUT_LEFT_BUTTON, "middle": GLUT_MIDDLE_BUTTON, "right": GLUT_RIGHT_BUTTON,
            "0": 0, "1": 1, "2": 2}


def _parse_event(token):
    """A scripted event token (str) or bytes (one key press per byte) -> list of events."""
    if isinstance(token, (bytes, bytearray)):
        return [("key", bytes([b]), GLUT_ACTIVE_SHIFT if chr(b).isupper() else 0) for b in token]
    token = str(token)
    low = token.lower()
    if token in (".", "wait"):
        return [("none",)]
    if len(token) == 1:
        return [("key", token.encode("latin-1"), GLUT_ACTIVE_SHIFT if token.isupper() else 0)]
    head, _, rest = low.partition(":")
    if rest:
        parts = rest.split(":")
        try:
            if head == "menu":
                value = token.partition(":")[2]
                return [("menu", int(value) if re.fullmatch(r"[+-]?\d+", value) else value)]
            if head == "click" and len(parts) == 3:
                return [("click", _BUTTONS[parts[0]], int(parts[1]), int(parts[2]))]
            if head == "mouse" and len(parts) == 4:
                state = {"down": GLUT_DOWN, "up": GLUT_UP}[parts[1]]
                return [("mouse", _BUTTONS[parts[0]], state, int(parts[2]), int(parts[3]))]
            if head == "motion" and len(parts) == 2:
                return [("motion", int(parts[0]), int(parts[1]))]
            if head == "reshape" and len(parts) == 1:
                w, _, h = parts[0].partition("x")
                return [("reshape", int(w), int(h))]
        except (KeyError, ValueError):
            pass
        raise ValueError(f"bad scripted event {token!r}")
    mods, name = 0, low
    if "+" in low[:-1]:
        *mod_names, name = low.split("+")
        for m in mod_names:
            if m not in _MODIFIERS:
                raise ValueError(f"bad scripted event {token!r}: unknown modifier {m!r}")
            mods |= _MODIFIERS[m]
        key_text = token.split("+")[-1]
        if len(key_text) == 1:
            ch = key_text
            if mods & GLUT_ACTIVE_CTRL and ch.isalpha():
                ch = chr(ord(ch.lower()) - 96)  # X maps ctrl+letter to the control code
            elif mods & GLUT_ACTIVE_SHIFT:
                ch = ch.upper()
            return [("key", ch.encode("latin-1"), mods)]
    name = name.removeprefix("glut_").removeprefix("key_")
    if name in _KEY_NAMES:
        return [("key", bytes([_KEY_NAMES[name]]), mods)]
    if name in _SPECIAL_NAMES:
        return [("special", _SPECIAL_NAMES[name], mods)]
    if re.fullmatch(r"0x[0-9a-f]{1,2}", name):
        return [("key", bytes([int(name, 16)]), mods)]
    raise ValueError(f"bad scripted event {token!r}")


def _event_window(st):
    live = [w for w in st.windows if w is not None]
    shown = [w for w in live if w.shown]
    return (shown or live)[0]


def _deliver(st, event):
    kind = event[0]
    if kind == "none":
        return
    win = _event_window(st)
    if st.pointer is None:
        st.pointer = (win.width // 2, win.height // 2)
    x, y = st.pointer
    if kind == "key":
        _input(win, "keyboard", event[2], event[1], x, y)
        _input(win, "keyboard_up", event[2], event[1], x, y)
    elif kind == "special":
        _input(win, "special", event[2], event[1], x, y)
        _input(win, "special_up", event[2], event[1], x, y)
    elif kind == "click":
        _mouse(st, win, event[1], GLUT_DOWN, event[2], event[3])
        _mouse(st, win, event[1], GLUT_UP, event[2], event[3])
    elif kind == "mouse":
        _mouse(st, win, *event[1:])
    elif kind == "motion":
        st.pointer = (event[1], event[2])
        _input(win, "motion" if st.buttons_down else "passive", None, event[1], event[2])
    elif kind == "menu":
        _choose_menu(st, win, event[1])
    elif kind == "reshape":
        st.system_events.append(("configure", win, max(1, event[1]), max(1, event[2])))
        _process_system_events(st)


def _mouse(st, win, button, state, x, y):
    st.pointer = (x, y)
    if button in win.menus:
        return  # that button pops up the attached menu instead
    if state == GLUT_DOWN:
        st.buttons_down.add(button)
    else:
        st.buttons_down.discard(button)
    _input(win, "mouse", 0, button, state, x, y)


def _input(win, name, modifiers, *args):
    func = win.callbacks.get(name)
    if func is None:
        return
    _state.modifiers = modifiers
    try:
        _set_window(win)
        func(*args)
    finally:
        _state.modifiers = None
    if _state.stop_reason:
        raise _StopLoop(_state.stop_reason)


def _find_menu_item(menu, wanted, seen=()):
    for label, value, is_sub in menu.items:
        if is_sub:
            sub = _menu_by_id(value)
            if sub is not None and sub.num not in seen:
                hit = _find_menu_item(sub, wanted, seen + (menu.num,))
                if hit:
                    return hit
        elif (value == wanted) if isinstance(wanted, int) else (label == wanted):
            return menu, value
    return None


def _choose_menu(st, win, wanted):
    for button in (GLUT_RIGHT_BUTTON, GLUT_MIDDLE_BUTTON, GLUT_LEFT_BUTTON):
        menu = _menu_by_id(win.menus[button]) if button in win.menus else None
        hit = menu and _find_menu_item(menu, wanted)
        if hit:
            break
    else:
        raise ValueError(f"scripted menu choice {wanted!r}: no such entry in a menu attached "
                         f"to window {win.num}")
    chosen_menu, value = hit
    x, y = st.pointer
    for status in (GLUT_MENU_IN_USE, GLUT_MENU_NOT_IN_USE):
        if st.menu_status is not None:
            func, with_position = st.menu_status
            _call(win, func, *((status, x, y) if with_position else (status,)))
    st.current_menu = chosen_menu
    _call(win, chosen_menu.func, value)


__all__ = sorted(name for name in globals() if name.startswith(("glut", "GLUT_")))
