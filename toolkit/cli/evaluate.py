"""``recon evaluate``: greedy episodes of a trained policy on any PettingZoo task."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def register(app: typer.Typer) -> None:
    """Add the ``evaluate`` verb to the CLI."""

    @app.command("evaluate")
    def evaluate(
        env: Annotated[str, typer.Option(
            help="PettingZoo ParallelEnv or AEC env factory module:factory.")],
        checkpoint: Annotated[Path, typer.Option(
            help="policy.pt, policy_best.pt or checkpoint.pt of a run on that env.")],
        episodes: Annotated[int, typer.Option(help="Greedy episodes to play.")] = 100,
        seed: Annotated[int, typer.Option(help="Seed of the evaluation episodes.")] = 0,
        env_arg: Annotated[
            list[str] | None,
            typer.Option("--env-arg", help="Factory keyword argument NAME=VALUE (repeatable)."),
        ] = None,
        out: Annotated[Path | None, typer.Option(
            help="CSV of the episodes (episode, return, return_without_last_step, steps, "
                 "success).")] = None,
        sampled: Annotated[bool, typer.Option(
            help="Draw the actions from an on-policy actor's distribution (mappo, ippo; "
                 "EPyMARL's test of them) instead of the most probable.")] = False,
    ) -> None:
        """Play greedy (or ``--sampled``) episodes of a trained policy; print the mean return
        both ways (all steps; without the last step, as EPyMARL counts) and write them as
        CSV."""
        from toolkit.learn.adapters import parse_env_args
        from toolkit.learn.evaluate import evaluate_checkpoint, write_csv

        result = evaluate_checkpoint(checkpoint, env, parse_env_args(list(env_arg or [])),
                                     episodes=episodes, seed=seed, sampled=sampled)
        kind = "sampled" if sampled else "greedy"
        typer.echo(f"{episodes} {kind} episodes of {checkpoint} on {env} (seed {seed}): "
                   f"mean return {result.mean('return'):.4f} over all steps, "
                   f"{result.mean('return_without_last_step'):.4f} without the last step "
                   f"(EPyMARL's counting); {result.mean('steps'):.1f} steps per episode")
        if out is not None:
            typer.echo(f"episodes: {write_csv(result, out)}")
