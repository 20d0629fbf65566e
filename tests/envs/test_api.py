"""PettingZoo's own API and seeding checks on recon_v0, plus the module convention."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test

from toolkit.envs import recon_v0
from toolkit.errors import ConfigError
from toolkit.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
PAPER = SCENARIOS / "paper.yaml"
TINY = SCENARIOS / "tiny.yaml"


@pytest.mark.parametrize("path", [PAPER, TINY], ids=["paper", "tiny"])
def test_parallel_api(path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # PettingZoo reports API slips as warnings
        parallel_api_test(recon_v0.parallel_env(scenario=path), num_cycles=1000)


@pytest.mark.parametrize("path", [PAPER, TINY], ids=["paper", "tiny"])
def test_parallel_seed(path):
    parallel_seed_test(lambda: recon_v0.parallel_env(scenario=path), num_cycles=500)


def test_aec_api(tiny):
    api_test(recon_v0.env(scenario=tiny), num_cycles=200)


def test_agents_and_spaces(paper):
    env = recon_v0.parallel_env(scenario=paper)
    assert env.possible_agents == ["uav_0", "uav_1", "uav_2"]
    obs, _ = env.reset(seed=3)
    for a in env.agents:
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
        assert env.action_space(a).n == 9
        assert env.observation_space(a).contains(obs[a])
    assert env.state_space.contains(env.state())
    assert env.state().shape == (env.builder.state_dim,)


def test_scenario_path_and_object_agree():
    a = recon_v0.parallel_env(scenario=TINY)
    b = recon_v0.parallel_env(scenario=load_scenario(TINY))
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=5)
    for agent in a.agents:
        np.testing.assert_array_equal(oa[agent], ob[agent])


def test_unknown_render_mode_is_a_config_error(tiny):
    with pytest.raises(ConfigError, match="render_mode"):
        recon_v0.parallel_env(scenario=tiny, render_mode="ansi")


def test_rgb_render_shows_the_uavs(tiny):
    env = recon_v0.parallel_env(scenario=tiny, render_mode="rgb_array")
    env.reset(seed=0)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    uav_blue = np.all(img == (30, 60, 200), axis=2)
    assert uav_blue.sum() > 0
