# Draw 110019 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 33.7676, team_size = 6, target_count = 3, high_share = 0.5, report_sigma = 2.80033, threat_scale = 0.588924, moving_share = 0.5, target_speed = 0.770761, obstacle_fill = 0.014317, n_uavs = 6, n_targets = 3, n_obstacles = 2.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110019
description: Draw 110019 of family mixed.
arena:
  x: [0.0, 34.0]
  y: [0.0, 34.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 42.9
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 47.3
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 52.4
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 38.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 42.5
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 47.7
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
  position: [31.648, 10.604, 0.0]
  threat_radius: 0.883
  report: {position: null, sigma: 2.8, motion_known: false}
  motion:
    type: waypoints
    points:
    - [25.763, 11.773, 0.0]
    - [20.013, 13.488, 0.0]
    speed: 0.771
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [11.046, 22.445, 0.0]
  threat_radius: 0.883
  report: {position: null, sigma: 2.8, motion_known: false}
  motion:
    type: waypoints
    points:
    - [10.078, 16.524, 0.0]
    - [9.546, 22.5, 0.0]
    speed: 0.771
    loop: true
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [13.994, 10.104, 0.0]
  threat_radius: 0.589
  report: {position: null, sigma: 2.8}
obstacles:
- id: o001
  type: cylinder
  center: [30.41, 14.752]
  radius: 1.252
  height: 7.542
- id: o002
  type: box
  center: [22.909, 4.354, 3.572]
  size: [4.578, 4.068, 7.144]
  yaw_deg: 0.0
