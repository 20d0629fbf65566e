"""How many runs each method has, and how far its training seeds spread.

- :func:`run_count_lines`: the report's statement of the unit, and which methods rest on a
  single run (one training seed, or no training);
- :func:`seed_spread`: each training seed's success rate per learner and scenario
  (``seed_spread.csv``), and :func:`seed_spread_lines` its table. A *learner* gathers the
  suite entries that train the same method with the same section but for the seed
  (:func:`learner_groups`): ``vdn-s0``, ``vdn-s1`` and ``vdn-s2`` trained alike on seeds
  0, 1 and 2 are one learner's three seeds here, though the verdict keeps their labels.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd

from toolkit.eval.columns import method_order
from toolkit.eval.stats.runs import UNTRAINED, run_frame, runs_per_method

#: The metric whose spread over seeds the report tabulates.
SPREAD_METRIC = "success"


def learner_groups(suite: dict) -> dict[str, str]:
    """Per trained label, its learner: the entries with the same method name and the same
    train section but for the seed form one learner, named after that method when no other
    group has its name, else after its first label."""
    keys: dict[str, str] = {}
    for entry in suite.get("methods", []):
        train = entry.get("train")
        if not train:
            continue
        rest = {k: v for k, v in train.items() if k not in ("seed", "seeds")}
        keys[str(entry.get("label") or entry["name"])] = json.dumps(
            [entry["name"], rest], sort_keys=True)
    names: dict[str, str] = {}
    for label, key in keys.items():
        names.setdefault(key, label)
    by_name: dict[str, list[str]] = {}
    for key in names:
        by_name.setdefault(json.loads(key)[0], []).append(key)
    for name, found in by_name.items():
        if len(found) == 1 and name not in keys:
            names[found[0]] = name
    return {label: names[key] for label, key in keys.items()}


def seed_spread(df: pd.DataFrame, groups: dict[str, str] | None = None,
                metric: str = SPREAD_METRIC) -> pd.DataFrame:
    """One row per trained run: learner (:func:`learner_groups`; the label where
    ``groups`` has none), scenario, method (the label), train_seed, value (the run's mean
    over its episodes), episodes; in the results' order of labels."""
    columns = ["learner", "scenario", "method", "train_seed", "value", "episodes"]
    if metric not in df:
        return pd.DataFrame(columns=columns)
    runs = run_frame(df, metric)
    runs = runs[runs["run"] != UNTRAINED].rename(columns={"run": "train_seed"})
    groups = groups or {}
    runs["learner"] = runs["method"].map(lambda m: groups.get(m, m))
    rank = {m: i for i, m in enumerate(method_order(df))}
    first = runs.groupby("learner")["method"].agg(lambda ms: min(rank[m] for m in ms))
    runs = runs.assign(_rank=runs["learner"].map(first))
    runs = runs.sort_values(["_rank", "scenario", "train_seed"], kind="stable")
    return runs.drop(columns="_rank")[columns].reset_index(drop=True)


def _rate(v: float) -> str:
    return "—" if math.isnan(v) else f"{v:.2f}"


def seed_spread_lines(spread: pd.DataFrame, metric: str = SPREAD_METRIC) -> list[str]:
    """The seed-spread section: one table per trained method, a row per scenario, a column
    per training seed, then the mean over seeds and the range (max − min)."""
    if spread.empty:
        return []
    out = ["## Seed spread", "",
           f"Each training seed's {metric} rate over the episode seeds, per learner and "
           "scenario (`seed_spread.csv`; suite entries trained alike but for the seed are one "
           "learner). *range*: best seed − worst seed; a range as large as the gap between "
           "two methods means one seed cannot tell them apart.", ""]
    for learner in dict.fromkeys(spread["learner"]):
        part = spread[spread["learner"] == learner]
        part = part.drop_duplicates(["scenario", "train_seed"])  # a seed under two labels
        seeds = sorted(int(s) for s in part["train_seed"].unique())
        labels = list(dict.fromkeys(part["method"]))
        title = learner if labels == [learner] else f"{learner} ({', '.join(labels)})"
        out += [f"**{title}**", "",
                "| scenario | " + " | ".join(f"seed {s}" for s in seeds) + " | mean | range |",
                "|---|" + ":-:|" * (len(seeds) + 2)]
        for scenario, g in part.groupby("scenario", sort=True):
            by = dict(zip(g["train_seed"].astype(int), g["value"], strict=True))
            values = np.array(list(by.values()), dtype=np.float64)
            cells = [_rate(by.get(s, math.nan)) for s in seeds]
            out.append(f"| {scenario} | " + " | ".join(cells)
                       + f" | {_rate(float(values.mean()))} | {_rate(float(np.ptp(values)))} |")
        out.append("")
    return out


def run_count_lines(df: pd.DataFrame) -> list[str]:
    """Which methods rest on one run per scenario: the untrained ones (by design) and the
    trained ones with a single training seed (no interval over runs for them)."""
    counts = runs_per_method(df)
    order = method_order(df)
    untrained, single, several = [], [], []
    for method in order:
        rows = counts[counts["method"] == method]
        if not bool(rows["trained"].any()):
            untrained.append(method)
        elif int(rows["runs"].min()) < 2:
            low = int(rows["runs"].min())
            where = rows[rows["runs"] == low]["scenario"].tolist()
            scope = "every scenario" if len(where) == len(rows) else ", ".join(sorted(where))
            single.append(f"{method} ({scope})")
        else:
            several.append(f"{method} ({int(rows['runs'].min())}"
                           + (f"–{int(rows['runs'].max())}" if rows["runs"].nunique() > 1
                              else "") + " seeds)")
    out = ["A run is one training run: a trained network's mean over the episode "
           "seeds. A method the suite did not train is one run per scenario, its mean over "
           "the same seeds (the sweep and the classical pipeline are deterministic given the "
           "seed, so a rerun adds nothing; a given checkpoint is one training run); intervals "
           "come from the spread between training seeds."]
    if several:
        out.append("Trained on several seeds: " + "; ".join(several) + ".")
    if single:
        out.append("**One training seed** (no interval over runs; its verdicts cannot be "
                   "significant against another single run): " + "; ".join(single) + ".")
    if untrained:
        out.append("Not trained by the suite (one run each): " + ", ".join(untrained) + ".")
    return ["## Runs", "", " ".join(out), ""]
