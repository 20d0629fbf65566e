"""The harness freezes the objects alive before a process's first episode out of the cyclic
collector's reach: once, with no value of the episode changed, and with nothing of the
planners' bindings reported leaked at exit."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

#: The scenario file, by absolute path: the child may start in any folder.
THREAT_HEAVY = Path(__file__).resolve().parents[2] / "scenarios" / "threat_heavy.yaml"

CHILD = r"""
import gc, json, sys, yaml
import toolkit.eval.harness as harness
from toolkit.eval.metrics import TIMING_COLUMNS
from toolkit.scenario import scenario_from_dict
if sys.argv[1] == "off":
    harness._frozen = True  # as if already done: no freeze in this process
data = yaml.safe_load(open(sys.argv[2]))
data["timing"]["max_steps"] = 12
scenario = scenario_from_dict(data)
rows = [harness.run_episode(scenario, "classical", 1).row for _ in range(2)]
frozen = gc.get_freeze_count()
print(json.dumps({"frozen": frozen,
                  "rows": [{k: v for k, v in r.items() if k not in TIMING_COLUMNS}
                           for r in rows]}, default=str))
"""


def _child(mode: str) -> tuple[dict, str]:
    done = subprocess.run([sys.executable, "-c", CHILD, mode, str(THREAT_HEAVY)],
                          capture_output=True, text=True, timeout=600, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1]), done.stderr


def test_the_freeze_happens_once_changes_no_row_and_leaves_no_leak_report():
    on, err_on = _child("on")
    off, _ = _child("off")
    assert on["frozen"] > 10_000 and off["frozen"] == 0
    assert on["rows"] == off["rows"]  # the collector's pauses change no value
    assert on["rows"][0] == on["rows"][1]  # the second episode (no second freeze) alike
    assert "leaked" not in err_on  # the frozen bindings are freed at exit
