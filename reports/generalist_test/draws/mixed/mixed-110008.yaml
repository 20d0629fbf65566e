# Draw 110008 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 50.2436, team_size = 2, target_count = 1, high_share = 0.5, report_sigma = 2.12458, threat_scale = 1.12035, moving_share = 0, target_speed = 0.636924, obstacle_fill = 0.077248, n_uavs = 2, n_targets = 1, n_obstacles = 35.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110008
description: Draw 110008 of family mixed.
arena:
  x: [0.0, 50.0]
  y: [0.0, 50.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.6
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.5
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
  position: [25.657, 45.305, 0.0]
  threat_radius: 1.681
  report: {position: null, sigma: 2.125}
obstacles:
- id: o001
  type: cylinder
  center: [6.296, 37.469]
  radius: 0.901
  height: 8.302
- id: o002
  type: box
  center: [43.955, 19.588, 4.347]
  size: [2.612, 3.507, 8.694]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [25.584, 8.434]
  radius: 1.125
  height: 10.61
- id: o004
  type: box
  center: [30.201, 25.865, 5.185]
  size: [3.264, 2.839, 10.37]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [23.219, 15.686]
  radius: 0.566
  height: 8.934
- id: o006
  type: cylinder
  center: [17.516, 17.607]
  radius: 1.087
  height: 11.348
- id: o007
  type: cylinder
  center: [35.271, 46.655]
  radius: 1.273
  height: 11.3
- id: o008
  type: cylinder
  center: [3.282, 45.774]
  radius: 1.371
  height: 8.48
- id: o009
  type: cylinder
  center: [39.885, 24.311]
  radius: 0.678
  height: 11.312
- id: o010
  type: box
  center: [34.068, 14.571, 3.537]
  size: [2.186, 1.402, 7.074]
  yaw_deg: 0.0
- id: o011
  type: cylinder
  center: [5.589, 18.79]
  radius: 1.237
  height: 11.65
- id: o012
  type: cylinder
  center: [24.777, 28.988]
  radius: 0.819
  height: 11.332
- id: o013
  type: cylinder
  center: [30.069, 36.52]
  radius: 0.694
  height: 9.028
- id: o014
  type: box
  center: [44.613, 38.254, 4.188]
  size: [4.031, 4.116, 8.376]
  yaw_deg: 0.0
- id: o015
  type: cylinder
  center: [36.004, 24.857]
  radius: 1.128
  height: 8.996
- id: o016
  type: box
  center: [23.713, 24.081, 5.815]
  size: [2.377, 2.447, 11.63]
  yaw_deg: 0.0
- id: o017
  type: cylinder
  center: [45.679, 13.919]
  radius: 0.586
  height: 9.886
- id: o018
  type: box
  center: [7.699, 27.412, 3.913]
  size: [1.984, 4.663, 7.826]
  yaw_deg: 0.0
- id: o019
  type: cylinder
  center: [9.945, 42.603]
  radius: 1.08
  height: 8.246
- id: o020
  type: cylinder
  center: [15.13, 38.17]
  radius: 1.123
  height: 8.926
- id: o021
  type: cylinder
  center: [17.86, 2.986]
  radius: 0.604
  height: 7.694
- id: o022
  type: box
  center: [23.277, 39.67, 4.823]
  size: [4.988, 1.05, 9.646]
  yaw_deg: 0.0
- id: o023
  type: cylinder
  center: [47.932, 28.239]
  radius: 0.519
  height: 7.646
- id: o024
  type: box
  center: [36.307, 36.872, 3.635]
  size: [4.213, 4.981, 7.27]
  yaw_deg: 0.0
- id: o025
  type: cylinder
  center: [16.903, 23.845]
  radius: 0.469
  height: 9.37
- id: o026
  type: cylinder
  center: [21.891, 32.098]
  radius: 1.07
  height: 9.93
- id: o027
  type: cylinder
  center: [42.109, 11.404]
  radius: 0.443
  height: 11.324
- id: o028
  type: box
  center: [28.41, 15.222, 4.045]
  size: [3.217, 1.207, 8.09]
  yaw_deg: 0.0
- id: o029
  type: cylinder
  center: [0.908, 40.86]
  radius: 0.408
  height: 8.552
- id: o030
  type: cylinder
  center: [5.385, 32.883]
  radius: 1.199
  height: 10.31
- id: o031
  type: box
  center: [45.805, 3.784, 5.791]
  size: [3.989, 4.907, 11.582]
  yaw_deg: 0.0
- id: o032
  type: box
  center: [32.958, 3.565, 5.802]
  size: [3.317, 3.9, 11.604]
  yaw_deg: 0.0
- id: o033
  type: cylinder
  center: [16.667, 8.165]
  radius: 0.595
  height: 7.98
- id: o034
  type: box
  center: [41.403, 47.756, 3.802]
  size: [1.997, 3.637, 7.604]
  yaw_deg: 0.0
- id: o035
  type: box
  center: [19.453, 46.976, 3.733]
  size: [4.27, 3.705, 7.466]
  yaw_deg: 0.0
