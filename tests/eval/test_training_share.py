"""Suite entries that train the same thing share one training run (the hybrids train the
bare learner), and a resumed benchmark reuses that run for all of them."""

from __future__ import annotations

import json
from pathlib import Path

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
                {"name": "assign-vdn", "train": {"episodes": 5, "seed": 1}},  # another seed
                {"name": "assign-vdn-shield", "train": train},
                {"name": "qmix", "train": train},
            ],
            "seeds": 1,
        },
        "share.yaml",
    )


def test_hybrids_name_the_bare_learner_as_what_they_train():
    assert trained_name("vdn-shield") == "vdn"
    assert trained_name("assign-qmix") == "qmix"
    assert trained_name("assign-vdn-shield") == "vdn"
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
            (s, ("vdn", "vdn-shield", "assign-vdn-shield"), "vdn"),
            (s, ("assign-vdn",), "assign-vdn"),
            (s, ("qmix",), "qmix"),
        ]
    assert served == sorted(expected)


def test_shared_entries_get_the_same_checkpoint_and_resume_reuses_it(tmp_path: Path):
    suite = _suite()
    names = {p: Path(p).stem for p in suite.scenarios}
    calls: list[TrainJob] = []

    def runner(jobs):
        for job in jobs:
            calls.append(job)
            run_dir = Path(job.run_dir)
            run_dir.mkdir(parents=True, exist_ok=True)
            ckpt = run_dir / "policy_best.pt"
            ckpt.write_text(job.entry.column)
            yield job, ckpt

    specs = train_methods(suite, tmp_path, names, runner=runner)
    assert len(calls) == 6
    for path in suite.scenarios:
        shared = {specs[(label, path)].split("=", 1)[1]
                  for label in ("vdn", "vdn-shield", "assign-vdn-shield")}
        assert shared == {str((tmp_path / "train" / "vdn" / names[path] / "policy_best.pt")
                              .resolve())}
        assert specs[("vdn-shield", path)].startswith("vdn-shield=")
        assert specs[("assign-vdn", path)] != specs[("vdn", path)]
        marker = json.loads((tmp_path / "train" / "vdn" / names[path] / "trained.json")
                            .read_text())
        assert marker["method"] == "vdn"
    calls.clear()
    again = train_methods(suite, tmp_path, names, runner=runner)
    assert calls == [] and again == specs
