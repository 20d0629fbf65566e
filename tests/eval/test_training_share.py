"""Suite entries that train the same thing share one training run (a shielded learner trains
the bare learner; the allocation hybrids train with the allocation in the loop, a run of
their own that ``assign-vdn-shield`` shares with ``assign-vdn``), and a resumed benchmark
reuses that run for all of them."""

from __future__ import annotations

import json
from pathlib import Path

from training_helpers import fake_runner

from toolkit.eval.suite import suite_from_dict
from toolkit.eval.training import TrainJob, train_methods, training_jobs
from toolkit.methods import trained_name

SCENARIOS = ["tiny", "paper"]


def _suite():
    train = {"episodes": 5, "seed": 0}
    return suite_from_dict(
        {
            "name": "share",
            "scenarios": SCENARIOS,
            "methods": [
                "sweep",
                {"name": "vdn", "train": train},
                {"name": "vdn-shield", "train": train},
                {"name": "assign-vdn", "train": train},
                {"name": "assign-vdn-shield", "train": train},
                {"name": "assign-qmix", "train": {"episodes": 5, "seed": 1}},  # another seed
                {"name": "qmix", "train": train},
            ],
            "seeds": 1,
        },
        "share.yaml",
    )


def test_shielded_learners_train_the_bare_learner_and_allocation_hybrids_their_own():
    assert trained_name("vdn-shield") == "vdn"
    assert trained_name("assign-qmix") == "assign-qmix"
    assert trained_name("assign-vdn") == "assign-vdn"
    assert trained_name("assign-vdn-shield") == "assign-vdn"
    assert trained_name("vdn") == "vdn" and trained_name("classical") == "classical"


def test_one_run_per_trained_method_scenario_and_train_section(tmp_path: Path):
    suite = _suite()
    names = {p: Path(p).stem for p in suite.scenarios}
    jobs = training_jobs(suite, tmp_path, names)
    served = sorted(
        (names[j.scenario_path], tuple(e.column for e in j.entries), Path(j.run_dir).parent.name)
        for j in jobs
    )
    expected = []
    for s in SCENARIOS:
        expected += [
            (s, ("vdn", "vdn-shield"), "vdn"),
            (s, ("assign-vdn", "assign-vdn-shield"), "assign-vdn"),
            (s, ("assign-qmix",), "assign-qmix"),
            (s, ("qmix",), "qmix"),
        ]
    assert served == sorted(expected)


def test_shared_entries_get_the_same_checkpoint_and_resume_reuses_it(tmp_path: Path):
    suite = _suite()
    names = {p: Path(p).stem for p in suite.scenarios}
    calls: list[TrainJob] = []
    runner = fake_runner(calls, lambda job: job.entry.column)
    specs = train_methods(suite, tmp_path, names, runner=runner)
    assert len(calls) == 8
    # largest first: paper's 3 UAVs before tiny's 2, the 5-episode runs in suite order
    assert [(names[j.scenario_path], j.entry.column) for j in calls] == [
        ("paper", "vdn"), ("paper", "assign-vdn"), ("paper", "assign-qmix"), ("paper", "qmix"),
        ("tiny", "vdn"), ("tiny", "assign-vdn"), ("tiny", "assign-qmix"), ("tiny", "qmix")]
    for path in suite.scenarios:
        for run, labels in (("vdn", ("vdn", "vdn-shield")),
                            ("assign-vdn", ("assign-vdn", "assign-vdn-shield"))):
            shared = {specs[(label, path, 0)].split("=", 1)[1] for label in labels}
            assert shared == {str((tmp_path / "train" / run / names[path] / "policy_best.pt")
                                  .resolve())}
            marker = json.loads((tmp_path / "train" / run / names[path] / "trained.json")
                                .read_text())
            assert marker["method"] == run
        assert specs[("vdn-shield", path, 0)].startswith("vdn-shield=")
        assert specs[("assign-vdn-shield", path, 0)].startswith("assign-vdn-shield=")
        assert specs[("assign-vdn", path, 0)] != specs[("vdn", path, 0)]
        assert specs[("assign-qmix", path, 1)] != specs[("qmix", path, 0)]
    calls.clear()
    again = train_methods(suite, tmp_path, names, runner=runner)
    assert calls == [] and again == specs
