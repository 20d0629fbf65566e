"""Rewriting a report whose logs and training runs are gone keeps their figures."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
from handlogs import log_builder, straight_line

from toolkit.eval.figures import keep_undrawable
from toolkit.eval.report import write_report

DATA = Path(__file__).parent / "data"


def _embedded(text: str) -> list[str]:
    return re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)


def test_figures_without_sources_are_kept_in_their_sections(tmp_path):
    shutil.copy(DATA / "results.csv", tmp_path / "results.csv")
    figs = tmp_path / "figures"
    figs.mkdir()
    for name in ("beta_top.png", "beta_coverage.png", "learning_classical_beta.png",
                 "gamma_top.png"):
        (figs / name).write_bytes(b"png")
    log = log_builder()([straight_line(2.5, 0, 10, 1.0)], detect_time=np.array([3.0, np.nan]),
                        scenario_name="alpha")
    log.save(tmp_path / "logs" / "alpha__sweep__seed0.npz")
    text = write_report(tmp_path).read_text()
    paths = _embedded(text)
    # beta's figures are kept, alpha's are drawn from its log, once; gamma is no scenario
    assert paths.count("figures/alpha_top.png") == 1
    assert (figs / "alpha_top.png").stat().st_size > 1000
    assert "figures/gamma_top.png" not in paths
    beta = text.index("## Scenario: beta")
    for rel in ("figures/beta_top.png", "figures/beta_coverage.png",
                "figures/learning_classical_beta.png"):
        assert text.index(rel) > beta
    assert "figures/beta_3d.png" not in paths  # never there


def test_learning_curves_go_to_the_longest_matching_scenario(tmp_path):
    figs = tmp_path / "figures"
    figs.mkdir()
    (figs / "learning_vdn-s0_threat_heavy.png").write_bytes(b"png")
    (figs / "learning_vdn_heavy.png").write_bytes(b"png")
    out: dict[str, dict[str, list[str]]] = {}
    keep_undrawable(tmp_path, ["heavy", "threat_heavy"], out)
    assert out["threat_heavy"]["Learning curves"] == ["figures/learning_vdn-s0_threat_heavy.png"]
    assert out["heavy"]["Learning curves"] == ["figures/learning_vdn_heavy.png"]
