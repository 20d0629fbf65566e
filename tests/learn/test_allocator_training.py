"""Training with an allocation in the loop (the ``allocator`` learner option): recorded in
the run, reproducible for a seed, resumable, refused in one line where it cannot work."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from learn_helpers import TINY_OPTIONS, NearestAllocator, two_target_tiny

from toolkit.errors import ConfigError
from toolkit.inform import make_briefing
from toolkit.learn.checkpoint import load_checkpoint
from toolkit.learn.run import make_env, resume_training, start_training
from toolkit.learn.train import CHECKPOINT_FILE, CURVE_CSV, POLICY_FILE

STUB = "learn_helpers:NearestAllocator"
MILP = "baselines.hybrid:MilpAllocator"


def run(out: Path, scenario: Path, *, allocator: str | None = STUB, episodes: int = 4,
        stop_after: int | None = None, mode: str = "lockstep") -> None:
    extra = (f"vector_reset={mode}",) + (() if allocator is None else (f"allocator={allocator}",))
    start_training("vdn", out, scenario=scenario, episodes=episodes, seed=3,
                   overrides=TINY_OPTIONS + extra, progress=False, stop_after=stop_after)


def test_the_env_of_a_run_takes_its_flags_from_the_allocator(tmp_path) -> None:
    from toolkit.learn.config import LearnerConfig
    from toolkit.learn.run import env_info

    scenario = two_target_tiny(tmp_path)
    info = env_info(scenario, None)
    fixed = make_env(info, LearnerConfig.from_dict({"num_envs": 2}))
    env = make_env(info, LearnerConfig.from_dict({"num_envs": 2, "allocator": STUB}))
    assert fixed.env.allocation is None
    obs, _, _ = env.reset(0)
    flags = env.env.allocation.flags
    for b in range(2):  # each copy's own drawn reports and start jitter decide
        brief = make_briefing(env.env.sim, b)
        target = NearestAllocator().allocate(brief, brief.initial, 0)
        assert flags[b].tolist() == brief.target_high[target].tolist()
    assert (flags != np.array(fixed.spec.task)).any()  # not the fixed split everywhere
    task = env.env.builder.layout["task"].start
    np.testing.assert_array_equal(obs[..., task], flags.astype(np.float32))
    assert env.spec == fixed.spec  # the spec keeps the fixed split the flags start from


@pytest.mark.parametrize("mode", ["lockstep", "auto"])
def test_training_with_an_allocator_is_reproducible_resumable_and_recorded(
    tmp_path, mode
) -> None:
    scenario = two_target_tiny(tmp_path)
    run(tmp_path / "a", scenario, mode=mode)
    run(tmp_path / "b", scenario, mode=mode)
    run(tmp_path / "c", scenario, stop_after=4, mode=mode)  # killed at 4: checkpoint at 2
    resume_training(tmp_path / "c", progress=False)
    run(tmp_path / "fixed", scenario, allocator=None, mode=mode)
    a, b, c, fixed = ((tmp_path / n / CURVE_CSV).read_bytes() for n in ("a", "b", "c", "fixed"))
    assert a == b == c
    assert a != fixed  # the allocated flags change what the learner sees
    wa, wb, wc = (load_checkpoint(tmp_path / n / POLICY_FILE)["agent"] for n in "abc")
    assert all(torch.equal(wa[k], wb[k]) and torch.equal(wa[k], wc[k]) for k in wa)
    config = json.loads((tmp_path / "a" / "config.json").read_text())
    assert config["learner"]["allocator"] == STUB
    for name in (CHECKPOINT_FILE, POLICY_FILE):
        saved = json.loads(load_checkpoint(tmp_path / "a" / name)["config"])
        assert saved["allocator"] == STUB


@pytest.mark.parametrize(
    "value, reason",
    [
        ("nocolon", "--set: allocator: expected module:Class, got 'nocolon'"),
        ("no_such_module_xyz:A", "--set: allocator: cannot import module 'no_such_module_xyz'"),
        ("learn_helpers:Missing", "--set: allocator: module 'learn_helpers' has no 'Missing'"),
        ("learn_helpers:TINY", "--set: allocator: learn_helpers:TINY cannot be built"),
    ],
)
def test_a_bad_allocator_is_one_located_line(tmp_path, value, reason) -> None:
    with pytest.raises(ConfigError) as err:
        run(tmp_path / "run", two_target_tiny(tmp_path), allocator=value)
    assert str(err.value).startswith(reason) and "\n" not in str(err.value)
    assert not (tmp_path / "run" / CHECKPOINT_FILE).exists()


def test_an_allocator_needs_a_recon_scenario(tmp_path) -> None:
    with pytest.raises(ConfigError, match="^--set: allocator: only a recon scenario takes an"):
        start_training("vdn", tmp_path / "run", env_factory="toolkit.learn.toy:matrix_game",
                       episodes=2, overrides=("num_envs=1", f"allocator={STUB}"),
                       progress=False)


def test_a_short_run_with_the_milp_allocator_trains_the_assigned_policy(tmp_path) -> None:
    from baselines.hybrid import AssignedPolicy, MilpAllocator
    from toolkit.eval.harness import run_episode

    scenario = two_target_tiny(tmp_path)
    run(tmp_path / "milp", scenario, allocator=MILP, episodes=2)
    run(tmp_path / "again", scenario, allocator=MILP, episodes=2)
    curves = ((tmp_path / n / CURVE_CSV).read_bytes() for n in ("milp", "again"))
    assert next(curves) == next(curves)  # the MILP allocation is one for its seed
    ckpt = tmp_path / "milp" / POLICY_FILE
    policy = AssignedPolicy(ckpt)
    assert isinstance(policy.allocator, MilpAllocator) and policy.cfg.allocator == MILP
    row = run_episode(scenario, f"assign-vdn={ckpt}", 1).row
    assert row["method"] == "assign-vdn" and np.isfinite(row["team_return"])
