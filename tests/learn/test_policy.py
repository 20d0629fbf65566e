"""The trained policy as a Controller: decentralised greedy execution on a Simulation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from learn_helpers import TINY_OPTIONS

from toolkit.controller import Controller
from toolkit.errors import CheckpointError
from toolkit.inform import make_briefing, make_percept
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.run import start_training
from toolkit.learn.train import CHECKPOINT_FILE, POLICY_FILE
from toolkit.scenario import load_scenario
from toolkit.sim.control import CommandLevel
from toolkit.sim.simulation import Simulation


@pytest.fixture(scope="module", params=["mlp", "gru"])
def trained(request, tmp_path_factory, tiny_scenario) -> Path:
    out = tmp_path_factory.mktemp(f"policy_{request.param}")
    start_training("vdn", out, scenario=tiny_scenario, episodes=4, progress=False,
                   overrides=TINY_OPTIONS + (f"network={request.param}",))
    return out


def test_policy_is_a_controller_flying_the_action_table(trained, tiny_scenario) -> None:
    from toolkit.envs.actions import DIRECTIONS

    scenario = load_scenario(tiny_scenario)
    policy = LearnedPolicy(trained / POLICY_FILE)
    assert isinstance(policy, Controller) and policy.name == "vdn"
    sim = Simulation(scenario, seed=1, log=False)
    policy.reset(make_briefing(sim), 1)
    for _ in range(5):
        cmd = policy.act(make_percept(sim))
        actions = policy._last[0]
        assert np.all(cmd.level == int(CommandLevel.VELOCITY_ALTITUDE))
        np.testing.assert_allclose(cmd.values[:, :2],
                                   DIRECTIONS[actions] * scenario.uavs.cruise_speed)
        np.testing.assert_allclose(cmd.values[:, 2], scenario.uavs.cruise_altitude)
        sim.step(cmd)


def test_training_checkpoint_and_policy_file_act_alike(trained, tiny_scenario) -> None:
    scenario = load_scenario(tiny_scenario)
    runs = []
    for name in (POLICY_FILE, CHECKPOINT_FILE):
        policy = LearnedPolicy(trained / name)
        sim = Simulation(scenario, seed=2, log=False)
        policy.reset(make_briefing(sim), 2)
        seq = []
        for _ in range(8):
            cmd = policy.act(make_percept(sim))
            seq.append(cmd.values.copy())
            sim.step(cmd)
        runs.append(np.array(seq))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_each_uav_acts_on_its_own_observation_only(trained) -> None:
    """Scrambling the other UAVs' observations never changes a UAV's greedy action."""
    policy = LearnedPolicy(trained / POLICY_FILE)
    n, d = policy.spec.n_agents, policy.spec.obs_dim
    rng = np.random.default_rng(0)
    alive = np.ones(n, bool)
    for _ in range(20):
        obs = rng.normal(size=(n, d)).astype(np.float32)
        policy._hidden = policy.policy.initial_hidden(1)
        policy._last = np.full((1, n), -1, np.int64)
        base = policy.greedy_actions(obs, alive)
        for i in range(n):
            other = rng.normal(size=(n, d)).astype(np.float32)
            other[i] = obs[i]
            policy._hidden = policy.policy.initial_hidden(1)
            policy._last = np.full((1, n), -1, np.int64)
            assert policy.greedy_actions(other, alive)[i] == base[i]


def test_lost_uav_holds(trained) -> None:
    policy = LearnedPolicy(trained / POLICY_FILE)
    n, d = policy.spec.n_agents, policy.spec.obs_dim
    alive = np.array([False] + [True] * (n - 1))
    with torch.no_grad():
        actions = policy.greedy_actions(np.ones((n, d), np.float32), alive)
    assert actions[0] == 0


def test_scenario_with_other_team_size_is_refused(trained) -> None:
    paper = Path(__file__).resolve().parents[2] / "scenarios" / "paper.yaml"
    policy = LearnedPolicy(trained / POLICY_FILE)
    sim = Simulation(load_scenario(paper), seed=0, log=False)
    with pytest.raises(CheckpointError, match="trained for 2 UAVs"):
        policy.reset(make_briefing(sim), 0)


def test_policy_flies_with_the_task_flags_it_trained_with(trained, tiny_scenario) -> None:
    """The env's fixed allocation is stored in the checkpoint and used at execution, so
    the harness builds the very observations training saw."""
    from toolkit.envs.reward import task_flags

    scenario = load_scenario(tiny_scenario)
    policy = LearnedPolicy(trained / POLICY_FILE)
    assert policy.spec.task == tuple(bool(f) for f in task_flags(scenario))
    sim = Simulation(scenario, seed=0, log=False)
    policy.reset(make_briefing(sim), 0)
    assert policy._builder.task.tolist() == list(policy.spec.task)
