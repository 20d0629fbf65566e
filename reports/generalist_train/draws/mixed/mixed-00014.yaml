# Draw 14 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 21.544, team_size = 6, target_count = 1, high_share = 0.5, report_sigma = 1.72948, threat_scale = 1.12896, moving_share = 0, target_speed = 0.733151, obstacle_fill = 0.034959, n_uavs = 6, n_targets = 1, n_obstacles = 4.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00014
description: Draw 14 of family mixed.
arena:
  x: [0.0, 21.5]
  y: [0.0, 21.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 41.1
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 49.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 60.9
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 31.5
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 39.6
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 51.7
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
  position: [10.056, 15.84, 0.0]
  threat_radius: 1.693
  report: {position: null, sigma: 1.729}
obstacles:
- id: o001
  type: box
  center: [18.678, 13.035, 4.627]
  size: [2.684, 1.884, 9.254]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [19.419, 6.359, 4.425]
  size: [3.198, 1.19, 8.85]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [14.994, 19.782]
  radius: 1.034
  height: 10.21
- id: o004
  type: box
  center: [3.858, 14.209, 4.175]
  size: [2.047, 2.396, 8.35]
  yaw_deg: 0.0
