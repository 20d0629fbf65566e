# Draw 17 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 54.2578, team_size = 2, target_count = 2, high_share = 0.5, report_sigma = 1.7153, threat_scale = 0.565946, moving_share = 0, target_speed = 0.780559, obstacle_fill = 0.023725, n_uavs = 2, n_targets = 2, n_obstacles = 11.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00017
description: Draw 17 of family mixed.
arena:
  x: [0.0, 54.5]
  y: [0.0, 54.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.7
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.3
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
  position: [39.986, 11.299, 0.0]
  threat_radius: 0.849
  report: {position: null, sigma: 1.715}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [16.055, 7.693, 0.0]
  threat_radius: 0.566
  report: {position: null, sigma: 1.715}
obstacles:
- id: o001
  type: cylinder
  center: [1.849, 29.961]
  radius: 0.959
  height: 11.944
- id: o002
  type: box
  center: [37.146, 42.247, 3.787]
  size: [2.542, 4.047, 7.574]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [32.196, 47.691, 4.931]
  size: [2.343, 3.178, 9.862]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [8.212, 40.742]
  radius: 1.401
  height: 7.634
- id: o005
  type: box
  center: [7.036, 52.028, 4.231]
  size: [1.931, 2.014, 8.462]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [39.973, 51.612]
  radius: 1.039
  height: 9.258
- id: o007
  type: box
  center: [15.348, 14.99, 3.522]
  size: [4.125, 4.932, 7.044]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [48.543, 6.064, 5.245]
  size: [1.096, 2.82, 10.49]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [28.516, 9.517]
  radius: 0.773
  height: 7.256
- id: o010
  type: cylinder
  center: [2.226, 17.665]
  radius: 1.322
  height: 11.144
- id: o011
  type: box
  center: [48.73, 14.01, 4.222]
  size: [1.677, 4.593, 8.444]
  yaw_deg: 0.0
