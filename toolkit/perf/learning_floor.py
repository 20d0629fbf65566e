"""``recon perf`` provider: how far VDN's gradient step is from the bare matrix products it
must do, on the paper scenario's and swarm10's shapes, and what that floor means for a
2000-episode run.

The ``paper`` preset (Table 1) prices learning at ``updates_per_train`` gradient steps of
``batch_size`` transitions every ``train_every`` environment steps. Each gradient step
runs the agent MLP forward on the taken step (with gradients), forward twice on the next
step (online for the double-Q argmax, target for its value; no gradients) and backward
once. The *floor* is that work alone: three plain ``nn.Sequential`` forwards of the same
shapes, one backward and an RMSprop step, with nothing else (no replay gather, no mixer,
no masks, no loss bookkeeping). recon's step is
:meth:`~toolkit.learn.learner.ValueDecompositionLearner.update` on a synthetic batch of
the same shapes, timed in the same process, alternating with the floor.

The projection multiplies the floor by the gradient steps of a run of 2000 full-length
episodes (``2000 · max_steps / train_every · updates_per_train``): the CPU time that
learning alone takes on one core even if every step ran at the floor, to be set beside
the 1/5 of the whole run's time that a five-times cheaper run would have.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from toolkit.perf import Figure
from toolkit.resources import shipped_path

if TYPE_CHECKING:
    from toolkit.learn.buffer import Batch
    from toolkit.learn.config import LearnerConfig
    from toolkit.learn.spec import EnvSpec

SCENARIOS = ("paper", "swarm10")
EPISODES = 2000
ROUNDS = 6
"""Alternating rounds of each side; the figure is each side's fastest round."""
STEPS_PER_ROUND = 4


def _shapes(name: str) -> tuple[LearnerConfig, EnvSpec]:
    """The ``paper`` preset's VDN config and the env spec of scenario ``name``."""
    from toolkit.learn.run import env_info, make_env, resolve_config

    cfg = resolve_config("vdn", "paper", ())
    env = make_env(env_info(shipped_path(f"scenarios/{name}.yaml"), None), cfg)
    return cfg, env.spec


def synthetic_batch(spec: EnvSpec, batch: int, seed: int = 0) -> Batch:
    """A batch of ``batch`` single transitions of random numbers in ``spec``'s shapes."""
    import torch

    from toolkit.learn.buffer import Batch

    rng = np.random.default_rng(seed)
    n, d, a, s = spec.n_agents, spec.obs_dim, spec.n_actions, spec.state_dim
    return Batch(
        obs=torch.from_numpy(rng.standard_normal((batch, 2, n, d), np.float32)),
        state=torch.from_numpy(rng.standard_normal((batch, 2, s), np.float32)),
        alive=torch.ones(batch, 2, n, dtype=torch.bool),
        last_action=torch.from_numpy(rng.integers(-1, a, (batch, 2, n))),
        actions=torch.from_numpy(rng.integers(0, a, (batch, 1, n))),
        reward=torch.from_numpy(rng.standard_normal((batch, 1), np.float32)),
        terminated=torch.zeros(batch, 1, dtype=torch.bool),
        mask=torch.ones(batch, 1, dtype=torch.bool),
    )


def _floor_step(cfg: LearnerConfig, spec: EnvSpec) -> Callable[[], None]:
    """A closure doing the floor's work once (module doc)."""
    import torch
    from torch import nn

    rows = cfg.batch_size * spec.n_agents
    width = spec.obs_dim + (spec.n_agents if cfg.agent_id_input else 0)

    def mlp() -> nn.Module:
        return nn.Sequential(nn.Linear(width, cfg.hidden), nn.ReLU(),
                             nn.Linear(cfg.hidden, cfg.hidden), nn.ReLU(),
                             nn.Linear(cfg.hidden, spec.n_actions))

    net, target = mlp(), mlp()
    x, x_next = torch.randn(rows, width), torch.randn(rows, width)
    opt = torch.optim.RMSprop(net.parameters(), lr=cfg.lr)

    def step() -> None:
        q = net(x).max(dim=-1).values.sum()
        with torch.inference_mode():
            net(x_next)
            target(x_next)
        opt.zero_grad()
        q.backward()
        opt.step()

    return step


def _time_round(step: Callable[[], object], rounds: list[float]) -> None:
    """Append the CPU seconds per call of ``STEPS_PER_ROUND`` calls of ``step``."""
    cpu = time.process_time()
    for _ in range(STEPS_PER_ROUND):
        step()
    rounds.append((time.process_time() - cpu) / STEPS_PER_ROUND)


def measure_scenario(name: str) -> dict[str, float]:
    """Seconds per gradient step, recon's and the floor's, and the run's gradient steps."""
    import torch

    from toolkit.learn.learner import ValueDecompositionLearner

    torch.set_num_threads(1)
    cfg, spec = _shapes(name)
    learner = ValueDecompositionLearner(cfg, spec, seed=0)
    batch = synthetic_batch(spec, cfg.batch_size)
    floor = _floor_step(cfg, spec)
    recon_step = lambda: learner.update(batch)  # noqa: E731
    recon_step(), floor()  # first calls allocate
    ours: list[float] = []
    bare: list[float] = []
    for _ in range(ROUNDS):
        _time_round(recon_step, ours)
        _time_round(floor, bare)
    steps = EPISODES * spec.max_steps / cfg.train_every * cfg.updates_per_train
    return {"recon_s": min(ours), "floor_s": min(bare), "gradient_steps": steps}


def measure() -> list[Figure]:
    """Per scenario: recon's gradient step, the floor, their ratio, and the learning time
    of a 2000-episode run at the floor."""
    out: list[Figure] = []
    for name in SCENARIOS:
        m = measure_scenario(name)
        how = (f"{name}, VDN, paper preset: one gradient step on a synthetic batch of its "
               "shapes, fastest of 6 alternating rounds of 4, one torch thread")
        out += [
            Figure(f"learning_floor_{name}_recon_ms", m["recon_s"] * 1e3, "ms", how),
            Figure(f"learning_floor_{name}_floor_ms", m["floor_s"] * 1e3, "ms",
                   how + "; the floor: the step's matrix products alone (module doc)"),
            Figure(f"learning_floor_{name}_ratio", m["recon_s"] / m["floor_s"], "x",
                   "recon's gradient step over the floor's, same process"),
            Figure(f"learning_floor_{name}_run_min", m["floor_s"] * m["gradient_steps"] / 60,
                   "min", f"learning of a 2000-episode full-length {name} run if every one "
                   f"of its {m['gradient_steps']:.0f} gradient steps ran at the floor"),
        ]
    return out
