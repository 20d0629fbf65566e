"""scripts/pipeline_seeds.py: a bad setting is one located line and exit 2."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[2]


def test_a_bad_setting_names_the_field_and_exits_2() -> None:
    spec = importlib.util.spec_from_file_location("pipeline_seeds",
                                                  ROOT / "scripts" / "pipeline_seeds.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    result = CliRunner().invoke(module.app, [str(ROOT / "scenarios" / "tiny.yaml"),
                                             "--set", "belief_search.belief.stream=-1"])
    assert result.exit_code == 2
    assert "belief_search.belief.stream" in result.output
    assert "Traceback" not in result.output
