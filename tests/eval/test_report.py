"""Reports: the reviewed markdown for a fixed results.csv, statistics with known answers."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from handlogs import log_builder, straight_line

from toolkit.errors import ConfigError
from toolkit.eval.report import ALL, BootstrapConfig, bootstrap_ci, summarize, write_report
from toolkit.eval.results import read_results

DATA = Path(__file__).parent / "data"


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    return tmp_path


def test_report_matches_the_reviewed_markdown(run_dir):
    path = write_report(run_dir, figures=False)
    assert path.read_text() == (DATA / "expected_report.md").read_text()
    summary = pd.read_csv(run_dir / "summary.csv")
    assert set(summary["scenario"]) == {"alpha", "beta", ALL}


def test_summary_means_and_best_marks(run_dir):
    df = pd.DataFrame.from_records(read_results(run_dir / "results.csv"))
    s = summarize(df).set_index(["scenario", "method", "metric"])
    # means agree with a plain group-by (NaN-skipping)
    expected = df.groupby(["scenario", "method"])["time_to_all_detected_s"].mean()
    for (scenario, method), value in expected.items():
        got = s.loc[(scenario, method, "time_to_all_detected_s"), "mean"]
        assert (np.isnan(got) and np.isnan(value)) or got == pytest.approx(value)
    assert s.loc[("alpha", "sweep", "time_to_all_detected_s"), "k"] == 1
    # direction: lower energy wins, higher coverage wins
    assert s.loc[("alpha", "classical", "energy_J"), "best"]
    assert not s.loc[("alpha", "sweep", "energy_J"), "best"]
    assert s.loc[("beta", "sweep", "coverage"), "best"]
    # a tie marks nobody; descriptive columns are never marked
    assert not s.loc[("alpha", "sweep", "low_detected"), "best"]
    assert not s.loc[("alpha", "classical", "low_detected"), "best"]
    assert not s.xs("steps", level="metric")["best"].any()
    # a time that exists in more episodes beats a better mean over fewer: in beta only the
    # classical pipeline ever found both targets
    assert s.loc[("beta", "classical", "time_to_all_detected_s"), "best"]
    # pooled: ALL is the mean over every episode of the method
    pooled = df[df["method"] == "sweep"]["coverage"].mean()
    assert s.loc[(ALL, "sweep", "coverage"), "mean"] == pytest.approx(pooled)


def test_bootstrap_interval_known_answers():
    rng = np.random.default_rng(0)
    # two values: resampled means are 0, 0.5, 1 with probabilities 1/4, 1/2, 1/4
    assert bootstrap_ci(np.array([0.0, 1.0]), rng, 4000, 0.95) == (0.0, 1.0)
    assert bootstrap_ci(np.array([2.5]), rng, 100, 0.95) == (2.5, 2.5)
    assert bootstrap_ci(np.array([3.0, 3.0, 3.0]), rng, 100, 0.95) == (3.0, 3.0)
    # many values: close to the normal-theory interval mean ± 1.96 σ/√n
    x = rng.normal(10.0, 2.0, size=400)
    lo, hi = bootstrap_ci(x, rng, 4000, 0.95)
    half = 1.96 * x.std(ddof=1) / np.sqrt(x.size)
    assert lo == pytest.approx(x.mean() - half, abs=0.1 * half)
    assert hi == pytest.approx(x.mean() + half, abs=0.1 * half)


def test_report_is_reproducible_and_seeded(run_dir, tmp_path):
    df = pd.DataFrame.from_records(read_results(run_dir / "results.csv"))
    a = summarize(df, BootstrapConfig(seed=1))
    b = summarize(df, BootstrapConfig(seed=1))
    c = summarize(df, BootstrapConfig(seed=2))
    pd.testing.assert_frame_equal(a, b)
    assert not np.allclose(a["ci_low"].fillna(0), c["ci_low"].fillna(0))
    # a cell's interval does not depend on which other methods are in the table
    alone = summarize(df[df["method"] == "sweep"], BootstrapConfig(seed=1))
    key = ["scenario", "method", "metric"]
    merged = alone.merge(a, on=key, suffixes=("", "_all"))
    assert np.allclose(merged["ci_low"], merged["ci_low_all"], equal_nan=True)


def test_figures_are_written_and_embedded(run_dir):
    log = log_builder()([straight_line(2.5, 0, 10, 1.0), straight_line(7.5, 0, 10, 1.0)],
                        detect_time=np.array([3.0, np.nan]), scenario_name="alpha")
    log.save(run_dir / "logs" / "alpha__sweep__seed0.npz")
    log.save(run_dir / "logs" / "alpha__sweep__seed1.npz")
    log.save(run_dir / "logs" / "alpha__classical__seed0.npz")
    curve_dir = run_dir / "train" / "classical" / "alpha"
    curve_dir.mkdir(parents=True)
    pd.DataFrame({"episode": range(20), "team_return": np.linspace(0, 5, 20)}).to_csv(
        curve_dir / "curve.csv", index=False)
    text = write_report(run_dir).read_text()
    embedded = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    for rel in embedded:
        assert (run_dir / rel).is_file() and (run_dir / rel).stat().st_size > 1000
    names = {Path(p).name for p in embedded}
    assert {"alpha_top.png", "alpha_3d.png", "alpha_rates.png", "alpha_coverage.png",
            "learning_classical_alpha.png", "metric_energy_J.png"} <= names
    assert "beta_top.png" not in names  # no log kept for beta
    assert "metric_rescues.png" not in names  # a column the results lack: no empty chart
    alpha = text.index("## Scenario: alpha")
    assert alpha < text.index("alpha_top.png") < text.index("## Scenario: beta")


def test_missing_or_empty_results_are_user_errors(tmp_path):
    with pytest.raises(ConfigError, match="no such benchmark directory"):
        write_report(tmp_path / "none")
    (tmp_path / "results.csv").write_text("scenario,method,seed\n")
    with pytest.raises(ConfigError, match="no results"):
        write_report(tmp_path)


def test_a_method_on_fewer_scenarios_competes_by_share_not_count(run_dir):
    df = pd.DataFrame.from_records(read_results(run_dir / "results.csv"))
    solo = df[(df["scenario"] == "alpha") & (df["method"] == "sweep")].copy()
    solo["method"] = "solo"
    solo["coverage"] = 0.9
    s = summarize(pd.concat([df, solo], ignore_index=True)).set_index(
        ["scenario", "method", "metric"])
    assert s.loc[(ALL, "solo", "coverage"), "n"] == 3
    assert s.loc[(ALL, "solo", "coverage"), "best"]
    assert not s.loc[(ALL, "sweep", "coverage"), "best"]
    assert ("beta", "solo", "coverage") not in s.index  # no rows where it did not run
