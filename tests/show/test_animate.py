"""Animations: frame count and size, UAVs drawn where the log puts them, replays equal to
flights, and bad requests refused in one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from cli_driver import run_recon as _recon
from handlogs import straight_line
from PIL import Image

from toolkit.eval.harness import run_episode
from toolkit.show.animate import (
    UAV_COLOURS,
    AnimationSettings,
    EpisodeAnimator,
    frame_times,
    sample_index,
    write_animation,
)
from toolkit.sim.log import EpisodeLog

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "scenarios" / "tiny.yaml"
FLAT = AnimationSettings(three_d=False)


def test_frame_times_follow_the_speedup_and_end_on_the_last_sample(make_log):
    log = make_log([straight_line(2.0, 1.0, 9.0, 1.0)])  # 8 s of flight at 10 Hz
    times = frame_times([log], AnimationSettings(fps=10, speedup=4.0))
    assert times[-1] == pytest.approx(log.t[-1])
    assert np.allclose(np.diff(times[:-1]), 0.4)
    assert len(times) == 21  # 0, 0.4, ..., 7.6, then 8.0
    capped = frame_times([log], AnimationSettings(fps=10, speedup=0.1, max_frames=50))
    assert len(capped) == 50


def test_gif_has_the_expected_frame_count_and_size(make_log, tmp_path):
    log = make_log([straight_line(2.0, 1.0, 9.0, 1.0), straight_line(7.0, 1.0, 5.0, 1.0)])
    settings = AnimationSettings(fps=10, speedup=4.0, three_d=False)
    path, count = write_animation([log, log], tmp_path / "two.gif", ["a", "b"], settings)
    assert count == len(frame_times([log], settings))
    with Image.open(path) as gif:
        assert gif.n_frames == count
        width, height = gif.size
    animator = EpisodeAnimator([log, log], ["a", "b"], settings)
    expected = animator.fig.canvas.get_width_height()
    animator.close()
    assert (width, height) == expected
    assert not list(tmp_path.glob(".*partial*"))  # nothing half-written left behind


def _is_colour(pixel: np.ndarray, colour: tuple[float, float, float]) -> bool:
    return bool(np.abs(pixel.astype(float) - 255 * np.asarray(colour)).max() < 40)


def test_a_uav_is_drawn_at_its_logged_position(make_log):
    path = straight_line(2.0, 1.0, 9.0, 1.0)
    log = make_log([path])
    animator = EpisodeAnimator([log], ["one"], FLAT)
    t = 3.0
    frame = animator.frame(t)
    k = sample_index(log, t)
    here = animator.top[0].pixel_of(animator.fig, *log.pos[k, 0, :2])
    ahead = animator.top[0].pixel_of(animator.fig, *log.pos[-1, 0, :2])
    animator.close()
    colour = UAV_COLOURS[0]
    col, row = (int(round(v)) for v in here)
    assert _is_colour(frame[row, col], colour)
    col, row = (int(round(v)) for v in ahead)  # where it will be at the end: nothing yet
    window = frame[row - 2:row + 3, col - 2:col + 3].reshape(-1, 3)
    assert not any(_is_colour(p, colour) for p in window)


def test_a_loss_is_marked_from_its_time_on(make_log):
    log = make_log([straight_line(2.0, 1.0, 9.0, 1.0)],
                   events=[{"t": 4.0, "kind": "collision", "uav": 0, "detail": ""}])
    animator = EpisodeAnimator([log], None, FLAT)
    panel = animator.top[0]
    animator.frame(3.9)
    before = [m.get_xydata().size for m in panel.loss_marks], panel.loss_labels[0].get_visible()
    animator.frame(4.2)
    after_xy = panel.loss_marks[0].get_xydata()
    label = panel.loss_labels[0].get_text()
    animator.close()
    assert before == ([0], False)
    assert np.allclose(after_xy[0], log.pos[sample_index(log, 4.0), 0, :2])
    assert "collision" in label and "4.0 s" in label


def test_replay_from_a_saved_log_equals_the_flown_episode(tmp_path):
    flown = run_episode(TINY, "sweep", 1).log
    saved = EpisodeLog.load(flown.save(tmp_path / "log.npz"))
    settings = AnimationSettings(three_d=True, max_frames=6)
    frames = []
    for log in (flown, saved):
        animator = EpisodeAnimator([log], ["x"], settings)
        frames.append(list(animator.frames()))
        animator.close()
    assert len(frames[0]) == len(frames[1]) == 6
    assert all(np.array_equal(a, b) for a, b in zip(*frames, strict=True))
    assert np.isfinite(saved.view_angle_deg)


def test_a_log_written_before_the_camera_fields_still_loads(make_log, tmp_path):
    log = make_log([straight_line(2.0, 1.0, 9.0, 1.0)])
    path = log.save(tmp_path / "old.npz")
    with np.load(path) as data:
        kept = {k: data[k] for k in data.files if k not in ("view_angle_deg", "camera_gimbal")}
    np.savez_compressed(path, **kept)
    old = EpisodeLog.load(path)
    assert np.isnan(old.view_angle_deg) and old.camera_gimbal is False
    animator = EpisodeAnimator([old], None, FLAT)
    animator.frame(1.0)  # footprints are left out, the rest is drawn
    assert not animator.top[0].footprints[0].get_visible()
    animator.close()


def test_show_animates_two_seeds_side_by_side_and_replays_a_log(monkeypatch, capsys,
                                                                   tmp_path):
    out = tmp_path / "two.gif"
    code, stdout, err = _recon(monkeypatch, capsys, "show", "--scenario", str(TINY),
                               "--method", "sweep", "--seeds", "0,1", "--animate", str(out))
    assert code == 0, err
    with Image.open(out) as gif:
        two_wide = gif.size[0]
    log = run_episode(TINY, "sweep", 0).log
    log.save(tmp_path / "kept.npz")
    one = tmp_path / "one.gif"
    code, stdout, err = _recon(monkeypatch, capsys, "show", "--log", str(tmp_path / "kept.npz"),
                               "--animate", str(one))
    assert code == 0, err
    with Image.open(one) as gif:
        assert 1.8 * gif.size[0] < two_wide  # two columns against one


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["show", "--scenario", str(TINY), "--method", "sweep", "--animate", "x.avi"],
         "unknown animation format '.avi'"),
        (["show", "--scenario", str(TINY), "--method", "sweep", "--out", "x.xyz"],
         "unknown figure format '.xyz'"),
        (["show", "--scenario", str(TINY), "--method", "sweep"], "give --out"),
        (["show", "--log", "kept.npz", "--scenario", str(TINY), "--animate", "x.gif"],
         "give no --scenario"),
        (["show", "--log", "nothing.npz", "--animate", "x.gif"], "nothing.npz"),
        (["show", "--scenario", str(TINY), "--methods", "sweep,classical", "--seeds", "0,1",
          "--animate", "x.gif"], "one method on several seeds"),
        (["show", "--scenario", str(TINY), "--method", "sweep", "--seeds", "0,a",
          "--animate", "x.gif"], "not a comma-separated list of integers"),
        (["show", "--scenario", str(TINY), "--method", "sweep", "--seed", "-1",
          "--animate", "x.gif"], "must be in 0.."),
        (["show", "--scenario", str(TINY), "--methods", "sweep,sweep", "--out", "x.png"],
         "a still figure draws one episode"),
    ],
)
def test_bad_show_requests_exit_2_with_one_line(monkeypatch, capsys, tmp_path, args, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "kept.npz").write_bytes(b"")
    code, _, err = _recon(monkeypatch, capsys, *args)
    assert code == 2
    assert message in err, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not list(tmp_path.glob("x.*"))


def _garbage(path: Path) -> None:
    path.write_bytes(bytes(range(256)) * 3)


def _plain_npy(path: Path) -> None:
    with open(path, "wb") as fh:
        np.save(fh, np.arange(4))


def _other_npz(path: Path) -> None:
    with open(path, "wb") as fh:
        np.savez(fh, weights=np.ones(3))


def _object_npz(path: Path) -> None:
    with open(path, "wb") as fh:
        np.savez(fh, t=np.array([{"t": 0.0}], dtype=object))


@pytest.mark.parametrize("write", [_garbage, _plain_npy, _other_npz, _object_npz])
def test_show_refuses_a_file_that_is_no_episode_log_in_one_line(monkeypatch, capsys, tmp_path,
                                                                   write):
    """Whatever else the file is, the user reads which file and that recon did not write it,
    never numpy's advice on pickled data."""
    monkeypatch.chdir(tmp_path)
    write(tmp_path / "stranger.npz")
    code, _, err = _recon(monkeypatch, capsys, "show", "--log", "stranger.npz",
                          "--animate", "x.gif")
    assert code == 2
    assert "stranger.npz" in err and "not an episode log written by recon" in err, err
    assert "allow_pickle" not in err and "If you trust" not in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not list(tmp_path.glob("x.*"))
