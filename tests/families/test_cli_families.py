"""``recon generate``, ``recon validate`` on family files and ``recon show --family``: the
files they write, and one line with exit code 2 for what a user can get wrong."""

from __future__ import annotations

from pathlib import Path

import pytest
from cli_driver import run_recon as _recon

from toolkit.families import draw, load_family
from toolkit.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def test_generate_writes_the_draws_commented_with_family_and_index(monkeypatch, capsys,
                                                                   tmp_path: Path) -> None:
    code, out, _ = _recon(monkeypatch, capsys, "generate", "urban", "--draws", "2",
                          "--split", "test", "--out", str(tmp_path))
    assert code == 0
    assert "wrote 2 draws of urban (split test, indices 110000..110001)" in out
    assert "rejection rate" in out
    fam = load_family("urban")
    for index in (110000, 110001):
        path = tmp_path / f"urban-{index:05d}.yaml"
        text = path.read_text()
        assert text.startswith(f"# Draw {index} of family urban")
        assert load_scenario(path).model_dump() == draw(fam, index).scenario.model_dump()


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["generate", "urban", "--draws", "0"], "--draws: 0: must be >= 1"),
        (["generate", "urban", "--split", "holdout"], "not a split of family 'urban'"),
        (["generate", "urban", "--draws", "20000", "--split", "test"], "--start"),
        (["generate", "atlantis"], "no such family file or shipped family"),
        (["show", "--family", "clutter", "--scenario", "paper", "--method", "sweep", "--out",
          "x.png"], "give --scenario or --family, not both"),
        (["show", "--family", "clutter", "--cell", "99", "--method", "sweep", "--out", "x.png"],
         "no sweep cell 99"),
    ],
)
def test_bad_flags_give_one_line_and_exit_two(monkeypatch, capsys, tmp_path: Path,
                                              args: list[str], words: str) -> None:
    if args[0] == "generate":
        args = [*args, "--out", str(tmp_path / "out")]
    code, _, err = _recon(monkeypatch, capsys, *args)
    assert code == 2
    assert words in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()  # nothing half-written


def test_validate_checks_family_files_and_their_first_draw(monkeypatch, capsys,
                                                           tmp_path: Path) -> None:
    crowded = tmp_path / "crowded.yaml"
    crowded.write_text("name: crowded\nbase: paper\nparameters: {obstacle_count: 900}\n"
                       "obstacles: {kind: cylinders}\nvalidity: {max_tries: 3}\n")
    shipped = str(ROOT / "scenarios" / "families" / "wind.yaml")
    code, out, err = _recon(monkeypatch, capsys, "validate", shipped, str(crowded))
    assert code == 2
    assert out.startswith(f"ok  {shipped}  (family wind, 3 parameters")
    assert f"{crowded}: obstacles.min_gap: unsatisfiable" in err
