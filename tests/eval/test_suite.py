"""Suite files: the shipped ones load; bad ones name file, field and reason."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from toolkit.errors import SuiteError
from toolkit.eval.suite import load_suite

SUITES = Path(__file__).resolve().parents[2] / "scenarios" / "suites"


@pytest.mark.parametrize("name", ["quick", "full", "paper_experiment", "robustness",
                                  "generalist_bench", "generalist", "generalist_test",
                                  "generalist_train"])
def test_shipped_suites_load(name):
    suite = load_suite(SUITES / f"{name}.yaml")
    assert suite.name == name
    assert all(Path(p).is_file() for p in suite.scenarios)
    assert len(set(suite.labels())) == len(suite.methods)


def test_names_specs_and_seeds_expand(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({
        "name": "s",
        "scenarios": ["tiny"],
        "methods": ["sweep", "vdn=ck.pt", {"name": "qmix", "label": "qmix-10",
                                           "train": {"episodes": 10}}],
        "seeds": [4, 2],
    }))
    suite = load_suite(path)
    assert suite.seeds == (4, 2)
    assert suite.labels() == ["sweep", "vdn", "qmix-10"]
    assert [m.spec() for m in suite.methods] == ["sweep", "vdn=ck.pt", "qmix"]
    assert suite.methods[2].spec(checkpoint="x.pt") == "qmix=x.pt"
    assert suite.methods[2].train.episodes == 10
    assert Path(suite.scenarios[0]).name == "tiny.yaml"


GOOD = {"name": "s", "scenarios": ["tiny"], "methods": ["sweep"], "seeds": 2}


@pytest.mark.parametrize(
    ("change", "field", "reason"),
    [
        ({"methods": ["nosuch"]}, "methods.0.name", "unknown method 'nosuch'"),
        ({"methods": ["sweep", "sweep"]}, "methods.1.label", "repeats"),
        ({"scenarios": ["atlantis"]}, "scenarios.0", "no scenario file"),
        ({"scenarios": []}, "scenarios", "at least 1"),
        ({"seeds": 0}, "seeds", "positive integer"),
        ({"seeds": [1, 1]}, "seeds", "repeat"),
        ({"seeds": [-1]}, "seeds", "must be in 0..4294967295"),
        ({"colour": "red"}, "colour", "Extra inputs"),
        ({"methods": [{"name": "vdn", "train": {"episodes": 0}}]}, "methods.0.train.episodes",
         "greater than 0"),
        ({"methods": [{"name": "vdn", "checkpoint": "a", "train": {"episodes": 3}}]},
         "methods.0", "at most one"),
        ({"keep_logs": -1}, "keep_logs", "greater than or equal"),
        ({"axis": {"label": "wind", "points": {"tiny": 0, "paper": 2}}}, "axis.points.paper",
         "not the name of one of the suite's scenarios"),
        ({"axis": {"label": "wind", "points": {"tiny": 0}}}, "axis.points", "at least 2"),
        # labels are data, not paths; seeds fit the RNGs; nothing is run twice silently
        ({"methods": [{"name": "sweep", "label": "../../../x"}]}, "methods.0.label",
         "'../../../x' holds characters a label cannot have"),
        ({"methods": [{"name": "sweep", "label": "a,b"}]}, "methods.0.label",
         "'a,b' holds characters"),
        ({"methods": [{"name": "sweep", "label": ""}]}, "methods.0.label", "at least 1"),
        ({"seeds": [2**70]}, "seeds", "must be in 0..4294967295"),
        ({"seeds": 10**9}, "seeds", "at most 100000 seeds"),
        ({"scenarios": ["tiny", "tiny"]}, "scenarios.1", "'tiny' repeats scenarios.0"),
        ({"methods": ["sweep=foo"]}, "methods.0.name", "sweep takes no argument"),
        # a bad learner option is found before anything runs, under its own field
        ({"methods": [{"name": "vdn", "train": {"episodes": 3, "options": {"lr": -1}}}]},
         "methods.0.train.options.lr", "must be > 0"),
        ({"methods": [{"name": "qmix-shield", "train": {"episodes": 3,
                                                        "options": {"preset": "nosuch"}}}]},
         "methods.0.train.options.preset", "unknown preset"),
        ({"methods": [{"name": "assign-vdn", "train": {"episodes": 3,
                                                       "options": {"colour": 1}}}]},
         "methods.0.train.options.colour", "unknown option"),
    ],
)
def test_bad_suites_name_file_field_and_reason(tmp_path, change, field, reason):
    path = tmp_path / "bad.yaml"
    data = dict(GOOD)
    data.update(change)
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(SuiteError) as info:
        load_suite(path)
    err = info.value
    assert err.file == str(path)
    assert err.field == field
    assert reason in err.reason
    assert str(err).startswith(f"{path}: {field}: ")


def test_missing_name_unreadable_and_non_mapping_files(tmp_path):
    with pytest.raises(SuiteError, match="no such file"):
        load_suite(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(SuiteError, match="not valid YAML"):
        load_suite(bad)
    bad.write_text("- just\n- a list\n")
    with pytest.raises(SuiteError, match="must be a mapping"):
        load_suite(bad)
    bad.write_text(yaml.safe_dump({"scenarios": ["tiny"], "methods": ["sweep"], "seeds": 1}))
    with pytest.raises(SuiteError, match="name: Field required"):
        load_suite(bad)


def test_a_method_can_be_limited_to_some_scenarios(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({
        "name": "s", "scenarios": ["tiny", "paper"], "seeds": 1,
        "methods": ["sweep", {"name": "vdn", "checkpoint": "p.pt", "scenarios": ["paper"]}],
    }))
    suite = load_suite(path)
    tiny, paper = suite.scenarios
    assert suite.runs_on(suite.methods[0], tiny) and suite.runs_on(suite.methods[0], paper)
    assert suite.runs_on(suite.methods[1], paper) and not suite.runs_on(suite.methods[1], tiny)
    path.write_text(yaml.safe_dump({
        "name": "s", "scenarios": ["tiny"], "seeds": 1,
        "methods": [{"name": "sweep", "scenarios": ["paper"]}],
    }))
    with pytest.raises(SuiteError) as info:
        load_suite(path)
    assert info.value.field == "methods.0.scenarios.0"
    assert "not one of the suite's scenarios" in info.value.reason


def test_checkpoints_resolve_from_the_suite_folder(tmp_path, monkeypatch):
    (tmp_path / "ck.pt").write_bytes(b"x")
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"name": "s", "scenarios": ["tiny"], "seeds": 1,
                                    "methods": [{"name": "vdn", "checkpoint": "ck.pt"}]}))
    monkeypatch.chdir(tmp_path.parent)
    suite = load_suite(path)
    assert Path(suite.methods[0].checkpoint).resolve() == (tmp_path / "ck.pt").resolve()
