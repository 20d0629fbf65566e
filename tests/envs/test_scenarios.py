"""recon_v0 works with any team size, target count, obstacle count and sensor ring."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from toolkit.envs import recon_v0
from toolkit.envs.vector import ReconVectorEnv
from toolkit.scenario import load_scenario

SCENARIOS = sorted((Path(__file__).resolve().parents[2] / "scenarios").glob("*.yaml"))


def _short_run(scenario, steps: int = 25) -> None:
    env = recon_v0.parallel_env(scenario=scenario)
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(0)
    space = env.observation_space(env.possible_agents[0])
    expected = 12 + 7 * (scenario.n_uavs - 1) + 1 + scenario.uavs.range_sensors.count + 4 * (
        scenario.n_targets) + scenario.env.coverage_window ** 2
    assert space.shape == (expected,)
    for _ in range(steps):
        if not env.agents:
            break
        obs, rew, _, _, info = env.step({a: int(rng.integers(9)) for a in env.agents})
        for a in obs:
            assert space.contains(obs[a])
            assert np.isfinite(rew[a])
            assert rew[a] == pytest.approx(
                sum(w * info[a][f"r_{k}"] for k, w in
                    scenario.reward.weights.model_dump().items()))
        assert env.state_space.contains(env.state())


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_every_shipped_scenario_runs(path):
    sc = load_scenario(path)
    _short_run(sc)
    vec = ReconVectorEnv(sc, 2, seed=0)
    obs, state, _ = vec.reset()
    assert obs.shape == (2, sc.n_uavs, vec.obs_dim) and state.shape == (2, vec.state_dim)
    _, _, rew, _, _, _ = vec.step(np.zeros((2, sc.n_uavs), dtype=int))
    assert rew.shape == (2, sc.n_uavs) and np.isfinite(rew).all()


def test_one_uav_no_obstacles_no_beams(make_variant):
    sc = make_variant("tiny.yaml", {
        "uavs": {"starts": [{"position": [2.0, 2.0, 0.0]}],
                 "range_sensors": {"count": 0, "max_range": 10.0}},
        "obstacles": [],
    })
    _short_run(sc, steps=60)
