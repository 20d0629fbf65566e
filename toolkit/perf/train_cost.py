"""``recon perf`` provider: the one-core time of a whole 2000-episode VDN run, projected,
for this code and for the code before the training-cost work (commit :data:`BASELINE`),
measured side by side in one call.

Each side runs :mod:`toolkit.perf.cost_probe` in its own process (torch, MKL and numba on
one thread): VDN with the ``paper`` preset trains from seed 0 past ``learning_starts``,
then at least 24 episodes and 36 gradient steps are timed in CPU seconds, split into
collection (stepping, acting, storing) and learning (sampling and gradient steps), and one
greedy evaluation is timed per vector step. The projection prices a run of 2000
full-length episodes (``max_steps`` each: the upper bound, since episodes that succeed or
crash end sooner) with each side's own schedule::

    steps    = 2000 · max_steps
    learning = steps / train_every · updates_per_train · (s per gradient step)
    collect  = steps · (s per environment step outside learning)
    evals    = (2000 // eval_every) · ceil(eval_episodes / num_envs) · max_steps
               · (s per greedy vector step)

The old code comes from ``git archive BASELINE`` of this checkout into
``$TMPDIR/recon-perf-BASELINE`` (kept for the next call, so its numba kernels compile
once), or from ``RECON_PERF_BASELINE`` (a folder holding that checkout); without either
the old side is skipped and said so.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from toolkit.perf import Figure
from toolkit.resources import is_checkout, shipped_path

ROOT = Path(__file__).resolve().parents[2]
PROBE = Path(__file__).resolve().with_name("cost_probe.py")
BASELINE = "bd4dc78"
"""The last commit before the training-cost work (issue 22)."""
SCENARIOS = ("paper", "swarm10")
"""Scenarios of the ``train_cost`` provider."""
ALL_SCENARIOS = ("paper", "open_field", "forest", "urban", "swarm10", "moving_targets",
                 "threat_heavy", "uncertain_reports", "narrow_gap", "tiny")
"""The full suite's ten scenarios (``python -m toolkit.perf.train_cost --all``)."""
EPISODES = 2000
"""Episodes of the projected run."""


def baseline_root() -> Path | None:
    """A checkout of :data:`BASELINE`: ``RECON_PERF_BASELINE``, or one extracted from
    this repository's history (None when neither is possible)."""
    given = os.environ.get("RECON_PERF_BASELINE")
    if given:
        return Path(given)
    target = Path(tempfile.gettempdir()) / f"recon-perf-{BASELINE}"
    if (target / "toolkit").is_dir():
        return target
    if not is_checkout():
        return None
    try:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", BASELINE],
                                 capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    partial = target.with_name(target.name + ".partial")
    partial.mkdir(parents=True, exist_ok=True)
    subprocess.run(["tar", "-x", "-C", str(partial)], input=archive, check=True)
    partial.rename(target)
    return target


def probe(root: Path, scenario: Path) -> dict[str, float]:
    """Run the cost probe on the toolkit of ``root`` (its own folder first on the path)
    with the scenario file ``scenario``; its JSON result."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                "NUMBA_NUM_THREADS"):
        env[var] = "1"
    out = subprocess.run(
        [sys.executable, str(PROBE), "--root", str(root), "--scenario", str(scenario)],
        capture_output=True, text=True, check=True, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def projected_s(cost: dict[str, float], episodes: int = EPISODES) -> dict[str, float]:
    """One-core seconds of a run of ``episodes`` full-length episodes: learning,
    collection, evaluations and their total (the module docstring's formula)."""
    steps = episodes * cost["max_steps"]
    learning = steps / cost["train_every"] * cost["updates_per_train"] * cost["update_s"]
    collect = steps * cost["collect_s_per_step"]
    evals = (episodes // cost["eval_every"] if cost["eval_every"] else 0) * math.ceil(
        cost["eval_episodes"] / cost["num_envs"]) * cost["max_steps"] * \
        cost["eval_s_per_vector_step"]
    return {"learning": learning, "collect": collect, "evals": evals,
            "total": learning + collect + evals}


def _describe(cost: dict[str, float], parts: dict[str, float]) -> str:
    return (f"learning {parts['learning'] / 60:.1f} min ({cost['update_s'] * 1e3:.1f} ms per "
            f"gradient step), collection {parts['collect'] / 60:.1f} min "
            f"({cost['collect_s_per_step'] * 1e3:.2f} ms per env step), evaluations "
            f"{parts['evals'] / 60:.1f} min ({EPISODES // cost['eval_every']} of "
            f"{cost['eval_episodes']} episodes)")


def measure_scenarios(names: tuple[str, ...]) -> list[Figure]:
    """Projected minutes per run on each scenario, now and at :data:`BASELINE`, and their
    ratio; with several scenarios also the means over them."""
    old_root = baseline_root()
    figures: list[Figure] = []
    now_total: list[float] = []
    old_total: list[float] = []
    for name in names:
        scenario = shipped_path(f"scenarios/{name}.yaml")
        old = probe(old_root, scenario) if old_root is not None else None
        new = probe(ROOT, scenario)
        parts = projected_s(new)
        now_total.append(parts["total"] / 60)
        figures.append(Figure(
            f"train_run_min_{name}", parts["total"] / 60, "min",
            f"one-core time of a {EPISODES}-episode VDN run ('paper' preset) on "
            f"scenarios/{name}.yaml, projected from this code's costs: "
            f"{_describe(new, parts)}"))
        if old is None:
            continue
        before = projected_s(old)
        old_total.append(before["total"] / 60)
        figures.append(Figure(
            f"train_run_min_{name}_before", before["total"] / 60, "min",
            f"the same projection for the code at {BASELINE} (before the training-cost "
            f"work), measured in the same call: {_describe(old, before)}"))
        figures.append(Figure(
            f"train_run_speedup_{name}", before["total"] / parts["total"], "x",
            f"train_run_min_{name}_before / train_run_min_{name}"))
    if len(names) > 1:
        figures.append(Figure(
            "train_run_min_mean", sum(now_total) / len(now_total), "min",
            f"mean of train_run_min over {', '.join(names)}"))
        if len(old_total) == len(now_total):
            figures.append(Figure(
                "train_run_min_mean_before", sum(old_total) / len(old_total), "min",
                f"mean of train_run_min_before over the same scenarios; the ratio of the "
                f"means is {sum(old_total) / sum(now_total):.2f}x"))
    if old_root is None:
        figures.append(Figure("train_run_min_before_skipped", math.nan, "-",
                              f"no checkout of {BASELINE}: this is not a git checkout and "
                              "RECON_PERF_BASELINE is unset"))
    return figures


def measure() -> list[Figure]:
    """The ``train_cost`` provider: paper and swarm10."""
    return measure_scenarios(SCENARIOS)


def main() -> None:
    """``python -m toolkit.perf.train_cost [--all]``: the figures as JSON lines, each
    scenario's as soon as it is measured, on paper and swarm10 or (``--all``, long: both
    codes on ten scenarios) the full suite's scenarios, then the means."""
    import argparse
    from dataclasses import asdict

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--all", action="store_true", help="the full suite's ten scenarios")
    args = parser.parse_args()
    names = ALL_SCENARIOS if args.all else SCENARIOS
    totals: dict[str, list[float]] = {"now": [], "before": []}
    for name in names:
        for fig in measure_scenarios((name,)):
            print(json.dumps(asdict(fig)), flush=True)
            if fig.name == f"train_run_min_{name}":
                totals["now"].append(fig.value)
            elif fig.name == f"train_run_min_{name}_before":
                totals["before"].append(fig.value)
    now, before = totals["now"], totals["before"]
    summary = {"scenarios": list(names), "mean_min": sum(now) / len(now)}
    if len(before) == len(now):
        summary.update(mean_min_before=sum(before) / len(before),
                       ratio_of_means=sum(before) / sum(now))
    print(json.dumps(summary), flush=True)


if __name__ == "__main__":
    main()
