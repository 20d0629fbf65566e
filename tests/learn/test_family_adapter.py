"""Training over a family: every vector-env copy takes a new world of the split at reset."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml

from toolkit.errors import ConfigError
from toolkit.families.loading import FAMILY_DIR, SCENARIO_DIR, family_from_dict
from toolkit.families.source import DrawSource
from toolkit.learn.family_adapter import FamilyAdapter


def _family(observation: str = "entities"):
    data = yaml.safe_load((FAMILY_DIR / "team_size.yaml").read_text())
    base = yaml.safe_load((SCENARIO_DIR / "swarm10.yaml").read_text())
    base.setdefault("env", {})["observation"] = observation
    data["base"] = copy.deepcopy(base)
    return family_from_dict(data, "team_size (entities)")


@pytest.fixture(scope="module")
def family():
    return _family()


def test_each_reset_takes_the_train_world_of_its_seed_padded_to_the_family(family) -> None:
    source = DrawSource(family, "train", seed=3)
    adapter = FamilyAdapter(source, 3)
    obs, state, alive = adapter.reset(seed=0)
    sizes = [source.scenario(k).n_uavs for k in range(8)]
    assert adapter.worlds == [0, 1, 2]
    assert [c.n_agents for c in adapter.copies] == sizes[:3]
    assert obs.shape == (3, 10, adapter.spec.obs_dim) and state.shape == (3, adapter.spec.state_dim)
    for b, n in enumerate(sizes[:3]):
        assert alive[b].tolist() == [True] * n + [False] * (10 - n)
        assert (obs[b, n:] == 0).all() and (obs[b, :n] != 0).any()
    train = family.model.split_range("train")
    assert all(source.index(k) in train for k in range(6))
    # copy 1 alone restarts with seed 7: it takes world 7 of the stream, the others keep theirs
    adapter.reset_copies(np.array([False, True, False]), [7])
    assert adapter.worlds == [0, 7, 2]
    assert [c.n_agents for c in adapter.copies] == [sizes[0], sizes[7], sizes[2]]
    step = adapter.step(np.zeros((3, 10), np.int64))
    assert step.rewards.shape == (3, 10) and (step.rewards[~step.alive] == 0).all()
    assert step.obs.shape == obs.shape


def test_a_family_whose_team_varies_needs_the_entity_observation() -> None:
    with pytest.raises(ConfigError, match="env.observation: .*team_size varies"):
        FamilyAdapter(DrawSource(_family("eq22"), "train"), 2)


def test_a_fixed_count_family_trains_on_eq22_with_a_specialists_shapes() -> None:
    """clutter's worlds all hold 3 UAVs and 2 targets (trees and reports vary): its Eq. 22
    copies have the paper scenario's shapes, unpadded, and each copy's observation is the
    one its own world's recon_v0 gives."""
    from toolkit.envs.vector import ReconVectorEnv
    from toolkit.families import load_family
    from toolkit.families.draw import varied_count
    from toolkit.scenario import load_scenario

    fam = load_family("clutter")
    assert varied_count(fam) is None and varied_count(_family()) == "team_size"
    source = DrawSource(fam, "train", seed=1)
    adapter = FamilyAdapter(source, 2)
    paper = ReconVectorEnv(load_scenario(SCENARIO_DIR / "paper.yaml"), 1)
    assert (adapter.spec.n_agents, adapter.spec.obs_dim, adapter.spec.state_dim) == (
        paper.n_agents, paper.obs_dim, paper.state_dim)
    obs, state, alive = adapter.reset(seed=0)
    assert alive.all()
    for b in range(2):
        own = ReconVectorEnv(source.scenario(b), 1, seed=0, reset_mode="auto")
        o, s, _ = own.reset(seed=b)
        np.testing.assert_array_equal(obs[b], o[0])
        np.testing.assert_array_equal(state[b], s[0])
    assert not np.array_equal(obs[0], obs[1])  # two different worlds


def test_the_set_mixer_reads_a_padded_state_as_the_worlds_own(family) -> None:
    """The family's padded state names its slots (EnvSpec.state_sets); a set mixer with the
    same weights gives the same Q_tot on it as on the world's own, unpadded state."""
    import torch

    from toolkit.learn.mixers import SetQMixer
    from toolkit.learn.recon_adapter import builder_state_sets

    adapter = FamilyAdapter(DrawSource(family, "train", seed=3), 1)
    _, padded, alive = adapter.reset(seed=0)
    env = adapter.copies[0]
    _, own, _ = env.reset(seed=0)
    n, spec = env.n_agents, adapter.spec
    assert n < spec.n_agents and alive[0].sum() == n
    torch.manual_seed(0)
    big = SetQMixer(spec.n_agents, spec.state_sets, spec.state_dim, 8, 16)
    small = SetQMixer(n, builder_state_sets(env.builder), env.state_dim, 8, 16)
    small.load_state_dict(big.state_dict())
    q = torch.randn(1, spec.n_agents)
    torch.testing.assert_close(big(q, torch.from_numpy(padded)),
                               small(q[:, :n], torch.from_numpy(own)))
