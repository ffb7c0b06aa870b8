"""GL errors: recorded as the spec says, raised by default as PyOpenGL does.

`glemu.set_raise_errors(False)` (or GLEMU_RAISE_ERRORS=0 in the environment) gives plain
C semantics: the offending call has no effect and the error waits for glGetError.
"""
import os

from .enums import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_OUT_OF_MEMORY,
                    GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)

ERROR_NAMES = {
    GL_INVALID_ENUM: "GL_INVALID_ENUM", GL_INVALID_VALUE: "GL_INVALID_VALUE",
    GL_INVALID_OPERATION: "GL_INVALID_OPERATION", GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW",
    GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW", GL_OUT_OF_MEMORY: "GL_OUT_OF_MEMORY",
}

_raise_errors = os.environ.get("GLEMU_RAISE_ERRORS", "1") not in ("0", "false", "no")


def set_raise_errors(flag):
    """True (default): a GL error raises GLError. False: errors only accumulate for glGetError."""
    global _raise_errors
    _raise_errors = bool(flag)


def raise_errors():
    return _raise_errors


class GLError(Exception):
    """A GL error raised by the call that caused it; `err` is the GL error code."""

    def __init__(self, err, call, args=()):
        self.err = err
        self.baseOperation = call
        self.cArguments = tuple(args)
        name = ERROR_NAMES.get(err, hex(err))
        super().__init__(f"{call}{self.cArguments!r}: {name} (0x{err:04X})")


# PyOpenGL's other spellings and error classes (OpenGL.error).
GLerror = GLError


class GLUError(Exception):
    """PyOpenGL's GLU error class (glemu's GLU calls report as libGLU does, by return value)."""


GLUerror = GLUError
