"""The resolved learner config as text, with where each value came from.

Defaults (and the ``paper``/``fast``/``literal`` presets) are tuned for recon_v0; on any
other env those values are flagged, so that none applies silently. Under ``--preset
epymarl`` every value that is not EPyMARL's (a default the preset leaves, or one of the
preset's own choices, :data:`toolkit.learn.config.NOT_FROM_EPYMARL`) is flagged on any env.
"""

from __future__ import annotations

from collections.abc import Mapping

from toolkit.learn.config import GENERIC_PRESETS, NOT_FROM_EPYMARL, LearnerConfig
from toolkit.learn.protocol import learner_class

#: Options that steer bookkeeping (files, evaluation, threads), not the learning problem.
BOOKKEEPING = frozenset({
    "checkpoint_every", "eval_every", "eval_episodes", "select_on", "torch_threads",
    "smoothing", "num_envs", "method", "numpy_acting", "vector_reset", "logger",
    "eval_every_steps", "checkpoint_every_steps", "keep_best",
})
#: Options that are never EPyMARL's to choose (what the user asked for, what the env says).
GIVEN = frozenset({"method", "max_steps"})
#: Options only a recon scenario reads (another env refuses them when set).
RECON_ONLY = frozenset({"allocator"})


def recon_tuned(name: str, sources: Mapping[str, str]) -> bool:
    """Whether option ``name`` holds a value chosen for recon_v0 (a default, or a value of
    a preset other than the generic ones) rather than for the env at hand."""
    if name in BOOKKEEPING or name in RECON_ONLY:
        return False
    source = sources.get(name, "default")
    if source == "default":
        return True
    return source.startswith("preset ") and source.split(" ", 1)[1] not in GENERIC_PRESETS


def unused_options(cfg: LearnerConfig) -> set[str]:
    """Options that other options, or the learner (its ``ignores``), switch off."""
    out = set(getattr(learner_class(cfg.method), "ignores", ()))
    if cfg.episode_batch > 0:
        out.add("batch_size")
    if cfg.replay_episodes > 0:
        out.add("replay_size")
    if cfg.learn_after_store:
        out.add("train_every")
    if cfg.epsilon_anneal_steps > 0:
        out.add("epsilon_decay")
    if cfg.target_update_every > 0:
        out.add("tau")
    if cfg.method != "qmix":
        out.update({"mixer_embed", "hypernet_hidden", "mixer_state"})
    if cfg.eval_every_steps > 0:
        out.add("eval_every")
    if cfg.checkpoint_every_steps > 0:
        out.add("checkpoint_every")
    if not cfg.keep_best:
        out.add("select_on")
    if not learner_class(cfg.method).uses_state(cfg):
        out.add("pz_state")  # nothing reads the state
    if cfg.num_envs == 1:
        out.add("vector_reset")  # one copy never waits for another
    if "advantage" not in out:  # an on-policy learner: its estimator's own options
        out.update({"q_nstep", "tau", "target_update_every"} if cfg.advantage == "gae"
                   else {"gae_lambda"})
    return out


def not_epymarl(name: str, sources: Mapping[str, str]) -> bool:
    """Whether option ``name`` of a ``--preset epymarl`` run holds a value that is not
    EPyMARL's: a default the preset leaves, or a value the preset chose itself."""
    source = sources.get(name, "default")
    if name in GIVEN or source in ("--set", "options"):
        return False
    return source == "default" or name in NOT_FROM_EPYMARL


def describe_config(
    cfg: LearnerConfig, sources: Mapping[str, str], foreign: bool, preset_name: str,
) -> list[str]:
    """One line per option (``name = value  [source]``), values taken from recon_v0's
    tuning marked ``RECON DEFAULT`` when ``foreign`` (training on another env, which defines
    no success measure: then a note says that model selection falls back to the return)."""
    data = cfg.to_dict()
    width = max(len(k) for k in data)
    lines = [f"learner config (preset {preset_name}):"]
    flagged, foreign_values = [], []
    unused = unused_options(cfg)
    epymarl = preset_name == "epymarl"
    for name, value in data.items():
        source = sources.get(name, "default")
        mark = ""
        if name in unused or (foreign and name in RECON_ONLY and value is None):
            mark = "  (unused)"
        elif epymarl and not_epymarl(name, sources):
            mark = "  NOT EPYMARL"
            foreign_values.append(name)
        elif foreign and recon_tuned(name, sources):
            mark = "  RECON DEFAULT"
            flagged.append(name)
        lines.append(f"  {name:<{width}} = {value!r:<12} [{source}]{mark}")
    if "replay_size" not in getattr(learner_class(cfg.method), "ignores", ()):
        lines.append(f"  replay: {cfg.capacity_episodes} episodes of up to {cfg.max_steps} "
                     "steps")
    if foreign and cfg.select_on == "success" and cfg.keep_best and (
            cfg.eval_every > 0 or cfg.eval_every_steps > 0):
        lines.append("note: select_on = 'success', but this env defines no success measure: "
                     "the best evaluation (policy_best.pt) is chosen on eval_return instead")
    if foreign_values:
        lines.append(f"NOT EPYMARL: {len(foreign_values)} values are recon's, not EPyMARL's "
                     "(it has no such option or another value): " + ", ".join(foreign_values))
    if flagged:
        lines.append(f"warning: {len(flagged)} values are recon_v0's defaults, not chosen for "
                     "this env (--preset epymarl or --set to choose): " + ", ".join(flagged))
    return lines
