"""The count-free observation (env.observation: entities): Eq. 22's parts as padded sets."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from toolkit.envs.entities import nearest_obstacle_points
from toolkit.inform import make_batch_percept
from toolkit.sim.world import obstacle_distance

ENTITIES = {"env": {"observation": "entities", "max_teammates": 4, "max_targets": 5,
                    "max_obstacles": 3}}
MOVES = {0: (30.0, 10.0, 5.0), 1: (10.0, 30.0, 7.5), 2: (22.0, 18.0, 6.0)}


def _pair(hover_env, make_variant, changes=ENTITIES):
    """The Eq. 22 and the entity observation of the same flight."""
    flat = hover_env(MOVES)
    ent = hover_env(MOVES, scenario=make_variant("paper.yaml", changes))
    return flat, ent


def _observe(env, perm_uavs=None, perm_targets=None):
    percept = make_batch_percept(env.sim)
    reports = env._reports
    task = env.builder.task
    if perm_uavs is not None:
        u = np.asarray(perm_uavs)
        percept = dataclasses.replace(percept, pos=percept.pos[:, u], vel=percept.vel[:, u],
                                      quat=percept.quat[:, u], omega=percept.omega[:, u],
                                      alive=percept.alive[:, u], ranges=percept.ranges[:, u])
        task = task[u]
    if perm_targets is not None:
        t = np.asarray(perm_targets)
        percept = dataclasses.replace(percept, detected=percept.detected[:, t])
        reports = reports[:, t]
    return env.builder.observe(percept, reports, task=task)[0]


def _rows(obs, builder, name):
    start, count, width = builder.entities.entity_layout[name]
    return obs[..., start:start + count * width].reshape(*obs.shape[:-1], count, width)


def test_sets_hold_the_eq22_parts_padded_with_masked_zero_rows(hover_env, make_variant):
    flat, ent = _pair(hover_env, make_variant)
    o22, oe = _observe(flat), _observe(ent)
    L22, L = flat.builder.layout, ent.builder.layout
    for part in ("own_pos", "own_vel", "own_att", "own_rate", "task", "ranges", "coverage"):
        np.testing.assert_array_equal(oe[:, L[part]], o22[:, L22[part]])
    mates = _rows(oe, ent.builder, "teammates")
    np.testing.assert_array_equal(mates[:, :2], o22[:, L22["teammates"]].reshape(3, 2, 7))
    targets = _rows(oe, ent.builder, "targets")
    np.testing.assert_array_equal(targets[:, :2, :4], o22[:, L22["targets"]].reshape(3, 2, 4))
    assert (targets[:, :2, 4] == 1).all()
    np.testing.assert_array_equal(mates[:, 2:], 0.0)
    np.testing.assert_array_equal(targets[:, 2:], 0.0)
    assert oe.shape[-1] == ent.builder.obs_dim == L["obstacles"].stop


def test_obstacle_rows_point_at_the_nearest_surface(hover_env, make_variant):
    _, ent = _pair(hover_env, make_variant)
    oe = _observe(ent)
    obstacles = _rows(oe, ent.builder, "obstacles")
    real = min(3, ent.scenario.n_obstacles)
    assert real > 0
    assert (obstacles[:, :real, 3] == 1).all() and (obstacles[:, real:] == 0).all()
    pos = make_batch_percept(ent.sim).pos[0]
    extent = ent.builder.extent
    dist = np.linalg.norm(obstacles[:, :real, :3] * extent, axis=-1)
    assert (np.diff(dist, axis=1) >= -1e-5).all()  # nearest first
    # the nearest row's length is the distance to the nearest obstacle (signed distance)
    world = ent.sim.world
    sdf = obstacle_distance(pos, world.boxes, world.cylinders)
    np.testing.assert_allclose(dist[:, 0], np.maximum(sdf, 0.0), atol=1e-4)


def test_nearest_points_of_a_yawed_box_and_a_cylinder():
    box = np.array([[0.0, 0.0, 1.0, 2.0, 1.0, 1.0, math.pi / 2, 0.0]])  # long axis along y
    cyl = np.array([[10.0, 0.0, 1.0, 0.0, 3.0]])
    pos = np.array([[0.0, 5.0, 1.0], [10.0, 4.0, 5.0], [0.0, 0.5, 1.5]])
    near = nearest_obstacle_points(pos, box, cyl)
    np.testing.assert_allclose(near[0, 0], (0.0, 2.0, 1.0), atol=1e-12)
    np.testing.assert_allclose(near[1, 1], (10.0, 1.0, 3.0), atol=1e-12)
    np.testing.assert_allclose(near[2, 0], pos[2], atol=1e-12)  # inside: itself


@pytest.mark.parametrize("perm_uavs, perm_targets", [((2, 0, 1), (1, 0)), ((1, 2, 0), (0, 1))])
def test_invariant_to_the_order_of_entities(hover_env, make_variant, perm_uavs, perm_targets):
    _, ent = _pair(hover_env, make_variant)
    base = _observe(ent)
    moved = _observe(ent, perm_uavs, perm_targets)
    b = ent.builder
    self_end = b.layout["coverage"].stop
    for j, i in enumerate(perm_uavs):  # UAV j of the permuted world is UAV i
        np.testing.assert_array_equal(moved[j, :self_end], base[i, :self_end])
        for name in ("teammates", "targets", "obstacles"):
            a = _rows(base[i], b, name)
            c = _rows(moved[j], b, name)
            np.testing.assert_array_equal(np.unique(a, axis=0), np.unique(c, axis=0))


def test_too_small_maxima_are_refused_with_the_field(make_variant):
    from toolkit.errors import ScenarioError

    with pytest.raises(ScenarioError, match="env.max_targets: 1 rows cannot hold the 2 targets"):
        make_variant("paper.yaml", {"env": {"observation": "entities", "max_targets": 1}})
