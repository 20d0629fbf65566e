"""The hybrid variant scenario is the paper scenario with the crossing fixed split, and the
hybrids suite runs it."""

from __future__ import annotations

from pathlib import Path

from toolkit.envs.reward import task_flags
from toolkit.eval.suite import load_suite
from toolkit.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
CROSSING = ROOT / "scenarios" / "hybrids" / "paper_crossing.yaml"


def test_crossing_variant_is_the_paper_scenario_with_the_first_n_split() -> None:
    paper = load_scenario(ROOT / "scenarios" / "paper.yaml").model_dump()
    variant = load_scenario(CROSSING).model_dump()
    assert variant["env"]["task_allocation"] == "order"
    for d in (paper, variant):
        d.pop("name")
        d.pop("description")
        d["env"].pop("task_allocation")
    assert variant == paper


def test_the_crossing_split_sends_the_third_start_to_the_vehicle() -> None:
    # the depot is the high-value target: starts 0 and 1 serve it, start 2 ([3, 5]) the
    # vehicle, whose route crosses start 0's; paper.yaml's split sends start 1 ([5, 3])
    assert task_flags(load_scenario(CROSSING)).tolist() == [True, True, False]
    assert task_flags(load_scenario(ROOT / "scenarios" / "paper.yaml")).tolist() == [
        True, False, True]


def test_hybrids_suite_trains_each_learned_entry() -> None:
    suite = load_suite(ROOT / "scenarios" / "suites" / "hybrids.yaml")
    assert [Path(p).name for p in suite.scenarios] == ["paper_crossing.yaml"]
    trained = {m.column: m.train for m in suite.methods if m.train is not None}
    assert set(trained) == {"vdn", "vdn-shield", "assign-vdn"}
    assert len({(t.episodes, t.seed) for t in trained.values()}) == 1
    assert len(suite.seeds) == 10
