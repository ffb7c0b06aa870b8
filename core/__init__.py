"""The software pipeline: geometry, raster, per-fragment operations, framebuffer.

Numba's on-disk cache checks only the source file of the function it compiled, while a
kernel here inlines functions from its neighbours (triangles.py calls texture.py and
fragment.py). A stamp of every core source in the cache makes an edit anywhere in core
drop the whole cache (NUMBA_CACHE_DIR's too), so a stale kernel never runs after a change.
"""
import hashlib
import os
import pathlib


def _cache_dirs(here):
    """Where Numba keeps core's kernels: __pycache__ beside the sources, and with
    NUMBA_CACHE_DIR set the directory Numba derives there from core's path (its
    _CacheLocator.get_suitable_cache_subpath: the folder's name and the SHA-1 of its path)."""
    dirs = [here / "__pycache__"]
    user = os.environ.get("NUMBA_CACHE_DIR")
    if user:
        dirs.append(pathlib.Path(user) / f"{here.name}_{hashlib.sha1(str(here).encode()).hexdigest()}")
    return dirs


def _drop_stale_kernel_cache():
    here = pathlib.Path(__file__).resolve().parent
    digest = hashlib.sha1()
    for src in sorted(here.glob("*.py")):
        digest.update(src.name.encode())
        digest.update(src.read_bytes())
    for cache in _cache_dirs(here):
        stamp = cache / "kernels.stamp"
        try:
            if stamp.read_text() == digest.hexdigest():
                continue
        except OSError:
            pass
        try:
            cache.mkdir(parents=True, exist_ok=True)
            for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
                f.unlink(missing_ok=True)
            stamp.write_text(digest.hexdigest())
        except OSError:
            pass  # a read-only install: Numba then caches elsewhere or not at all


_drop_stale_kernel_cache()

from . import compile_notice  # noqa: E402  (after the cache check: it imports numba)

compile_notice.install("core.")
