"""The envs' ``allocator`` option: per-copy task flags in the observations, the state and
r_priority, solved at each episode start and after a loss or a detection only."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.allocation import AllocationEvents, CopyAllocationEvents, load_allocator
from toolkit.envs import recon_v0
from toolkit.envs.actions import HOLD
from toolkit.envs.reward import compute_rewards, snapshot
from toolkit.envs.vector import ReconVectorEnv
from toolkit.errors import ConfigError
from toolkit.knowledge import Percept

DEPOT, DEPOT_REPORT = (27.0, 28.0), (27.5, 28.5)
VEHICLE, VEHICLE_REPORT = (30.0, 12.0), (29.5, 12.6)
PARK = ((5.0, 35.0, 5.0), (10.0, 35.0, 5.0), (15.0, 35.0, 5.0))  # as conftest's: far from all


class ToHigh:
    """Every alive UAV serves the first high-value target (else target 0); records each
    call."""

    def __init__(self) -> None:
        self.calls: list[tuple[int, int, np.ndarray, np.ndarray]] = []

    def allocate(self, briefing, percept: Percept, seed: int) -> np.ndarray:
        self.calls.append((seed, percept.step, np.array(percept.alive),
                           np.array(percept.detected)))
        out = np.full(briefing.n_uavs, -1, dtype=np.int64)
        high = np.flatnonzero(briefing.target_high)
        out[np.asarray(percept.alive)] = int(high[0]) if len(high) else 0
        return out


def _task_inputs(env, obs: np.ndarray) -> np.ndarray:
    return obs[..., env.builder.layout["task"].start]


def _state_tasks(env, state: np.ndarray) -> np.ndarray:
    n = env.n_agents
    return state[..., env.builder.state_layout["uavs"]].reshape(*state.shape[:-1], n, 14)[..., 13]


def test_the_allocation_sets_every_copys_task_input_and_state_flags(paper):
    fixed = ReconVectorEnv(paper, 2, seed=0)
    obs, state, _ = fixed.reset()
    assert _task_inputs(fixed, obs).tolist() == [[1, 1, 0]] * 2  # the start-order split
    env = ReconVectorEnv(paper, 2, seed=0, allocator=ToHigh())
    obs, state, _ = env.reset()
    assert (_task_inputs(env, obs) == 1.0).all() and (_state_tasks(env, state) == 1.0).all()
    assert env.allocation.flags.all()
    for _ in range(3):
        obs, state, *_ = env.step(np.full((2, 3), HOLD))
        assert (_task_inputs(env, obs) == 1.0).all() and (_state_tasks(env, state) == 1.0).all()
    # everything else in the observation is the fixed env's
    part = np.ones(env.obs_dim, bool)
    part[env.builder.layout["task"]] = False
    obs_fixed, *_ = fixed.step(np.full((2, 3), HOLD))
    for _ in range(2):
        obs_fixed, *_ = fixed.step(np.full((2, 3), HOLD))
    np.testing.assert_array_equal(obs[..., part], obs_fixed[..., part])


def test_r_priority_follows_the_allocated_group(paper):
    def priority_of_uav2(allocator):
        env = recon_v0.parallel_env(scenario=paper, allocator=allocator)
        env.reset(seed=0)
        for i in range(3):
            env.sim.place_uav(0, i, PARK[i])
        start = np.array([20.0, 5.0, 5.0])
        env.sim.place_uav(0, 2, start)
        prev = snapshot(env.sim)
        d = np.subtract(DEPOT_REPORT, start[:2])
        env.sim.place_uav(0, 2, (*(start[:2] + 0.25 * d / np.linalg.norm(d)), 5.0))
        return compute_rewards(env.sim, prev, ctx=env.reward_ctx)[1]["priority"][0, 2], env

    step = 5.0 * 0.1  # cruise speed × decision period
    start = np.array([20.0, 5.0])
    end = start + 0.25 * np.subtract(DEPOT_REPORT, start) / np.linalg.norm(
        np.subtract(DEPOT_REPORT, start))
    to_vehicle = np.linalg.norm(start - VEHICLE_REPORT) - np.linalg.norm(end - VEHICLE_REPORT)
    fixed, env = priority_of_uav2(None)
    # low-value group: progress measured to the vehicle, value share 1/10
    assert fixed == pytest.approx(0.1 * to_vehicle / step)
    assert env.reward_ctx.group[2].tolist() == [False, True]
    allocated, env = priority_of_uav2(ToHigh())
    assert allocated == pytest.approx(0.25 / step)  # towards the depot, value share 1
    assert env.reward_ctx.group.tolist() == [[[True, False]] * 3]


def test_solved_again_per_copy_after_a_loss_or_a_detection_and_not_otherwise(paper):
    stub = ToHigh()
    env = ReconVectorEnv(paper, 2, seed=4, allocator=stub)
    env.reset()
    for b in range(2):
        for i in range(3):
            env.sim.place_uav(b, i, PARK[i])
    hold = np.full((2, 3), HOLD)
    assert [c[:2] for c in stub.calls] == [(4, 0), (5, 0)]  # each copy's episode seed
    for _ in range(4):
        env.step(hold)
    assert env.allocation.calls.tolist() == [1, 1]
    env.sim.place_uav(1, 0, (-5.0, 20.0, 5.0))  # copy 1 loses UAV 0 on the next step
    env.step(hold)
    assert env.allocation.calls.tolist() == [1, 2]
    seed, step, alive, _ = stub.calls[-1]
    assert (seed, step, alive.tolist()) == (5, 5, [False, True, True])
    env.sim.place_uav(0, 1, (*DEPOT, 5.0))  # copy 0 detects the depot
    env.step(hold)
    assert env.allocation.calls.tolist() == [2, 2]
    assert stub.calls[-1][0] == 4 and stub.calls[-1][3].tolist() == [True, False]
    for _ in range(3):
        env.step(hold)
    assert env.allocation.calls.tolist() == [2, 2]
    env.sim.place_uav(0, 2, (*VEHICLE, 5.0))  # the last target: nothing left to allocate
    *_, term, _, info = env.step(hold)
    assert term.tolist() == [True, False] and env.allocation.calls.tolist() == [2, 2]
    assert len(stub.calls) == 4


def test_the_single_env_solves_again_after_a_loss(paper):
    stub = ToHigh()
    env = recon_v0.parallel_env(scenario=paper, allocator=stub)
    env.reset(seed=9)
    hold = {a: HOLD for a in env.possible_agents}
    env.step(hold)
    assert env.allocation.calls.tolist() == [1] and stub.calls[0][:2] == (9, 0)
    env.sim.place_uav(0, 1, (-5.0, 20.0, 5.0))
    obs, *_ = env.step(hold)
    assert env.allocation.calls.tolist() == [2] and stub.calls[1][2].tolist() == [
        True, False, True]
    task = env.builder.layout["task"].start
    assert obs["uav_0"][task] == obs["uav_2"][task] == 1.0 and env.state()[13 + 14 * 2] == 1.0


def test_a_new_episode_solves_its_first_allocation(tiny_random):
    stub = ToHigh()
    env = ReconVectorEnv(tiny_random, 2, seed=0, reset_mode="auto", allocator=stub)
    env.reset()
    rng = np.random.default_rng(1)
    resets = 0
    for _ in range(2 * tiny_random.timing.max_steps):
        before = len(stub.calls)
        *_, info = env.step(rng.integers(0, 9, size=(2, 2)))
        new = [c[:2] for c in stub.calls[before:]]
        for b in np.flatnonzero(info["reset"]).tolist():
            resets += 1
            assert (env.episode_seeds[b], 0) in new
            assert env.allocation.calls[b] == 1
    assert resets >= 2


def test_copy_events_answer_as_one_event_watcher_per_copy(paper):
    env = ReconVectorEnv(paper, 3, seed=0)
    env.reset()
    from toolkit.inform import make_batch_percept, make_percept

    single = [AllocationEvents(make_percept(env.sim, b)) for b in range(3)]
    batch = make_batch_percept(env.sim)
    events = CopyAllocationEvents(batch.alive, batch.detected)
    rng = np.random.default_rng(0)
    fired = 0
    for t in range(40):
        if t == 5:
            env.sim.place_uav(1, 0, (*DEPOT, 5.0))
        if t == 9:
            env.sim.place_uav(2, 1, (-5.0, 20.0, 5.0))
        env.step(rng.integers(0, 9, size=(3, 3)))
        batch = make_batch_percept(env.sim)
        got = events.changed(batch.alive, batch.detected)
        want = [w.changed(make_percept(env.sim, b)) for b, w in enumerate(single)]
        assert got.tolist() == want
        fired += sum(want)
    assert fired >= 2


def test_load_allocator_names_the_field_in_one_line():
    assert type(load_allocator("baselines.hybrid:MilpAllocator")).__name__ == "MilpAllocator"
    for spec, reason in (("nocolon", "expected module:Class"),
                         ("no_such_module_xyz:A", "cannot import module"),
                         ("toolkit.allocation:Missing", "has no 'Missing'"),
                         ("toolkit.allocation:AllocationEvents", "cannot be built"),
                         ("toolkit.errors:ReconError", "is not an Allocator")):
        with pytest.raises(ConfigError) as err:
            load_allocator(spec, "run.yaml")
        text = str(err.value)
        assert text.startswith("run.yaml: allocator: ") and reason in text and "\n" not in text
