"""``recon train``: train a registered learner (VDN, QMIX, IDQN, or a plug-in's module:Class)
on a scenario, over a scenario family, or on any PettingZoo env."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from toolkit.errors import ConfigError
from toolkit.learn.config import PRESETS
from toolkit.learn.protocol import LEARNERS

if TYPE_CHECKING:
    from toolkit.learn.train import TrainResult


def register(app: typer.Typer) -> None:
    """Add the ``train`` verb to the CLI."""

    @app.command("train")
    def train(
        method: Annotated[str, typer.Option(
            help="Learner: " + " | ".join(LEARNERS) + ", or a plug-in's module:Class.")] = "vdn",
        scenario: Annotated[
            Path | None, typer.Option(help="Scenario file (recon_v0 vector env).")
        ] = None,
        family: Annotated[
            str | None,
            typer.Option(help="Train over a family (a file or shipped name): every episode "
                         "a new world of its train split; the best policy is chosen on its "
                         "validation split."),
        ] = None,
        episodes: Annotated[
            int | None, typer.Option(help="Episodes in total [2000; a resumed run: its own].")
        ] = None,
        seed: Annotated[int, typer.Option(help="Seed of everything.")] = 0,
        seeds: Annotated[
            str | None,
            typer.Option(help="Train these seeds together in one process (0-4, 0,2,7) on a "
                         "scenario, each into OUT/seed<k>, each the run --seed k gives."),
        ] = None,
        out: Annotated[Path | None, typer.Option(help="Run folder to write.")] = None,
        resume: Annotated[
            Path | None, typer.Option(help="Continue the run in this folder.")
        ] = None,
        env: Annotated[
            str | None,
            typer.Option(help="PettingZoo ParallelEnv or AEC env factory module:factory."),
        ] = None,
        env_arg: Annotated[
            list[str] | None,
            typer.Option("--env-arg", help="Factory keyword argument NAME=VALUE, the value "
                         "read as a YAML scalar (repeatable)."),
        ] = None,
        preset: Annotated[
            str, typer.Option(help="Option preset: " + " | ".join(PRESETS) + ".")
        ] = "paper",
        network: Annotated[
            str | None, typer.Option(help="Agent network: mlp | gru | entities | deepsets.")
        ] = None,
        num_envs: Annotated[
            int | None, typer.Option(help="Episode copies stepped together.")
        ] = None,
        set_: Annotated[
            list[str] | None,
            typer.Option("--set", help="Learner option key=value (repeatable)."),
        ] = None,
        progress: Annotated[bool, typer.Option(help="Show the progress bar.")] = True,
        logger: Annotated[
            str | None,
            typer.Option(help="Also log the curve and evaluations to: csv (the CSVs alone, "
                         "default) | tensorboard | wandb."),
        ] = None,
        allow_changed: Annotated[
            bool, typer.Option("--allow-changed", help="With --resume: go on although the "
                               "scenario file or the code changed since the run began.")
        ] = False,
    ) -> None:
        """Train a learner; writes config.json, curve.csv/png, eval.csv, checkpoint.pt,
        policy.pt and policy_best.pt."""
        from toolkit.learn.adapters import parse_env_args
        from toolkit.learn.epymarl_names import METHOD_ALIASES, translate_options
        from toolkit.learn.group import group_dirs, parse_seeds, resume_group, train_seeds
        from toolkit.learn.run import resume_training, start_training

        if method in METHOD_ALIASES:
            typer.echo(f"--method {method}: EPyMARL's name for {METHOD_ALIASES[method]}")
            method = METHOD_ALIASES[method]
        names = translate_options(list(set_ or []), "--set")
        for note in names.notes:
            typer.echo(f"EPyMARL name: {note}")
        if names.t_max is not None and episodes is not None:
            raise ConfigError("--set", "t_max", "give --episodes or t_max, not both")
        overrides = names.overrides
        if network is not None:
            overrides.append(f"network={network}")
        if num_envs is not None:
            overrides.append(f"num_envs={num_envs}")
        if logger is not None:
            overrides.append(f"logger={logger}")
        if resume is not None:
            if (overrides or env or scenario or family or env_arg or seeds
                    or names.t_max is not None):
                raise ConfigError("--resume", "options", "a resumed run keeps its own options; "
                                  "only --episodes may change")
            if not (resume / "config.json").exists() and any(resume.glob("seed*/config.json")):
                if allow_changed:
                    raise ConfigError("--allow-changed", "flag", "a group of seeds resumes "
                                      "only on the scenario file it started with")
                _report_group(resume_group(resume, episodes))
                return
            result = resume_training(resume, episodes, progress=progress,
                                     allow_changed=allow_changed, echo=typer.echo)
        elif seeds is not None:
            if allow_changed:
                raise ConfigError("--allow-changed", "flag", "only goes with --resume")
            if out is None:
                raise ConfigError("recon train", "--out", "give a folder for the seeds' runs")
            if env is not None or family is not None or scenario is None:
                raise ConfigError("recon train", "--seeds", "several seeds train together on "
                                  "a --scenario only")
            if seed != 0:
                raise ConfigError("recon train", "--seed", "give either --seed or --seeds")
            if names.t_max is not None:
                raise ConfigError("--set", "t_max", "a group of seeds takes --episodes")
            _report_group(train_seeds(
                method, group_dirs(out, parse_seeds(seeds)), scenario=scenario,
                episodes=2000 if episodes is None else episodes, preset_name=preset,
                overrides=overrides))
            return
        else:
            if allow_changed:
                raise ConfigError("--allow-changed", "flag", "only goes with --resume")
            if out is None:
                raise ConfigError("recon train", "--out", "give a run folder")
            result = start_training(
                method, out, scenario=scenario, env_factory=env,
                episodes=2000 if episodes is None else episodes, seed=seed,
                preset_name=preset, overrides=overrides, progress=progress,
                env_args=parse_env_args(list(env_arg or [])), echo=typer.echo,
                t_max=names.t_max, family=family,
            )
        _report(result)


def _report(result: TrainResult) -> None:
    """Print what a finished run did, its throughput, its last greedy evaluation and its
    best one (when the run kept it)."""
    typer.echo(f"trained {result.episodes} episodes ({result.env_steps} env steps, "
               f"{result.updates} updates) into {result.out_dir}")
    speed = result.throughput
    if speed.get("env_steps"):
        typer.echo(f"throughput: {speed['env_steps_per_cpu_s']:.0f} env steps per CPU second, "
                   f"{speed['env_steps_per_wall_s']:.0f} per wall second ({speed['env_steps']:.0f}"
                   f" training steps, {speed['eval_env_steps']:.0f} evaluation steps, "
                   f"{speed['cpu_s']:.1f} CPU s; {result.out_dir / 'throughput.json'})")
    last = result.last_eval
    if last and "eval_return_but_last" in last and not math.isnan(last["eval_return_but_last"]):
        typer.echo(f"last greedy evaluation (episode {last['episode']:.0f}): mean team return "
                   f"{last['eval_return']:.2f}, {last['eval_return_but_last']:.2f} without each "
                   "episode's last step (EPyMARL's count)")
    if math.isfinite(result.best_eval) and (result.out_dir / "policy_best.pt").exists():
        won = (f"success {result.best_success:.0%}, "
               if math.isfinite(result.best_success) else "")
        typer.echo(f"best greedy evaluation: {won}mean team return {result.best_eval:.1f} "
                   f"({result.out_dir / 'policy_best.pt'})")


def _report_group(results: dict[int, TrainResult]) -> None:
    """:func:`_report` for every seed of a group, in seed order."""
    for seed in sorted(results):
        typer.echo(f"seed {seed}:")
        _report(results[seed])
