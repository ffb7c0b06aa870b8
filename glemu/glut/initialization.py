"""glutInit (with GLUT's command line options) and the glutInit* settings of new windows."""
import re
import time

from .settings import _screen_size
from .state import _fatal, _state, _text, _warning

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
    _state.start_time = time.perf_counter()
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


__all__ = [n for n in dir() if n.startswith("glut")]
