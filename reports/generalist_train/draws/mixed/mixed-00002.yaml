# Draw 2 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 31.8017, team_size = 2, target_count = 3, high_share = 0.5, report_sigma = 2.54558, threat_scale = 1.05348, moving_share = 0.5, target_speed = 0.03807, obstacle_fill = 0.036049, n_uavs = 2, n_targets = 3, n_obstacles = 6.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00002
description: Draw 2 of family mixed.
arena:
  x: [0.0, 32.0]
  y: [0.0, 32.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 42.5
  - position: [6.0, 5.0, 0.0]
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
  position: [23.637, 21.632, 0.0]
  threat_radius: 1.58
  report: {position: null, sigma: 2.546}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [21.356, 4.449, 0.0]
  threat_radius: 1.58
  report: {position: null, sigma: 2.546, motion_known: false}
  motion:
    type: waypoints
    points:
    - [17.829, 9.303, 0.0]
    - [14.877, 4.079, 0.0]
    speed: 0.038
    loop: true
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [18.552, 24.036, 0.0]
  threat_radius: 1.053
  report: {position: null, sigma: 2.546, motion_known: false}
  motion:
    type: waypoints
    points:
    - [20.249, 18.281, 0.0]
    - [15.385, 21.794, 0.0]
    speed: 0.038
    loop: true
obstacles:
- id: o001
  type: box
  center: [7.495, 19.207, 5.897]
  size: [3.74, 3.027, 11.794]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [14.315, 15.58, 5.626]
  size: [3.667, 2.717, 11.252]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [28.852, 17.676, 3.611]
  size: [2.355, 2.605, 7.222]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [25.645, 9.0, 3.882]
  size: [4.058, 1.126, 7.764]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [24.318, 29.207, 5.475]
  size: [1.764, 1.523, 10.95]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [14.308, 29.079, 5.724]
  size: [1.012, 3.978, 11.448]
  yaw_deg: 0.0
