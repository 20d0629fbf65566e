"""Live lines of Ray trainings: a training task on a local Ray instance shows its progress
(episodes done of total, the last evaluation's success) before it returns, through its
files mirrored into the driver's run folder while it trains in its sandbox."""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from toolkit.eval.cluster import RayRunner
from toolkit.eval.suite import MethodEntry
from toolkit.eval.training import TrainJob
from toolkit.eval.training_progress import TrainingWatcher, describe

pytest.importorskip("ray")

HERE = Path(__file__).resolve().parent
TINY = HERE.parents[1] / "scenarios" / "tiny.yaml"


def test_a_running_ray_training_shows_its_progress_before_it_returns(tmp_path, monkeypatch):
    """The training waits for a gate that only a live progress line opens."""
    path = os.environ.get("PYTHONPATH", "")
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(p for p in (str(HERE), path) if p))
    gate, out, stop = tmp_path / "gate", tmp_path / "out", threading.Event()
    entry = MethodEntry(name="raymethods:GatedTrainer", label="gated", train={
        "episodes": 6, "seed": 0, "options": {"gate": str(gate)}})
    run_dir = out / "train" / "gated" / "tiny"
    seen: list[str] = []

    def watch() -> None:  # what the bench's display does, opening the gate on a live line
        watcher = TrainingWatcher(out)
        while not gate.exists() and not stop.wait(0.1):
            for run in watcher.poll():
                seen.append(describe(run))
                if run.done == 3 and not run.finished:
                    gate.touch()

    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    try:
        with RayRunner(workers=1) as runner:
            [(_, checkpoint)] = list(runner.train([TrainJob(entry, str(TINY), str(run_dir))]))
    finally:
        stop.set()
        thread.join()
    assert "train gated on tiny: 3/6 episodes, eval success 50%, ETA -" in seen
    assert checkpoint.read_text() == "trained"  # the returned folder replaced the mirror
    curve = (run_dir / "curve.csv").read_text().splitlines()
    assert curve[1:] == [f"{k},{k / 2}" for k in range(1, 7)]
