"""recon_v0 in other people's tools: pickling, PettingZoo's render / max-cycles / seed tests,
reset infos, and the Gymnasium views (centralised team, one UAV with scripted teammates)."""

from __future__ import annotations

import copy
import pickle
import types
from functools import partial
from pathlib import Path

import numpy as np
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import max_cycles_test, parallel_api_test, render_test, seed_test

from toolkit.envs import recon_v0
from toolkit.envs.gym_wrappers import SingleUAVGymEnv, TeamGymEnv

TINY = Path(__file__).resolve().parents[2] / "scenarios" / "tiny.yaml"


def rollout(env, seed: int, steps: int, actions: np.ndarray) -> list:
    """Observations and rewards of ``steps`` parallel steps with fixed actions per step."""
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for t in range(steps):
        if not env.agents:
            break
        obs, rew, *_ = env.step({a: int(actions[t, i]) for i, a in enumerate(env.agents)})
        out.append((obs, rew))
    return out


def same(a, b) -> bool:
    return pickle.dumps(a) == pickle.dumps(b)


def test_env_pickles_and_deep_copies_into_the_same_episodes() -> None:
    env = recon_v0.parallel_env(scenario=TINY, seed=4, max_cycles=9)
    env.reset(seed=1)
    actions = np.random.default_rng(0).integers(0, 9, size=(9, 2))
    for twin in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        assert twin is not env and twin.sim is not env.sim and twin.max_cycles == 9
        assert same(rollout(twin, 3, 9, actions), rollout(env, 3, 9, actions))


def test_max_cycles_replaces_the_scenario_limit_and_passes_pettingzoo() -> None:
    env = recon_v0.parallel_env(scenario=TINY, max_cycles=5)
    env.reset(seed=0)
    steps = 0
    while env.agents:
        env.step({a: 0 for a in env.agents})  # hold: nothing is detected or lost
        steps += 1
    assert steps == 5
    mod = types.SimpleNamespace(parallel_env=partial(recon_v0.parallel_env, scenario=TINY),
                                env=partial(recon_v0.env, scenario=TINY))
    max_cycles_test(mod)
    parallel_api_test(recon_v0.parallel_env(scenario=TINY, max_cycles=20), num_cycles=50)


def test_render_modes_pass_pettingzoo_render_test(monkeypatch) -> None:
    import matplotlib

    matplotlib.use("Agg")
    render_test(partial(recon_v0.env, scenario=TINY))
    env = recon_v0.parallel_env(scenario=TINY, render_mode="human")
    env.reset(seed=0)
    assert env.render() is None and env._figure is not None
    env.close()
    assert env._figure is None


def test_aec_seed_test() -> None:
    seed_test(partial(recon_v0.env, scenario=TINY), num_cycles=30)


def test_reset_infos_carry_the_step_info_keys() -> None:
    env = recon_v0.parallel_env(scenario=TINY)
    _, reset_infos = env.reset(seed=0)
    *_, step_infos = env.step({a: 1 for a in env.agents})
    for agent in env.possible_agents:
        assert set(reset_infos[agent]) == set(step_infos[agent])
        assert all(v == 0.0 for v in reset_infos[agent].values())


def test_team_gym_env_passes_check_env_and_replays_the_parallel_env() -> None:
    check_env(TeamGymEnv(TINY), skip_render_check=True)
    team = TeamGymEnv(TINY, max_cycles=12)
    par = recon_v0.parallel_env(scenario=TINY, max_cycles=12)
    actions = np.random.default_rng(1).integers(0, 9, size=(12, 2))
    obs, _ = team.reset(seed=7)
    p_obs, _ = par.reset(seed=7)
    np.testing.assert_array_equal(obs, np.concatenate([p_obs[a] for a in par.agents]))
    total, p_total = 0.0, 0.0
    for t in range(12):
        obs, rew, term, trunc, _ = team.step(actions[t])
        live = list(par.agents)
        _, p_rew, *_ = par.step({a: int(actions[t, i]) for i, a in enumerate(live)})
        total, p_total = total + rew, p_total + sum(p_rew.values())
        if term or trunc:
            break
    assert (term or trunc) and not par.agents
    assert total == p_total


def test_single_uav_gym_env_passes_check_env_and_holds_the_teammates() -> None:
    check_env(SingleUAVGymEnv(TINY, uav=1), skip_render_check=True)
    env = SingleUAVGymEnv(TINY, uav=0, max_cycles=6)
    env.reset(seed=2)
    start = env.par.sim.pos[0].copy()
    for _ in range(6):
        *_, term, trunc, _ = env.step(1)  # fly east; the teammate holds
        if term or trunc:
            break
    assert trunc and not term
    moved = np.linalg.norm((env.par.sim.pos[0] - start)[:, :2], axis=-1)  # climbing aside
    assert moved[0] > 0.3 and moved[1] < 1e-6, moved  # only the controlled UAV flew
    seen: list[set[str]] = []

    def script(obs, par):
        seen.append(set(obs))
        return {"uav_1": 3}

    env = SingleUAVGymEnv(TINY, uav=0, teammates=script, reward="team", max_cycles=3)
    env.reset(seed=2)
    env.step(0)
    assert seen == [{"uav_0", "uav_1"}]
