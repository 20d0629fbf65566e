"""``recon perf`` provider: the safety filter alone (:mod:`toolkit.shield`).

The shielded shipped VDN policy (``reports/checkpoints/vdn_paper_seed0.pt``) flies
``EPISODES`` whole episodes of the paper scenario (3 UAVs); every ``SafetyFilter.filter``
call (all UAVs of one decision step) and every policy ``act`` call is timed on its own, in
the thread's CPU time (``time.thread_time``: on a loaded machine wall time also counts the
time other processes hold the core) and in wall time.

* ``shield_ms_median`` / ``shield_ms_p95`` [target ≤ 2 ms]: one decision step of the filter
  for the team in CPU time, median and 95th percentile over every step of every episode;
* ``shield_wall_ms_median``: the same median in wall time;
* ``shield_qp_share``: fraction of UAV-decisions on which the filter solved its QP (the rest
  already satisfied every barrier and passed without a solve);
* ``shield_to_policy_ratio``: median filter time over median policy time, same run.
"""

from __future__ import annotations

import time

import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

PAPER = shipped_path("scenarios/paper.yaml")
CHECKPOINT = shipped_path("reports/checkpoints/vdn_paper_seed0.pt")
#: Episodes flown (seeds 0..EPISODES-1).
EPISODES = 5


def measure() -> list[Figure]:
    """Time the filter and the policy separately over whole shielded episodes."""
    from toolkit.eval.harness import episode_over
    from toolkit.inform import make_briefing, make_percept
    from toolkit.learn.shielded import ShieldedPolicy
    from toolkit.scenario import load_scenario
    from toolkit.sim.simulation import Simulation

    scenario = load_scenario(PAPER)
    policy = ShieldedPolicy(CHECKPOINT)
    shield_s: list[float] = []
    policy_s: list[float] = []
    wall_s: list[float] = []
    solves = decisions = 0
    warm = Simulation(scenario, 0, log=False)  # compile the kernels before timing
    policy.reset(make_briefing(warm), 0)
    policy.act(make_percept(warm))
    for seed in range(EPISODES):
        sim = Simulation(scenario, seed, log=False)
        policy.reset(make_briefing(sim), seed)
        solver = policy.shield._qp
        calls = {"n": 0}
        inner = solver.solve

        def counted(*args, _inner=inner, _calls=calls):  # count QP solves
            _calls["n"] += 1
            return _inner(*args)

        solver.solve = counted
        while not episode_over(sim):
            percept = make_percept(sim)
            t0 = time.thread_time()
            nominal = super(ShieldedPolicy, policy).act(percept)
            t1, w1 = time.thread_time(), time.perf_counter()
            commands = policy.shield.filter(nominal, percept)
            t2, w2 = time.thread_time(), time.perf_counter()
            policy_s.append(t1 - t0)
            shield_s.append(t2 - t1)
            wall_s.append(w2 - w1)
            decisions += int(np.count_nonzero(percept.alive))
            sim.step(commands)
        solves += calls["n"]
    ms = 1000.0 * np.asarray(shield_s)
    how = (f"SafetyFilter.filter per decision step (3 UAVs), CPU time, shielded shipped VDN "
           f"on paper.yaml, {EPISODES} episodes, {len(ms)} steps")
    return [
        Figure("shield_ms_median", float(np.median(ms)), "ms", how),
        Figure("shield_ms_p95", float(np.percentile(ms, 95)), "ms", how),
        Figure("shield_wall_ms_median", float(np.median(wall_s) * 1000.0), "ms",
               "the same, wall time"),
        Figure("shield_qp_share", solves / max(1, decisions), "fraction",
               "UAV-decisions that needed a QP solve, same run"),
        Figure("shield_to_policy_ratio", float(np.median(shield_s) / np.median(policy_s)),
               "ratio", "median filter CPU time / median policy act CPU time, same run"),
    ]
