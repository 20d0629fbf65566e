# Draw 110007 of family clutter (scenarios/families/clutter.yaml), sweep cell 8.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 0.5, obstacle_count = 20, n_uavs = 3, n_targets = 2, n_obstacles = 20.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c08-110007
description: Draw 110007 of family clutter.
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
  position: [18.412, 6.948, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 0.5}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [23.086, 28.866, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 0.5}
obstacles:
- id: o001
  type: cylinder
  center: [15.818, 13.995]
  radius: 0.487
  height: 7.574
- id: o002
  type: cylinder
  center: [5.353, 14.977]
  radius: 0.935
  height: 7.652
- id: o003
  type: cylinder
  center: [14.504, 31.951]
  radius: 0.677
  height: 7.392
- id: o004
  type: cylinder
  center: [33.315, 37.612]
  radius: 0.558
  height: 8.618
- id: o005
  type: cylinder
  center: [16.775, 28.338]
  radius: 0.58
  height: 8.506
- id: o006
  type: cylinder
  center: [25.428, 8.269]
  radius: 0.415
  height: 8.496
- id: o007
  type: cylinder
  center: [31.645, 8.462]
  radius: 0.632
  height: 7.622
- id: o008
  type: cylinder
  center: [9.164, 37.4]
  radius: 0.447
  height: 7.268
- id: o009
  type: cylinder
  center: [38.009, 34.96]
  radius: 0.99
  height: 7.598
- id: o010
  type: cylinder
  center: [12.892, 9.555]
  radius: 0.585
  height: 8.362
- id: o011
  type: cylinder
  center: [35.743, 10.427]
  radius: 0.972
  height: 7.13
- id: o012
  type: cylinder
  center: [1.401, 18.007]
  radius: 0.794
  height: 8.222
- id: o013
  type: cylinder
  center: [10.823, 16.699]
  radius: 0.685
  height: 7.102
- id: o014
  type: cylinder
  center: [26.923, 31.271]
  radius: 0.741
  height: 7.334
- id: o015
  type: cylinder
  center: [23.357, 16.49]
  radius: 0.53
  height: 8.552
- id: o016
  type: cylinder
  center: [16.486, 24.365]
  radius: 0.459
  height: 8.622
- id: o017
  type: cylinder
  center: [16.284, 35.464]
  radius: 0.921
  height: 7.366
- id: o018
  type: cylinder
  center: [25.575, 25.416]
  radius: 0.945
  height: 7.112
- id: o019
  type: cylinder
  center: [7.821, 33.691]
  radius: 0.854
  height: 8.246
- id: o020
  type: cylinder
  center: [37.395, 3.148]
  radius: 0.988
  height: 7.808
