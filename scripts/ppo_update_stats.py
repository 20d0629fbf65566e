"""``recon train`` for MAPPO or IPPO, printing what each update's batch looks like before
the update runs (to stderr, every ``--every`` updates and the first three):

* ``ent`` / ``pmax``: the policy's mean entropy (nats) and its most probable action's mean
  probability over the steps of alive agents (discrete actions);
* ``V`` / ``target``: the critic's values (in return units) and the GAE targets, mean ± std;
* ``adv_at_loss`` / ``losses``: the mean advantage of the steps after which an agent is no
  longer alive (a UAV lost), and how many such steps the batch holds;
* ``logp_gap``: the largest |log π(a) recomputed − log π(a) at acting| (0: the update sees
  the policy that acted);
* ``ret``: the batch's mean team return; ``vn_std``: value normalisation's running std.

    python scripts/ppo_update_stats.py [--every 5] -- --method mappo \\
        --scenario scenarios/paper.yaml --episodes 320 --seed 0 --out DIR [--set ...]

Everything after ``--`` goes to ``recon train`` unchanged; the run is the one it gives.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import torch

from toolkit.learn.onpolicy import ppo
from toolkit.learn.onpolicy.ppo_math import gae


def batch_stats(learner: ppo.PPOLearner, b: dict[str, torch.Tensor]) -> str:
    """One line of statistics of the padded batch ``b`` as ``learner`` sees it now."""
    with torch.no_grad():
        t_len = b["actions"].shape[1]
        v = learner._values(b)
        v = learner.value_norm.denormalise(v) if learner.value_norm is not None else v
        adv, target = gae(b["reward"], v, b["terminated"], b["mask"], learner.cfg.gamma,
                          learner.cfg.gae_lambda)
        alive = b["alive"][:, :t_len]
        live = b["mask"].unsqueeze(-1) & alive
        logits = learner.actor.sequence(b["obs"][:, :t_len], b["last_action"][:, :t_len])
        logp = torch.log_softmax(logits, dim=-1)
        entropy = -(logp.exp() * logp).sum(-1)[live]
        pmax = logp.exp().max(-1).values[live]
        gap = (logp.gather(-1, b["actions"].unsqueeze(-1)).squeeze(-1) - b["logp"])[live]
        lost = live & ~b["alive"][:, 1:t_len + 1]
        at_loss = float(adv[lost].mean()) if lost.any() else float("nan")
        line = (f"update {learner.updates} ent {entropy.mean():.3f} pmax {pmax.mean():.3f} "
                f"V {v[:, :t_len][live].mean():.1f}±{v[:, :t_len][live].std():.1f} "
                f"target {target[live].mean():.1f}±{target[live].std():.1f} "
                f"adv_at_loss {at_loss:.2f} losses {int(lost.sum())} "
                f"logp_gap {gap.abs().max():.2e} ret {b['reward'].sum(1).mean():.1f}")
        if learner.value_norm is not None:
            line += f" vn_std {float(learner.value_norm.stats.var.sqrt()):.1f}"
        return line


def main(argv: list[str] | None = None) -> None:
    """Parse ``--every``, patch the learner's update to print :func:`batch_stats`, then run
    ``recon train`` with the rest of the arguments."""
    args = sys.argv[1:] if argv is None else argv
    split = args.index("--") if "--" in args else len(args)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=5, help="print every N updates")
    opts = parser.parse_args(args[:split])
    train = ppo.PPOLearner._train

    def _train(self: ppo.PPOLearner, b: dict[str, torch.Tensor]) -> Any:
        line = batch_stats(self, b)
        if self.updates < 3 or self.updates % opts.every == 0:
            print(line, file=sys.stderr, flush=True)
        return train(self, b)

    ppo.PPOLearner._train = _train  # type: ignore[method-assign]
    from toolkit.cli.app import main as recon

    sys.argv = ["recon", "train", *args[split + 1:]]
    recon()


if __name__ == "__main__":
    main()
