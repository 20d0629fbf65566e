"""``recon perf`` provider for the classical baselines: planning, tracking, assignment, pipeline.

Figures (targets from the baselines' issue in brackets):

* ``plan_ms_median`` [≤ 50 ms]: one OMPL query (default planner, simplification and
  shortcutting included) from the paper scenario's first start, at cruise altitude, to each
  target's report, over `PLAN_SEEDS` seeds; ``plan_length_ratio_max`` is the worst ratio of
  the path length to the visibility-graph optimum of the same inflated map [≤ 1.05].
* ``track_ms_median`` [≤ 5 ms]: one MPC solve for one UAV while it flies a 30 m straight
  line at 5 m/s in the shared simulation (obstacle-free copy of the paper scenario);
  ``track_rms_m`` [≤ 0.3 m] the position error there, ``track_turn_rms_m`` on a right-angle
  turn.
* ``assign_ms_median`` [≤ 100 ms]: exact allocation for N = 10, M = 20 (4 high-value
  targets needing 2 UAVs), `ASSIGN_INSTANCES` random instances, ``weighted`` objective
  (``assign_maxmin_ms_median`` for the two-stage max-min objective).
* ``pipeline_success_10_seeds`` [1.0]: fraction of 10 seeds on which the pipeline detects
  every target of ``scenarios/paper.yaml`` with no UAV lost, over full episodes.
* ``pipeline_swarm10_decision_ms_mean`` [≤ 50 ms] and ``…_p95``: wall time of one
  ``act`` (all 10 UAVs: task updates, re-planning, one MPC solve each) on
  ``scenarios/swarm10.yaml``, seed 0, over its first `SWARM_STEPS` decision steps;
  ``pipeline_swarm10_decision_cpu_ms_mean``, ``…_p95`` and ``…_max``: the CPU time of the
  same calls (this process's, one core), which a loaded machine inflates far less than wall
  time: wall time is CPU time plus the time other processes held the core.
  ``pipeline_swarm10_belief_…`` [≤ 50 ms]: the same with the belief-driven search forced
  (``search_strategy: belief``): belief updates, leg choices and their transits included.
"""

from __future__ import annotations

import time

import numpy as np
import yaml

from baselines.assignment import AssignmentProblem, solve_assignment
from baselines.paths import PlannerConfig, PlanningSpace, plan_path
from baselines.pipeline import ClassicalPipeline
from baselines.tracking_run import fly_reference
from baselines.visgraph import band_is_prismatic, shortest_path_2d, world_polygons
from toolkit.inform import make_briefing, make_percept
from toolkit.perf import Figure
from toolkit.resources import shipped_path
from toolkit.scenario import Scenario, load_scenario, scenario_from_dict
from toolkit.sim.quadrotor import for_preset
from toolkit.sim.simulation import Simulation
from toolkit.sim.world import World

PAPER = shipped_path("scenarios/paper.yaml")
#: Seeds per planning query.
PLAN_SEEDS = 10
#: Random assignment instances timed.
ASSIGN_INSTANCES = 20
#: Seeds of the pipeline success figure.
PIPELINE_SEEDS = 10
#: Decision steps timed on the swarm scenario.
SWARM_STEPS = 100
SWARM = PAPER.parent / "swarm10.yaml"


def _plan_figures(scenario: Scenario) -> list[Figure]:
    world = World(scenario)
    cfg = PlannerConfig()
    radius = for_preset(scenario.uavs.airframe).collision_radius
    alt = scenario.uavs.cruise_altitude
    reports = np.array([t.report.position or t.position for t in scenario.targets], float)
    start = np.array([*scenario.start_positions[0, :2], alt])
    times, ratios = [], []
    for j in range(len(reports)):
        others = np.array(
            [[*reports[k, :2], t.threat_radius] for k, t in enumerate(scenario.targets) if k != j]
        )
        space = PlanningSpace.build(world, radius, alt, cfg, others)
        goal = np.array([*reports[j, :2], alt])
        w = space.world
        lo, hi = space.bounds[2]
        optimum = np.nan
        if band_is_prismatic(w.boxes, w.cylinders, lo, hi):
            polys = world_polygons(w.boxes, w.cylinders, lo, hi, space.keepouts)
            optimum, _ = shortest_path_2d(start, goal, polys)
        for seed in range(1, PLAN_SEEDS + 1):
            path = plan_path(space, start, goal, cfg, seed)
            times.append(path.solve_s)
            ratios.append(path.length / optimum)
    how = (
        f"OMPL {cfg.planner}, {cfg.check_budget} validity checks + PathSimplifier + shortcut, "
        f"paper.yaml start 0 → each report at {alt} m, {PLAN_SEEDS} seeds each"
    )
    return [
        Figure("plan_ms_median", 1000.0 * float(np.median(times)), "ms", how),
        Figure(
            "plan_length_ratio_max",
            float(np.nanmax(ratios)),
            "-",
            how + "; length / visibility-graph optimum (32-gon cylinders, threat discs)",
        ),
    ]


def _open_scenario() -> Scenario:
    data = yaml.safe_load(PAPER.read_text())
    data["obstacles"] = []
    return scenario_from_dict(data, PAPER)


def _track_figures() -> list[Figure]:
    scenario = _open_scenario()
    line = np.array([[5.0, 20.0, 5.0], [35.0, 20.0, 5.0]])
    turn = np.array([[5.0, 10.0, 5.0], [22.0, 10.0, 5.0], [22.0, 32.0, 5.0]])
    straight = fly_reference(scenario, line)
    times, rms = straight.solve_s, straight.rms
    rms_turn = fly_reference(scenario, turn).rms
    how = (
        "CasADi sqpmethod/qrqp NMPC, 15 steps x 0.1 s, ATTITUDE commands into the shared "
        "Simulation (paper.yaml without obstacles), 30 m line from hover, 5 m/s cruise"
    )
    return [
        Figure("track_ms_median", 1000.0 * float(np.median(times)), "ms", how),
        Figure("track_rms_m", rms, "m", how + "; RMS position error vs the reference"),
        Figure(
            "track_turn_rms_m", rms_turn, "m", how.replace("30 m line", "17 m + 22 m right turn")
        ),
    ]


def _assign_figures() -> list[Figure]:
    rng = np.random.default_rng(0)
    n, m = 10, 20
    out = []
    for objective in ("weighted", "maxmin"):
        times = []
        for _ in range(ASSIGN_INSTANCES):
            high = np.zeros(m, bool)
            high[:4] = True
            problem = AssignmentProblem(
                gain=rng.uniform(0.0, 1.0, (n, m)),
                cost=rng.uniform(20.0, 120.0, (n, m)),
                value=np.where(high, 10.0, rng.integers(1, 6, m).astype(float)),
                required=np.where(high, 2, 1),
                high=high,
            )
            t0 = time.perf_counter()
            solve_assignment(problem, objective, 0.01)  # type: ignore[arg-type]
            times.append(time.perf_counter() - t0)
        name = "assign_ms_median" if objective == "weighted" else "assign_maxmin_ms_median"
        how = (
            f"cvxpy + HiGHS MILP, N={n} UAVs, M={m} targets (4 high needing 2 UAVs), "
            f"{objective} objective, {ASSIGN_INSTANCES} random instances, problem built once "
            "with Parameters and re-solved (first solve includes the build)"
        )
        out.append(Figure(name, 1000.0 * float(np.median(times)), "ms", how))
    return out


def _pipeline_figure(scenario: Scenario) -> list[Figure]:
    ok = 0
    failures = 0
    rescues = 0
    for seed in range(PIPELINE_SEEDS):
        sim = Simulation(scenario, seed=seed, log=False)
        pipe = ClassicalPipeline()
        pipe.reset(make_briefing(sim), seed)
        for _ in range(scenario.timing.max_steps):
            sim.step(pipe.act(make_percept(sim)))
        ok += int(bool(sim.detected.all() and sim.alive.all()))
        failures += int(pipe.tracker.failures.sum())
        rescues += int(pipe.tracker.rescues.sum())
    how = (
        f"ClassicalPipeline on scenarios/paper.yaml, seeds 0-{PIPELINE_SEEDS - 1}, full "
        f"{scenario.timing.max_steps}-step episodes; success = every target detected and no "
        f"UAV lost (collision or bounds); over all runs {rescues} MPC rescue solves and "
        f"{failures} braking fallbacks. The "
        "paper scenario fixes its reports and has no start jitter, so seeds vary OMPL only"
    )
    return [Figure("pipeline_success_10_seeds", ok / PIPELINE_SEEDS, "fraction", how)]


def _time_swarm(strategy: str) -> tuple[list[float], list[float], Scenario]:
    """Wall and CPU ms of each ``act`` on swarm10 with the given search strategy."""
    scenario = load_scenario(SWARM)
    sim = Simulation(scenario, seed=0, log=False)
    pipe = ClassicalPipeline(search_strategy=strategy)
    pipe.reset(make_briefing(sim), 0)
    times, cpu = [], []
    for _ in range(SWARM_STEPS):
        percept = make_percept(sim)
        start, cpu_start = time.perf_counter(), time.process_time()
        commands = pipe.act(percept)
        times.append(1000.0 * (time.perf_counter() - start))
        cpu.append(1000.0 * (time.process_time() - cpu_start))
        sim.step(commands)
    return times, cpu, scenario


def _swarm_figures() -> list[Figure]:
    times, cpu, scenario = _time_swarm("auto")
    how = (f"ClassicalPipeline.act on scenarios/swarm10.yaml ({scenario.n_uavs} UAVs), seed 0, "
           f"decision steps 0-{SWARM_STEPS - 1}, one process; the decision period is "
           f"{1000.0 * scenario.timing.decision_dt:.0f} ms")
    cpu_how = how + "; CPU time of the process (one core), not wall time"
    b_times, b_cpu, _ = _time_swarm("belief")
    b_how = how.replace("ClassicalPipeline.act", "ClassicalPipeline(search_strategy=belief).act")
    return [Figure("pipeline_swarm10_decision_ms_mean", float(np.mean(times)), "ms", how),
            Figure("pipeline_swarm10_decision_ms_p95", float(np.percentile(times, 95)), "ms",
                   how),
            Figure("pipeline_swarm10_decision_cpu_ms_mean", float(np.mean(cpu)), "ms", cpu_how),
            Figure("pipeline_swarm10_decision_cpu_ms_p95", float(np.percentile(cpu, 95)), "ms",
                   cpu_how),
            Figure("pipeline_swarm10_decision_cpu_ms_max", float(np.max(cpu)), "ms", cpu_how),
            Figure("pipeline_swarm10_belief_decision_ms_mean", float(np.mean(b_times)), "ms",
                   b_how),
            Figure("pipeline_swarm10_belief_decision_cpu_ms_mean", float(np.mean(b_cpu)), "ms",
                   b_how + "; CPU time of the process (one core), not wall time"),
            Figure("pipeline_swarm10_belief_decision_cpu_ms_p95", float(np.percentile(b_cpu, 95)),
                   "ms", b_how + "; CPU time of the process (one core), not wall time")]


def measure() -> list[Figure]:
    """Run every baselines figure (about a minute on one core)."""
    scenario = load_scenario(PAPER)
    return (
        _plan_figures(scenario) + _track_figures() + _assign_figures() + _pipeline_figure(scenario)
        + _swarm_figures()
    )
