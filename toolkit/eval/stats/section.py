"""The statistics of a report: the verdict, the aggregates over scenarios, and their files.

:func:`write_statistics` is what ``recon report`` and ``recon bench`` call (through
:func:`toolkit.eval.report.write_report`). Next to ``summary.csv`` it writes

- ``verdict.csv``: per scenario and headline metric, best, runner-up, difference, interval;
- ``aggregate.csv``: per metric and method, IQM and mean of normalised scores, intervals;
- ``poi.csv``: per metric and ordered pair of methods, P(X > Y) and its interval;
- ``normalisation.csv``: per scenario and metric, the floor and ceiling of the scores;
- ``seed_spread.csv``: each trained run's success rate per scenario;
- ``sample_efficiency.csv``: greedy evaluation success against training progress, IQM
  over seeds, per learner and scenario and pooled (from the training runs' ``eval.csv``);
- ``marl_eval.json``: the runs in marl-eval's layout;
- ``figures/performance_profile.png`` and ``figures/sample_efficiency.png`` (unless
  figures are off),

and returns the markdown of the section. Every statistic takes a training run as the unit
(:mod:`~toolkit.eval.stats.runs`); the rules behind the numbers are in
:mod:`~toolkit.eval.stats.scores`, :mod:`~toolkit.eval.stats.aggregate` and
:mod:`~toolkit.eval.stats.verdict`.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from toolkit.eval.columns import method_order
from toolkit.eval.stats.efficiency import efficiency_frame, eval_runs
from toolkit.eval.stats.marl_eval import write_marl_eval
from toolkit.eval.stats.scores import SWEEP, Scale
from toolkit.eval.stats.spread import (
    learner_groups,
    run_count_lines,
    seed_spread,
    seed_spread_lines,
)
from toolkit.eval.stats.tables import (
    aggregate_frame,
    headline_statistic,
    poi_frame,
    profiles,
    score_all,
)
from toolkit.eval.stats.verdict import Verdict, verdicts

_FLOAT = "%.6g"

_STATISTIC = {"iqm": "IQM", "mean": "mean"}


def floor_label(suite: dict, methods: list[str]) -> str | None:
    """The label of the scripted sweep (the normalisation floor): the suite's first method
    named ``sweep``, else a method labelled ``sweep``, else none."""
    for entry in suite.get("methods", []):
        if entry.get("name") == SWEEP:
            return str(entry.get("label") or entry["name"])
    return SWEEP if SWEEP in methods else None


def _num(v: float) -> str:
    """A number at a precision that suits its size."""
    if math.isnan(v):
        return "—"
    a = abs(v)
    if a < 5e-4:
        return "0.000"  # not "-0.000"
    if a >= 100:
        return f"{v:.1f}"
    if a >= 1:
        return f"{v:.2f}"
    return f"{v:.3f}"


def _interval(value: float, low: float, high: float) -> str:
    if math.isnan(low):
        return f"{_num(value)} [n/a]"
    return f"{_num(value)} [{_num(low)}, {_num(high)}]"


def _significance(v: Verdict) -> str:
    if v.best_mean == v.runner_up_mean:
        return "tie"
    if math.isnan(v.ci_low):
        return "n/a"
    if v.significant:
        return "**yes** (no spread)" if v.no_spread else "**yes**"
    return "no"


def verdict_lines(found: list[Verdict], level: float, n_boot: int) -> list[str]:
    """The verdict section."""
    out = [
        "## Verdict",
        "",
        "Per scenario and metric: the best method (by its mean over runs), the runner-up, "
        f"and best − runner-up with its {level:.0%} bootstrap interval over runs ({n_boot} "
        "resamples; runs paired by training seed where both methods were trained on the "
        "same seeds; a method with one run stays at its value). n/a: one run on each side, "
        "so no interval. **yes**: the interval excludes zero. Energy and time to all "
        "detected are compared among successful episodes only: a method without a success "
        "has no value there and cannot be best. A missing time to first detection counts "
        "as the scenario's longest episode. *no spread*: every run of both methods had the "
        "same value. Runs: how many runs each side has.",
        "",
    ]
    if not found:
        return [*out, "Only one method: nothing to compare.", ""]
    out += [
        "| scenario | metric | best (mean) | runner-up (mean) | best − runner-up "
        f"[{level:.0%} CI] | runs | significant |",
        "|---|---|---|---|---|:-:|:-:|",
    ]
    for v in found:
        out.append(
            f"| {v.scenario} | {v.metric} | {v.best} ({_num(v.best_mean)}) | {v.runner_up} "
            f"({_num(v.runner_up_mean)}) | {_interval(v.difference, v.ci_low, v.ci_high)} | "
            f"{v.best_n}/{v.runner_up_n}{' paired' if v.paired else ''} | {_significance(v)} |"
        )
    return [*out, ""]


def _scale_cell(s: Scale) -> str:
    if s.rule == "fixed":
        return f"{_num(s.floor)} → {_num(s.ceiling)}"
    if s.rule == "constant":
        return f"all {_num(s.ceiling)} (left out)"
    return f"{s.floor_method} {_num(s.floor)} → {s.ceiling_method} {_num(s.ceiling)}"


def aggregate_lines(df: pd.DataFrame, agg: pd.DataFrame, poi: pd.DataFrame,
                    scales: dict[str, list[Scale]], level: float, n_boot: int,
                    figure: str | None) -> list[str]:
    """The aggregates section: normalisation, IQM table, PoI matrices, profile figure."""
    methods = method_order(df)
    metrics = list(scales)
    n_scen = df["scenario"].nunique()
    out = [
        "## Aggregates over scenarios",
        "",
        "The protocol of Agarwal et al. 2021 (*Deep RL at the edge of the statistical "
        "precipice*), as marl-eval (Gorsane et al. 2022) applies it to cooperative MARL; a run "
        "is one training run, its value the mean over its evaluation episodes (energy and "
        "time to all detected: over its successful episodes). Each run's value is normalised "
        "per scenario: 0 = the floor (the sweep's mean, or the worst method's where the sweep "
        "is best or absent), 1 = the best method's mean over runs; lower-is-better metrics are "
        "flipped so that higher is better; success is already a rate (0 → 1). Floor → "
        "ceiling per scenario:",
        "",
        "| scenario | " + " | ".join(metrics) + " |",
        "|---|" + "---|" * len(metrics),
    ]
    by_scenario: dict[str, dict[str, Scale]] = {}
    for metric, found in scales.items():
        for s in found:
            by_scenario.setdefault(s.scenario, {})[metric] = s
    for scenario in sorted(by_scenario):
        cells = [_scale_cell(by_scenario[scenario][m]) if m in by_scenario[scenario] else "—"
                 for m in metrics]
        out.append(f"| {scenario} | " + " | ".join(cells) + " |")
    out += [
        "",
        f"Aggregate normalised score per method [{level:.0%} stratified-bootstrap interval, "
        f"{n_boot} resamples: each resample redraws every scenario's runs; a scenario with "
        "one run keeps it]. IQM: the mean of the middle 50 % of runs pooled over scenarios; "
        "`aggregate.csv` has the mean too. n/a: one run per scenario, no interval.",
        "",
        "| method | scenarios | "
        + " | ".join(f"{m} ({_STATISTIC[headline_statistic(m)]})" for m in metrics) + " |",
        "|---|:-:|" + "---|" * len(metrics),
    ]
    for method in methods:
        rows = agg[agg["method"] == method] if not agg.empty else agg
        if rows.empty:
            continue
        n = df.loc[df["method"] == method, "scenario"].nunique()
        cells = []
        for metric in metrics:
            hit = rows[(rows["metric"] == metric)
                       & (rows["statistic"] == headline_statistic(metric))]
            cells.append("—" if hit.empty else _interval(*hit.iloc[0][
                ["value", "ci_low", "ci_high"]].astype(float)))
        out.append(f"| {method} | {n}/{n_scen} | " + " | ".join(cells) + " |")
    out += [""]
    out += poi_lines(poi, methods, metrics, level)
    if figure:
        out += [
            "**Performance profiles**: the fraction of runs whose normalised score exceeds τ "
            "(the mean over scenarios of each scenario's fraction), with pointwise "
            f"{level:.0%} stratified-bootstrap bands. A curve above another is better at every "
            "threshold; its value at τ = 0 is the share of runs better than the floor, at τ = 1 "
            "the share better than the best method's mean.",
            "",
            f"![performance_profile]({figure})",
            "",
        ]
    return out


def poi_lines(poi: pd.DataFrame, methods: list[str], metrics: list[str],
              level: float) -> list[str]:
    """One probability-of-improvement matrix per metric."""
    if poi.empty:
        return []
    out = [
        "### Probability of improvement",
        "",
        "Row X, column Y: P(X > Y), the chance that a run of X beats a run of Y on the same "
        "scenario (Mann-Whitney, ties count half), averaged over the scenarios both ran "
        f"[{level:.0%} stratified-bootstrap interval]. Above 0.5: X tends to be better; an "
        "interval above 0.5 is a significant improvement.",
        "",
    ]
    for metric in metrics:
        part = poi[poi["metric"] == metric]
        if part.empty:
            continue
        cells = part.set_index(["method", "other"])
        shown = [m for m in methods if m in set(part["method"])]
        out += [f"**{metric}**", "", "| X \\ Y | " + " | ".join(shown) + " |",
                "|---|" + "---|" * len(shown)]
        for x in shown:
            row = []
            for y in shown:
                if x == y or (x, y) not in cells.index:
                    row.append("—")
                    continue
                r = cells.loc[(x, y)]
                row.append(f"{r['p']:.2f} [{r['ci_low']:.2f}, {r['ci_high']:.2f}]"
                           if not math.isnan(r["ci_low"]) else f"{r['p']:.2f} [n/a]")
            out.append(f"| {x} | " + " | ".join(row) + " |")
        out.append("")
    return out


def efficiency_lines(figure: str | None, curves: pd.DataFrame, level: float) -> list[str]:
    """The sample-efficiency section."""
    if curves.empty:
        return []
    steps = bool((curves["axis"] == "env_steps").any())
    axis = ("environment steps (per scenario; the pooled panel against training episodes)"
            if steps else "training episodes")
    out = ["## Sample efficiency", "",
           f"Greedy evaluation success during training against {axis}, IQM over training "
           "seeds with "
           f"{level:.0%} bootstrap bands over seeds (stratified by scenario when pooled); "
           "one line per training run folder (a shielded learner shares its learner's runs). "
           "`sample_efficiency.csv` has the numbers.", ""]
    if figure:
        out += [f"![sample_efficiency]({figure})", ""]
    return out


def write_statistics(run: Path, df: pd.DataFrame, suite: dict, *, n_boot: int, level: float,
                     seed: int, figures: bool = True) -> list[str]:
    """Write the statistics files of a benchmark directory; return the section's markdown.

    ``df`` is the results frame in the report's method order, with ``train_seed``.
    """
    methods = method_order(df)
    scores = score_all(df, floor_label(suite, methods))
    found = verdicts(df, n_boot=n_boot, level=level, seed=seed)
    agg = aggregate_frame(scores, methods, n_boot=n_boot, level=level, seed=seed)
    poi = poi_frame(df, methods, n_boot=n_boot, level=level, seed=seed)
    spread = seed_spread(df, learner_groups(suite))
    trained = eval_runs(run)
    curves = efficiency_frame(trained, n_boot=n_boot, level=level, seed=seed)
    scales = {m: s.scales for m, s in scores.items()}
    pd.DataFrame.from_records([v.as_row() for v in found], columns=list(
        Verdict.__dataclass_fields__)).to_csv(run / "verdict.csv", index=False,
                                              float_format=_FLOAT)
    agg.to_csv(run / "aggregate.csv", index=False, float_format=_FLOAT)
    poi.to_csv(run / "poi.csv", index=False, float_format=_FLOAT)
    spread.to_csv(run / "seed_spread.csv", index=False, float_format=_FLOAT)
    if not curves.empty:
        curves.to_csv(run / "sample_efficiency.csv", index=False, float_format=_FLOAT)
    pd.DataFrame.from_records([s.as_row() for found_s in scales.values() for s in found_s]).to_csv(
        run / "normalisation.csv", index=False, float_format=_FLOAT)
    write_marl_eval(df, run / "marl_eval.json", curves=trained)
    figure = efficiency = None
    if figures:
        from toolkit.eval.stats.figure import efficiency_figure, profile_figure

        drawn = profiles(scores, methods, n_boot=n_boot, level=level, seed=seed)
        figure = profile_figure(run, drawn, methods, level) if drawn else None
        efficiency = efficiency_figure(run, curves, level) if not curves.empty else None
    return [*run_count_lines(df), *verdict_lines(found, level, n_boot),
            *aggregate_lines(df, agg, poi, scales, level, n_boot, figure),
            *seed_spread_lines(spread), *efficiency_lines(efficiency, curves, level)]
