"""A method is a guest of the harness: whatever it does ends its episode, never the bench.

:func:`call_guest` runs one of the method's calls (building it, ``reset``, ``act``) and turns
what a misbehaving method does into a one-line reason: an exception it raises, a
``sys.exit`` and an ``os._exit`` (which, while the guest runs on this thread, raises instead
of ending the worker process). :func:`checked_commands` refuses what ``act`` returned unless
it is one finite command per UAV at a known level, before the simulation sees it. The
harness then ends the episode and marks its row ``failed`` with the reason; the same happens
in a local worker and in a Ray task, so both backends give the same rows.

Errors a user caused (:class:`~toolkit.errors.ReconError`: a checkpoint of another team
size) are not the guest's doing and still stop the run with their own line.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from toolkit.errors import ReconError

T = TypeVar("T")

#: Longest reason kept (a guest's exception text can be long).
MAX_REASON = 200


class GuestExit(BaseException):  # noqa: N818 (it stands in for an exit)
    """Raised in place of ``os._exit`` called by a guest on the harness's thread."""

    def __init__(self, code: object) -> None:
        super().__init__(code)
        self.code = code


class GuestError(Exception):
    """A guest's call failed; ``reason`` is one line that says how."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


_real_exit = os._exit
_guest_threads: set[int] = set()
_guard = threading.Lock()


def _exit_unless_guest(code: int) -> None:
    """``os._exit`` as the guest sees it: a :class:`GuestExit` on a thread running a guest,
    the real exit anywhere else (a runtime's own threads keep their way out)."""
    if threading.get_ident() in _guest_threads:
        raise GuestExit(code)
    _real_exit(code)


@contextmanager
def _no_hard_exit() -> Iterator[None]:
    """While the block runs, ``os._exit`` on this thread raises :class:`GuestExit`."""
    me = threading.get_ident()
    with _guard:
        _guest_threads.add(me)
        os._exit = _exit_unless_guest
    try:
        yield
    finally:
        with _guard:
            _guest_threads.discard(me)
            if not _guest_threads:
                os._exit = _real_exit


def one_line(text: str) -> str:
    """``text`` on one line, at most :data:`MAX_REASON` characters."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= MAX_REASON else flat[: MAX_REASON - 3] + "..."


def call_guest(what: str, fn: Callable[..., T], *args: Any) -> T:
    """``fn(*args)``; raise :class:`GuestError` naming ``what`` when it raises or exits."""
    try:
        with _no_hard_exit():
            return fn(*args)
    except ReconError:
        raise
    except SystemExit as exc:
        raise GuestError(f"{what} called sys.exit({exc.code!r})") from None
    except GuestExit as exc:
        raise GuestError(f"{what} called os._exit({exc.code!r})") from None
    except Exception as exc:  # whatever a guest raises ends its episode, not the run
        raise GuestError(one_line(f"{what} raised {type(exc).__name__}: {exc}")) from None


def checked_commands(value: object, n_uavs: int) -> Any:
    """``value`` when it is a valid :class:`~toolkit.sim.commands.Commands` for ``n_uavs``
    UAVs (shape, level, finite values); else raise :class:`GuestError` saying what is
    wrong."""
    from toolkit.sim.commands import Commands

    if not isinstance(value, Commands):
        raise GuestError(f"act returned {type(value).__name__}, not Commands")
    try:
        return Commands(value.level, value.values).validate((n_uavs,))
    except (ValueError, TypeError) as exc:
        raise GuestError(one_line(f"act returned unusable commands: {exc}")) from None
