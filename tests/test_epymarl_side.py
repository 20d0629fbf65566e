"""The bookkeeping of the EPyMARL side-by-side (``toolkit/perf/epymarl_side.py``)."""

from __future__ import annotations

import json

import pytest

from toolkit.perf.epymarl_side import (
    ENV_KEY,
    SideRun,
    final_test,
    last_test_return,
    sampled_means,
    summary,
    training_steps,
)


def test_both_loops_run_whole_episodes_past_t_max() -> None:
    # EPyMARL's `while t_env <= t_max` and recon's t_max // 25 + 1 episodes
    assert training_steps(20_000) == 20_025
    assert training_steps(24) == 25
    assert training_steps(25) == 50
    # the on-policy learners' parallel runner: batches of 10 episodes (250 steps)
    assert training_steps(200_000, 10) == 200_250
    assert training_steps(249, 10) == 250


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


def test_last_test_return_reads_the_learner_s_own_sacred_folder(tmp_path) -> None:
    run = tmp_path / "results" / "sacred" / "mappo" / ENV_KEY / "3"
    run.mkdir(parents=True)
    (run / "info.json").write_text(json.dumps({"test_return_mean": [-70.0, -54.25]}))
    log = 'Started run with ID "3"\n'
    assert last_test_return(tmp_path, log, "mappo") == -54.25
    assert last_test_return(tmp_path, log, "vdn") is None


def test_recon_s_final_tests_come_from_eval_csv_and_the_sampled_csv(tmp_path) -> None:
    evals = tmp_path / "eval.csv"
    evals.write_text("episode,env_steps,eval_return,eval_return_but_last,eval_steps\n"
                     "1,25,-90.0,-86.0,25.0\n8001,200025,-56.5,-54.0,25.0\n")
    assert final_test(evals) == (-54.0, -56.5)
    evals.write_text("episode,env_steps,eval_return,eval_return_but_last,eval_steps\n")
    assert final_test(evals) == (None, None)
    sampled = tmp_path / "sampled.csv"
    sampled.write_text("episode,return,return_without_last_step,steps,success\n"
                       "0,-60.0,-57.0,25,\n1,-50.0,-48.0,25,\n")
    assert sampled_means(sampled) == (-55.0, -52.5)
