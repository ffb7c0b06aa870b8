"""The software pipeline: geometry, raster, per-fragment operations, framebuffer.

Numba's on-disk cache checks only the source file of the function it compiled, while a
kernel here inlines functions from its neighbours (triangles.py calls texture.py and
fragment.py). A stamp of every core source in __pycache__ makes an edit anywhere in core
drop the whole cache, so a stale kernel never runs after a change.
"""
import hashlib
import pathlib


def _drop_stale_kernel_cache():
    here = pathlib.Path(__file__).resolve().parent
    cache = here / "__pycache__"
    digest = hashlib.sha1()
    for src in sorted(here.glob("*.py")):
        digest.update(src.name.encode())
        digest.update(src.read_bytes())
    stamp = cache / "kernels.stamp"
    try:
        if stamp.read_text() == digest.hexdigest():
            return
    except OSError:
        pass
    try:
        cache.mkdir(exist_ok=True)
        for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
            f.unlink(missing_ok=True)
        stamp.write_text(digest.hexdigest())
    except OSError:
        pass  # a read-only install: Numba then caches elsewhere or not at all


_drop_stale_kernel_cache()

from . import compile_notice  # noqa: E402  (after the cache check: it imports numba)

compile_notice.install("core.")
