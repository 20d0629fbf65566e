"""Constants shared by the learner tests (imported by name: tests/learn is on sys.path)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"

#: Small-budget options: 2 copies, learning from the second round, checkpoints and greedy
#: evaluations (2 episodes) every round.
TINY_OPTIONS = (
    "num_envs=2", "checkpoint_every=2", "learning_starts=60", "train_every=40",
    "batch_size=64", "updates_per_train=2", "hidden=32", "eval_every=2", "eval_episodes=2",
)


def logged_scalars(csv: Path, group: str) -> dict[str, list[tuple[int, float]]]:
    """What a dashboard should hold for a run's CSV: every finite value of each column but
    ``episode``, tagged ``group/column``, with its row's episode, in row order."""
    import math

    import pandas as pd

    table = pd.read_csv(csv)
    out: dict[str, list[tuple[int, float]]] = {}
    for _, row in table.iterrows():
        for col in table.columns:
            if col != "episode" and math.isfinite(row[col]):
                out.setdefault(f"{group}/{col}", []).append((int(row["episode"]), row[col]))
    return out


def assert_same_segments(a: Path, b: Path) -> None:
    """Both runs hold the same replay segment files with the same episodes."""
    names = sorted(p.name for p in (a / "replay").iterdir())
    assert names == sorted(p.name for p in (b / "replay").iterdir()) and names
    for name in names:
        sa = torch.load(a / "replay" / name, weights_only=True)
        sb = torch.load(b / "replay" / name, weights_only=True)
        assert sa.keys() == sb.keys()
        for key, value in sa.items():
            if isinstance(value, torch.Tensor):
                assert torch.equal(value, sb[key]), (name, key)


class NearestAllocator:
    """A stand-in allocator for training tests, importable as
    ``learn_helpers:NearestAllocator``: every alive UAV serves the undetected target whose
    report is nearest to it (−1 when none is left)."""

    def allocate(self, briefing, percept, seed: int):
        import numpy as np

        out = np.full(briefing.n_uavs, -1, dtype=np.int64)
        open_t = np.flatnonzero(~np.asarray(percept.detected))
        if len(open_t) == 0:
            return out
        d = np.linalg.norm(np.asarray(percept.pos)[:, None, :2]
                           - np.asarray(briefing.reports)[None, open_t, :2], axis=2)
        alive = np.asarray(percept.alive)
        out[alive] = open_t[d.argmin(axis=1)][alive]
        return out


def two_target_tiny(folder: Path) -> Path:
    """tiny.yaml with a second, high-value target near the UAVs' start, written into
    ``folder``: an allocation then splits the team."""
    import yaml

    data = yaml.safe_load(TINY.read_text())
    data["targets"].append({"id": "post", "value_class": "high", "value": 5.0,
                            "position": [4.0, 12.0, 0.0], "threat_radius": 1.0,
                            "report": {"position": None, "sigma": 0.5}})
    path = Path(folder) / "tiny2.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def assert_flag_game_solved(agent: Callable) -> None:
    """Every agent answers right in at least 95 % of the flag game's teams of each size
    (2-4; the optimum is 1, a constant answer scores about 0.6), acting greedily on the
    values ``agent(obs, last_action)`` returns (its first output: (B, N, A))."""
    from toolkit.learn.toy import FlagGameBatch

    env = FlagGameBatch(512)
    obs, _, present = env.reset(seed=10**6)
    with torch.no_grad():
        q = agent(torch.from_numpy(obs), torch.full((512, 4), -1))[0]
    right = (q.argmax(-1).numpy() == env.answer()) | ~present
    for size in (2, 3, 4):
        team = env._size == size
        assert team.sum() > 50
        assert right[team].all(axis=1).mean() >= 0.95, size


def logged_run(run: Path, scenario: Path, logger: str) -> dict[str, list[tuple[int, float]]]:
    """Train 4 tiny episodes into ``run`` with ``logger`` and return every scalar its
    curve.csv and eval.csv hold, by tag (``curve/COL``, ``eval/COL``)."""
    from toolkit.learn.run import start_training
    from toolkit.learn.train import CURVE_CSV, EVAL_CSV

    start_training("vdn", run, scenario=scenario, episodes=4, seed=0, progress=False,
                   overrides=(*TINY_OPTIONS, "eval_every=2", f"logger={logger}"))
    expected = {**logged_scalars(run / CURVE_CSV, "curve"),
                **logged_scalars(run / EVAL_CSV, "eval")}
    assert any(t.startswith("eval/") for t in expected)
    assert {"curve/team_return", "curve/epsilon", "curve/loss"} <= set(expected)
    return expected


def killed_and_resumed(cfg: object, folder: Path) -> tuple[object, object]:
    """A cue-game run of ``cfg`` (seed 3, 40 episodes) played whole in ``folder/full`` and,
    in ``folder/cut``, killed after 28 episodes and resumed; asserts the two curves are the
    same and returns (the whole run's trainer loaded from its checkpoint, the resumed
    trainer) for the caller to compare their learners."""
    from toolkit.learn.toy import CueGameBatch
    from toolkit.learn.train import CURVE_CSV, Trainer

    full, cut = folder / "full", folder / "cut"
    Trainer(cfg, CueGameBatch(4), full, seed=3).run(episodes=40, progress=False)
    Trainer(cfg, CueGameBatch(4), cut, seed=3).run(episodes=40, progress=False, stop_after=28)
    resumed = Trainer(cfg, CueGameBatch(4), cut, seed=3)
    resumed.run(episodes=40, resume=True, progress=False)
    assert (full / CURVE_CSV).read_text() == (cut / CURVE_CSV).read_text()
    again = Trainer(cfg, CueGameBatch(4), full, seed=3)
    again.load_checkpoint(full / "checkpoint.pt")
    return again, resumed
