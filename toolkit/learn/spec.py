"""What a multi-agent environment looks like to a learner: agents, shapes, limits, masks.

The adapters describe an environment with an :class:`EnvSpec`, and every learner builds
its networks from one, so neither needs to import the other.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class EnvSpec:
    """Shapes of a multi-agent environment, as the learner needs them."""

    n_agents: int
    obs_dim: int
    state_dim: int
    n_actions: int
    max_steps: int
    reward_terms: tuple[str, ...] = ()
    task: tuple[bool, ...] = ()
    """Fixed per-agent role flags the env put into the observations it trained on (recon's
    Eq. 23 task flag; empty where the env has none): a trained policy flies with them."""
    masked: bool = False
    """Some actions can be unavailable (action masks, padded action ranges)."""
    entities: tuple[tuple[str, int, int, int], ...] = ()
    """The observation's entity sets (``env.observation: entities``): per set its name,
    start, rows and row width (the mask last); empty for a flat observation."""
    state_sets: tuple[tuple[str, int, int, int, int], ...] = ()
    """The global state's sets of slots, for a mixer or critic that reads the state as sets:
    per set its name, start, rows, row width and mask column (the column of a row's real /
    alive flag, or −1: a row is real where any of its values is non-zero). The first set
    has one row per agent, in agent order; values outside every set are global scalars.
    Empty: the state is one flat vector."""
    action_dim: int = 0
    """0: one of ``n_actions`` discrete actions per agent; K > 0: a continuous action of K
    values in [−1, 1] per agent (the env scales them; ``n_actions`` is then K too)."""

    @property
    def continuous(self) -> bool:
        """Whether actions are continuous vectors rather than discrete choices."""
        return self.action_dim > 0

    def to_dict(self) -> dict[str, object]:
        """Plain dict (JSON / checkpoint)."""
        out: dict[str, object] = {
            "n_agents": self.n_agents, "obs_dim": self.obs_dim, "state_dim": self.state_dim,
            "n_actions": self.n_actions, "max_steps": self.max_steps,
            "reward_terms": list(self.reward_terms),
        }
        if self.task:
            out["task"] = list(self.task)
        if self.masked:  # absent when False, so that earlier files read the same
            out["masked"] = True
        if self.entities:
            out["entities"] = [list(e) for e in self.entities]
        if self.state_sets:  # absent for a flat state, so that earlier files read the same
            out["state_sets"] = [list(e) for e in self.state_sets]
        if self.action_dim:
            out["action_dim"] = self.action_dim
        return out

    @classmethod
    def from_dict(cls, data: dict[str, object]) -> EnvSpec:
        """Inverse of :meth:`to_dict`."""
        return cls(
            n_agents=int(data["n_agents"]), obs_dim=int(data["obs_dim"]),
            state_dim=int(data["state_dim"]), n_actions=int(data["n_actions"]),
            max_steps=int(data["max_steps"]),
            reward_terms=tuple(str(t) for t in data.get("reward_terms", ())),
            task=tuple(bool(t) for t in data.get("task", ())),
            masked=bool(data.get("masked", False)),
            entities=tuple((str(n), int(s), int(r), int(w))
                           for n, s, r, w in data.get("entities", ())),
            state_sets=tuple((str(n), int(s), int(r), int(w), int(m))
                             for n, s, r, w, m in data.get("state_sets", ())),
            action_dim=int(data.get("action_dim", 0)),
        )

    def same_env(self, saved: dict[str, object]) -> bool:
        """Whether ``saved`` (a :meth:`to_dict` of a checkpoint) describes this environment;
        a file written before the spec carried ``state_sets`` matches without them."""
        mine = self.to_dict()
        if "state_sets" not in saved:
            mine.pop("state_sets", None)
        return mine == saved
