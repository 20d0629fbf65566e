"""Training the learned methods a suite asks for, before their episodes run.

A method entry with ``train: {episodes: E, seed: S, options: {...}}`` is trained once per
scenario of the suite, into ``DIR/train/LABEL/SCENARIO/`` (checkpoint and learning curve);
an existing checkpoint there is reused, so a resumed benchmark does not train again.
"""

from __future__ import annotations

from pathlib import Path

from toolkit.eval.suite import MethodEntry, Suite

#: File name of the learning curve a training run writes beside its checkpoint.
CURVE_FILE = "curve.csv"


def train_dir(out_dir: Path, label: str, scenario: str) -> Path:
    """Where the training run of ``label`` on ``scenario`` lives."""
    return out_dir / "train" / label / scenario


def train_one(entry: MethodEntry, scenario_path: str, run_dir: Path) -> Path:
    """Train ``entry`` on one scenario into ``run_dir``; return the checkpoint path."""
    from toolkit.learn.train import train_for_bench

    assert entry.train is not None
    return Path(
        train_for_bench(
            algorithm=entry.name,
            scenario=scenario_path,
            out_dir=run_dir,
            episodes=entry.train.episodes,
            seed=entry.train.seed,
            options=dict(entry.train.options),
        )
    )


def train_methods(suite: Suite, out_dir: Path, names: dict[str, str]) -> dict[tuple[str, str], str]:
    """Return the method spec for every (label, scenario path), training where asked."""
    specs: dict[tuple[str, str], str] = {}
    for entry in suite.methods:
        for path in suite.scenarios:
            if entry.train is None:
                specs[(entry.column, path)] = entry.spec()
                continue
            run_dir = train_dir(out_dir, entry.column, names[path])
            found = sorted(run_dir.glob("checkpoint*")) if run_dir.is_dir() else []
            ckpt = found[0] if found else None
            if ckpt is None:
                ckpt = train_one(entry, path, run_dir)
            specs[(entry.column, path)] = entry.spec(checkpoint=str(ckpt))
    return specs
