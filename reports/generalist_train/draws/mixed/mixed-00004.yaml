# Draw 4 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 45.1576, team_size = 2, target_count = 2, high_share = 0.5, report_sigma = 0.716797, threat_scale = 0.79509, moving_share = 0.5, target_speed = 0.086772, obstacle_fill = 0.00344, n_uavs = 2, n_targets = 2, n_obstacles = 1.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00004
description: Draw 4 of family mixed.
arena:
  x: [0.0, 45.0]
  y: [0.0, 45.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.4
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.7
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
  position: [40.855, 27.908, 0.0]
  threat_radius: 1.193
  report: {position: null, sigma: 0.717, motion_known: false}
  motion:
    type: waypoints
    points:
    - [38.721, 22.3, 0.0]
    - [32.855, 23.557, 0.0]
    speed: 0.087
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [17.365, 25.346, 0.0]
  threat_radius: 0.795
  report: {position: null, sigma: 0.717}
obstacles:
- id: o001
  type: box
  center: [23.459, 21.956, 5.371]
  size: [4.933, 3.331, 10.742]
  yaw_deg: 0.0
