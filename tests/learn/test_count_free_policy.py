"""A policy trained with the entity observation and network flies another team size."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import yaml

from toolkit.envs.vector import ReconVectorEnv
from toolkit.errors import CheckpointError
from toolkit.inform import make_briefing
from toolkit.learn.config import LearnerConfig
from toolkit.learn.policy import LearnedPolicy
from toolkit.learn.recon_adapter import ReconAdapter
from toolkit.learn.train import CHECKPOINT_FILE, Trainer
from toolkit.scenario.loading import scenario_from_dict


def _tiny(path, observation: str, extra_uav: bool):
    data = yaml.safe_load(path.read_text())
    data.setdefault("env", {})["observation"] = observation
    if extra_uav:
        data["uavs"]["starts"].append({"position": [6.0, 2.0, 0.0], "yaw_deg": 45.0})
    return scenario_from_dict(data, f"tiny ({observation}, extra UAV {extra_uav})")


def _checkpoint(tmp_path, scenario, network: str, agent_id: bool):
    cfg = LearnerConfig(method="vdn", network=network, agent_id_input=agent_id, num_envs=2,
                        hidden=16, eval_episodes=2, learning_starts=10**6, max_steps=5,
                        checkpoint_every=1)
    out = tmp_path / f"{network}-{agent_id}"
    Trainer(cfg, ReconAdapter(scenario, 2), out, seed=0).run(episodes=2, progress=False)
    return out / CHECKPOINT_FILE


def test_entity_policy_flies_a_larger_team_and_the_others_are_refused(tmp_path,
                                                                       tiny_scenario) -> None:
    two = _tiny(tiny_scenario, "entities", extra_uav=False)
    three = _tiny(tiny_scenario, "entities", extra_uav=True)
    policy = LearnedPolicy(_checkpoint(tmp_path, two, "entities", agent_id=False))
    env = ReconVectorEnv(three, 1, seed=0)
    obs, _, _ = env.reset(seed=0)
    briefing = make_briefing(env.sim)
    policy.reset(briefing, seed=0)
    actions = policy.greedy_actions(obs[0], np.ones(3, bool))
    with torch.no_grad():
        q, _ = policy.policy.agent(torch.from_numpy(obs), torch.full((1, 3), -1))
    assert actions.tolist() == q[0].argmax(-1).tolist()  # three UAVs, one network
    for network, agent_id in (("entities", True), ("mlp", False)):
        other = LearnedPolicy(_checkpoint(tmp_path, two, network, agent_id))
        with pytest.raises(CheckpointError, match="trained for 2 UAVs"):
            other.reset(briefing, seed=0)


def test_entity_policy_reads_an_eq22_scenario_as_the_entity_env_does(tmp_path,
                                                                      tiny_scenario) -> None:
    """Zero-shot on a shipped (Eq. 22) scenario: the policy builds the entity observation
    with its own set rows, the very numbers an entity-observation env gives."""
    from toolkit.inform import make_percept

    two = _tiny(tiny_scenario, "entities", extra_uav=False)
    policy = LearnedPolicy(_checkpoint(tmp_path, two, "entities", agent_id=False))
    flat = ReconVectorEnv(_tiny(tiny_scenario, "eq22", extra_uav=True), 1, seed=0)
    sets = ReconVectorEnv(_tiny(tiny_scenario, "entities", extra_uav=True), 1, seed=0)
    flat.reset(seed=4)
    want, _, _ = sets.reset(seed=4)
    assert flat.obs_dim != policy.spec.obs_dim  # the Eq. 22 form would be refused
    briefing = make_briefing(flat.sim)
    policy.reset(briefing, seed=4)
    got = policy._builder.observe(make_percept(flat.sim), briefing.reports)
    np.testing.assert_array_equal(got, want[0])


def test_a_count_free_policy_grows_its_rows_for_a_larger_team(tmp_path, tiny_scenario) -> None:
    """Trained with one teammate row (2 UAVs), flown on 3 UAVs: the network is rebuilt with
    two rows and the trained weights, and acts as that network does on the 3-UAV env."""
    def scenario(extra_uav: bool, mates: int):
        data = yaml.safe_load(tiny_scenario.read_text())
        data.setdefault("env", {}).update(observation="entities", max_teammates=mates)
        if extra_uav:
            data["uavs"]["starts"].append({"position": [6.0, 2.0, 0.0], "yaw_deg": 45.0})
        return scenario_from_dict(data, "tiny")

    cfg = LearnerConfig(method="vdn", network="deepsets", agent_id_input=False, num_envs=2,
                        hidden=16, eval_episodes=2, learning_starts=10**6, max_steps=5,
                        checkpoint_every=1)
    Trainer(cfg, ReconAdapter(scenario(False, 1), 2), tmp_path / "run", seed=0).run(
        episodes=2, progress=False)
    policy = LearnedPolicy(tmp_path / "run" / CHECKPOINT_FILE)
    assert dict((n, r) for n, _, r, _ in policy.spec.entities)["teammates"] == 1
    env = ReconVectorEnv(scenario(True, 2), 1, seed=0)
    obs, _, _ = env.reset(seed=2)
    policy.reset(make_briefing(env.sim), seed=2)
    assert policy._builder.obs_dim == env.obs_dim
    actions = policy.greedy_actions(obs[0], np.ones(3, bool))
    with torch.no_grad():
        q, _ = policy.policy.agent(torch.from_numpy(obs), torch.full((1, 3), -1))
    assert actions.tolist() == q[0].argmax(-1).tolist()
    trained = LearnedPolicy(tmp_path / "run" / CHECKPOINT_FILE)
    for key, value in trained.policy.agent.state_dict().items():
        assert torch.equal(value, policy.policy.agent.state_dict()[key])


def test_a_count_free_policy_refuses_other_range_beams_naming_them(tmp_path,
                                                                  tiny_scenario) -> None:
    two = _tiny(tiny_scenario, "entities", extra_uav=False)
    policy = LearnedPolicy(_checkpoint(tmp_path, two, "entities", agent_id=False))
    data = yaml.safe_load(tiny_scenario.read_text())
    data["uavs"]["range_sensors"]["count"] = 16
    env = ReconVectorEnv(scenario_from_dict(data, "tiny (16 beams)"), 1, seed=0)
    env.reset(seed=0)
    with pytest.raises(CheckpointError, match=r"it reads 8 range beams \(here 16\)"):
        policy.reset(make_briefing(env.sim), seed=0)
