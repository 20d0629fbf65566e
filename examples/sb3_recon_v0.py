"""recon_v0 in Stable-Baselines3: one PPO policy shared by every UAV (SuperSuit), and PPO on
the centralised team (TeamGymEnv). Needs ``pip install -e .[interop]``; run from the
repository root: ``python examples/sb3_recon_v0.py``."""

import supersuit as ss
from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env
from stable_baselines3.common.utils import set_random_seed
from stable_baselines3.common.vec_env import VecEnv

from toolkit.envs import recon_v0
from toolkit.envs.gym_wrappers import TeamGymEnv


def shared_vec_env(scenario: str = "scenarios/tiny.yaml", copies: int = 2,
                   max_cycles: int = 60, seed: int = 0) -> VecEnv:
    """``copies`` recon_v0 episodes side by side as one SB3 VecEnv, one slot per UAV."""
    # keep_lost: a lost UAV stays as "black death" (zeros, reward 0), since SuperSuit's
    # vector env needs every agent on every step.
    env = recon_v0.parallel_env(scenario=scenario, max_cycles=max_cycles, keep_lost=True)
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    vec = ss.concat_vec_envs_v1(vec, copies, num_cpus=0, base_class="stable_baselines3")
    vec.venv.reset(seed=seed)  # copy i plays seeds from seed + i (SB3's env.seed() fails here)
    return vec


def train_shared_ppo(steps: int = 256, seed: int = 0, **env_args: object) -> PPO:
    """PPO with parameter sharing: every UAV acts with, and trains, the same network."""
    set_random_seed(seed)  # not PPO(seed=...): it calls the VecEnv's missing seed()
    vec = shared_vec_env(seed=seed, **env_args)
    model = PPO("MlpPolicy", vec, n_steps=32, batch_size=64, n_epochs=2, verbose=0)
    return model.learn(total_timesteps=steps)


def train_team_ppo(steps: int = 128, seed: int = 0, scenario: str = "scenarios/tiny.yaml",
                   max_cycles: int = 60) -> PPO:
    """PPO on the whole team as one agent: joint observation, MultiDiscrete action."""
    env = TeamGymEnv(scenario, max_cycles=max_cycles)
    check_env(env)
    model = PPO("MlpPolicy", env, n_steps=64, batch_size=32, n_epochs=2, seed=seed, verbose=0)
    return model.learn(total_timesteps=steps)


if __name__ == "__main__":
    shared = train_shared_ppo()
    team = train_team_ppo()
    print("shared PPO steps:", shared.num_timesteps, "team PPO steps:", team.num_timesteps)
