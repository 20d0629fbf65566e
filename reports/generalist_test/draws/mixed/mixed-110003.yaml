# Draw 110003 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 44.0172, team_size = 4, target_count = 4, high_share = 0.5, report_sigma = 0.629942, threat_scale = 1.04319, moving_share = 0, target_speed = 0.087496, obstacle_fill = 0.05395, n_uavs = 4, n_targets = 4, n_obstacles = 14.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110003
description: Draw 110003 of family mixed.
arena:
  x: [0.0, 44.0]
  y: [0.0, 44.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.4
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 41.6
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
  position: [8.659, 17.431, 0.0]
  threat_radius: 1.565
  report: {position: null, sigma: 0.63}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [29.02, 17.913, 0.0]
  threat_radius: 1.565
  report: {position: null, sigma: 0.63}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [16.166, 39.356, 0.0]
  threat_radius: 1.043
  report: {position: null, sigma: 0.63}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [3.295, 34.406, 0.0]
  threat_radius: 1.043
  report: {position: null, sigma: 0.63}
obstacles:
- id: o001
  type: box
  center: [37.634, 24.487, 3.707]
  size: [3.348, 3.831, 7.414]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [28.396, 31.725, 5.773]
  size: [3.603, 3.786, 11.546]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [20.212, 22.686, 3.887]
  size: [4.739, 3.265, 7.774]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [1.149, 36.732]
  radius: 0.688
  height: 8.016
- id: o005
  type: box
  center: [40.542, 10.477, 5.254]
  size: [1.09, 1.582, 10.508]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [34.414, 11.893, 4.748]
  size: [3.029, 4.027, 9.496]
  yaw_deg: 0.0
- id: o007
  type: box
  center: [23.297, 16.337, 5.619]
  size: [2.56, 3.142, 11.238]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [33.97, 18.083]
  radius: 1.48
  height: 9.342
- id: o009
  type: cylinder
  center: [15.414, 14.484]
  radius: 1.039
  height: 7.912
- id: o010
  type: cylinder
  center: [39.271, 33.051]
  radius: 0.9
  height: 7.552
- id: o011
  type: box
  center: [17.181, 5.124, 5.111]
  size: [1.664, 4.92, 10.222]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [34.752, 39.885, 3.587]
  size: [1.424, 3.431, 7.174]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [12.015, 40.108, 4.054]
  size: [1.554, 1.018, 8.108]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [32.23, 3.101, 5.438]
  size: [3.47, 4.345, 10.876]
  yaw_deg: 0.0
