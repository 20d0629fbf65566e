"""Methods for the Ray tests, imported by Ray workers by ``module:Class`` (tests/eval is put
on their ``PYTHONPATH``): the scripted sweep, a worker that dies, and a training that
waits for a gate."""

from __future__ import annotations

import json
import os
import signal
import time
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


class GatedTrainer(ScriptedSweep):
    """The sweep with a train hook that writes a run's progress files as a trainer does
    (config.json, then half its curve.csv and one eval.csv row) and waits for the gate file
    ``options["gate"]`` before it finishes, so a test can look while it trains."""

    @staticmethod
    def train(request):  # noqa: D102
        run, half = Path(request.out_dir), request.episodes // 2
        run.mkdir(parents=True, exist_ok=True)
        (run / "config.json").write_text(json.dumps({"episodes": request.episodes}))
        with open(run / "curve.csv", "w") as curve:
            curve.write("episode,team_return\n")
            curve.writelines(f"{k},{k / 2}\n" for k in range(1, half + 1))
        (run / "eval.csv").write_text(f"episode,eval_success\n{half},0.5\n")
        gate, start = Path(request.options["gate"]), time.monotonic()
        while not gate.exists():
            if time.monotonic() - start > 60:
                raise TimeoutError("the gate was never opened")
            time.sleep(0.05)
        with open(run / "curve.csv", "a") as curve:
            curve.writelines(f"{k},{k / 2}\n" for k in range(half + 1, request.episodes + 1))
        (run / "policy.txt").write_text("trained")
        return run / "policy.txt"
