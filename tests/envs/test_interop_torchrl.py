"""The TorchRL recipe of ``examples/torchrl_recon_v0.py``: recon_v0's parallel env in
``PettingZooWrapper`` with lost UAVs masked, per-step infos kept, and the same episode as the
plain env; and the AEC path through lost UAVs with the AEC form's default ``keep_lost``."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from tests.envs.conftest import TINY
from tests.envs.interop_examples import load_example
from toolkit.envs import recon_v0
from toolkit.envs.recon_v0 import blank_info

torchrl_envs = pytest.importorskip("torchrl.envs")  # the interop extra; CI installs it

recipe = load_example("torchrl_recon_v0")
WEST, HOLD = 5, 0  # uav_0 flies out of the arena's west side; uav_1 hovers
MAX_CYCLES = 20
pytestmark = pytest.mark.filterwarnings("ignore:PettingZoo in TorchRL is tested")


def fly_out(td):
    """Policy: uav_0 west, uav_1 holds."""
    td["uav", "action"] = torch.tensor([WEST, HOLD])
    return td


def test_random_rollout_has_the_shapes_infos_and_masks_of_recon_v0() -> None:
    env = recipe.torchrl_env(scenario=str(TINY), max_cycles=MAX_CYCLES, seed=0)
    par = recon_v0.parallel_env(scenario=TINY)
    d, s = par.observation_space("uav_0").shape[0], par.state_space.shape[0]
    data = recipe.random_rollout(env, steps=50)
    nxt = data["next"]
    assert data.batch_size == (50,)
    assert nxt["uav", "observation"].shape == (50, 2, d) and nxt["state"].shape == (50, s)
    assert data["uav", "action"].shape == (50, 2) and nxt["uav", "reward"].shape == (50, 2, 1)
    info = nxt["uav", "info"]
    assert set(info.keys()) == set(blank_info(alive=True))  # per-step infos, every key
    torch.testing.assert_close(info["reward"], nxt["uav", "reward"][..., 0], rtol=0, atol=0)
    done = nxt["done"][:, 0]
    assert done.sum() >= 2  # 20-step episodes: at least two ended and were reset
    assert info["alive"].dtype == torch.float32  # TorchRL makes every info float32
    gone = ~nxt["uav", "mask"]
    # a UAV leaves the mask when it is lost (alive 0) or when its episode ends
    assert torch.equal(gone, (info["alive"] == 0) | done[:, None])


def test_a_lost_uav_is_masked_and_the_episode_is_the_plain_envs() -> None:
    env = recipe.torchrl_env(scenario=str(TINY), max_cycles=MAX_CYCLES, seed=3)
    data = env.rollout(100, policy=fly_out, break_when_any_done=True)
    assert data.batch_size == (MAX_CYCLES,)  # uav_1 hovers on until the step limit
    par = recon_v0.parallel_env(scenario=TINY, max_cycles=MAX_CYCLES)
    obs, _ = par.reset(seed=env._env.episode_seed)  # the episode TorchRL played
    np.testing.assert_array_equal(data["uav", "observation"][0].numpy(),
                                  np.stack([obs["uav_0"], obs["uav_1"]]))
    mask, term, rew = (data["next", "uav", k] for k in ("mask", "terminated", "reward"))
    for t in range(MAX_CYCLES):
        obs, rewards, terms, _, _ = par.step({a: WEST if a == "uav_0" else HOLD
                                               for a in par.agents})
        for i, agent in enumerate(par.possible_agents):
            live = agent in par.agents
            assert bool(mask[t, i]) == live
            if agent in rewards:  # it flew this step (the step of its loss included)
                assert rew[t, i, 0].item() == np.float32(rewards[agent])
                assert bool(term[t, i, 0]) == terms[agent]
                np.testing.assert_array_equal(
                    data["next", "uav", "observation"][t, i].numpy(), obs[agent])
            else:
                assert rew[t, i, 0].item() == 0.0 and bool(term[t, i, 0])
    lost = int(mask[:, 0].sum())
    assert 0 < lost < MAX_CYCLES - 1 and not par.agents


def aec_env(seed: int = 0, **kwargs):
    env = recon_v0.env(scenario=TINY, max_cycles=MAX_CYCLES, **kwargs)
    return torchrl_envs.PettingZooWrapper(env, group_map={"uav": ["uav_0", "uav_1"]},
                                          use_mask=True, done_on_any=False,
                                          return_state=True, seed=seed)


def test_the_aec_path_runs_through_lost_uavs_by_default() -> None:
    data = aec_env().rollout(100, policy=fly_out, break_when_any_done=True)
    assert data.batch_size == (2 * MAX_CYCLES,)  # one turn per UAV and cycle
    alive = data["next", "uav", "info", "alive"][:, 0]
    assert alive[0] == 1 and alive[-1] == 0
    lost = 0
    for seed in range(3):  # a random policy, episodes reset as they end
        random = aec_env(seed).rollout(200, break_when_any_done=False)
        lost += int((random["next", "uav", "info", "alive"] == 0).any())
        assert random["next", "done"].sum() >= 4
    assert lost >= 1


def test_the_aec_path_needs_the_fixed_agent_set() -> None:
    # keep_lost=False drops a lost UAV from the AEC dicts, as PettingZoo's AEC contract has it;
    # TorchRL reads every possible agent's reward at every turn (docs/learning.md)
    with pytest.raises(KeyError, match="uav_0"):
        aec_env(keep_lost=False).rollout(100, policy=fly_out, break_when_any_done=True)


def test_torchrl_c_extension_does_not_load_on_this_torch() -> None:
    # torchrl 0.15.0's C++ part was built against another torch: what needs it fails (the
    # recipe does not), e.g. prioritized replay; docs/learning.md names the error
    from torchrl.data import LazyTensorStorage, PrioritizedReplayBuffer

    with pytest.raises(RuntimeError, match="SumSegmentTreeFp32 is not available"):
        PrioritizedReplayBuffer(alpha=0.6, beta=0.4, storage=LazyTensorStorage(4))
