"""Training dashboards: every curve and evaluation row, also sent to TensorBoard or W&B.

``curve.csv`` and ``eval.csv`` are always written (the ``csv`` logger is just them). The
``tensorboard`` logger writes event files under ``RUN/tensorboard/`` (open them with
``tensorboard --logdir RUN``); ``wandb`` logs a run under ``RUN/wandb/``, offline unless an
account is set up (``WANDB_API_KEY`` or ``wandb login``). Each scalar of a row is logged
under ``curve/<column>`` or ``eval/<column>`` at the row's episode, so the return, every
reward term, ε, the learning rate, the loss and the greedy evaluations are seen step by step.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

from toolkit.errors import ConfigError

#: The logger names ``--logger`` takes.
LOGGERS = ("csv", "tensorboard", "wandb")
#: The W&B key every row carries its episode under (the x-axis of its charts).
WANDB_STEP = "episode"


class ScalarSink(Protocol):
    """Where logged rows go besides the CSV files."""

    def log_rows(self, group: str, rows: Sequence[Mapping[str, Any]]) -> None:
        """Log every finite scalar of ``rows`` under ``group/<column>`` at the row's episode."""

    def close(self) -> None:
        """Flush and release the sink."""


def _scalars(row: Mapping[str, Any]) -> dict[str, float]:
    """The finite numeric values of a row, as floats."""
    out: dict[str, float] = {}
    for key, value in row.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            try:
                value = float(value)  # numpy scalars
            except (TypeError, ValueError):
                continue
        if math.isfinite(float(value)):
            out[str(key)] = float(value)
    return out


class TensorBoardSink:
    """Event files through PyTorch's ``SummaryWriter`` (needs the ``tensorboard`` package)."""

    def __init__(self, run_dir: Path, resume_after: int | None = None) -> None:
        """Open ``RUN/tensorboard``; a resumed run drops the events logged after episode
        ``resume_after`` (those episodes run again, as in curve.csv)."""
        try:
            from torch.utils.tensorboard import SummaryWriter
        except ImportError:
            raise ConfigError("--logger", "tensorboard", "needs the tensorboard package: pip "
                              "install 'recon-uav[dashboards]'") from None
        purge = None if resume_after is None else resume_after + 1
        self.writer = SummaryWriter(log_dir=str(Path(run_dir) / "tensorboard"),
                                    purge_step=purge)

    def log_rows(self, group: str, rows: Sequence[Mapping[str, Any]]) -> None:
        """Add every finite scalar of each row at its episode."""
        for row in rows:
            values = _scalars(row)
            step = int(values.get("episode", 0))
            for key, value in values.items():
                if key != "episode":
                    self.writer.add_scalar(f"{group}/{key}", value, global_step=step)
        self.writer.flush()

    def close(self) -> None:
        """Flush and close the event file."""
        self.writer.close()


class WandbSink:
    """A Weights & Biases run, offline unless an account is configured.

    Rows are logged with their ``episode`` as W&B's x-axis (``define_metric``), not as its
    step: evaluation rows come after the curve rows of later episodes, and W&B drops a row
    whose step went back. A resumed run logs a new W&B run from its checkpoint's episode on.
    """

    def __init__(self, run_dir: Path, name: str, config: Mapping[str, Any]) -> None:
        try:
            import wandb
        except ImportError:
            raise ConfigError("--logger", "wandb", "needs the wandb package: pip install "
                              "'recon-uav[dashboards]'") from None
        mode = "online" if os.environ.get("WANDB_API_KEY") else "offline"
        self.run = wandb.init(dir=str(run_dir), name=name, config=dict(config), mode=mode,
                              reinit="create_new")
        self.run.define_metric(WANDB_STEP)
        for group in ("curve", "eval"):
            self.run.define_metric(f"{group}/*", step_metric=WANDB_STEP)

    def log_rows(self, group: str, rows: Sequence[Mapping[str, Any]]) -> None:
        """Log each row's scalars with its episode."""
        for row in rows:
            values = _scalars(row)
            step = int(values.pop("episode", 0))
            self.run.log({WANDB_STEP: step, **{f"{group}/{k}": v for k, v in values.items()}})

    def close(self) -> None:
        """Finish the run."""
        self.run.finish()


def open_sink(kind: str, run_dir: Path, name: str, config: Mapping[str, Any],
              resume_after: int | None = None) -> ScalarSink | None:
    """The sink of logger ``kind`` for a run folder, or None for ``csv`` (the CSVs alone);
    ``resume_after`` is the episode a resumed run goes on from."""
    if kind == "csv":
        return None
    if kind == "tensorboard":
        return TensorBoardSink(run_dir, resume_after)
    if kind == "wandb":
        return WandbSink(run_dir, name, config)
    raise ConfigError("--logger", "-", f"unknown logger {kind!r}; use one of {', '.join(LOGGERS)}")
