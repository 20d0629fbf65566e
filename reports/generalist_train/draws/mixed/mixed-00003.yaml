# Draw 3 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 54.6719, team_size = 4, target_count = 1, high_share = 0.5, report_sigma = 1.13236, threat_scale = 1.42882, moving_share = 0, target_speed = 0.56719, obstacle_fill = 0.012406, n_uavs = 4, n_targets = 1, n_obstacles = 5.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00003
description: Draw 3 of family mixed.
arena:
  x: [0.0, 54.5]
  y: [0.0, 54.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 47.6
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.4
  - position: [6.0, 6.0, 0.0]
    yaw_deg: 45.0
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
  position: [11.544, 37.551, 0.0]
  threat_radius: 2.143
  report: {position: null, sigma: 1.132}
obstacles:
- id: o001
  type: box
  center: [51.762, 24.593, 3.765]
  size: [4.581, 2.446, 7.53]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [41.637, 31.364]
  radius: 0.799
  height: 11.962
- id: o003
  type: cylinder
  center: [24.423, 20.146]
  radius: 1.137
  height: 8.94
- id: o004
  type: box
  center: [39.751, 16.33, 4.786]
  size: [4.257, 4.443, 9.572]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [31.908, 31.057]
  radius: 1.436
  height: 10.276
