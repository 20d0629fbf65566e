# Draw 15 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 59.1836, team_size = 2, target_count = 1, high_share = 0.5, report_sigma = 0.829243, threat_scale = 1.70347, moving_share = 0.5, target_speed = 0.373982, obstacle_fill = 0.055834, n_uavs = 2, n_targets = 1, n_obstacles = 27.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00015
description: Draw 15 of family mixed.
arena:
  x: [0.0, 59.0]
  y: [0.0, 59.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.9
  - position: [6.0, 5.0, 0.0]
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
  position: [15.423, 53.949, 0.0]
  threat_radius: 2.555
  report: {position: null, sigma: 0.829}
obstacles:
- id: o001
  type: box
  center: [24.132, 36.382, 5.533]
  size: [4.718, 3.682, 11.066]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [37.537, 7.795, 4.507]
  size: [3.872, 1.888, 9.014]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [13.876, 23.482, 4.389]
  size: [4.209, 2.58, 8.778]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [25.024, 20.436, 5.567]
  size: [1.707, 1.741, 11.134]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [16.342, 37.519]
  radius: 0.421
  height: 11.536
- id: o006
  type: cylinder
  center: [28.33, 30.576]
  radius: 0.804
  height: 9.762
- id: o007
  type: cylinder
  center: [31.833, 39.333]
  radius: 1.214
  height: 10.714
- id: o008
  type: box
  center: [43.488, 28.047, 4.962]
  size: [3.55, 3.47, 9.924]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [39.869, 0.726]
  radius: 0.417
  height: 9.918
- id: o010
  type: cylinder
  center: [11.684, 30.757]
  radius: 1.188
  height: 7.618
- id: o011
  type: cylinder
  center: [54.909, 29.438]
  radius: 0.467
  height: 11.204
- id: o012
  type: box
  center: [20.917, 14.78, 5.266]
  size: [2.299, 3.991, 10.532]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [29.362, 17.712, 4.507]
  size: [2.825, 1.669, 9.014]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [4.048, 47.413, 5.211]
  size: [3.774, 1.256, 10.422]
  yaw_deg: 0.0
- id: o015
  type: cylinder
  center: [3.054, 55.567]
  radius: 1.021
  height: 11.398
- id: o016
  type: box
  center: [16.161, 49.412, 5.087]
  size: [2.833, 2.726, 10.174]
  yaw_deg: 0.0
- id: o017
  type: box
  center: [38.801, 38.673, 5.225]
  size: [4.704, 4.648, 10.45]
  yaw_deg: 0.0
- id: o018
  type: box
  center: [13.239, 42.883, 5.957]
  size: [4.898, 2.789, 11.914]
  yaw_deg: 0.0
- id: o019
  type: box
  center: [3.564, 33.097, 4.23]
  size: [2.495, 3.294, 8.46]
  yaw_deg: 0.0
- id: o020
  type: box
  center: [51.297, 4.953, 5.503]
  size: [4.721, 4.46, 11.006]
  yaw_deg: 0.0
- id: o021
  type: box
  center: [48.184, 52.154, 4.305]
  size: [4.094, 2.215, 8.61]
  yaw_deg: 0.0
- id: o022
  type: cylinder
  center: [3.552, 21.576]
  radius: 1.333
  height: 10.302
- id: o023
  type: box
  center: [49.698, 13.451, 4.724]
  size: [2.003, 2.912, 9.448]
  yaw_deg: 0.0
- id: o024
  type: cylinder
  center: [2.213, 26.575]
  radius: 0.428
  height: 10.888
- id: o025
  type: box
  center: [49.024, 20.083, 5.026]
  size: [3.158, 1.942, 10.052]
  yaw_deg: 0.0
- id: o026
  type: cylinder
  center: [30.899, 8.199]
  radius: 0.98
  height: 8.032
- id: o027
  type: box
  center: [30.005, 49.893, 5.534]
  size: [4.742, 2.389, 11.068]
  yaw_deg: 0.0
