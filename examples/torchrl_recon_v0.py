"""recon_v0 in TorchRL: the parallel env through ``PettingZooWrapper``, lost UAVs masked.
Needs ``pip install -e .[interop]``; run from the repository root:
``python examples/torchrl_recon_v0.py``."""

from tensordict import TensorDictBase
from torchrl.envs import PettingZooWrapper

from toolkit.envs import recon_v0


def torchrl_env(scenario: str = "scenarios/tiny.yaml", max_cycles: int = 60,
                seed: int = 0) -> PettingZooWrapper:
    """recon_v0 as a TorchRL env: one group "uav", a mask of the UAVs still flying."""
    env = recon_v0.parallel_env(scenario=scenario, max_cycles=max_cycles)
    agents = env.possible_agents
    # use_mask: lost UAVs leave the env, the mask says which entries are real;
    # done_on_any=False: the episode goes on until every UAV is done.
    return PettingZooWrapper(env, group_map={"uav": agents}, use_mask=True,
                             done_on_any=False, return_state=True, seed=seed)


def random_rollout(env: PettingZooWrapper, steps: int = 100) -> TensorDictBase:
    """``steps`` steps with uniformly random actions, resetting at each episode end."""
    return env.rollout(steps, break_when_any_done=False)


if __name__ == "__main__":
    data = random_rollout(torchrl_env())
    print(data)
    print("UAVs flying per step:", data["next", "uav", "mask"].sum(-1).tolist())
