"""One writer per output folder: an exclusive OS file lock on ``FOLDER/.recon.lock``.

``bench``, ``compare``, ``train`` and ``report`` hold :func:`folder_lock` on the folder
they write while they write it. A second process that asks for the same folder is refused
at once with one line naming the holder's PID and command (read from the lock file, which
the holder writes after it took the lock). The lock is ``fcntl.flock`` on an open file:
the kernel drops it when its process ends in any way, so a lock file left by a killed run
is simply taken over by the next writer. The file itself stays (removing it would let two
writers lock two different files of the same name).

Within one process the lock is re-entrant (a bench that writes its report keeps the lock
it holds), and the file descriptor is not inherited by child processes.
"""

from __future__ import annotations

import fcntl
import json
import os
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from toolkit.errors import ConfigError

#: The lock file inside a locked folder (a folder holding only it counts as empty).
LOCK_FILE = ".recon.lock"

_held: dict[Path, int] = {}  # resolved folder -> times this process entered its lock


def make_folder(folder: Path, flag: str) -> None:
    """Create ``folder`` (and its parents); one ConfigError naming ``flag`` when it is a file
    or cannot be written."""
    if folder.exists() and not folder.is_dir():
        raise ConfigError(str(folder), flag, "is a file, not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise ConfigError(str(folder), flag, "a part of this path is a file, not a folder"
                          ) from None
    except OSError as exc:
        raise ConfigError(str(folder), flag, f"cannot create it: {exc.strerror}") from None


def holder(folder: Path) -> dict[str, object]:
    """What the lock file of ``folder`` says about its last holder (``{}`` if unreadable)."""
    try:
        data = json.loads((Path(folder) / LOCK_FILE).read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _describe(info: dict[str, object]) -> str:
    if not info:
        return "another process (it has not yet written its PID)"
    return f"PID {info.get('pid', '?')} ({info.get('command', '?')})"


@contextmanager
def folder_lock(folder: str | os.PathLike[str], flag: str = "--out") -> Iterator[Path]:
    """Hold the exclusive lock of ``folder`` (created if missing) for the ``with`` block.

    Raises ConfigError naming ``flag`` when another process holds it, or when the folder
    cannot be created or written (a file, a read-only file system).
    """
    path = Path(folder)
    make_folder(path, flag)
    key = path.resolve()
    if key in _held:
        _held[key] += 1
        try:
            yield path
        finally:
            _held[key] -= 1
        return
    try:
        fd = os.open(key / LOCK_FILE, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    except OSError as exc:
        raise ConfigError(str(path), flag, f"cannot write here: {exc.strerror}") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise ConfigError(
                str(path), flag, f"in use by {_describe(holder(key))}; wait for it to end or "
                "choose another folder"
            ) from None
        _write_holder(fd)
        _held[key] = 1
        try:
            yield path
        finally:
            del _held[key]
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def _write_holder(fd: int) -> None:
    """Write this process's PID, command line and start time into the locked file."""
    argv0 = Path(sys.argv[0] if sys.argv else "python")
    program = argv0.name
    if program == "__main__.py":
        program = f"python -m {argv0.parent.name}"
    elif program == "app.py" and argv0.parent.name == "cli":
        program = "recon"
    command = " ".join([program, *sys.argv[1:]])
    text = json.dumps({"pid": os.getpid(), "command": command[:300],
                       "since": time.strftime("%Y-%m-%dT%H:%M:%S%z")}) + "\n"
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, text.encode(), 0)
    except OSError:  # a full disk: the lock holds all the same, only its note is missing
        pass


def is_locked_here(folder: str | os.PathLike[str]) -> bool:
    """Whether this process holds the lock of ``folder``."""
    return Path(folder).resolve() in _held


def visible_entries(folder: Path) -> list[Path]:
    """The entries of ``folder`` other than its lock file."""
    return [p for p in folder.iterdir() if p.name != LOCK_FILE]
