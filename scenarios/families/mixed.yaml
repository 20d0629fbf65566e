# Mixed worlds: the family a generalist policy trains on. The paper's airframe, sensors,
# reward and 40 s episodes, in worlds that span the shipped layouts' ranges: square arenas of
# 20-60 m (tiny's to urban's and swarm10's), 2-6 UAVs from a start area in the south-west
# corner, 1-4 targets (half of them high value, needing 2 UAVs) drawn at least 10 m from the
# start, report errors of 0.2-3 m (paper's to uncertain_reports'), threat zones at 0.5-2
# times the paper's, a patrolling half of the targets in one draw of three at up to 1 m/s,
# and a forest-and-blocks clutter of boxes and tree trunks covering 0-8 % of the ground.
# Every draw reads its observation as entity sets (`env.observation: entities`), so that one
# network flies every team and target count: 5 teammate rows and 4 target rows fit the
# family; a count-free policy flown on a larger world (swarm10's 10 UAVs and 8 targets,
# outside the 2-6 trained on) reads it with as many rows as it needs.
# `recon train --family mixed` trains on the train split, selects on validation, and the
# test split is the held-out draws.
name: mixed
description: >-
  20-60 m arenas, 2-6 UAVs, 1-4 targets, 0.2-3 m report error, some patrols, 0-8 % clutter
  of boxes and trunks; entity observations.
base: paper
env: {observation: entities, max_teammates: 5, max_targets: 4, max_obstacles: 4}
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  arena_size: {uniform: [20.0, 60.0]}
  team_size: {integers: [2, 6]}
  target_count: {integers: [1, 4]}
  high_share: 0.5
  report_sigma: {uniform: [0.2, 3.0]}
  threat_scale: {uniform: [0.5, 2.0]}
  moving_share: {choice: [0.0, 0.0, 0.5]}
  target_speed: {uniform: [0.0, 1.0]}
  obstacle_fill: {uniform: [0.0, 0.08]}
  obstacle_radius: {uniform: [0.4, 1.5]}
  obstacle_height: {uniform: [7.0, 12.0]}
  box_side: {uniform: [1.0, 5.0]}
obstacles: {kind: mixed, box_share: 0.5, min_gap: 2.0, clear_start: 4.0, clear_target: 2.0}
team: {start_area: {x: [2.0, 8.0], y: [2.0, 8.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 10.0
  classes:
    high: {value: 10.0, required_uavs: 2, threat_radius: 1.5}
    low: {value: 1.0, required_uavs: 1, threat_radius: 1.0}
