# Draw 110000 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 50.6873, team_size = 3, target_count = 1, high_share = 0.5, report_sigma = 0.891575, threat_scale = 1.11302, moving_share = 0, target_speed = 0.5557, obstacle_fill = 0.059427, n_uavs = 3, n_targets = 1, n_obstacles = 21.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110000
description: Draw 110000 of family mixed.
arena:
  x: [0.0, 50.5]
  y: [0.0, 50.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 47.8
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.2
  start_jitter: 0.3
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, sees_uavs: true, noise_std: 0.0}
reward:
  weights: {safe: 1.0, priority: 1.0, speed: 0.1, guide: 0.02, finish: 1.0}
  collision_penalty: -5.0
  out_of_bounds_penalty: -10.0
  target_proximity_penalty: -1.0
  obstacle_distance: 1.0
  teammate_distance_factor: 1.0
  target_distance: 1.0
  speed_gain: 0.03
  backward_penalty: -0.1
  guide_distance_scale: 10.0
  finish_reward: 200.0
  finish_split: flat
  priority_gain: 5.0
  priority_split: flat
  priority_distance: geodesic
  priority_clearance: 2.0
  separation_gain: 20.0
  separation_distance: 3.0
  priority_when_done: others
env: {coverage_window: 9, lose_on_collision: true, end_on_loss: false, task_allocation: nearest, observation: entities,
  max_teammates: 5, max_targets: 4, max_obstacles: 4}
assignment: {cost: length, objective: weighted, cost_weight: 0.01}
targets:
- id: high00
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [20.173, 11.674, 0.0]
  threat_radius: 1.67
  report: {position: null, sigma: 0.892}
obstacles:
- id: o001
  type: box
  center: [15.107, 13.572, 4.716]
  size: [4.483, 2.417, 9.432]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [38.292, 25.273]
  radius: 1.145
  height: 8.144
- id: o003
  type: cylinder
  center: [47.066, 37.09]
  radius: 1.376
  height: 9.318
- id: o004
  type: box
  center: [29.8, 11.876, 3.501]
  size: [3.739, 3.913, 7.002]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [30.631, 32.648]
  radius: 1.102
  height: 7.726
- id: o006
  type: cylinder
  center: [18.9, 5.05]
  radius: 0.668
  height: 7.498
- id: o007
  type: box
  center: [22.273, 26.353, 5.851]
  size: [4.007, 1.439, 11.702]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [8.154, 20.43]
  radius: 0.988
  height: 7.31
- id: o009
  type: box
  center: [9.698, 33.311, 3.612]
  size: [3.222, 3.683, 7.224]
  yaw_deg: 0.0
- id: o010
  type: box
  center: [29.825, 43.562, 4.36]
  size: [1.299, 2.014, 8.72]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [20.584, 44.594, 4.309]
  size: [1.07, 2.142, 8.618]
  yaw_deg: 0.0
- id: o012
  type: cylinder
  center: [36.059, 15.278]
  radius: 1.42
  height: 10.972
- id: o013
  type: box
  center: [47.25, 12.912, 4.404]
  size: [3.369, 3.319, 8.808]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [7.427, 46.093, 4.28]
  size: [3.386, 2.807, 8.56]
  yaw_deg: 0.0
- id: o015
  type: cylinder
  center: [4.626, 25.587]
  radius: 0.522
  height: 11.242
- id: o016
  type: cylinder
  center: [21.373, 35.286]
  radius: 0.739
  height: 11.262
- id: o017
  type: box
  center: [42.086, 6.843, 4.562]
  size: [4.717, 4.959, 9.124]
  yaw_deg: 0.0
- id: o018
  type: cylinder
  center: [31.887, 20.433]
  radius: 0.768
  height: 8.2
- id: o019
  type: box
  center: [44.763, 48.398, 3.841]
  size: [1.19, 3.066, 7.682]
  yaw_deg: 0.0
- id: o020
  type: box
  center: [30.608, 26.168, 5.849]
  size: [4.519, 3.146, 11.698]
  yaw_deg: 0.0
- id: o021
  type: box
  center: [46.731, 25.892, 4.121]
  size: [4.262, 4.41, 8.242]
  yaw_deg: 0.0
