"""A GL rendering context: the framebuffer the window system gave, plus GL state.

GLUT (or a test) creates one with `create_context` and makes it current; every gl*
call then acts on `current()`.
"""
import numpy as np

from core import formats, profiles
from core.framebuffer import Framebuffer

from .state import GLState

_current = None
_next_profile = None   # set_profile before any context: the profile of contexts created next


class Context:
    def __init__(self, width, height, *, double=False, alpha_bits=0, depth_bits=0,
                 stencil_bits=0, accum_bits=0, ds_format=None):
        if ds_format is None:
            ds_format = formats.choose_format(depth_bits, stencil_bits)
            if ds_format is None:
                raise ValueError(f"no depth/stencil format with depth>={depth_bits} stencil>={stencil_bits}")
        self.double = bool(double)
        self.profile = _next_profile or profiles.default_name()
        self.fb = Framebuffer(width, height, color_buffers=2 if double else 1,
                              alpha_bits=alpha_bits, ds_format=ds_format, accum_bits=accum_bits)
        self.state = GLState(self)
        # Called after glFlush/glFinish: the window system's view of a finished picture
        # (glemu/glut captures single-buffered windows drawn outside their display callback).
        self.on_flush = None
        # Called after each glAccum(GL_ACCUM or GL_LOAD): one accumulation pass done
        # (glemu/glut moves its progress bar on long multipass frames).
        self.on_accum = None

    @property
    def width(self):
        return self.fb.width

    @property
    def height(self):
        return self.fb.height

    def swap_buffers(self):
        """Show the back buffer. The back buffer keeps its contents (the spec leaves them undefined)."""
        self.state.flush()
        if self.double:
            np.copyto(self.fb.colors[0], self.fb.colors[1])

    def front_rgba(self):
        """The displayed picture as an (height, width, 4) uint8 array, top row first."""
        self.state.flush()
        return self.fb.colors[0][::-1].copy()


def create_context(width, height, **kwargs):
    return Context(width, height, **kwargs)


def make_current(ctx):
    global _current
    _current = ctx


def current():
    return _current


def set_profile(name):
    """Choose the precision profile ("exact" or "fast", core/profiles.py) of the current
    context; with no current context, of the contexts created from now on. Unknown names
    raise ValueError (this is glemu's own call, not a GL one)."""
    global _next_profile
    profiles.code(name)
    if _current is None:
        _next_profile = name
        return
    _current.state.changed()
    _current.profile = name


def get_profile():
    """The current context's profile, or the one the next context will get."""
    if _current is None:
        return _next_profile or profiles.default_name()
    return _current.profile
