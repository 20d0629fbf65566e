"""Episode metrics: the only place that scores, identical for every method.

Every number comes from the :class:`~toolkit.sim.log.EpisodeLog` the simulation wrote (its
final summaries and its decimated trajectories), plus what only the harness knows (decision
steps taken, team return, decision times, the controller's counters). A method cannot
influence how it is scored.

Definitions (one row of ``results.csv`` per episode):

- ``coverage``: fraction of the arena's coverage-grid cells whose centre lay inside at least
  one alive UAV's camera footprint at some sensor tick (``coverage_bits != 0``). Every grid
  cell counts, including cells under obstacles.
- ``redundant_coverage``: among the cells seen at least once, the fraction seen by two or
  more distinct UAVs (popcount of ``coverage_bits`` >= 2); 0 when no cell was seen. It
  measures wasted overlap between teammates, not a UAV re-flying its own track.
- ``targets_detected`` / ``high_detected`` / ``low_detected``: targets with a finite
  detection time, in total and per value class; ``*_total`` the counts in the scenario.
- ``value_detected``: value-weighted fraction, ``sum(value[detected]) / sum(value)``.
- ``time_to_first_detection_s``: earliest detection time (empty when none detected).
- ``time_to_all_detected_s``: time the last target was detected, empty unless all were.
- ``energy_J``: electrical/mechanical energy summed over the team (J).
- ``path_length_m``: distance flown summed over the team (m).
- ``collisions``: UAVs that collided with an obstacle, the ground after take-off or a teammate.
- ``out_of_bounds``: UAVs that left the arena bounds at least once.
- ``min_separation_m``: smallest distance between two UAVs over the episode (empty for one UAV).
- ``threat_exposure_s``: UAV-seconds spent inside targets' threat zones, summed over the team.
- ``team_return``: undiscounted sum over decision steps and UAVs of the shared reward
  (``toolkit.envs.reward.compute_rewards``), the same scale for learned and classical methods.
- ``decision_ms_mean``: mean wall time of one ``Controller.act`` call (ms), all UAVs at once.
- ``decision_cpu_ms_max``: the most CPU time (``time.process_time``, ms) one ``act`` call
  took: a diagnostic of the slowest decision that a loaded machine does not inflate (a
  method's budgets are counted in work, never in time).
- ``setup_ms``: wall time of ``Controller.reset`` (ms): a planner's allocation and path
  planning before take-off (building the method, e.g. loading a network, is not counted).
- ``fallbacks``: decisions on which the method fell back to a safe command because its own
  computation failed (the classical pipeline's MPC braking fallback), from the controller's
  optional ``stats()["fallbacks"]``; 0 for methods that have none.
- ``interventions``: UAV-decisions on which a safety filter (:mod:`toolkit.shield`) changed
  the method's command, from ``stats()["interventions"]``; 0 for methods without one.
- ``brakes``: UAV-decisions on which the safety filter found no safe command (its QP was
  infeasible) and braked, from ``stats()["brakes"]``; 0 for methods without one.
- ``rescues``: solves of the classical pipeline's MPC that needed its longer, cold-started
  rescue solve, because the warm-started one failed or the UAV's last solve fell back to
  braking (``stats()["rescues"]``); 0 for methods without one.
- ``clock_stops``: planner attempts a wall-clock cap ended before their work budget
  (``stats()["clock_stops"]``): always 0 unless a real-time mode is switched on; above 0 the
  episode depends on the machine's load and the report warns.
- ``success``: 1 when every target was detected **and** no UAV collided, left the bounds or
  was lost (not alive at the end of the episode); else 0 (:func:`toolkit.rules.success`,
  the notion model selection in training uses too).
"""

from __future__ import annotations

import math
from typing import Any, Literal, Protocol

import numpy as np

from toolkit.rules import success as rules_success

#: Columns of ``results.csv``, in order.
COLUMNS: tuple[str, ...] = (
    "scenario",
    "method",
    "seed",
    "steps",
    "sim_time_s",
    "coverage",
    "redundant_coverage",
    "targets_detected",
    "targets_total",
    "high_detected",
    "high_total",
    "low_detected",
    "low_total",
    "value_detected",
    "time_to_first_detection_s",
    "time_to_all_detected_s",
    "energy_J",
    "path_length_m",
    "collisions",
    "out_of_bounds",
    "min_separation_m",
    "threat_exposure_s",
    "team_return",
    "decision_ms_mean",
    "decision_cpu_ms_max",
    "setup_ms",
    "fallbacks",
    "interventions",
    "brakes",
    "rescues",
    "clock_stops",
    "success",
    "status",
    "reason",
)

#: Columns that say whether the row can be trusted, not what it scored: ``status`` is
#: ``ok``, ``invalid`` (a metric was not finite and is left empty) or ``failed`` (the
#: method raised, exited or sent unusable commands; the row scores the episode up to
#: there, with ``success`` 0); ``reason`` says why (empty when ok).
STATUS_COLUMNS: tuple[str, ...] = ("status", "reason")

#: Columns whose cells are text.
TEXT_COLUMNS: frozenset[str] = frozenset({"scenario", "method", *STATUS_COLUMNS})

#: Columns read from the controller's optional ``stats()`` (0 where it has no such entry).
STAT_COLUMNS: tuple[str, ...] = ("fallbacks", "interventions", "brakes", "rescues",
                                 "clock_stops")

#: Columns that identify an episode rather than score it.
KEY_COLUMNS: tuple[str, ...] = ("scenario", "method", "seed")

#: Columns that depend on wall-clock time and so differ between otherwise identical runs.
TIMING_COLUMNS: tuple[str, ...] = ("decision_ms_mean", "decision_cpu_ms_max", "setup_ms")

Direction = Literal["higher", "lower", "none"]

#: Which direction is better for each scored column ("none": descriptive, not ranked).
DIRECTIONS: dict[str, Direction] = {
    "steps": "none",
    "sim_time_s": "none",
    "coverage": "higher",
    "redundant_coverage": "lower",
    "targets_detected": "higher",
    "targets_total": "none",
    "high_detected": "higher",
    "high_total": "none",
    "low_detected": "higher",
    "low_total": "none",
    "value_detected": "higher",
    "time_to_first_detection_s": "lower",
    "time_to_all_detected_s": "lower",
    "energy_J": "lower",
    "path_length_m": "lower",
    "collisions": "lower",
    "out_of_bounds": "lower",
    "min_separation_m": "higher",
    "threat_exposure_s": "lower",
    "team_return": "higher",
    "decision_ms_mean": "lower",
    "decision_cpu_ms_max": "lower",
    "setup_ms": "lower",
    "fallbacks": "lower",
    "interventions": "lower",
    "brakes": "lower",
    "rescues": "lower",
    "clock_stops": "lower",
    "success": "higher",
}

#: Integer-valued columns (written without a decimal point).
INTEGER_COLUMNS: frozenset[str] = frozenset(
    {
        "seed",
        "steps",
        "targets_detected",
        "targets_total",
        "high_detected",
        "high_total",
        "low_detected",
        "low_total",
        "collisions",
        "out_of_bounds",
        "fallbacks",
        "interventions",
        "brakes",
        "rescues",
        "clock_stops",
        "success",
    }
)


class _Log(Protocol):
    """The part of ``EpisodeLog`` that scoring reads."""

    t: np.ndarray
    alive: np.ndarray
    coverage_bits: np.ndarray
    detect_time: np.ndarray
    target_value: np.ndarray
    target_high: np.ndarray
    energy_final: np.ndarray
    path_length: np.ndarray
    collided: np.ndarray
    out_of_bounds: np.ndarray
    min_separation: float
    threat_exposure: np.ndarray


def popcount(bits: np.ndarray) -> np.ndarray:
    """Number of set bits of each int64 entry (how many distinct UAVs saw each cell)."""
    b = np.asarray(bits, dtype=np.int64).view(np.uint64)
    return np.bitwise_count(b).astype(np.int64)


def coverage_fractions(coverage_bits: np.ndarray) -> tuple[float, float]:
    """Return ``(coverage, redundant_coverage)`` of a coverage-bit grid (see module doc)."""
    counts = popcount(coverage_bits)
    seen = int(np.count_nonzero(counts >= 1))
    total = counts.size
    coverage = seen / total if total else 0.0
    redundant = int(np.count_nonzero(counts >= 2)) / seen if seen else 0.0
    return coverage, redundant


def _optional(value: float) -> float:
    """NaN for "no value" (written as an empty cell), else the float."""
    return float(value) if math.isfinite(value) else math.nan


def episode_metrics(
    log: _Log,
    *,
    scenario: str,
    method: str,
    seed: int,
    steps: int,
    team_return: float,
    decision_ms_mean: float,
    decision_cpu_ms_max: float = math.nan,
    setup_ms: float = math.nan,
    fallbacks: int = 0,
    interventions: int = 0,
    brakes: int = 0,
    rescues: int = 0,
    clock_stops: int = 0,
) -> dict[str, Any]:
    """Score one episode: a dict with exactly :data:`COLUMNS` as keys (module doc defines each).

    ``steps``, ``team_return``, ``decision_ms_mean``, ``decision_cpu_ms_max``, ``setup_ms``
    and the :data:`STAT_COLUMNS` come from the harness, which also sets
    :data:`STATUS_COLUMNS`;
    all else is read from ``log``. Missing values (no detection, one UAV) are NaN.
    """
    detect_time = np.asarray(log.detect_time, dtype=np.float64)
    detected = np.isfinite(detect_time)
    high = np.asarray(log.target_high, dtype=bool)
    value = np.asarray(log.target_value, dtype=np.float64)
    n_targets = int(detect_time.size)
    total_value = float(value.sum())
    coverage, redundant = coverage_fractions(log.coverage_bits)

    collided = np.asarray(log.collided, dtype=bool)
    left = np.asarray(log.out_of_bounds, dtype=bool)
    alive_end = np.asarray(log.alive, dtype=bool)[-1]
    all_found = bool(detected.all())
    success = bool(rules_success(detected, alive_end, collided, left))

    t = np.asarray(log.t, dtype=np.float64)
    n_uavs = int(np.asarray(log.path_length).size)
    min_sep = float(log.min_separation) if n_uavs > 1 else math.nan

    return {
        "scenario": scenario,
        "method": method,
        "seed": int(seed),
        "steps": int(steps),
        "sim_time_s": float(t[-1]) if t.size else 0.0,
        "coverage": coverage,
        "redundant_coverage": redundant,
        "targets_detected": int(detected.sum()),
        "targets_total": n_targets,
        "high_detected": int((detected & high).sum()),
        "high_total": int(high.sum()),
        "low_detected": int((detected & ~high).sum()),
        "low_total": int((~high).sum()),
        "value_detected": float(value[detected].sum() / total_value) if total_value else 0.0,
        "time_to_first_detection_s": (
            float(detect_time[detected].min()) if detected.any() else math.nan
        ),
        "time_to_all_detected_s": (
            float(detect_time.max()) if all_found and n_targets else math.nan
        ),
        "energy_J": float(np.sum(log.energy_final)),
        "path_length_m": float(np.sum(log.path_length)),
        "collisions": int(collided.sum()),
        "out_of_bounds": int(left.sum()),
        "min_separation_m": _optional(min_sep),
        "threat_exposure_s": float(np.sum(log.threat_exposure)),
        "team_return": float(team_return),
        "decision_ms_mean": float(decision_ms_mean),
        "decision_cpu_ms_max": _optional(float(decision_cpu_ms_max)),
        "setup_ms": float(setup_ms),
        "fallbacks": int(fallbacks),
        "interventions": int(interventions),
        "brakes": int(brakes),
        "rescues": int(rescues),
        "clock_stops": int(clock_stops),
        "success": int(success),
        "status": "ok",
        "reason": "",
    }
