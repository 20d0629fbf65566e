# Draw 12 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 50.5729, team_size = 5, target_count = 4, high_share = 0.5, report_sigma = 0.604711, threat_scale = 1.80553, moving_share = 0, target_speed = 0.362071, obstacle_fill = 0.057791, n_uavs = 5, n_targets = 4, n_obstacles = 26.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00012
description: Draw 12 of family mixed.
arena:
  x: [0.0, 50.5]
  y: [0.0, 50.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.7
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.4
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 49.3
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 40.9
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.5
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
  position: [33.333, 6.534, 0.0]
  threat_radius: 2.708
  report: {position: null, sigma: 0.605}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [16.087, 33.795, 0.0]
  threat_radius: 2.708
  report: {position: null, sigma: 0.605}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [11.897, 13.799, 0.0]
  threat_radius: 1.806
  report: {position: null, sigma: 0.605}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [31.909, 42.797, 0.0]
  threat_radius: 1.806
  report: {position: null, sigma: 0.605}
obstacles:
- id: o001
  type: box
  center: [35.976, 37.837, 5.772]
  size: [2.316, 1.142, 11.544]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [46.641, 9.337, 4.174]
  size: [4.89, 1.308, 8.348]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [19.973, 26.388, 4.088]
  size: [4.257, 2.656, 8.176]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [9.538, 26.837, 5.588]
  size: [3.799, 1.235, 11.176]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [47.568, 46.279, 5.413]
  size: [4.677, 2.498, 10.826]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [18.507, 12.014]
  radius: 1.403
  height: 7.428
- id: o007
  type: box
  center: [19.979, 5.104, 4.989]
  size: [2.068, 2.311, 9.978]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [37.487, 28.61]
  radius: 1.444
  height: 9.098
- id: o009
  type: cylinder
  center: [20.333, 16.606]
  radius: 1.499
  height: 11.814
- id: o010
  type: box
  center: [44.201, 22.887, 5.948]
  size: [4.371, 1.964, 11.896]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [46.776, 36.665, 3.981]
  size: [3.615, 1.701, 7.962]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [3.15, 19.373, 5.99]
  size: [1.697, 1.354, 11.98]
  yaw_deg: 0.0
- id: o013
  type: cylinder
  center: [1.632, 38.203]
  radius: 0.66
  height: 7.216
- id: o014
  type: cylinder
  center: [7.199, 35.811]
  radius: 0.759
  height: 10.75
- id: o015
  type: box
  center: [34.833, 21.71, 3.732]
  size: [1.404, 4.49, 7.464]
  yaw_deg: 0.0
- id: o016
  type: box
  center: [28.441, 36.626, 4.147]
  size: [2.443, 1.676, 8.294]
  yaw_deg: 0.0
- id: o017
  type: cylinder
  center: [5.494, 15.218]
  radius: 1.099
  height: 8.348
- id: o018
  type: cylinder
  center: [44.732, 15.909]
  radius: 1.42
  height: 9.03
- id: o019
  type: cylinder
  center: [5.87, 43.325]
  radius: 1.407
  height: 10.458
- id: o020
  type: box
  center: [35.453, 2.049, 4.455]
  size: [2.383, 2.075, 8.91]
  yaw_deg: 0.0
- id: o021
  type: box
  center: [31.362, 29.828, 5.512]
  size: [1.754, 4.989, 11.024]
  yaw_deg: 0.0
- id: o022
  type: cylinder
  center: [25.09, 9.783]
  radius: 1.138
  height: 9.032
- id: o023
  type: cylinder
  center: [1.538, 30.59]
  radius: 1.378
  height: 8.012
- id: o024
  type: box
  center: [17.885, 47.766, 4.086]
  size: [3.206, 3.4, 8.172]
  yaw_deg: 0.0
- id: o025
  type: cylinder
  center: [41.03, 9.214]
  radius: 0.566
  height: 8.234
- id: o026
  type: box
  center: [25.073, 46.304, 5.629]
  size: [3.096, 4.809, 11.258]
  yaw_deg: 0.0
