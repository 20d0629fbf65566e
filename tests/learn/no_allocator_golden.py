"""Recorded outputs of the env and of training without an allocator, for the regression check.

``record(tmp)`` steps the vector env (both reset modes) and the single env with fixed random
actions on tiny.yaml (start jitter, drawn reports) and paper.yaml, and trains VDN and QMIX
for a few episodes on tiny.yaml in both reset modes, returning every observation, state,
reward and reward term, the learning curves and the final networks (observations and states
as sketches, :func:`sketched`, to keep the file small).
``tests/data/no_allocator_golden.npz`` holds what the code before the envs took an allocator
returned (commit d87861d); ``python tests/learn/no_allocator_golden.py`` rewrites it (only
for an intended change of the env or the learner).

Another CPU rounds the numba kernels' last bits differently (up to 2e-13 relative in the
rewards between two machines here), which flips the last bit of some float32 observations:
digests of the bytes cannot survive that, so each observation and state array is kept as a
sketch, its rows projected on :data:`SKETCH_DIM` fixed random directions, which the test
compares with a tolerance far below what any change of the env moves them by.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "data" / "no_allocator_golden.npz"
TINY = ROOT / "scenarios" / "tiny.yaml"
PAPER = ROOT / "scenarios" / "paper.yaml"

#: (scenario, copies, reset mode, steps) of the vector-env rollouts.
VECTOR_CASES = {
    "tiny_auto": (TINY, 3, "auto", 150),
    "tiny_lockstep": (TINY, 2, "lockstep", 130),
    "paper_lockstep": (PAPER, 2, "lockstep", 60),
}
#: Options of the recorded training runs (small budget, learning from the second round).
TRAIN_OPTIONS = (
    "num_envs=2", "checkpoint_every=2", "learning_starts=60", "train_every=40",
    "batch_size=64", "updates_per_train=2", "hidden=32", "eval_every=2", "eval_episodes=2",
)
TRAIN_CASES = {
    "vdn_lockstep": ("vdn", "lockstep"),
    "vdn_auto": ("vdn", "auto"),
    "qmix_lockstep": ("qmix", "lockstep"),
}
TRAIN_EPISODES = 4
#: Fields kept as sketches: ``field#sketch``.
SKETCHED = ("obs", "next_obs", "state")
#: Random directions per sketch row.
SKETCH_DIM = 8


def sketch(value: np.ndarray) -> np.ndarray:
    """(T, SKETCH_DIM) float64: each leading-axis row of ``value`` flattened and projected on
    fixed standard-normal directions (seeded by the row length, so the same for a field
    on every run)."""
    rows = np.asarray(value, dtype=np.float64).reshape(len(value), -1)
    directions = np.random.default_rng(rows.shape[1]).standard_normal((rows.shape[1],
                                                                      SKETCH_DIM))
    return rows @ directions


def sketched(out: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """``out`` with the :data:`SKETCHED` fields replaced by their :func:`sketch`."""
    return {(f"{key}#sketch" if key.rpartition("/")[2] in SKETCHED else key):
            (sketch(value) if key.rpartition("/")[2] in SKETCHED else value)
            for key, value in out.items()}


def vector_rollout(scenario: Path, copies: int, mode: str, steps: int) -> dict[str, np.ndarray]:
    """Every output of ``steps`` vector-env steps under seeded random actions."""
    from toolkit.envs.reward import TERMS
    from toolkit.envs.vector import ReconVectorEnv

    env = ReconVectorEnv(scenario, copies, seed=5, reset_mode=mode)
    rng = np.random.default_rng(11)
    obs, state, _ = env.reset()
    rows: dict[str, list[np.ndarray]] = {"obs": [obs], "state": [state], "rewards": [],
                                         "next_obs": [], "done": []}
    rows.update({f"r_{k}": [] for k in TERMS})
    for _ in range(steps):
        actions = rng.integers(0, env.n_actions, size=(copies, env.n_agents))
        obs, state, rewards, term, trunc, info = env.step(actions)
        rows["obs"].append(obs)
        rows["state"].append(state)
        rows["rewards"].append(rewards)
        rows["next_obs"].append(info["next_obs"])
        rows["done"].append(np.stack([term, trunc, info["reset"]]))
        for k in TERMS:
            rows[f"r_{k}"].append(info[f"r_{k}"])
    return {k: np.stack(v) for k, v in rows.items()}


def single_rollout(scenario: Path, steps: int) -> dict[str, np.ndarray]:
    """Observations, rewards and states of the single env under seeded random actions."""
    from toolkit.envs import recon_v0

    env = recon_v0.parallel_env(scenario=scenario)
    obs, _ = env.reset(seed=2)
    rng = np.random.default_rng(3)
    names = env.possible_agents
    rows: dict[str, list[np.ndarray]] = {"obs": [], "rewards": [], "state": []}
    for _ in range(steps):
        rows["obs"].append(np.stack([obs.get(a, np.zeros(env.builder.obs_dim, np.float32))
                                     for a in names]))
        rows["state"].append(env.state())
        if not env.agents:
            obs, _ = env.reset()
            continue
        actions = {a: int(rng.integers(0, 9)) for a in env.agents}
        obs, rew, _, _, _ = env.step(actions)
        rows["rewards"].append(np.array([rew.get(a, 0.0) for a in names]))
    return {k: np.stack(v) for k, v in rows.items()}


def train_outputs(method: str, mode: str, out: Path) -> dict[str, np.ndarray]:
    """Curve columns and final agent weights of a short tiny.yaml training run."""
    import pandas as pd

    from toolkit.learn.checkpoint import load_checkpoint
    from toolkit.learn.run import start_training

    start_training(method, out, scenario=TINY, episodes=TRAIN_EPISODES, seed=0,
                   overrides=(*TRAIN_OPTIONS, f"vector_reset={mode}"), progress=False)
    curve = pd.read_csv(out / "curve.csv")
    got = {f"curve_{c}": curve[c].to_numpy(np.float64) for c in curve.columns}
    agent = load_checkpoint(out / "policy.pt")["agent"]
    got.update({f"agent_{k}": v.numpy() for k, v in agent.items()})
    return got


def record() -> dict[str, np.ndarray]:
    """Every recorded case: ``case/field`` -> array."""
    out: dict[str, np.ndarray] = {}
    for case, args in VECTOR_CASES.items():
        out.update({f"{case}/{k}": v for k, v in vector_rollout(*args).items()})
    for name, path in (("tiny", TINY), ("paper", PAPER)):
        out.update({f"single_{name}/{k}": v for k, v in single_rollout(path, 70).items()})
    with tempfile.TemporaryDirectory() as tmp:
        for case, (method, mode) in TRAIN_CASES.items():
            got = train_outputs(method, mode, Path(tmp) / case)
            out.update({f"train_{case}/{k}": v for k, v in got.items()})
    return sketched(out)


if __name__ == "__main__":
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(GOLDEN, **record())
    print(f"wrote {GOLDEN}")
