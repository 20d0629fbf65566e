"""A method is a guest: what it does wrong ends its episode with a row marked failed and the
reason, checked before the simulation sees it; no NaN or infinity reaches results.csv."""

from __future__ import annotations

import math
import os
import sys
import threading
from pathlib import Path

import pytest
from guests import AT, MODES, REASONS, Misbehave, RaisesAtReset

from toolkit.cli.app import main
from toolkit.eval.guest import GuestError, call_guest
from toolkit.eval.harness import run_episode
from toolkit.eval.results import read_results, write_sorted
from toolkit.eval.validity import mark_row

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
TINY = ROOT / "scenarios" / "tiny.yaml"


@pytest.mark.parametrize("mode", MODES)
def test_each_misbehaviour_ends_the_episode_with_a_failed_row_and_its_reason(mode):
    result = run_episode(TINY, Misbehave(mode), 0, label="bad")
    row = result.row
    assert row["status"] == "failed" and REASONS[mode] in row["reason"], row["reason"]
    assert row["steps"] == AT  # the steps before the bad one flew; it never reached the sim
    assert row["success"] == 0
    assert int(result.log.t.size) > 0


def test_a_sound_episode_is_ok_and_a_raising_reset_fails_at_step_zero():
    assert run_episode(TINY, "sweep", 0).row["status"] == "ok"
    row = run_episode(TINY, RaisesAtReset(), 0).row
    assert (row["status"], row["steps"]) == ("failed", 0)
    assert row["reason"] == "reset raised KeyError: 'briefing'"


def test_os_exit_raises_only_on_the_guests_thread_and_is_restored_after():
    real = os._exit
    seen = []

    def guest() -> None:
        other = threading.Thread(target=lambda: seen.append(os._exit is not real))
        other.start()
        other.join()
        os._exit(4)

    with pytest.raises(GuestError, match=r"act called os._exit\(4\)"):
        call_guest("act", guest)
    assert os._exit is real and seen == [True]  # patched, yet another thread exits for real


def test_non_finite_metrics_are_left_empty_and_named():
    row = {"scenario": "s", "method": "m", "seed": 0, "energy_J": math.inf,
           "path_length_m": math.nan, "min_separation_m": math.nan, "success": 1,
           "status": "ok", "reason": ""}
    marked = mark_row(row)
    assert marked["status"] == "invalid"
    assert marked["reason"] == "not finite, left empty: energy_J (inf), path_length_m (nan)"
    assert math.isnan(marked["energy_J"]) and marked["success"] == 1
    failed = mark_row(row, "act raised X")
    assert failed["status"] == "failed" and failed["success"] == 0
    assert failed["reason"].startswith("act raised X; not finite")


def test_no_inf_reaches_results_csv(tmp_path):
    row = {**run_episode(TINY, "sweep", 1).row, "team_return": math.inf}
    path = tmp_path / "results.csv"
    write_sorted(path, [mark_row(row)])
    header, cells = (line.split(",") for line in path.read_text().splitlines()[:2])
    numbers = [c for h, c in zip(header, cells, strict=False) if h != "reason"]
    assert not [c for c in numbers if c.lower() in ("inf", "-inf", "nan")]
    back = read_results(path)[0]
    assert back["status"] == "invalid" and "team_return (inf)" in back["reason"]


def test_a_bench_with_failed_episodes_exits_3_and_the_report_lists_them(
    tmp_path, monkeypatch, capsys
):
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(HERE), str(ROOT)]))
    out = tmp_path / "out"
    monkeypatch.setattr(sys, "argv", [
        "recon", "compare", "--scenario", str(TINY), "--methods",
        "guests:Misbehave=raise,guests:Misbehave=none", "--seeds", "1", "--out", str(out),
        "--no-figures"])
    with pytest.raises(SystemExit) as info:
        main()
    assert info.value.code == 3
    err = capsys.readouterr().err
    assert "2 episodes failed and 0 have invalid metrics (of 2)" in err
    report = (out / "report.md").read_text()
    assert "## Episodes flagged (2 of 2)" in report
    assert "| guests:Misbehave-1 | 0 | failed | act raised RuntimeError" in report


def test_a_worker_killed_by_its_method_gives_a_failed_row_and_the_bench_goes_on(
    tmp_path, monkeypatch
):
    from toolkit.eval.benchmark import run_benchmark
    from toolkit.eval.suite import suite_from_dict
    from toolkit.eval.workers import WORKER_DIED

    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(HERE), str(ROOT)]))
    suite = suite_from_dict({"name": "k", "scenarios": [str(TINY)], "keep_logs": 0,
                             "methods": [{"name": "guests:KilledOnSeed", "label": "killed",
                                          "arg": "1"}], "seeds": [1]}, "k.yaml")
    run = run_benchmark(suite, tmp_path / "out")  # no BrokenProcessPool: the bench ends
    rows = {r["seed"]: r for r in read_results(tmp_path / "out" / "results.csv")}
    assert {s: r["status"] for s, r in rows.items()} == {1: "failed"}
    assert rows[1]["reason"] == WORKER_DIED and rows[1]["steps"] == 0
    assert [r["seed"] for r in run.flagged] == [1]


def test_a_simulation_that_cannot_go_on_ends_the_episode_with_a_failed_row(monkeypatch):
    import numpy as np

    from toolkit.sim.simulation import Simulation

    real = Simulation.step
    calls = []

    def step(self, commands):
        calls.append(1)
        if len(calls) > 3:  # values the integrator cannot take (a turbulence at 1e9 m)
            raise np.linalg.LinAlgError("Matrix is not positive definite")
        return real(self, commands)

    monkeypatch.setattr(Simulation, "step", step)
    row = run_episode(TINY, "sweep", 1).row
    assert (row["status"], row["steps"], row["success"]) == ("failed", 3, 0)
    assert row["reason"] == ("the simulation raised LinAlgError: Matrix is not positive "
                             "definite")
