"""Run one episode of one method on one scenario and score it.

The harness is the same loop for every method: build the simulation, ``reset`` the
controller with the episode's :class:`~toolkit.knowledge.Briefing`, then ``act`` on each
step's :class:`~toolkit.knowledge.Percept` → ``sim.step`` until :mod:`toolkit.rules` says
the episode is over, timing each decision (wall time, and the CPU time of the slowest
one) and summing the shared team reward, and finally
score the log with :func:`toolkit.eval.metrics.episode_metrics`. A method never receives
the simulation itself.
"""

from __future__ import annotations

import atexit
import gc
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from toolkit.controller import Controller
from toolkit.errors import ReconError
from toolkit.eval.guest import GuestError, call_guest, checked_commands, one_line
from toolkit.eval.metrics import STAT_COLUMNS, episode_metrics
from toolkit.eval.validity import mark_row
from toolkit.rules import EpisodeRules

if TYPE_CHECKING:
    from toolkit.scenario import Scenario
    from toolkit.sim.log import EpisodeLog
    from toolkit.sim.simulation import Simulation


@dataclass
class EpisodeResult:
    """One scored episode: its ``results.csv`` row and its log."""

    row: dict[str, Any]
    log: EpisodeLog


def as_scenario(scenario: Scenario | str | Path) -> Scenario:
    """Return ``scenario`` itself, or load it from a file path."""
    if isinstance(scenario, (str, Path)):
        from toolkit.scenario import load_scenario

        return load_scenario(scenario)
    return scenario


def episode_over(sim: Simulation) -> bool:
    """Whether ``sim``'s episode is over by :class:`toolkit.rules.EpisodeRules`."""
    rules = EpisodeRules.of(sim.scenario)
    return bool(rules.over(sim.detected, sim.alive, int(sim.step_count)))


class TeamReturn:
    """Sums the env's shared reward (``compute_rewards``) over decision steps and UAVs."""

    def __init__(self, sim: Simulation) -> None:
        from toolkit.envs.reward import RewardContext, snapshot

        self._ctx = RewardContext.from_scenario(sim.scenario)
        self._snapshot = snapshot
        self._prev = snapshot(sim)
        self.total = 0.0

    def update(self, sim: Simulation) -> None:
        """Add the rewards of the decision period that just ended."""
        from toolkit.envs.reward import compute_rewards

        rewards, _ = compute_rewards(sim, self._prev, ctx=self._ctx)
        self.total += float(np.sum(rewards))
        self._prev = self._snapshot(sim)


def run_episode(
    scenario: Scenario | str | Path,
    method: str | Controller,
    seed: int,
    *,
    label: str | None = None,
) -> EpisodeResult:
    """Run one episode of ``method`` (a registry spec or a controller) and score it.

    ``label`` is the ``method`` column (default: the spec's name or the controller's name).
    A method that raises, exits or sends unusable commands ends the episode early: its row
    is marked ``failed`` with the reason (:mod:`toolkit.eval.guest`); a metric that is not
    finite is left empty and the row marked ``invalid`` (:mod:`toolkit.eval.validity`).
    """
    from toolkit.methods import make_method, parse_spec
    from toolkit.sim.simulation import Simulation

    scen = as_scenario(scenario)
    name = parse_spec(method)[0] if isinstance(method, str) else method.name
    sim = Simulation(scen, seed, log=True)
    team = TeamReturn(sim)
    timer = {"setup_s": math.nan, "decision_s": 0.0, "decision_cpu_max": 0.0}
    steps, failure, counts = 0, "", {}
    try:
        controller = (call_guest("building the method", make_method, method)
                      if isinstance(method, str) else method)
        steps = _fly(sim, controller, seed, team, timer)
        counts = call_guest("stats", _stats, controller)
    except GuestError as exc:
        failure = exc.reason
        steps = int(sim.step_count)
    row = episode_metrics(
        sim.log,
        scenario=scen.name,
        method=label or name,
        seed=seed,
        steps=steps,
        team_return=team.total,
        decision_ms_mean=1000.0 * timer["decision_s"] / steps if steps else float("nan"),
        decision_cpu_ms_max=1000.0 * timer["decision_cpu_max"] if steps else float("nan"),
        setup_ms=1000.0 * timer["setup_s"],
        **{c: int(counts.get(c, 0)) for c in STAT_COLUMNS},
    )
    return EpisodeResult(row=mark_row(row, failure), log=sim.log)


def _stats(controller: Controller) -> dict[str, Any]:
    """The controller's optional ``stats()`` counts."""
    stats = getattr(controller, "stats", None)
    return dict(stats()) if callable(stats) else {}


_frozen = False


def freeze_long_lived_objects() -> None:
    """Once per process, before its first episode: collect, then move every object alive
    now (the imported libraries: torch, pandas, scipy, the planners' bindings) out of the
    cyclic garbage collector's reach (`gc.freeze`), and give them back to it at exit
    (`gc.unfreeze`, so that the final collection frees them and nanobind finds no live
    instance to warn about). Otherwise a full collection walks them all, and in a process
    that had imported the CLI's libraries one that fell inside a decision of the pipeline
    doubled it (409 ms of CPU against 175 ms without). Reference counting still frees the
    frozen objects, and what the episodes create is collected as before; no value depends
    on it, only where the collector's pauses fall."""
    global _frozen
    if _frozen:
        return
    _frozen = True
    gc.collect()
    gc.freeze()
    atexit.register(gc.unfreeze)


def _fly(sim: Simulation, controller: Controller, seed: int, team: TeamReturn,
         timer: dict[str, float]) -> int:
    """Fly the episode: reset, then act → checked commands → step until it is over; return
    the decision steps taken. Raises GuestError when the method misbehaves or the
    simulation cannot go on."""
    from toolkit.inform import make_briefing, make_percept

    freeze_long_lived_objects()
    briefing = make_briefing(sim)
    start = time.perf_counter()
    call_guest("reset", controller.reset, briefing, seed)
    timer["setup_s"] = time.perf_counter() - start
    steps = 0
    while not episode_over(sim):
        percept = make_percept(sim)
        start, cpu_start = time.perf_counter(), time.process_time()
        answer = call_guest("act", controller.act, percept)
        timer["decision_s"] += time.perf_counter() - start
        timer["decision_cpu_max"] = max(timer["decision_cpu_max"],
                                        time.process_time() - cpu_start)
        commands = checked_commands(answer, sim.n_uavs)
        try:
            sim.step(commands)
            team.update(sim)
        except ReconError:
            raise
        except Exception as exc:  # values the simulation cannot integrate end the episode
            raise GuestError(one_line(f"the simulation raised {type(exc).__name__}: {exc}")
                              ) from None
        steps += 1
    return steps


def unrun_row(scenario: Scenario | str | Path, label: str, seed: int, reason: str
              ) -> dict[str, Any]:
    """The ``failed`` row of an episode that could not be run at all (its worker process
    died): the world at take-off, scored, with ``reason``."""
    from toolkit.sim.simulation import Simulation

    scen = as_scenario(scenario)
    sim = Simulation(scen, seed, log=True)
    row = episode_metrics(sim.log, scenario=scen.name, method=label, seed=seed, steps=0,
                          team_return=0.0, decision_ms_mean=math.nan)
    return mark_row(row, reason)
