"""The bookkeeping of the EPyMARL side-by-side (``toolkit/perf/epymarl_side.py``)."""

from __future__ import annotations

import json

import pytest

from toolkit.perf.epymarl_side import ENV_KEY, SideRun, last_test_return, summary, training_steps


def test_both_loops_run_whole_episodes_past_t_max() -> None:
    # EPyMARL's `while t_env <= t_max` and recon's t_max // 25 + 1 episodes
    assert training_steps(20_000) == 20_025
    assert training_steps(24) == 25
    assert training_steps(25) == 50


def test_ratio_is_total_steps_over_total_cpu_per_side() -> None:
    runs = [SideRun("epymarl", 0, 100, 1.0, 2.0), SideRun("recon", 0, 100, 0.25, 1.0),
            SideRun("epymarl", 1, 100, 3.0, 2.0), SideRun("recon", 1, 100, 0.75, 1.0)]
    out = summary(runs)
    assert out["epymarl_steps_per_cpu_s"] == pytest.approx(50.0)
    assert out["recon_steps_per_cpu_s"] == pytest.approx(200.0)
    assert out["ratio"] == pytest.approx(4.0)


def test_last_test_return_comes_from_sacred_info(tmp_path) -> None:
    run = tmp_path / "results" / "sacred" / "vdn" / ENV_KEY / "7"
    run.mkdir(parents=True)
    values = [{"py/object": "numpy.float64", "value": v} for v in (-80.0, -55.5)]
    (run / "info.json").write_text(json.dumps({"test_return_mean": values}))
    log = '[INFO 08:22:59] pymarl Started run with ID "7"\n'
    assert last_test_return(tmp_path, log) == -55.5
    assert last_test_return(tmp_path, "no id here") is None
