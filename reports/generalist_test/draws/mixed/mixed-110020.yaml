# Draw 110020 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 48.6401, team_size = 3, target_count = 1, high_share = 0.5, report_sigma = 1.84813, threat_scale = 1.19251, moving_share = 0.5, target_speed = 0.834619, obstacle_fill = 0.023396, n_uavs = 3, n_targets = 1, n_obstacles = 13.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110020
description: Draw 110020 of family mixed.
arena:
  x: [0.0, 48.5]
  y: [0.0, 48.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.0
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.0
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
  position: [16.577, 37.723, 0.0]
  threat_radius: 1.789
  report: {position: null, sigma: 1.848}
obstacles:
- id: o001
  type: cylinder
  center: [13.851, 37.216]
  radius: 0.557
  height: 7.142
- id: o002
  type: cylinder
  center: [41.205, 34.186]
  radius: 0.887
  height: 7.608
- id: o003
  type: cylinder
  center: [29.589, 23.539]
  radius: 1.325
  height: 8.234
- id: o004
  type: box
  center: [22.183, 35.924, 4.339]
  size: [4.532, 2.056, 8.678]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [10.983, 46.53, 5.12]
  size: [1.764, 3.168, 10.24]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [35.506, 39.371, 3.956]
  size: [1.777, 4.029, 7.912]
  yaw_deg: 0.0
- id: o007
  type: box
  center: [42.185, 39.796, 4.004]
  size: [2.304, 4.047, 8.008]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [43.056, 45.181]
  radius: 0.867
  height: 10.294
- id: o009
  type: cylinder
  center: [23.566, 13.25]
  radius: 0.667
  height: 10.742
- id: o010
  type: cylinder
  center: [22.124, 44.765]
  radius: 1.137
  height: 8.156
- id: o011
  type: cylinder
  center: [10.165, 19.876]
  radius: 0.9
  height: 7.334
- id: o012
  type: cylinder
  center: [37.639, 12.697]
  radius: 0.665
  height: 7.628
- id: o013
  type: cylinder
  center: [29.038, 45.92]
  radius: 1.252
  height: 11.352
