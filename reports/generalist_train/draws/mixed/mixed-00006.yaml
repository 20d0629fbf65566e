# Draw 6 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 47.1923, team_size = 2, target_count = 1, high_share = 0.5, report_sigma = 2.66062, threat_scale = 0.535088, moving_share = 0, target_speed = 0.562443, obstacle_fill = 0.031513, n_uavs = 2, n_targets = 1, n_obstacles = 11.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00006
description: Draw 6 of family mixed.
arena:
  x: [0.0, 47.0]
  y: [0.0, 47.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.5
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.6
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
  position: [26.544, 12.594, 0.0]
  threat_radius: 0.803
  report: {position: null, sigma: 2.661}
obstacles:
- id: o001
  type: cylinder
  center: [39.133, 14.087]
  radius: 0.44
  height: 8.568
- id: o002
  type: box
  center: [2.839, 43.373, 5.428]
  size: [1.824, 3.13, 10.856]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [6.73, 31.679]
  radius: 1.133
  height: 10.948
- id: o004
  type: box
  center: [16.606, 34.129, 5.235]
  size: [4.196, 3.199, 10.47]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [19.49, 43.318, 5.278]
  size: [1.738, 4.609, 10.556]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [44.092, 40.923]
  radius: 0.819
  height: 10.172
- id: o007
  type: cylinder
  center: [42.529, 33.303]
  radius: 0.991
  height: 11.964
- id: o008
  type: box
  center: [35.088, 34.773, 4.763]
  size: [4.217, 4.595, 9.526]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [44.034, 12.254]
  radius: 1.145
  height: 11.922
- id: o010
  type: cylinder
  center: [28.376, 31.042]
  radius: 0.63
  height: 7.478
- id: o011
  type: box
  center: [20.009, 15.849, 5.461]
  size: [4.89, 4.257, 10.922]
  yaw_deg: 0.0
