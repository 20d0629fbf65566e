"""Methods for the Ray tests, imported by Ray workers by ``module:Class`` (tests/eval is put
on their ``PYTHONPATH``): the scripted sweep, plus one way to fail."""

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


class FailOnSeed(ScriptedSweep):
    """The sweep, which raises at the reset of one seed."""

    def __init__(self, seed: str) -> None:
        super().__init__()
        self.bad = int(seed)

    def reset(self, sim, seed):  # noqa: D102
        if seed == self.bad:
            raise RuntimeError(f"seed {seed} is refused")
        super().reset(sim, seed)
