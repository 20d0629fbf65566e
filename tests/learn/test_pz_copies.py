"""Several copies of a PettingZoo task as one vector env: each copy plays the episode its
seed gives, an ended copy is not stepped, runs record their copies and old runs keep one,
and ``pz_state: observations`` hands the state-reading learners EPyMARL's state."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from gymnasium import spaces
from pettingzoo import ParallelEnv

from toolkit.errors import ConfigError
from toolkit.learn.adapters import PettingZooAdapter
from toolkit.learn.config import LearnerConfig
from toolkit.learn.pz_copies import PettingZooCopies
from toolkit.learn.run import make_env, start_training, with_copies


class SeededWalk(ParallelEnv):
    """Two agents; an episode lasts ``seed % 3 + 1`` steps; each observation holds the seed,
    the step and the agent's last action; the reward is the sum of the actions. Counts
    its ``step`` and ``state`` calls."""

    metadata = {"name": "seeded_walk_v0", "render_modes": [], "is_parallelizable": True}
    steps = 0
    states = 0

    def __init__(self) -> None:
        self.possible_agents = ["a", "b"]
        self.agents: list[str] = []
        self._seed, self._t = 0, 0
        self._last = {a: 0 for a in self.possible_agents}

    def observation_space(self, agent: str) -> spaces.Box:
        """Three numbers."""
        return spaces.Box(-1e6, 1e6, (3,), np.float32)

    def action_space(self, agent: str) -> spaces.Discrete:
        """Three actions."""
        return spaces.Discrete(3)

    def _obs(self) -> dict[str, np.ndarray]:
        return {a: np.array([self._seed, self._t, self._last[a]], np.float32)
                for a in self.agents}

    def state(self) -> np.ndarray:
        """A state unlike the observations (so a test can tell which one a learner got)."""
        SeededWalk.states += 1
        return np.full(6, -7.0, np.float32)

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        """Start the episode of ``seed``."""
        self._seed, self._t = int(seed or 0), 0
        self.agents = list(self.possible_agents)
        self._last = {a: 0 for a in self.possible_agents}
        return self._obs(), {a: {} for a in self.agents}

    def step(self, actions: dict[str, int]) -> tuple[dict, dict, dict, dict, dict]:
        """Advance one step; the episode ends after ``seed % 3 + 1`` of them."""
        if not self.agents:
            raise RuntimeError("stepped after the episode ended")
        SeededWalk.steps += 1
        self._t += 1
        self._last = {a: int(actions[a]) for a in self.agents}
        total = float(sum(self._last.values()))
        obs = self._obs()
        done = self._t >= self._seed % 3 + 1
        agents = list(self.agents)
        if done:
            self.agents = []
        return (obs, {a: total for a in agents}, {a: done for a in agents},
                {a: False for a in agents}, {a: {} for a in agents})


def seeded_walk() -> SeededWalk:
    """The factory (``recon train --env test_pz_copies:seeded_walk``)."""
    return SeededWalk()


def _copies(k: int, use_state: bool = True) -> PettingZooCopies:
    return PettingZooCopies([PettingZooAdapter(SeededWalk(), None, default_max_steps=10,
                                               use_state=use_state) for _ in range(k)])


def test_each_copy_plays_the_episode_of_its_seed_and_an_ended_copy_is_not_stepped() -> None:
    env = _copies(3)
    obs, _, alive = env.reset(30)  # copies' seeds 30, 31, 32: episodes of 1, 2 and 3 steps
    assert obs[:, 0, 0].tolist() == [30.0, 31.0, 32.0]
    assert alive.all()
    SeededWalk.steps = 0
    ended = []
    actions = np.array([[1, 2], [0, 1], [2, 2]])
    for t in range(3):
        res = env.step(actions)
        ended.append((res.terminated | res.truncated).tolist())
        if t == 0:
            np.testing.assert_array_equal(res.rewards, [[3, 3], [1, 1], [4, 4]])
            # b's last action; copy 0 terminated: its agents' observations are zeros
            np.testing.assert_array_equal(res.obs[:, 1, 2], [0, 1, 2])
    assert ended == [[True, False, False], [False, True, False], [False, False, True]]
    assert SeededWalk.steps == 1 + 2 + 3  # none after its episode ended
    assert not res.alive[:2].any() and not res.obs[:2].any()  # ended rows: zeros, not alive

    single = PettingZooAdapter(SeededWalk(), None, default_max_steps=10)
    obs1, _, _ = single.reset(31)
    np.testing.assert_array_equal(env.reset(30)[0][1], obs1[0])
    np.testing.assert_array_equal(env.step(actions).obs[1], single.step(actions[1:2]).obs[0])


def test_reset_copies_resets_the_masked_copies_with_their_seeds_alone() -> None:
    env = _copies(3)
    env.reset(1)  # copy 0: seed 1, an episode of 2 steps
    env.step(np.ones((3, 2), np.int64))
    obs, _, alive = env.reset_copies(np.array([False, True, True]), [40, 44])
    assert obs[:, 0, 0].tolist() == [1.0, 40.0, 44.0]
    assert obs[:, 0, 1].tolist() == [1.0, 0.0, 0.0]  # copy 0 keeps its step
    with pytest.raises(ValueError, match="no copy"):
        env.reset_copies(np.zeros(3, np.bool_), [])


def test_copies_of_another_shape_are_refused_naming_the_factory() -> None:
    class Wider(SeededWalk):
        def observation_space(self, agent: str) -> spaces.Box:
            return spaces.Box(-1e6, 1e6, (4,), np.float32)

        def _obs(self) -> dict[str, np.ndarray]:
            return {a: np.zeros(4, np.float32) for a in self.agents}

    with pytest.raises(ConfigError, match="copy 1 of the env has another shape") as err:
        PettingZooCopies([PettingZooAdapter(SeededWalk(), None),
                          PettingZooAdapter(Wider(), None)], source="pkg:factory")
    assert str(err.value).startswith("pkg:factory")


def test_a_new_run_records_its_copies_and_a_section_without_them_builds_one(tmp_path) -> None:
    info: dict[str, Any] = {"kind": "pettingzoo", "factory": "test_pz_copies:seeded_walk",
                            "args": {}}
    cfg = LearnerConfig(method="mappo", num_envs=4)
    assert with_copies(info, cfg, {"num_envs": "--set"})["copies"] == 4
    assert with_copies(info, cfg, {})["copies"] == 1  # recon's default is for its scenarios
    assert isinstance(make_env(info, cfg), PettingZooAdapter)  # written before copies
    assert make_env({**info, "copies": 4}, cfg).num_envs == 4
    for bad in ("three", 0, 2.5, True):
        with pytest.raises(ConfigError, match=r"env\.copies: must be a whole number >= 1"):
            make_env({**info, "copies": bad}, cfg, source="run/config.json")

    start_training("mappo", tmp_path / "run", episodes=8, env_factory="test_pz_copies:seeded_walk",
                   overrides=("num_envs=4", "rollout_episodes=4", "eval_every=0",
                              "checkpoint_every=8", "hidden=8"), progress=False)
    saved = json.loads((tmp_path / "run" / "config.json").read_text())
    assert saved["env"]["copies"] == 4
    curve = (tmp_path / "run" / "curve.csv").read_text().splitlines()
    assert len(curve) == 1 + 8


def test_pz_state_observations_gives_the_concatenated_observations_without_state() -> None:
    info = {"kind": "pettingzoo", "factory": "test_pz_copies:seeded_walk", "args": {},
            "copies": 2}
    SeededWalk.states = 0
    env = make_env(info, LearnerConfig(method="mappo", pz_state="observations"))
    obs, state, _ = env.reset(5)
    np.testing.assert_array_equal(state, obs.reshape(2, -1))
    assert SeededWalk.states == 0
    _, state, _ = make_env(info, LearnerConfig(method="mappo")).reset(5)  # pz_state: env
    assert (state == -7.0).all()
