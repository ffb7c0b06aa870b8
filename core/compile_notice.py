"""One line on stderr when the project's kernels compile: a fresh install spends its first
run compiling them (Numba's on-disk cache makes later runs start at once), and a program
that seems to hang for half a minute should say why. Loading from the cache is silent.
Each package with kernels (core, and a façade with its own) installs its module prefix."""
import sys

from numba.core import event

MESSAGE = "stencilemu: compiling kernels, first run only (cached afterwards) ..."


_prefixes = []


class _Notice(event.Listener):
    said = False

    def on_start(self, ev):
        if _Notice.said:
            return
        func = getattr(ev.data.get("dispatcher"), "py_func", None)
        if getattr(func, "__module__", "").startswith(tuple(_prefixes)):
            _Notice.said = True
            print(MESSAGE, file=sys.stderr, flush=True)

    def on_end(self, ev):
        pass


def install(prefix):
    """Announce the first compile of a kernel whose module starts with prefix ("core.")."""
    if not _prefixes:
        event.register("numba:compile", _Notice())
    if prefix not in _prefixes:
        _prefixes.append(prefix)
