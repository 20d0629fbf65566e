"""``recon perf`` provider: how fast episodes animate (``recon show --animate``).

One 40 s episode of the scripted sweep on the paper scenario (seed 0) is flown once, then
rendered with the default :class:`~toolkit.show.animate.AnimationSettings` (top view and
3-D, 4x real time at 10 fps: 101 frames) and written as a GIF. Figures are in CPU time of
this process, so a loaded machine changes them little: frames per CPU second, and the CPU
seconds that the whole 40 s episode's animation takes (the target is under 30 s).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from toolkit.perf import Figure


def measure() -> list[Figure]:
    """Render one paper-scenario episode as a GIF and time it in CPU seconds."""
    from toolkit.eval.harness import run_episode
    from toolkit.resources import shipped_path
    from toolkit.show.animate import write_animation

    log = run_episode(shipped_path("scenarios/paper.yaml"), "sweep", 0).log
    with tempfile.TemporaryDirectory() as tmp:
        start = time.process_time()
        path, frames = write_animation([log], Path(tmp) / "paper.gif")
        cpu = time.process_time() - start
        size = path.stat().st_size
    episode = float(log.t[-1])
    how = (f"paper scenario, sweep, seed 0 ({episode:.0f} s of flight), default settings "
           f"(top view + 3-D, 4x real time, 10 fps): {frames} frames, GIF of "
           f"{size / 1e6:.2f} MB; process CPU time")
    return [
        Figure("render_frames_per_cpu_s", frames / cpu, "frames/s", how),
        Figure("render_episode_cpu_s", cpu, "s", how + f"; a {episode:.0f} s episode"),
    ]
