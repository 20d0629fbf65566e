# Draw 110012 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 46.2886, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 2.14291, threat_scale = 0.541248, moving_share = 0, target_speed = 0.692382, obstacle_fill = 0.023382, n_uavs = 2, n_targets = 4, n_obstacles = 8.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110012
description: Draw 110012 of family mixed.
arena:
  x: [0.0, 46.5]
  y: [0.0, 46.5]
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
  position: [36.54, 43.82, 0.0]
  threat_radius: 0.812
  report: {position: null, sigma: 2.143}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [24.655, 9.866, 0.0]
  threat_radius: 0.812
  report: {position: null, sigma: 2.143}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [36.802, 32.666, 0.0]
  threat_radius: 0.541
  report: {position: null, sigma: 2.143}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [19.572, 38.682, 0.0]
  threat_radius: 0.541
  report: {position: null, sigma: 2.143}
obstacles:
- id: o001
  type: box
  center: [16.74, 15.3, 5.283]
  size: [2.987, 2.031, 10.566]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [36.784, 9.425]
  radius: 1.095
  height: 8.832
- id: o003
  type: box
  center: [27.872, 44.177, 4.117]
  size: [3.029, 2.193, 8.234]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [39.3, 26.09]
  radius: 1.348
  height: 9.812
- id: o005
  type: cylinder
  center: [24.831, 4.128]
  radius: 1.194
  height: 8.806
- id: o006
  type: cylinder
  center: [1.106, 18.234]
  radius: 0.792
  height: 9.59
- id: o007
  type: box
  center: [41.463, 37.382, 3.951]
  size: [1.873, 4.479, 7.902]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [31.946, 5.771, 4.574]
  size: [3.205, 4.269, 9.148]
  yaw_deg: 0.0
