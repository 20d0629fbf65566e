"""On-disk cache of numba kernels that inline code from other modules.

:func:`cache_depends_on` is the one place that reaches into numba's cache: numba keys a cached
kernel on its own source file only, and the flight-control kernel inlines the rigid-body step
of ``quadrotor.py`` and reads layout offsets computed in other modules.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numba


def cache_depends_on(dispatcher: object, *paths: str | Path) -> bool:
    """Make the on-disk cache of the ``cache=True`` kernel ``dispatcher`` depend on ``paths``.

    numba keys a cached kernel on the source file that defines it (its modification time and
    size) and on the function's own bytecode, not on the files of the functions it inlines or
    the module constants it reads. A kernel that inlines a function from another module would
    keep running stale compiled code after that module changed. numba offers no public hook
    for this (numba/numba#8396 proposes one), so this helper appends a SHA-256 of ``paths``
    to the source stamp numba compares before it trusts a cache index: any edit of one of the
    files makes the index stale and the kernel is compiled afresh.

    It reaches into numba's cache object (``dispatcher._cache._cache_file._source_stamp``,
    present in numba 0.5x-0.6x); tests/sim/test_jitcache.py checks that it still takes effect.
    Returns True when the stamp was extended, False when the kernel has no file cache
    (``cache=False``, or ``NUMBA_DISABLE_JIT``).
    """
    digest = hashlib.sha256()
    for path in paths:
        digest.update(Path(path).read_bytes())
    cache = getattr(dispatcher, "_cache", None)
    if cache is None or type(cache).__name__ == "NullCache":
        return False
    cache_file = getattr(cache, "_cache_file", None)
    if not hasattr(cache_file, "_source_stamp"):
        raise RuntimeError(
            f"numba {numba.__version__} keeps no source stamp where "
            "toolkit.sim.jitcache.cache_depends_on expects it; update the helper"
        )
    cache_file._source_stamp = (cache_file._source_stamp, digest.hexdigest())
    return True



__all__ = ["cache_depends_on"]
