"""The replay on disk, incrementally: each episode is written once, in segment files.

A checkpoint of a run records how many episodes the replay had received (``added``); the
episodes themselves live in ``replay/ep<first>-<stop>.pt`` files next to it, one per
checkpoint, holding the episodes added since the one before. Loading writes every
segment's episodes that are still in the replay (numbers ``added − size … added − 1``)
back into their slots. A segment whose episodes have all been overwritten is deleted
after the next checkpoint; a segment beyond the checkpoint (left by a run killed between
writing it and the checkpoint) is ignored and then replaced. Files are written atomically
and read with ``weights_only`` like every checkpoint (:mod:`toolkit.learn.checkpoint`).
"""

from __future__ import annotations

import re
from pathlib import Path

from toolkit.errors import CheckpointError
from toolkit.learn.buffer import EpisodeReplay
from toolkit.learn.checkpoint import KIND_REPLAY, load_checkpoint, save_atomic

REPLAY_DIR = "replay"
_NAME = re.compile(r"^ep(\d{9})-(\d{9})\.pt$")


def _segments(folder: Path) -> list[tuple[int, int, Path]]:
    """(first, stop, path) of every segment file in ``folder``, oldest first."""
    if not folder.is_dir():
        return []
    out = []
    for path in folder.iterdir():
        m = _NAME.match(path.name)
        if m:
            out.append((int(m.group(1)), int(m.group(2)), path))
    return sorted(out)


class ReplayStore:
    """Writes and reads one run's replay segments under ``run_dir/replay``."""

    def __init__(self, run_dir: Path) -> None:
        self.folder = Path(run_dir) / REPLAY_DIR
        self.saved_upto = 0
        """Episodes already on disk (every number below this one)."""

    def save_new(self, replay: EpisodeReplay) -> int:
        """Write the episodes added since the last save as one segment (none: no file);
        return the bytes written."""
        first, stop = max(self.saved_upto, replay.first_stored), replay.added
        for _, seg_stop, path in _segments(self.folder):
            if seg_stop > first:  # from a run killed before its checkpoint: stale
                path.unlink()
        if stop <= first:
            return 0
        path = self.folder / f"ep{first:09d}-{stop:09d}.pt"
        save_atomic({"kind": KIND_REPLAY, **replay.episodes(first, stop)}, path)
        self.saved_upto = stop
        return path.stat().st_size

    def prune(self, replay: EpisodeReplay) -> None:
        """Delete the segments whose episodes have all left the replay."""
        for _, stop, path in _segments(self.folder):
            if stop <= replay.first_stored:
                path.unlink()

    def load(self, replay: EpisodeReplay, added: int, checkpoint: Path) -> None:
        """Fill ``replay`` with the episodes of a checkpoint that had received ``added``."""
        replay.set_counters(added)
        need = replay.first_stored
        for first, stop, path in _segments(self.folder):
            lo, hi = max(first, replay.first_stored), min(stop, added)
            if hi <= lo:
                continue
            if lo > need:
                break
            data = load_checkpoint(path, kinds=(KIND_REPLAY,))
            try:
                part = EpisodeReplay.slice_episodes(data, lo, hi)
                replay.put_episodes(part)
            except (KeyError, ValueError, RuntimeError) as exc:
                raise CheckpointError(str(path), "contents", f"does not fit this run: {exc}") \
                    from None
            need = max(need, hi)
        if need < added:
            raise CheckpointError(str(checkpoint), "replay",
                                  f"episodes {need}..{added - 1} are missing from "
                                  f"{self.folder}")
        self.saved_upto = added
