# Draw 110009 of family clutter (scenarios/families/clutter.yaml), sweep cell 13.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 2, obstacle_count = 30, n_uavs = 3, n_targets = 2, n_obstacles = 30.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c13-110009
description: Draw 110009 of family clutter.
arena:
  x: [0.0, 40.0]
  y: [0.0, 40.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 3.0, 0.0]
    yaw_deg: 45.0
  - position: [5.0, 3.0, 0.0]
    yaw_deg: 48.6
  - position: [3.0, 5.0, 0.0]
    yaw_deg: 41.4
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
env: {coverage_window: 9, lose_on_collision: true, end_on_loss: false, task_allocation: nearest}
assignment: {cost: length, objective: weighted, cost_weight: 0.01}
targets:
- id: high00
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [29.023, 31.513, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 2.0}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [32.21, 21.301, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 2.0}
obstacles:
- id: o001
  type: cylinder
  center: [22.19, 22.665]
  radius: 0.564
  height: 8.504
- id: o002
  type: cylinder
  center: [1.137, 18.829]
  radius: 0.552
  height: 8.484
- id: o003
  type: cylinder
  center: [29.633, 13.234]
  radius: 0.474
  height: 7.62
- id: o004
  type: cylinder
  center: [29.072, 36.633]
  radius: 0.465
  height: 8.94
- id: o005
  type: cylinder
  center: [7.347, 13.973]
  radius: 0.514
  height: 8.94
- id: o006
  type: cylinder
  center: [18.909, 21.339]
  radius: 0.92
  height: 7.972
- id: o007
  type: cylinder
  center: [17.062, 13.514]
  radius: 0.443
  height: 7.322
- id: o008
  type: cylinder
  center: [7.828, 39.05]
  radius: 0.403
  height: 8.37
- id: o009
  type: cylinder
  center: [10.041, 23.509]
  radius: 0.802
  height: 7.654
- id: o010
  type: cylinder
  center: [21.696, 14.041]
  radius: 0.535
  height: 8.538
- id: o011
  type: cylinder
  center: [27.416, 1.286]
  radius: 0.761
  height: 7.202
- id: o012
  type: cylinder
  center: [27.419, 26.719]
  radius: 0.532
  height: 7.008
- id: o013
  type: cylinder
  center: [20.94, 35.736]
  radius: 0.788
  height: 8.778
- id: o014
  type: cylinder
  center: [10.258, 33.717]
  radius: 0.969
  height: 8.236
- id: o015
  type: cylinder
  center: [13.631, 14.171]
  radius: 0.517
  height: 8.098
- id: o016
  type: cylinder
  center: [35.914, 34.529]
  radius: 0.886
  height: 8.046
- id: o017
  type: cylinder
  center: [24.238, 1.844]
  radius: 0.405
  height: 8.402
- id: o018
  type: cylinder
  center: [14.28, 21.26]
  radius: 0.688
  height: 7.42
- id: o019
  type: cylinder
  center: [18.925, 3.082]
  radius: 0.608
  height: 8.408
- id: o020
  type: cylinder
  center: [36.317, 24.983]
  radius: 0.889
  height: 8.754
- id: o021
  type: cylinder
  center: [3.839, 37.049]
  radius: 0.562
  height: 7.472
- id: o022
  type: cylinder
  center: [38.313, 18.399]
  radius: 0.697
  height: 8.284
- id: o023
  type: cylinder
  center: [23.823, 28.426]
  radius: 0.821
  height: 7.016
- id: o024
  type: cylinder
  center: [26.298, 9.107]
  radius: 0.786
  height: 8.948
- id: o025
  type: cylinder
  center: [37.141, 14.574]
  radius: 0.472
  height: 7.544
- id: o026
  type: cylinder
  center: [25.945, 18.169]
  radius: 0.689
  height: 8.942
- id: o027
  type: cylinder
  center: [39.354, 32.193]
  radius: 0.566
  height: 8.814
- id: o028
  type: cylinder
  center: [22.565, 4.962]
  radius: 0.727
  height: 8.62
- id: o029
  type: cylinder
  center: [14.72, 35.577]
  radius: 0.882
  height: 7.47
- id: o030
  type: cylinder
  center: [1.85, 25.189]
  radius: 0.529
  height: 7.546
