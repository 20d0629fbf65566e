"""Fly the classical pipeline on harness seeds with its settings changed, one row per seed.

    python scripts/pipeline_seeds.py scenarios/moving_targets_bounded.yaml --seeds 10 \
        --set belief_search.belief.stream=27

Each ``--set key=value`` changes one `baselines.pipeline.PipelineConfig` field (``a.b=v``
for a nested one), as ``--set`` does for training options. The episodes are those of
``recon compare`` (`toolkit.eval.harness.run_episode`, seeds ``first`` … ``first + seeds -
1``); the last line gives the success, the mean targets detected and the mean time to all
detected over the successes. Used for the sensitivity figures of docs/search.md.

``--areas`` flies nothing: per seed it prints, for each target, the area of the arena its
prior belief (`baselines.belief.TeamBelief`, from that seed's reports) holds denser than at
the target's true position (read from the scenario, for this analysis only), and of the
union over the targets: ground that a search spending its effort where the belief is
densest covers before it reaches the targets.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from baselines.belief import TeamBelief
from baselines.pipeline import ClassicalPipeline, PipelineConfig
from toolkit.errors import ReconError
from toolkit.eval.harness import run_episode
from toolkit.inform import make_briefing
from toolkit.scenario import Scenario, load_scenario
from toolkit.sim.simulation import Simulation

app = typer.Typer(add_completion=False)


@app.command()
def main(
    scenario: Annotated[Path, typer.Argument(help="Scenario file.")],
    seeds: Annotated[int, typer.Option(help="Episodes (harness seeds).")] = 10,
    first: Annotated[int, typer.Option(help="First seed.")] = 0,
    set_: Annotated[list[str] | None, typer.Option("--set", help="key=value of PipelineConfig.")
                    ] = None,
    areas: Annotated[bool, typer.Option(help="Print the prior areas denser than the truth.")
                     ] = False,
) -> None:
    """Print one row per seed and a summary line (or, with ``--areas``, the prior areas)."""
    try:
        scen = load_scenario(scenario)
        cfg = PipelineConfig().with_overrides(set_ or [])
    except ReconError as exc:  # a bad file or setting: one located line, exit 2
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(2) from None
    if areas:
        for seed in range(first, first + seeds):
            own, union = denser_than_truth(scen, seed)
            typer.echo(f"seed {seed}: " + ", ".join(f"{a:.0f}" for a in own)
                       + f" m²; union {union:.0f} m²")
        return
    wins, detected, times = 0, [], []
    for seed in range(first, first + seeds):
        row = run_episode(scen, ClassicalPipeline(cfg), seed).row
        wins += int(row["success"])
        detected.append(float(row["targets_detected"]))
        if row["success"]:
            times.append(float(row["time_to_all_detected_s"]))
        typer.echo(f"seed {seed}: success {int(row['success'])}, detected "
                   f"{int(row['targets_detected'])}, time to all {row['time_to_all_detected_s']}")
    mean_time = float(np.mean(times)) if times else math.nan
    typer.echo(f"{scen.name} {' '.join(set_ or []) or '(defaults)'}: success {wins / seeds:.2f}, "
               f"detected {np.mean(detected):.2f}, time to all {mean_time:.1f} s")


def denser_than_truth(scenario: Scenario, seed: int) -> tuple[list[float], float]:
    """Per target, the area (m²) where the prior belief of episode ``seed`` is denser than at
    the target's true take-off position, and the area of their union."""
    sim = Simulation(scenario, seed=seed, log=False)
    belief = TeamBelief(make_briefing(sim))
    maps, cell = belief.maps(), float(belief.spec.cell)
    truth = np.asarray(sim.targets.positions_at(0.0), float)
    union = np.zeros(belief.spec.shape, dtype=bool)
    own = []
    for j in range(len(truth)):
        at = tuple(int(v) for v in belief.spec.cell_index(truth[j][None, :2], clip=True)[0])
        denser = maps[j] > maps[j][at]
        union |= denser
        own.append(float(denser.sum()) * cell**2)
    return own, float(union.sum()) * cell**2


if __name__ == "__main__":
    app()
