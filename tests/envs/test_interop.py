"""recon_v0 in other people's tools: pickling, PettingZoo's render / max-cycles / seed tests,
reset infos, lost UAVs kept as black death, and the Gymnasium views (centralised team, one UAV
with scripted teammates)."""

from __future__ import annotations

import copy
import pickle
import types
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import max_cycles_test, parallel_api_test, render_test, seed_test

from toolkit.envs import recon_v0
from toolkit.envs.gym_wrappers import SingleUAVGymEnv, TeamGymEnv
from toolkit.errors import ConfigError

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
        assert reset_infos[agent].pop("alive") is True and step_infos[agent]["alive"] is True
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


WEST, HOLD = 5, 0  # uav_0 flies out of the arena's west side; uav_1 hovers


def fly_out(env, steps: int, dead_actions: int = WEST) -> list:
    """Steps of uav_0 flying west and uav_1 holding (a kept lost UAV gets ``dead_actions``)."""
    env.reset(seed=0)
    out = []
    for _ in range(steps):
        if not env.agents:
            break
        alive = env.sim.alive[0]
        out.append(env.step({a: (WEST if alive[0] else dead_actions) if a == "uav_0" else HOLD
                             for a in env.agents}))
    return out


def test_keep_lost_keeps_a_lost_uav_as_black_death_and_changes_nothing_else(tiny) -> None:
    plain = fly_out(recon_v0.parallel_env(scenario=tiny, max_cycles=20), 20)
    kept = fly_out(recon_v0.parallel_env(scenario=tiny, max_cycles=20, keep_lost=True), 20,
                   dead_actions=3)  # flying north, if it were heard
    assert len(plain) == len(kept) == 20
    lost = next(t for t, step in enumerate(plain) if step[2].get("uav_0"))
    assert 0 < lost < 19 and plain[lost][4]["uav_0"]["r_out"] < 0
    assert plain[lost][4]["uav_0"]["alive"] is False and plain[lost][4]["uav_1"]["alive"]
    for t, (p, k) in enumerate(zip(plain, kept, strict=True)):
        np.testing.assert_array_equal(p[0]["uav_1"], k[0]["uav_1"])  # the teammate's episode
        assert p[1]["uav_1"] == k[1]["uav_1"] and p[4]["uav_1"] == k[4]["uav_1"]
        assert set(k[0]) == {"uav_0", "uav_1"}  # both present on every step
        assert k[2] == {"uav_0": False, "uav_1": False}
        assert k[3] == {"uav_0": t == 19, "uav_1": t == 19}  # uav_0 ends with the others
        if t <= lost:
            np.testing.assert_array_equal(p[0]["uav_0"], k[0]["uav_0"])
            assert p[1]["uav_0"] == k[1]["uav_0"] and p[4]["uav_0"] == k[4]["uav_0"]
        else:
            assert not k[0]["uav_0"].any() and k[1]["uav_0"] == 0.0
            info = dict(k[4]["uav_0"])
            assert info.pop("alive") is False and info.pop("team_reward") == k[1]["uav_1"]
            assert all(v == 0.0 for v in info.values())


def test_keep_lost_passes_pettingzoo_and_pickles(tiny) -> None:
    env = recon_v0.parallel_env(scenario=tiny, max_cycles=20, keep_lost=True)
    parallel_api_test(env, num_cycles=50)
    assert pickle.loads(pickle.dumps(env)).keep_lost is True


def test_keep_lost_must_be_a_bool(tiny) -> None:
    with pytest.raises(ConfigError, match="keep_lost"):
        recon_v0.parallel_env(scenario=tiny, keep_lost="yes")



EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
LEARNING = Path(__file__).resolve().parents[2] / "docs" / "learning.md"


def test_the_docs_show_the_example_recipes_as_they_are() -> None:
    docs = LEARNING.read_text(encoding="utf-8")
    for name in ("sb3_recon_v0.py", "torchrl_recon_v0.py"):
        text = (EXAMPLES / name).read_text(encoding="utf-8")
        assert f"`examples/{name}`" in docs, name
        assert f"```python\n{text}```\n" in docs, f"docs/learning.md differs from {name}"


class _AllOnHigh:
    """Every alive UAV serves the first high-value target (its task input is then 1)."""

    def allocate(self, briefing, percept, seed: int) -> np.ndarray:
        out = np.full(briefing.n_uavs, -1, dtype=np.int64)
        out[np.asarray(percept.alive)] = int(np.flatnonzero(briefing.target_high)[0])
        return out


def test_team_gym_env_takes_an_allocator_as_recon_v0_does() -> None:
    team = TeamGymEnv(allocator=_AllOnHigh())  # paper.yaml: a high-value depot
    par = recon_v0.parallel_env(allocator=_AllOnHigh())
    obs, _ = team.reset(seed=3)
    p_obs, _ = par.reset(seed=3)
    np.testing.assert_array_equal(obs, np.concatenate([p_obs[a] for a in par.agents]))
    fixed, _ = TeamGymEnv().reset(seed=3)
    d = len(obs) // len(par.agents)
    task = np.arange(len(obs)) % d == par.builder.layout["task"].start
    assert obs[task].tolist() == [1.0] * 3 and fixed[task].tolist() != [1.0] * 3
    np.testing.assert_array_equal(obs[~task], fixed[~task])  # and nothing else changed
