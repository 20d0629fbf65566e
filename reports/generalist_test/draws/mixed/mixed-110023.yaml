# Draw 110023 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 38.7362, team_size = 6, target_count = 1, high_share = 0.5, report_sigma = 0.883876, threat_scale = 1.67659, moving_share = 0, target_speed = 0.779107, obstacle_fill = 0.011126, n_uavs = 6, n_targets = 1, n_obstacles = 3.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110023
description: Draw 110023 of family mixed.
arena:
  x: [0.0, 38.5]
  y: [0.0, 38.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.2
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.9
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 51.2
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 39.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 42.9
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 47.2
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
  position: [5.734, 24.025, 0.0]
  threat_radius: 2.515
  report: {position: null, sigma: 0.884}
obstacles:
- id: o001
  type: cylinder
  center: [18.87, 8.087]
  radius: 0.673
  height: 9.214
- id: o002
  type: box
  center: [29.565, 2.749, 4.346]
  size: [2.503, 4.22, 8.692]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [5.04, 30.177, 4.552]
  size: [4.395, 4.667, 9.104]
  yaw_deg: 0.0
