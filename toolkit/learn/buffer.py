"""Episode replay: whole episodes in fixed-size arrays, FIFO, sampled with a seeded Generator.

Episodes are stored step-aligned so the MLP learner can draw single transitions (uniform
over every stored step) and the GRU learner can draw whole episodes with padding masks.
A replay of ``state_dim`` 0 keeps no global state (for learners that never read it): the
states it is given are dropped, and its batches carry a (B, T + 1, 0) ``state``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import torch

from toolkit.errors import ConfigError


@dataclass
class Batch:
    """A minibatch as tensors with a (B, T) leading shape (T = 1 for transitions).

    ``obs``/``state``/``alive`` carry T + 1 steps (the last is the next observation);
    ``last_action`` (B, T + 1, N) is the previous action at each of those steps (-1 none);
    ``mask`` marks real (unpadded) steps.
    """

    obs: torch.Tensor
    state: torch.Tensor
    alive: torch.Tensor
    last_action: torch.Tensor
    actions: torch.Tensor
    reward: torch.Tensor
    terminated: torch.Tensor
    mask: torch.Tensor
    avail: torch.Tensor | None = None
    """(B, T + 1, N, A) bool: which actions were available (None: all, always)."""


#: Arrays with a time axis, and how many steps beyond the episode's length they keep.
_TIMED = {"obs": 1, "state": 1, "alive": 1, "avail": 1, "actions": 0, "reward": 0,
          "terminated": 0}


def replay_bytes(capacity: int, max_steps: int, n_agents: int, obs_dim: int, state_dim: int,
                 n_actions: int | None = None) -> int:
    """Bytes the arrays of an :class:`EpisodeReplay` of this shape take."""
    t1 = max_steps + 1
    per_episode = (t1 * n_agents * obs_dim * 4 + t1 * state_dim * 4 + t1 * n_agents
                   + max_steps * n_agents * 8 + max_steps * 4 + max_steps + 8
                   + (t1 * n_agents * n_actions if n_actions is not None else 0))
    return capacity * per_episode


def available_memory() -> int | None:
    """Bytes of memory available to a new allocation (``MemAvailable``, else the physical
    memory); None where neither can be read."""
    try:
        for line in open("/proc/meminfo").read().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return None


def _size(n: float) -> str:
    """``7.54 TiB``."""
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if n < 1024 or unit == "TiB":
            return f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} TiB"


def check_replay_fits(capacity: int, max_steps: int, n_agents: int, obs_dim: int,
                      state_dim: int, n_actions: int | None = None,
                      available: int | None = None) -> int:
    """The replay's bytes, before anything is allocated; one ConfigError line naming the
    observation size, the replay size and the bytes when they exceed the available memory
    (``available``, else :func:`available_memory`)."""
    need = replay_bytes(capacity, max_steps, n_agents, obs_dim, state_dim, n_actions)
    free = available_memory() if available is None else available
    if free is not None and need > free:
        one = replay_bytes(1, max_steps, n_agents, obs_dim, state_dim, n_actions)
        fits = max(0, free // 2 // one)
        raise ConfigError("replay", "replay_episodes", (
            f"the replay needs {_size(need)} ({capacity} episodes of {max_steps} steps × "
            f"{n_agents} agents, observation {obs_dim} and state {state_dim} floats each), "
            f"more than the {_size(free)} of memory available; set replay_episodes to at "
            f"most {fits} (half the memory) or a smaller replay_size"))
    return need


class EpisodeReplay:
    """FIFO store of ``capacity`` episodes of at most ``max_steps`` steps.

    Episode number g (counting every episode ever added, ``added``) lives in slot
    g mod ``capacity``; ``episodes(start, stop)`` and ``put_episodes`` move a range of them
    in and out, which is how checkpoints save the replay incrementally. With ``n_actions``
    the replay also keeps the available actions of every step.
    """

    def __init__(
        self,
        capacity: int,
        max_steps: int,
        n_agents: int,
        obs_dim: int,
        state_dim: int,
        rng: np.random.Generator,
        n_actions: int | None = None,
    ) -> None:
        check_replay_fits(capacity, max_steps, n_agents, obs_dim, state_dim, n_actions)
        self.capacity = capacity
        self.max_steps = max_steps
        self.rng = rng
        t1 = max_steps + 1
        self.obs = np.zeros((capacity, t1, n_agents, obs_dim), np.float32)
        self.state = np.zeros((capacity, t1, state_dim), np.float32)
        self.alive = np.zeros((capacity, t1, n_agents), np.bool_)
        self.actions = np.zeros((capacity, max_steps, n_agents), np.int64)
        self.reward = np.zeros((capacity, max_steps), np.float32)
        self.terminated = np.zeros((capacity, max_steps), np.bool_)
        self.length = np.zeros(capacity, np.int64)
        self.avail = (np.zeros((capacity, t1, n_agents, n_actions), np.bool_)
                      if n_actions is not None else None)
        self._arrays = ("obs", "state", "alive", "actions", "reward", "terminated", "length",
                        *(("avail",) if n_actions is not None else ()))
        self.ptr = 0
        self.size = 0
        self.added = 0

    @property
    def transitions(self) -> int:
        """Number of stored transitions."""
        return int(self.length[: self.size].sum())

    def add(
        self,
        obs: np.ndarray,
        state: np.ndarray,
        alive: np.ndarray,
        actions: np.ndarray,
        reward: np.ndarray,
        terminated: np.ndarray,
        length: np.ndarray,
        avail: np.ndarray | None = None,
    ) -> None:
        """Store B episodes: obs/state/alive/avail are (B, T + 1, …), the rest (B, T, …),
        with T = ``max_steps``; ``length`` (B,) steps each (later steps are stored as zeros)."""
        length = np.asarray(length, np.int64).reshape(-1)
        count = len(length)
        idx = (self.ptr + np.arange(count)) % self.capacity
        steps = np.arange(self.max_steps + 1)[None, :]
        keep_next = steps <= length[:, None]
        keep = keep_next[:, :-1] & (steps[:, :-1] < length[:, None])
        items = [
            ("obs", obs, keep_next), ("alive", alive, keep_next),
            ("actions", actions, keep), ("reward", reward, keep), ("terminated", terminated, keep),
        ]
        if self.state.shape[-1]:
            items.append(("state", state, keep_next))
        if self.avail is not None:
            items.append(("avail", avail, keep_next))
        for name, src, m in items:
            src = np.asarray(src)
            mask = m.reshape(m.shape + (1,) * (src.ndim - 2))
            getattr(self, name)[idx] = np.where(mask, src, 0)
        self.length[idx] = length
        self.ptr = int((self.ptr + count) % self.capacity)
        self.size = min(self.size + count, self.capacity)
        self.added += count

    def _gather(self, ep: np.ndarray, t0: np.ndarray, width: int) -> Batch:
        """Steps t0 … t0 + width − 1 (plus the next observation) of episodes ``ep``.

        Rows are taken by flat index (episode · steps + step) from each array viewed as
        one long axis of steps, into a step-major block: ``obs[:, k]`` of the batch is then
        one contiguous (B, N, D) slab, which is how the learner reads single transitions."""
        steps = self.max_steps + 1
        t_next = t0[None, :] + np.arange(width + 1)[:, None]  # (width + 1, B)
        flat_next = ep[None, :] * steps + t_next
        flat = ep[None, :] * self.max_steps + np.minimum(t_next[:-1], self.max_steps - 1)
        prev_flat = ep[None, :] * self.max_steps + np.maximum(t_next - 1, 0)

        def take(arr: np.ndarray, index: np.ndarray) -> torch.Tensor:
            rows = arr.reshape(-1, *arr.shape[2:])
            out = np.take(rows, index.reshape(-1), axis=0)
            return torch.from_numpy(out.reshape(*index.shape, *arr.shape[2:])).transpose(0, 1)

        prev = take(self.actions, prev_flat)
        prev.masked_fill_(torch.from_numpy(t_next == 0).transpose(0, 1).unsqueeze(-1), -1)
        return Batch(
            obs=take(self.obs, flat_next),
            state=(take(self.state, flat_next) if self.state.shape[-1] else
                   torch.zeros(len(ep), width + 1, 0)),
            alive=take(self.alive, flat_next),
            last_action=prev,
            actions=take(self.actions, flat),
            reward=take(self.reward, flat),
            terminated=take(self.terminated, flat),
            mask=torch.from_numpy(t_next[:-1] < self.length[ep][None, :]).transpose(0, 1),
            avail=(take(self.avail, flat_next) if self.avail is not None else None),
        )

    def sample_transitions(self, count: int) -> Batch:
        """``count`` transitions drawn uniformly (with replacement) over every stored step."""
        lengths = self.length[: self.size]
        ends = np.cumsum(lengths)
        flat = self.rng.integers(0, int(ends[-1]), size=count)
        ep = np.searchsorted(ends, flat, side="right")
        t0 = flat - (ends[ep] - lengths[ep])
        return self._gather(ep, t0, 1)

    def sample_episodes(self, count: int) -> Batch:
        """``count`` whole episodes drawn uniformly without replacement while enough are
        stored (with replacement before)."""
        ep = self.rng.choice(self.size, size=count, replace=self.size < count)
        width = int(self.length[ep].max())
        return self._gather(np.asarray(ep), np.zeros(count, np.int64), width)

    # ----------------------------------------------------------------- persistence
    @property
    def first_stored(self) -> int:
        """Number of the oldest stored episode."""
        return self.added - self.size

    def episodes(self, start: int, stop: int) -> dict[str, object]:
        """Episodes numbered ``start`` … ``stop`` − 1 (all still stored) as tensors, the
        time axis cut after the longest of them (the rest is zeros)."""
        if not (self.first_stored <= start <= stop <= self.added):
            raise ValueError(f"episodes {start}..{stop} are not all stored")
        slots = np.arange(start, stop) % self.capacity
        width = int(self.length[slots].max()) if len(slots) else 0
        out: dict[str, object] = {"first": int(start), "count": int(stop - start)}
        for name in self._arrays:
            arr = getattr(self, name)[slots]
            if name in _TIMED:
                arr = arr[:, : width + _TIMED[name]]
            out[name] = torch.from_numpy(np.ascontiguousarray(arr))
        return out

    def put_episodes(self, data: dict[str, object]) -> None:
        """Write the episodes of an :meth:`episodes` dict back into their slots (counters
        are set by :meth:`set_counters`); ValueError on a shape mismatch."""
        first, count = int(data["first"]), int(data["count"])
        slots = np.arange(first, first + count) % self.capacity
        for name in self._arrays:
            src = data[name].numpy()
            dst = getattr(self, name)
            if name == "state" and not dst.shape[-1]:
                continue  # a replay without state drops what an older checkpoint kept
            width = src.shape[1] if name in _TIMED else None
            inner = (src.shape[2:] == dst.shape[2:] and width <= dst.shape[1]
                     if width is not None else src.shape[1:] == dst.shape[1:])
            if not inner or src.shape[0] != count:
                raise ValueError(f"replay array {name} has shape {src.shape}")
            if width is None:
                dst[slots] = src
            else:
                dst[slots, :width] = src
                dst[slots, width:] = 0

    @staticmethod
    def slice_episodes(data: dict[str, object], start: int, stop: int) -> dict[str, object]:
        """Episodes ``start`` … ``stop`` − 1 of an :meth:`episodes` dict."""
        first, count = int(data["first"]), int(data["count"])
        if not (first <= start <= stop <= first + count):
            raise ValueError(f"episodes {start}..{stop} not in {first}..{first + count}")
        out: dict[str, object] = {"first": start, "count": stop - start}
        for key, value in data.items():
            if isinstance(value, torch.Tensor) and value.dim() > 0 and key != "first":
                out[key] = value[start - first: stop - first]
        return out

    def set_counters(self, added: int) -> None:
        """Set ``added`` (and with it size and the write position) after loading."""
        self.added = int(added)
        self.size = min(self.added, self.capacity)
        self.ptr = self.added % self.capacity

    def state_dict(self) -> dict[str, object]:
        """Plain dict of tensors and ints (the stored part only, oldest first)."""
        return {"ptr": self.ptr, "size": self.size, "added": self.added,
                **self.episodes(self.first_stored, self.added)}

    def load_state_dict(self, data: dict[str, object]) -> None:
        """Restore from :meth:`state_dict`; raises ValueError on a shape mismatch."""
        size = int(data["size"])
        if size > self.capacity:
            raise ValueError(f"replay holds {size} episodes, capacity is {self.capacity}")
        for name in self._arrays:
            getattr(self, name)[:] = 0
        self.put_episodes(data)
        self.set_counters(int(data["added"]))
