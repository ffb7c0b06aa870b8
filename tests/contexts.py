"""Making glemu contexts in tests."""
from glemu import context as _context


def make_ctx(width=64, height=48, **kwargs):
    """A current glemu context with the given planes (keyword arguments of create_context)."""
    c = _context.create_context(width, height, **kwargs)
    _context.make_current(c)
    return c
