# Draw 110026 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 30.9982, team_size = 6, target_count = 3, high_share = 0.5, report_sigma = 1.13488, threat_scale = 0.505603, moving_share = 0.5, target_speed = 0.600156, obstacle_fill = 0.026963, n_uavs = 6, n_targets = 3, n_obstacles = 5.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110026
description: Draw 110026 of family mixed.
arena:
  x: [0.0, 31.0]
  y: [0.0, 31.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 42.6
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 47.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 53.5
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 37.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 42.1
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 48.2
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
  position: [25.461, 18.087, 0.0]
  threat_radius: 0.758
  report: {position: null, sigma: 1.135, motion_known: false}
  motion:
    type: waypoints
    points:
    - [23.015, 12.608, 0.0]
    - [20.442, 18.028, 0.0]
    speed: 0.6
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [27.025, 28.375, 0.0]
  threat_radius: 0.758
  report: {position: null, sigma: 1.135, motion_known: false}
  motion:
    type: waypoints
    points:
    - [28.682, 22.608, 0.0]
    - [26.561, 16.996, 0.0]
    speed: 0.6
    loop: true
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [4.376, 26.374, 0.0]
  threat_radius: 0.506
  report: {position: null, sigma: 1.135}
obstacles:
- id: o001
  type: box
  center: [6.682, 13.745, 4.929]
  size: [2.435, 2.061, 9.858]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [27.575, 8.881]
  radius: 1.354
  height: 7.198
- id: o003
  type: box
  center: [14.883, 19.946, 5.685]
  size: [1.573, 2.702, 11.37]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [15.123, 5.074]
  radius: 1.209
  height: 9.032
- id: o005
  type: box
  center: [14.813, 13.564, 4.697]
  size: [3.963, 3.371, 9.394]
  yaw_deg: 0.0
