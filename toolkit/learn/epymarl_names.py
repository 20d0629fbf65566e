"""EPyMARL's option names, understood where recon has the same meaning.

A user coming from EPyMARL writes ``t_max=200000`` or ``epsilon_anneal_time=50000``; these
become recon's options (table in docs/learning.md, "EPyMARL's names"). A name whose
EPyMARL meaning recon does not offer is refused with the reason, never mapped to an option
that only sounds alike (EPyMARL's ``standardise_returns`` is not recon's
``standardise_rewards``). A name that is also one of recon's options keeps recon's meaning:
EPyMARL's ``batch_size`` counts episodes, recon's counts transitions (EPyMARL's is recon's
``episode_batch``, which ``--preset epymarl`` sets).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from toolkit.errors import ConfigError

#: EPyMARL algorithm names → recon learners.
METHOD_ALIASES = {"iql": "idqn"}

#: EPyMARL option → recon option, where the meaning and the unit are the same.
RENAMED = {
    "epsilon_start": "epsilon_max",
    "epsilon_finish": "epsilon_min",
    "epsilon_anneal_time": "epsilon_anneal_steps",
    "grad_norm_clip": "grad_clip",
    "mixing_embed_dim": "mixer_embed",
    "hypernet_embed": "hypernet_hidden",
    "hidden_dim": "hidden",
    "obs_agent_id": "agent_id_input",
    "obs_last_action": "last_action_input",
    "buffer_size": "replay_episodes",
    "reward_scalarisation": "team_reward",
}

#: EPyMARL options recon refuses, with the reason.
REFUSED = {
    "standardise_returns": "recon has no return standardisation; standardise_rewards "
                           "(EPyMARL's standardise_rewards) is a different option",
    "hypernet_layers": "recon's QMIX hypernetworks always have two layers (EPyMARL's 2)",
}


def _truth(raw: str, key: str, source: str) -> bool:
    """A YAML-style boolean."""
    low = raw.strip().lower()
    if low in ("true", "1", "yes"):
        return True
    if low in ("false", "0", "no"):
        return False
    raise ConfigError(source, key, f"expected true or false, got {raw!r}")


def _number(raw: str, key: str, source: str) -> float:
    try:
        value = float(raw)
    except ValueError:
        raise ConfigError(source, key, f"expected a number, got {raw!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise ConfigError(source, key, f"must be a finite number > 0, got {raw!r}")
    return value


@dataclass
class Translated:
    """recon overrides for a list of ``key=value`` items, plus what the EPyMARL names said."""

    overrides: list[str] = field(default_factory=list)
    """``key=value`` items in recon's names."""
    notes: list[str] = field(default_factory=list)
    """One line per EPyMARL name understood, saying what it became."""
    t_max: int | None = None
    """EPyMARL's ``t_max``: the training budget in environment steps, when given."""


def _special(key: str, raw: str, source: str, out: Translated) -> bool:
    """Names that map by value; True when ``key`` was one of them."""
    def target() -> None:
        value = _number(raw, key, source)
        if value > 1:
            out.overrides.append(f"target_update_every={int(value)}")
            out.notes.append(f"{key}={raw} -> target_update_every={int(value)}")
        else:
            out.overrides += [f"tau={value}", "target_update_every=0"]
            out.notes.append(f"{key}={raw} -> tau={value} (soft update)")

    def rnn() -> None:
        network = "gru" if _truth(raw, key, source) else "mlp"
        out.overrides.append(f"network={network}")
        out.notes.append(f"{key}={raw} -> network={network}")

    def common() -> None:
        if not _truth(raw, key, source):
            raise ConfigError(source, key, "recon's learners optimise one team reward; "
                              "per-agent rewards (common_reward=false) have no equivalent")
        out.notes.append(f"{key}={raw}: the team reward, as recon always trains")

    def t_max() -> None:
        value = _number(raw, key, source)
        if value != int(value):
            raise ConfigError(source, key, f"expected a whole number of env steps, got {raw!r}")
        out.t_max = int(value)

    handlers: dict[str, Callable[[], None]] = {
        "target_update_interval_or_tau": target, "use_rnn": rnn, "common_reward": common,
        "t_max": t_max,
    }
    if key not in handlers:
        return False
    handlers[key]()
    return True


def translate_options(items: Iterable[str], source: str = "--set") -> Translated:
    """recon's ``key=value`` items for ``items``, EPyMARL's names translated."""
    out = Translated()
    for item in items:
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep:
            out.overrides.append(item)  # with_overrides names the mistake
            continue
        if key in REFUSED:
            raise ConfigError(source, key, REFUSED[key])
        if key in RENAMED:
            out.overrides.append(f"{RENAMED[key]}={raw}")
            out.notes.append(f"{key}={raw.strip()} -> {RENAMED[key]}")
            continue
        if not _special(key, raw, source, out):
            out.overrides.append(item)
    return out


def episodes_for(t_max: int, max_steps: int) -> int:
    """Episodes that cover ``t_max`` environment steps at ``max_steps`` per episode, as
    EPyMARL's loop runs (``while t_env <= t_max``: whole episodes until past t_max)."""
    return t_max // max_steps + 1
