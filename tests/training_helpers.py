"""Helpers for tests of suite training and training over a family."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

import yaml


def fake_runner(calls: list, content: Callable = lambda job: str(job.train_seed)
                ) -> Callable[[Iterable], Iterator]:
    """A training runner that trains nothing: each job gets a run folder holding a
    ``policy_best.pt`` whose text is ``content(job)``; the jobs are appended to ``calls``."""
    def runner(jobs):
        for job in jobs:
            calls.append(job)
            run_dir = Path(job.run_dir)
            run_dir.mkdir(parents=True, exist_ok=True)
            ckpt = run_dir / "policy_best.pt"
            ckpt.write_text(content(job))
            yield job, ckpt
    return runner


def write_tiny_family(folder: Path, tiny: Path, splits: dict | None = None) -> Path:
    """``folder/tinyfam.yaml``: 1-2 UAVs of the tiny scenario, one target drawn at least 6 m
    from the start, entity observations; train, validation and test splits by default."""
    data = {
        "name": "tinyfam", "base": str(tiny),
        "env": {"observation": "entities", "max_teammates": 2, "max_targets": 2},
        "splits": splits or {"train": [0, 1000], "validation": [1000, 1100],
                             "test": [1100, 1200]},
        "parameters": {"team_size": {"integers": [1, 2]}, "target_count": 1},
        "team": {"start_area": {"x": [2.0, 4.0], "y": [2.0, 3.0]}, "spacing": 2.0},
        "targets": {"placement": "drawn", "min_start_distance": 6.0},
    }
    path = folder / "tinyfam.yaml"
    path.write_text(yaml.safe_dump(data))
    return path
