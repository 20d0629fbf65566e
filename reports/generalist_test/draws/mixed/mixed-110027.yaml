# Draw 110027 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 43.7582, team_size = 5, target_count = 3, high_share = 0.5, report_sigma = 1.4066, threat_scale = 1.4937, moving_share = 0.5, target_speed = 0.012424, obstacle_fill = 0.026764, n_uavs = 5, n_targets = 3, n_obstacles = 5.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110027
description: Draw 110027 of family mixed.
arena:
  x: [0.0, 44.0]
  y: [0.0, 44.0]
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
    yaw_deg: 50.2
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 40.1
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.3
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
  position: [39.324, 3.994, 0.0]
  threat_radius: 2.241
  report: {position: null, sigma: 1.407, motion_known: false}
  motion:
    type: waypoints
    points:
    - [35.474, 8.596, 0.0]
    - [41.457, 8.138, 0.0]
    speed: 0.012
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [24.461, 5.63, 0.0]
  threat_radius: 2.241
  report: {position: null, sigma: 1.407, motion_known: false}
  motion:
    type: waypoints
    points:
    - [20.913, 10.468, 0.0]
    - [15.02, 11.597, 0.0]
    speed: 0.012
    loop: true
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [33.847, 36.146, 0.0]
  threat_radius: 1.494
  report: {position: null, sigma: 1.407}
obstacles:
- id: o001
  type: box
  center: [15.039, 32.961, 4.821]
  size: [4.345, 3.176, 9.642]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [21.282, 3.548]
  radius: 0.724
  height: 8.724
- id: o003
  type: box
  center: [30.615, 4.325, 4.951]
  size: [4.24, 4.933, 9.902]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [28.095, 26.988]
  radius: 1.43
  height: 8.846
- id: o005
  type: box
  center: [15.367, 16.971, 5.88]
  size: [4.908, 3.699, 11.76]
  yaw_deg: 0.0
