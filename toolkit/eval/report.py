"""Reports from a benchmark directory: ``report.md``, ``summary.csv`` and ``figures/``.

The only place that formats. For every scenario and every scored metric, each method gets
its mean over seeds and a 95 % percentile-bootstrap interval of that mean (seeded, so the
report is reproducible); the best method per metric is in bold, by the metric's direction
(:data:`toolkit.eval.metrics.DIRECTIONS`). The overall table pools all episodes of a
method (every scenario has the same seeds, so each counts alike). A metric defined only for
some episodes (e.g. ``time_to_all_detected_s``) is averaged over those, and its cell says
how many ``(k/n)``; for "best", a value in a larger share of episodes beats a better mean.
The costs (:data:`toolkit.eval.stats.runs.COST_METRICS`: energy, time to all detected) are
averaged over successful episodes only, ``(k/n)`` counting those, and the best cost is the
lowest among methods with a successful episode: a method that never succeeded cannot be best
on a cost. These tables pool a method's episodes over its training runs; the verdict and the
aggregates (:mod:`toolkit.eval.stats`) take a training run as the unit.
"""

from __future__ import annotations

import json
import math
import os
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from toolkit.errors import ConfigError
from toolkit.eval.columns import ALL, METRICS, OVERALL, in_suite_order, method_order
from toolkit.eval.metrics import DIRECTIONS
from toolkit.eval.results import read_results
from toolkit.eval.stats.runs import COST_METRICS, episode_values, with_train_seeds
from toolkit.folder_lock import folder_lock
from toolkit.input_digests import changed_inputs


@dataclass(frozen=True)
class BootstrapConfig:
    """Options of the bootstrap intervals in a report."""

    n_boot: int = 2000
    """Bootstrap resamples per interval."""
    level: float = 0.95
    """Confidence level of the intervals."""
    seed: int = 0
    """Seed of the bootstrap resampling (each cell derives its own stream from it)."""


_ARROW = {"higher": "↑", "lower": "↓", "none": ""}

def bootstrap_ci(
    values: np.ndarray, rng: np.random.Generator, n_boot: int, level: float
) -> tuple[float, float]:
    """Percentile-bootstrap interval of the mean of ``values`` (NaN-free, non-empty)."""
    n = values.size
    if n == 1 or np.all(values == values[0]):
        return float(values[0]), float(values[0])
    idx = rng.integers(0, n, size=(n_boot, n))
    means = values[idx].mean(axis=1)
    alpha = (1.0 - level) / 2.0
    lo, hi = np.quantile(means, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def _cell_rng(seed: int, *names: str) -> np.random.Generator:
    """A generator for one table cell, independent of which other cells exist."""
    return np.random.default_rng([seed, zlib.crc32("|".join(names).encode())])


def summarize(df: pd.DataFrame, cfg: BootstrapConfig | None = None) -> pd.DataFrame:
    """One row per (scenario or ``ALL``, method, metric): n, k, mean, interval, best."""
    cfg = cfg or BootstrapConfig()
    records = []
    groups = [(s, df[df["scenario"] == s]) for s in sorted(df["scenario"].unique())]
    groups.append((ALL, df))
    methods = method_order(df)
    for scenario, part in groups:
        for method in methods:
            rows = part[part["method"] == method]
            if rows.empty:  # the method does not run on this scenario
                continue
            for metric in METRICS:
                raw = _table_values(rows, metric)
                vals = raw[~np.isnan(raw)]
                mean = lo = hi = math.nan
                if vals.size:
                    mean = float(vals.mean())
                    rng = _cell_rng(cfg.seed, scenario, method, metric)
                    lo, hi = bootstrap_ci(vals, rng, cfg.n_boot, cfg.level)
                records.append(
                    {
                        "scenario": scenario,
                        "method": method,
                        "metric": metric,
                        "direction": DIRECTIONS[metric],
                        "n": int(raw.size),
                        "k": int(vals.size),
                        "mean": mean,
                        "ci_low": lo,
                        "ci_high": hi,
                    }
                )
    out = pd.DataFrame.from_records(records)
    out["best"] = _best_flags(out)
    return out


def _table_values(rows: pd.DataFrame, metric: str) -> np.ndarray:
    """A metric's episode values as the tables show them: NaN where missing (the column too,
    in a results file from before it existed); a cost NaN where the episode failed."""
    if metric not in rows:
        return np.full(len(rows), np.nan)
    if metric in COST_METRICS:
        return episode_values(rows, metric)  # a cost is never censored: success has it
    return rows[metric].to_numpy(dtype=np.float64)


def _best_flags(summary: pd.DataFrame) -> np.ndarray:
    """True where a method is best for its (scenario, metric), among two or more methods.

    Best means: the metric exists in the largest share of episodes (``k/n``; a method that
    never detects every target has no time to all detected, which is worse than any time),
    then the best mean in the metric's direction. A cost (:data:`COST_METRICS`) is compared
    among the methods with a successful episode, by mean alone. Nothing is marked when every
    method ties.
    """
    best = np.zeros(len(summary), dtype=bool)
    for (_, metric), part in summary.groupby(["scenario", "metric"], sort=False):
        direction = DIRECTIONS[metric]
        if direction == "none" or len(part) < 2:
            continue
        share = part["k"].to_numpy() / np.maximum(part["n"].to_numpy(), 1)
        sign = 1.0 if direction == "higher" else -1.0
        score = sign * part["mean"].to_numpy(dtype=np.float64)
        if share.max() == 0:
            continue
        cand = share > 0 if metric in COST_METRICS else np.isclose(share, share.max())
        top = np.max(score[cand])
        hit = cand & np.isclose(score, top, rtol=1e-12, atol=0.0)
        if hit.all():
            continue  # every method ties: nothing to mark
        best[part.index.to_numpy()[hit]] = True
    return best


def _num(v: float) -> str:
    """A number at a precision that suits its size."""
    if math.isnan(v):
        return "—"
    a = abs(v)
    if a >= 100:
        return f"{v:.1f}"
    if a >= 1:
        return f"{v:.2f}"
    return f"{v:.3f}"


def _cell(rec: pd.Series) -> str:
    """``mean [lo, hi]`` with a ``(k/n)`` note when some episodes have no value."""
    if rec["k"] == 0:
        return "—"
    text = f"{_num(rec['mean'])} [{_num(rec['ci_low'])}, {_num(rec['ci_high'])}]"
    if rec["k"] < rec["n"]:
        text += f" ({rec['k']}/{rec['n']})"
    return f"**{text}**" if rec["best"] else text


def metric_table(summary: pd.DataFrame, scenario: str, metrics: tuple[str, ...]) -> str:
    """A markdown table: one row per metric, one column per method."""
    part = summary[summary["scenario"] == scenario]
    methods = list(dict.fromkeys(part["method"].tolist()))
    lines = [
        "| metric | better | " + " | ".join(methods) + " |",
        "|---|:-:|" + "---|" * len(methods),
    ]
    for metric in metrics:
        rows = part[part["metric"] == metric].set_index("method")
        cells = [_cell(rows.loc[m]) for m in methods]
        lines.append(f"| {metric} | {_ARROW[DIRECTIONS[metric]]} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _figure_block(title: str, paths: list[str]) -> list[str]:
    """Markdown lines embedding figures by relative path."""
    if not paths:
        return []
    lines = [f"**{title}**", ""]
    lines += [f"![{Path(p).stem}]({p})" for p in paths]
    return lines + [""]


def _seeds_text(train: dict) -> str:
    """The training seeds of a train section, as the setup lists them."""
    seeds = train.get("seeds")
    if seeds:
        return f"{len(seeds)} training seeds ({', '.join(str(k) for k in seeds)})"
    return f"seed {train.get('seed', 0)}"


def _method_line(entry: dict) -> str:
    """One method of the suite, as run."""
    label = entry.get("label") or entry["name"]
    what = f"`{entry['name']}`"
    if entry.get("train"):
        t = entry["train"]
        opts = ", ".join(f"{k}={v}" for k, v in sorted(t.get("options", {}).items()))
        what += f", trained per scenario: {t['episodes']} episodes, {_seeds_text(t)}"
        what += f" ({opts})" if opts else ""
    elif entry.get("checkpoint") or entry.get("arg"):
        what += f" with `{entry.get('checkpoint') or entry.get('arg')}`"
    if entry.get("scenarios"):
        what += "; only on " + ", ".join(f"`{p}`" for p in entry["scenarios"])
    return f"- {label}: {what}"


def _setup_lines(suite: dict, versions: dict[str, str], run_time: str | None = None
                 ) -> list[str]:
    """The setup section: scenario files, methods as run, software versions, run time."""
    if not suite:
        return []
    out = ["## Setup", ""]
    out += ["Scenarios: " + ", ".join(f"`{p}`" for p in suite.get("scenarios", [])) + ".", ""]
    out += ["Methods:", "", *[_method_line(m) for m in suite.get("methods", [])], ""]
    if versions:
        out += ["Software: " + ", ".join(f"{k} {v}" for k, v in versions.items()
                                         if not isinstance(v, dict)) + ".", ""]
    if run_time:
        out += [run_time, ""]
    out += [
        "Timing columns (`decision_ms_mean`, `setup_ms`) are wall-clock times on the machine "
        "that ran the suite (platform above), every worker busy, and `decision_cpu_ms_max` "
        "the CPU time of the slowest decision; every other column is fixed by the seeds "
        "(identical across processes and backends on one machine, whatever its load).",
        "",
    ]
    return out


def clock_warning(df: pd.DataFrame) -> list[str]:
    """A warning when a real-time mode's wall-clock cap ended some planning (``clock_stops``):
    those episodes depend on the machine's load, not on their seeds alone."""
    if "clock_stops" not in df or not (df["clock_stops"].fillna(0) > 0).any():
        return []
    hit = df[df["clock_stops"].fillna(0) > 0]
    cells = ", ".join(f"{m} on {s}" for (s, m), _ in hit.groupby(["scenario", "method"]))
    return [
        f"> **Warning: real-time mode.** In {len(hit)} of {len(df)} episodes ({cells}) a "
        "wall-clock cap ended planning before its work budget (`clock_stops` "
        f"{int(hit['clock_stops'].sum())} in all): those rows depend on the machine's load and "
        "a rerun need not reproduce them.",
        "",
    ]


def flagged_lines(df: pd.DataFrame) -> list[str]:
    """The report's list of episodes whose row is not ``ok`` (failed, or with a metric left
    empty because it was not finite), with the reason; none when every row is ok."""
    if "status" not in df:
        return []
    bad = df[~df["status"].isin(["ok", ""])]
    if bad.empty:
        return []
    out = [f"## Episodes flagged ({len(bad)} of {len(df)})", "",
           "`failed`: the method raised, exited or sent unusable commands, and the episode "
           "ended there (its row scores it up to then, with success 0). `invalid`: a metric "
           "was not finite and is left empty.", "",
           "| scenario | method | seed | status | reason |", "|---|---|---|---|---|"]
    for rec in bad.sort_values(["scenario", "method", "seed"]).itertuples():
        reason = str(rec.reason).replace("|", "\\|")
        out.append(f"| {rec.scenario} | {rec.method} | {rec.seed} | {rec.status} | {reason} |")
    return [*out, ""]


def changed_lines(changes: list[dict[str, str]]) -> list[str]:
    """The report's warning that a resumed run went on from changed inputs
    (``--allow-changed``): which, and when; none when nothing changed."""
    if not changes:
        return []
    out = ["## Inputs changed during the run", "",
           "This folder was resumed with `--allow-changed` after these inputs changed, so "
           "its rows may come from different versions of them:", ""]
    for c in changes:
        out.append(f"- {c['what']} ({c['path']}): {c['before'][:20]} → {c['after'][:20]}, "
                   f"resumed {c['at']}")
    return [*out, ""]


def _seed_list(seeds: list) -> str:
    """The seeds, or their range and count when there are many (family draws: one unit per
    sweep cell, draw and seed)."""
    if len(seeds) <= 20:
        return ", ".join(str(s) for s in seeds)
    return f"{seeds[0]} … {seeds[-1]} ({len(seeds)} in all)"


def render_markdown(
    df: pd.DataFrame,
    summary: pd.DataFrame,
    *,
    suite: dict | None = None,
    figures: dict[str, dict[str, list[str]]] | None = None,
    cfg: BootstrapConfig | None = None,
    versions: dict[str, str] | None = None,
    statistics: list[str] | None = None,
    run_time: str | None = None,
    notes: list[str] | None = None,
) -> str:
    """The whole ``report.md`` text; ``figures[scenario or ALL][title]`` lists figure paths
    (``figures["axis"]``: the degradation curves of a suite with a disturbance axis);
    ``statistics``: the lines of the verdict and aggregates (:mod:`toolkit.eval.stats`);
    ``run_time``: the sentence of :func:`toolkit.eval.timing.timing_line`; ``notes``: lines
    on what the reader must know first (episodes that failed, inputs that changed)."""
    cfg = cfg or BootstrapConfig()
    figures = figures or {}
    suite = suite or {}
    scenarios = sorted(df["scenario"].unique())
    methods = method_order(df)
    seeds = sorted(df["seed"].unique())
    name = suite.get("name", "benchmark")
    out = [f"# Benchmark report: {name}", ""]
    if suite.get("description"):
        out += [str(suite["description"]).strip(), ""]
    out += [
        _size_line(df, scenarios, methods, seeds),
        "",
        f"Each cell: mean over seeds [{cfg.level:.0%} percentile-bootstrap interval of the "
        f"mean, {cfg.n_boot} resamples, seed {cfg.seed}]. **Bold**: the best method for that "
        "metric (↑ higher is better, ↓ lower is better; rows without an arrow are "
        "descriptive). `(k/n)`: the metric exists for k of n episodes only (e.g. time to "
        "all detected); a value in a larger share of episodes beats a better mean. Energy "
        "and time to all detected are costs of success: averaged over successful episodes "
        "only (k/n counts those), the lowest among methods with a success is best, so a "
        "method that never succeeded cannot win them. A trained method's cells pool its "
        "training runs' episodes. Metric definitions: `toolkit/eval/metrics.py`.",
        "",
        *clock_warning(df),
        *_setup_lines(suite, versions or {}, run_time),
        *(notes or []),
        *(statistics or []),
        "## Overall (all scenarios pooled)",
        "",
        *(["A method run on some scenarios only is pooled over those.", ""]
          if any(m.get("scenarios") for m in suite.get("methods", [])) else []),
        metric_table(summary, ALL, OVERALL),
        "",
    ]
    for title, paths in figures.get(ALL, {}).items():
        out += _figure_block(title, paths)
    axis = suite.get("axis")
    if axis:
        from toolkit.eval.degradation import degradation_table

        out += [f"## Degradation against {axis['label']}", "",
                *degradation_table(summary, axis["label"], axis["points"])]
        for title, paths in figures.get("axis", {}).items():
            out += _figure_block(title, paths)
    for scenario in scenarios:
        out += [f"## Scenario: {scenario}", "", metric_table(summary, scenario, METRICS), ""]
        for title, paths in figures.get(scenario, {}).items():
            out += _figure_block(title, paths)
    return "\n".join(out).rstrip() + "\n"


def _size_line(df: pd.DataFrame, scenarios: list, methods: list[str], seeds: list) -> str:
    """What the results hold: scenarios × methods (× training runs) × episode seeds."""
    runs = df.groupby(["scenario", "method"])["train_seed"].nunique() if "train_seed" in df \
        else pd.Series(dtype=int)
    several = bool((runs > 1).any())
    return (f"{len(scenarios)} scenarios × {len(methods)} methods"
            + (" (trained methods: × their training seeds)" if several else "")
            + f" × {len(seeds)} seeds = {len(df)} episodes. Methods: {', '.join(methods)}. "
            f"Seeds: {_seed_list(seeds)}.")


def load_frame(path: str | os.PathLike[str]) -> pd.DataFrame:
    """``results.csv`` as a DataFrame (raises ConfigError when missing or empty)."""
    rows = read_results(path)
    if not rows:
        raise ConfigError(str(path), "<file>", "no results to report")
    return pd.DataFrame.from_records(rows)


def write_report(
    run_dir: str | os.PathLike[str],
    *,
    figures: bool = True,
    cfg: BootstrapConfig | None = None,
) -> Path:
    """Write ``report.md``, ``summary.csv`` (and ``figures/``) for a benchmark directory,
    and the statistics files of :mod:`toolkit.eval.stats.section`."""
    run = Path(run_dir)
    if not run.is_dir():
        raise ConfigError(str(run), "DIR", "no such benchmark directory")
    with folder_lock(run, "DIR"):
        return _write_report(run, figures, cfg)


def _write_report(run: Path, figures: bool, cfg: BootstrapConfig | None) -> Path:
    """:func:`write_report` in the locked folder ``run``."""
    from toolkit.eval.regimes import by_family, family_view, regime_maps, sweeps_of

    drawn = load_frame(run / "results.csv")
    df = by_family(drawn)  # family draws are aggregated per family
    suite_path = run / "suite.resolved.yaml"
    suite = yaml.safe_load(suite_path.read_text()) if suite_path.is_file() else {}
    df = in_suite_order(with_train_seeds(df, suite), suite)
    cfg = cfg or BootstrapConfig()
    summary = summarize(df, cfg)
    summary.to_csv(run / "summary.csv", index=False, float_format="%.6g")
    figs: dict[str, dict[str, list[str]]] = {}
    if figures:
        from toolkit.eval.figures import draw_all

        figs = draw_all(run, df, summary)
        if suite.get("axis"):
            from toolkit.eval.degradation import degradation_figure

            axis = suite["axis"]
            figs["axis"] = {"Degradation curves (mean and 95 % interval)": [
                degradation_figure(run, summary, axis["label"], axis["points"])]}
    from toolkit.eval.stats.section import write_statistics

    stats = write_statistics(run, df, suite, n_boot=cfg.n_boot, level=cfg.level, seed=cfg.seed,
                             figures=figures)
    versions_path = run / "versions.json"
    versions = json.loads(versions_path.read_text()) if versions_path.is_file() else {}
    from toolkit.eval.timing import timing_line

    notes = [*flagged_lines(df), *changed_lines(changed_inputs(run))]
    text = render_markdown(df, summary, suite=family_view(suite), figures=figs, cfg=cfg,
                           versions=versions, statistics=stats, run_time=timing_line(run),
                           notes=notes)
    regimes = regime_maps(run, in_suite_order(drawn, suite), method_order(df), figures,
                          sweeps_of(suite))
    if regimes:
        text = text.rstrip() + "\n\n" + "\n".join(regimes).rstrip() + "\n"
    path = run / "report.md"
    path.write_text(text)
    return path
