"""Methods for the Ray tests, imported by Ray workers by ``module:Class`` (tests/eval is put
on their ``PYTHONPATH``): the scripted sweep, plus a worker that dies."""

from __future__ import annotations

import os
import signal
from pathlib import Path

from toolkit.scripted import ScriptedSweep


class DieOnce(ScriptedSweep):
    """The sweep, whose process kills itself (SIGKILL) at its first decision unless the
    marker file exists; it writes its process id there first, so the retry flies on."""

    def __init__(self, marker: str) -> None:
        super().__init__()
        self.marker = Path(marker)

    def act(self, obs):  # noqa: D102
        if not self.marker.exists():
            self.marker.write_text(str(os.getpid()))
            os.kill(os.getpid(), signal.SIGKILL)
        return super().act(obs)
