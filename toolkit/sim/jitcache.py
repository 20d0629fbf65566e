"""On-disk cache of numba kernels: what invalidates it, and saying when it compiles.

This module is the one place that reaches into numba's cache. :func:`cache_depends_on`
extends a kernel's cache key: numba keys a cached kernel on its own source file only, and the
flight-control kernel inlines the rigid-body step of ``quadrotor.py`` and reads layout
offsets computed in other modules. :func:`announce_compilation` prints one line before a
first run compiles the kernels (about a minute), so that run does not look hung.

The cache lives beside the sources (``toolkit/sim/__pycache__`` and the other packages'
``__pycache__``; ``NUMBA_CACHE_DIR`` moves it, and numba falls back to a per-user folder when
the install is read-only). An entry is compiled afresh after any of: a new install or edit of
the kernel's file or of a file it inlines (their time stamps and contents), another numba or
Python version, another CPU model or instruction set (``NUMBA_CPU_NAME`` included).
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path
from typing import TextIO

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


_announced = False


def compiled_for_this_machine(dispatcher: object) -> bool:
    """Whether ``dispatcher``'s disk cache holds a compilation for this CPU whose source stamp
    still matches (True too for a kernel without a file cache: nothing to announce)."""
    cache = getattr(dispatcher, "_cache", None)
    if cache is None or type(cache).__name__ == "NullCache":
        return True
    try:
        index = cache._cache_file._load_index()  # {} when missing or stale
        magic = dispatcher.targetctx.codegen().magic_tuple()
    except AttributeError:  # another numba layout: say nothing rather than fail
        return True
    return any(key[1] == magic for key in index)


def cache_folder(dispatcher: object) -> str | None:
    """The folder of ``dispatcher``'s disk cache (None without one)."""
    cache = getattr(dispatcher, "_cache", None)
    return getattr(cache, "_cache_path", None)


def announce_compilation(dispatcher: object, stream: TextIO | None = None) -> bool:
    """Print one line, once per process, when ``dispatcher`` (the flight kernel every run
    uses) has no compilation cached for this machine: the first run then compiles every
    kernel. Returns whether it printed."""
    global _announced
    if _announced or compiled_for_this_machine(dispatcher):
        return False
    _announced = True
    print("recon: compiling the flight kernels for this machine, once per install "
          f"(about a minute; cached in {cache_folder(dispatcher)}; `recon warmup` does it "
          "ahead)", file=stream or sys.stderr, flush=True)
    return True


__all__ = ["announce_compilation", "cache_depends_on", "cache_folder",
           "compiled_for_this_machine"]
