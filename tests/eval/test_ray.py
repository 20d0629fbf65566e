"""The Ray backend on a local instance gives the local backend's rows for the same seeds."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from toolkit.eval.benchmark import run_benchmark
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.eval.results import read_results
from toolkit.eval.suite import suite_from_dict

pytest.importorskip("ray")

TINY = Path(__file__).resolve().parents[2] / "scenarios" / "tiny.yaml"


def _scored(path: Path) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in read_results(path)]


def test_ray_rows_equal_local_rows(tmp_path):
    suite = suite_from_dict(
        {"name": "r", "scenarios": [str(TINY)], "methods": ["sweep"], "seeds": 3,
         "keep_logs": 1},
        "r.yaml",
    )
    local = run_benchmark(suite, tmp_path / "local", workers=2, backend="local")
    ray_run = run_benchmark(suite, tmp_path / "ray", workers=2, backend="ray")
    assert local.ran == ray_run.ran == 3
    a, b = _scored(tmp_path / "local" / "results.csv"), _scored(tmp_path / "ray" / "results.csv")
    assert [(r["scenario"], r["method"], r["seed"]) for r in a] == [
        ("tiny", "sweep", s) for s in range(3)
    ]
    for x, y in zip(a, b, strict=True):
        for k in x:
            same = x[k] == y[k] or (isinstance(x[k], float) and np.isnan(x[k]) and np.isnan(y[k]))
            assert same, k
    # the kept log was written by the Ray worker, as by the local one
    assert (tmp_path / "ray" / "logs" / "tiny__sweep__seed0.npz").is_file()
