"""The layouts `recon perf --only decisions` times: 10 UAVs each, the generated ones drawn
from the team_size family's test split."""

from __future__ import annotations

from pathlib import Path

from baselines.decision_perf import LAYOUTS, layout_scenario
from toolkit.families import load_family


def test_every_timed_layout_has_ten_uavs_and_the_generated_ones_are_test_draws() -> None:
    generated = 0
    for label, source, seeds in LAYOUTS:
        scenario, name = layout_scenario(source)
        assert scenario.n_uavs == 10, label
        assert seeds, label
        if isinstance(source, tuple):
            family, index = source
            lo, hi = load_family(family).model.splits["test"]
            assert lo <= index < hi and label == f"{Path(family).stem}_{index}"
            assert name == f"scenarios/families/{Path(family).name} draw {index}"
            generated += 1
    assert generated >= 2
