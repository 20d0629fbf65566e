# Draw 24 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 44.9298, team_size = 6, target_count = 1, high_share = 0.5, report_sigma = 0.776936, threat_scale = 0.558145, moving_share = 0.5, target_speed = 0.500374, obstacle_fill = 0.072991, n_uavs = 6, n_targets = 1, n_obstacles = 16.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00024
description: Draw 24 of family mixed.
arena:
  x: [0.0, 45.0]
  y: [0.0, 45.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.5
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 50.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 40.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.3
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 46.8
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
  position: [42.418, 26.927, 0.0]
  threat_radius: 0.837
  report: {position: null, sigma: 0.777}
obstacles:
- id: o001
  type: cylinder
  center: [2.311, 19.384]
  radius: 1.339
  height: 11.118
- id: o002
  type: cylinder
  center: [38.025, 6.312]
  radius: 1.445
  height: 10.848
- id: o003
  type: box
  center: [37.918, 22.67, 5.204]
  size: [3.247, 4.177, 10.408]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [31.012, 31.097, 4.845]
  size: [4.335, 4.916, 9.69]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [8.8, 15.522]
  radius: 1.424
  height: 9.144
- id: o006
  type: cylinder
  center: [27.536, 24.036]
  radius: 1.144
  height: 11.038
- id: o007
  type: box
  center: [19.516, 24.892, 3.99]
  size: [3.554, 4.32, 7.98]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [33.265, 3.864]
  radius: 0.924
  height: 9.222
- id: o009
  type: cylinder
  center: [7.239, 29.679]
  radius: 1.441
  height: 7.81
- id: o010
  type: cylinder
  center: [8.319, 22.988]
  radius: 1.441
  height: 7.98
- id: o011
  type: box
  center: [16.962, 12.721, 3.731]
  size: [4.072, 4.956, 7.462]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [19.078, 31.88, 3.756]
  size: [1.333, 3.053, 7.512]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [23.51, 5.952, 5.614]
  size: [4.884, 2.352, 11.228]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [27.026, 16.614, 5.803]
  size: [4.514, 4.191, 11.606]
  yaw_deg: 0.0
- id: o015
  type: box
  center: [32.318, 41.293, 4.489]
  size: [3.375, 1.029, 8.978]
  yaw_deg: 0.0
- id: o016
  type: cylinder
  center: [12.597, 22.559]
  radius: 0.843
  height: 9.892
