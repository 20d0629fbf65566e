"""Safe checkpoints: plain dicts of tensors, ints, floats and strings, written atomically.

Files are written with ``torch.save`` to a hidden temporary file in the same folder, synced,
then renamed over the target, so a killed process never leaves a half-written checkpoint.
They are read back with ``torch.load(weights_only=True)``: nothing but tensors and plain
containers is ever unpickled. Every failure raises :class:`CheckpointError` naming the
file and the reason.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import torch

from toolkit.errors import CheckpointError
from toolkit.resources import find_shipped

#: Value of the ``format`` key that marks a recon learner checkpoint.
FORMAT = "recon-learner"
#: Layout version; bump when the keys change.
VERSION = 1
#: ``kind`` of a full training checkpoint (resumable) and of a bare policy.
KIND_TRAINING = "training"
KIND_POLICY = "policy"
#: ``kind`` of a replay segment (episodes only; see :mod:`toolkit.learn.replay_store`).
KIND_REPLAY = "replay"


def save_atomic(payload: dict[str, Any], path: Path) -> None:
    """Write ``payload`` (plus format/version keys) to ``path`` atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    data = {"format": FORMAT, "version": VERSION, **payload}
    with open(tmp, "wb") as fh:
        torch.save(data, fh)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def load_checkpoint(path: Path, kinds: tuple[str, ...] = (KIND_TRAINING, KIND_POLICY)) -> dict:
    """Load and check a checkpoint; raise CheckpointError for a missing, corrupted,
    truncated or foreign file, or one of a kind not in ``kinds``. A shipped checkpoint's
    repository path (``reports/checkpoints/vdn_paper_seed0.pt``) works from any directory."""
    path = Path(path)
    if not path.exists():
        path = find_shipped(path, "reports/checkpoints", suffix=".pt") or path
    if path.is_dir():
        raise CheckpointError(str(path), "file", "is a folder, not a checkpoint file")
    if not path.is_file():
        raise CheckpointError(str(path), "file", "no such checkpoint file")
    try:
        with warnings.catch_warnings():  # torch warns about foreign pickle protocols
            warnings.simplefilter("ignore", UserWarning)
            data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises several types for damaged zip/pickle data
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        if reason.startswith("Weights only load failed"):  # torch's text advises unsafe loading
            reason = "it holds more than tensors and plain containers, or is not a torch file"
        raise CheckpointError(
            str(path), "file", f"corrupted, truncated or unsafe checkpoint ({reason[:200]})"
        ) from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(str(path), "format", "not a recon learner checkpoint")
    if data.get("version") != VERSION:
        raise CheckpointError(
            str(path), "version", f"layout version {data.get('version')!r}, expected {VERSION}"
        )
    if data.get("kind") not in kinds:
        expected = " or ".join(kinds)
        raise CheckpointError(
            str(path), "kind", f"checkpoint kind {data.get('kind')!r}, expected {expected}"
        )
    required = ("first", "count") if data["kind"] == KIND_REPLAY else ("config", "spec", "agent")
    for key in required:
        if key not in data:
            raise CheckpointError(str(path), key, "missing from checkpoint")
    return data
