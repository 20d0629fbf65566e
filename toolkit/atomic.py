"""Writing a file so that a reader (or a run killed half-way) sees the old file or the whole
new one, never part of it."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

__all__ = ["atomic_file"]


@contextmanager
def atomic_file(path: str | os.PathLike[str], mode: str = "w", **open_kw: Any
                ) -> Iterator[IO[Any]]:
    """An open file for ``path``'s new content: a temporary file beside it (``SUFFIX.tmp``,
    the folder made where missing) that replaces ``path`` when the block ends and is removed
    when the block raises. ``mode`` and ``open_kw`` are :func:`open`'s."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=f"{path.suffix}.tmp")
    try:
        with os.fdopen(fd, mode, **open_kw) as fh:
            yield fh
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
