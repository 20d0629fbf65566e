# Draw 26 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 46.8185, team_size = 3, target_count = 1, high_share = 0.5, report_sigma = 2.47523, threat_scale = 1.78006, moving_share = 0, target_speed = 0.825576, obstacle_fill = 0.05601, n_uavs = 3, n_targets = 1, n_obstacles = 24.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00026
description: Draw 26 of family mixed.
arena:
  x: [0.0, 47.0]
  y: [0.0, 47.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.1
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 41.9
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
  position: [31.462, 24.993, 0.0]
  threat_radius: 2.67
  report: {position: null, sigma: 2.475}
obstacles:
- id: o001
  type: box
  center: [14.362, 36.641, 5.411]
  size: [1.52, 1.61, 10.822]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [39.668, 1.99]
  radius: 1.171
  height: 7.6
- id: o003
  type: cylinder
  center: [18.771, 5.881]
  radius: 1.356
  height: 11.656
- id: o004
  type: box
  center: [21.078, 31.789, 3.502]
  size: [1.653, 4.811, 7.004]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [26.058, 21.103, 4.209]
  size: [3.709, 4.472, 8.418]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [16.525, 20.264, 5.787]
  size: [1.401, 4.418, 11.574]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [42.543, 26.763]
  radius: 0.565
  height: 8.322
- id: o008
  type: box
  center: [43.382, 9.813, 5.532]
  size: [1.113, 1.616, 11.064]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [12.563, 41.097]
  radius: 0.78
  height: 10.744
- id: o010
  type: box
  center: [34.918, 32.108, 3.893]
  size: [1.571, 3.264, 7.786]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [21.188, 14.444, 5.822]
  size: [3.35, 3.835, 11.644]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [29.73, 37.253, 3.72]
  size: [1.835, 3.969, 7.44]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [37.954, 17.939, 5.725]
  size: [1.783, 1.516, 11.45]
  yaw_deg: 0.0
- id: o014
  type: cylinder
  center: [6.005, 26.776]
  radius: 1.409
  height: 9.63
- id: o015
  type: cylinder
  center: [8.468, 12.817]
  radius: 0.54
  height: 9.392
- id: o016
  type: box
  center: [10.432, 23.859, 5.795]
  size: [2.601, 1.527, 11.59]
  yaw_deg: 0.0
- id: o017
  type: cylinder
  center: [14.286, 14.61]
  radius: 0.783
  height: 10.534
- id: o018
  type: cylinder
  center: [7.49, 39.048]
  radius: 1.479
  height: 7.19
- id: o019
  type: box
  center: [35.433, 42.718, 5.991]
  size: [4.905, 1.35, 11.982]
  yaw_deg: 0.0
- id: o020
  type: box
  center: [45.087, 41.185, 4.564]
  size: [3.183, 1.157, 9.128]
  yaw_deg: 0.0
- id: o021
  type: cylinder
  center: [24.813, 2.447]
  radius: 1.22
  height: 9.162
- id: o022
  type: box
  center: [4.366, 44.19, 4.314]
  size: [1.15, 3.711, 8.628]
  yaw_deg: 0.0
- id: o023
  type: box
  center: [28.703, 11.258, 4.216]
  size: [1.679, 4.259, 8.432]
  yaw_deg: 0.0
- id: o024
  type: cylinder
  center: [36.777, 23.825]
  radius: 0.971
  height: 10.308
