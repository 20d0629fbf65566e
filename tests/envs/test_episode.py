"""Episode end (truncation, termination, losses) and bit-for-bit determinism."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.envs import recon_v0
from toolkit.envs.actions import HOLD


def test_truncated_not_terminated_at_400_steps(paper):
    env = recon_v0.parallel_env(scenario=paper)
    env.reset(seed=0)
    assert paper.timing.max_steps == 400
    for k in range(1, 401):
        _, _, term, trunc, _ = env.step({a: HOLD for a in env.agents})
        assert not any(term.values())
        assert all(trunc.values()) == (k == 400) and any(trunc.values()) == (k == 400)
    assert env.agents == []
    with pytest.raises(RuntimeError):
        env.step({})


def test_loss_removes_only_the_lost_uav(hover_env):
    env = hover_env({1: (20.0, 40.4, 5.0)})  # just past the north wall
    _, _, term, trunc, _ = env.step({a: HOLD for a in env.agents})
    assert term == {"uav_0": False, "uav_1": True, "uav_2": False}
    assert not any(trunc.values())
    assert env.agents == ["uav_0", "uav_2"]
    obs, _, _, _, _ = env.step({a: HOLD for a in env.agents})
    assert set(obs) == {"uav_0", "uav_2"}


def test_end_on_loss_ends_the_episode(hover_env, make_variant):
    sc = make_variant("paper.yaml", {"env": {"end_on_loss": True}})
    env = hover_env({1: (20.0, 40.4, 5.0)}, scenario=sc)
    _, _, term, _, _ = env.step({a: HOLD for a in env.agents})
    assert all(term.values()) and env.agents == []


def test_losing_every_uav_terminates(hover_env):
    env = hover_env({0: (-0.5, 20.0, 5.0), 1: (40.5, 20.0, 5.0), 2: (20.0, -0.5, 5.0)})
    _, _, term, trunc, _ = env.step({a: HOLD for a in env.agents})
    assert all(term.values()) and not any(trunc.values())


def _episode(scenario, seed, action_seed):
    env = recon_v0.parallel_env(scenario=scenario)
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    trace = [obs]
    while env.agents:
        acts = {a: int(rng.integers(9)) for a in env.agents}
        out = env.step(acts)
        trace.append(out)
    return trace, env.state()


def _same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, tuple | list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return np.array_equal(a, b)


def test_same_seed_same_episode(tiny_random):
    first, s1 = _episode(tiny_random, seed=7, action_seed=1)
    again, s2 = _episode(tiny_random, seed=7, action_seed=1)
    assert len(first) > 5
    assert _same(first, again) and np.array_equal(s1, s2)
    other, _ = _episode(tiny_random, seed=8, action_seed=1)
    assert not _same(first[0], other[0])  # jitter and the drawn report depend on the seed


def test_reset_without_seed_follows_the_seed_stream(tiny_random):
    a = recon_v0.parallel_env(scenario=tiny_random)
    b = recon_v0.parallel_env(scenario=tiny_random)
    a.reset(seed=3)
    b.reset(seed=3)
    oa, _ = a.reset()
    ob, _ = b.reset()
    assert a.episode_seed == b.episode_seed != 3
    assert _same(oa, ob)
