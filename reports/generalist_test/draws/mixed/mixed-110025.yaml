# Draw 110025 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 59.0462, team_size = 6, target_count = 1, high_share = 0.5, report_sigma = 2.58448, threat_scale = 1.34878, moving_share = 0.5, target_speed = 0.857518, obstacle_fill = 0.040836, n_uavs = 6, n_targets = 1, n_obstacles = 23.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110025
description: Draw 110025 of family mixed.
arena:
  x: [0.0, 59.0]
  y: [0.0, 59.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.9
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.1
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 48.6
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.6
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.8
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 46.2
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
  position: [4.917, 54.144, 0.0]
  threat_radius: 2.023
  report: {position: null, sigma: 2.584}
obstacles:
- id: o001
  type: box
  center: [20.124, 29.442, 5.284]
  size: [3.197, 4.294, 10.568]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [16.126, 45.398]
  radius: 0.419
  height: 11.23
- id: o003
  type: box
  center: [12.954, 55.277, 5.355]
  size: [3.741, 2.868, 10.71]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [32.058, 14.739]
  radius: 1.239
  height: 9.422
- id: o005
  type: cylinder
  center: [26.812, 3.636]
  radius: 1.267
  height: 10.708
- id: o006
  type: cylinder
  center: [20.077, 16.908]
  radius: 1.455
  height: 9.916
- id: o007
  type: cylinder
  center: [34.059, 50.933]
  radius: 0.716
  height: 9.274
- id: o008
  type: cylinder
  center: [45.155, 36.898]
  radius: 1.284
  height: 10.08
- id: o009
  type: cylinder
  center: [11.364, 20.025]
  radius: 1.142
  height: 9.718
- id: o010
  type: cylinder
  center: [51.432, 56.186]
  radius: 0.949
  height: 8.326
- id: o011
  type: box
  center: [34.404, 4.127, 3.877]
  size: [2.482, 2.712, 7.754]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [35.601, 28.284, 5.498]
  size: [1.474, 1.566, 10.996]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [51.351, 47.695, 3.688]
  size: [3.7, 4.735, 7.376]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [30.842, 25.206, 5.543]
  size: [2.385, 2.349, 11.086]
  yaw_deg: 0.0
- id: o015
  type: box
  center: [47.315, 22.62, 3.709]
  size: [1.964, 4.695, 7.418]
  yaw_deg: 0.0
- id: o016
  type: cylinder
  center: [28.323, 35.271]
  radius: 0.884
  height: 8.618
- id: o017
  type: box
  center: [40.545, 34.073, 3.891]
  size: [1.28, 2.199, 7.782]
  yaw_deg: 0.0
- id: o018
  type: cylinder
  center: [38.58, 9.45]
  radius: 0.963
  height: 11.564
- id: o019
  type: box
  center: [10.479, 41.191, 3.757]
  size: [3.178, 2.002, 7.514]
  yaw_deg: 0.0
- id: o020
  type: cylinder
  center: [38.031, 42.321]
  radius: 1.374
  height: 11.99
- id: o021
  type: box
  center: [50.525, 3.76, 3.784]
  size: [4.611, 3.539, 7.568]
  yaw_deg: 0.0
- id: o022
  type: cylinder
  center: [0.541, 39.941]
  radius: 0.493
  height: 10.418
- id: o023
  type: box
  center: [21.476, 39.374, 5.534]
  size: [2.449, 3.509, 11.068]
  yaw_deg: 0.0
