# Draw 110001 of family clutter (scenarios/families/clutter.yaml), sweep cell 8.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 0.5, obstacle_count = 20, n_uavs = 3, n_targets = 2, n_obstacles = 20.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c08-110001
description: Draw 110001 of family clutter.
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
  position: [7.941, 33.919, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 0.5}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [6.936, 27.235, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 0.5}
obstacles:
- id: o001
  type: cylinder
  center: [30.694, 34.337]
  radius: 0.966
  height: 7.342
- id: o002
  type: cylinder
  center: [34.389, 33.916]
  radius: 0.674
  height: 8.412
- id: o003
  type: cylinder
  center: [3.304, 12.193]
  radius: 0.71
  height: 7.698
- id: o004
  type: cylinder
  center: [18.764, 22.149]
  radius: 0.544
  height: 7.666
- id: o005
  type: cylinder
  center: [22.278, 8.905]
  radius: 0.862
  height: 8.48
- id: o006
  type: cylinder
  center: [36.43, 16.146]
  radius: 0.434
  height: 8.482
- id: o007
  type: cylinder
  center: [14.668, 19.43]
  radius: 0.705
  height: 8.864
- id: o008
  type: cylinder
  center: [9.63, 14.423]
  radius: 0.858
  height: 8.858
- id: o009
  type: cylinder
  center: [5.038, 29.683]
  radius: 0.673
  height: 8.934
- id: o010
  type: cylinder
  center: [34.251, 19.285]
  radius: 0.772
  height: 8.294
- id: o011
  type: cylinder
  center: [24.296, 38.168]
  radius: 0.961
  height: 8.6
- id: o012
  type: cylinder
  center: [13.268, 12.606]
  radius: 0.697
  height: 8.354
- id: o013
  type: cylinder
  center: [32.284, 30.822]
  radius: 0.673
  height: 7.276
- id: o014
  type: cylinder
  center: [38.441, 38.067]
  radius: 0.45
  height: 8.372
- id: o015
  type: cylinder
  center: [34.025, 6.2]
  radius: 0.963
  height: 8.356
- id: o016
  type: cylinder
  center: [34.78, 26.181]
  radius: 0.756
  height: 8.262
- id: o017
  type: cylinder
  center: [3.281, 20.675]
  radius: 0.888
  height: 8.526
- id: o018
  type: cylinder
  center: [30.899, 16.805]
  radius: 0.875
  height: 7.362
- id: o019
  type: cylinder
  center: [11.23, 32.014]
  radius: 0.705
  height: 7.804
- id: o020
  type: cylinder
  center: [27.302, 36.309]
  radius: 0.501
  height: 7.594
