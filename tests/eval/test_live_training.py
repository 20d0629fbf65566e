"""A training task's progress files, followed and mirrored piece by piece, equal the files
at every point: appended rows, a rewritten (shorter) curve, a new config; a run whose folder
came back is left alone. The queue here is a list standing in for Ray's."""

from __future__ import annotations

import time
from pathlib import Path

from toolkit.eval.live_training import FOLLOWED, FileFollower, Mirror, follow


class ListQueue:
    """The part of ``ray.util.queue.Queue`` used, over a list."""

    def __init__(self) -> None:
        self.items: list = []

    def put_nowait_batch(self, items: list) -> None:
        self.items.extend(items)

    def qsize(self) -> int:
        return len(self.items)

    def get_nowait_batch(self, n: int) -> list:
        out, self.items = self.items[:n], self.items[n:]
        return out


def _same(a: Path, b: Path) -> None:
    """The followed files of task folder ``a`` are those of ``b``, byte for byte; ``b`` has
    no other file."""
    files = sorted(p.relative_to(a) for p in a.rglob("*") if p.name in FOLLOWED)
    assert files == sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    for rel in files:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel


def test_mirrored_files_follow_appends_rewrites_and_a_new_config(tmp_path):
    task, driver, queue = tmp_path / "task", tmp_path / "driver", ListQueue()
    follower, mirror = FileFollower(task, 0), Mirror(queue, {0: driver})
    task.mkdir()

    def step() -> int:
        queue.put_nowait_batch(follower.pieces())
        n = mirror.drain()
        _same(task, driver)
        return n

    (task / "config.json").write_text('{"episodes": 4}')
    (task / "curve.csv").write_text("episode,r\n1,0.5\n")
    (task / "policy.pt").write_bytes(b"not followed")
    assert step() == 2
    assert step() == 0  # nothing new: nothing sent
    with open(task / "curve.csv", "a") as fh:
        fh.write("2,0.7\n3,")  # a line still being written
    (task / "eval.csv").write_text("episode,eval_success\n2,0.25\n")
    assert step() == 2
    (task / "curve.csv").write_text("episode,r\n1,0.5\n")  # rewritten shorter (a resume)
    (task / "config.json").write_text('{"episodes": 40}')
    assert step() == 2
    mirror.close(0)
    (task / "curve.csv").write_text("episode,r\n")
    queue.put_nowait_batch(follower.pieces())
    assert mirror.drain() == 1
    assert (driver / "curve.csv").read_text() == "episode,r\n1,0.5\n"  # a closed run stays


def test_follow_sends_the_last_bytes_before_the_block_ends(tmp_path):
    task, driver, queue = tmp_path / "task", tmp_path / "driver", ListQueue()
    with follow(task, 3, queue, period_s=60.0):  # no periodic read within the block
        (task / "sub").mkdir(parents=True)
        (task / "sub" / "config.json").write_text('{"episodes": 2}')
        (task / "sub" / "curve.csv").write_text("episode,r\n1,0\n2,1\n")
    assert {p.run for p in queue.items} == {3}
    Mirror(queue, {3: driver}).drain()
    _same(task, driver)
    with follow(task, 3, None):  # no queue: nothing followed
        pass


def test_a_failing_queue_never_fails_the_training(tmp_path):
    class Gone(ListQueue):
        def put_nowait_batch(self, items: list) -> None:
            raise ConnectionError("the queue's actor is gone")

    queue = Gone()
    with follow(tmp_path, 0, queue, period_s=0.01):
        (tmp_path / "curve.csv").write_text("episode,r\n1,0\n")
        time.sleep(0.1)
    assert queue.items == []
