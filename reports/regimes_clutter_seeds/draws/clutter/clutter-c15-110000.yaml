# Draw 110000 of family clutter (scenarios/families/clutter.yaml), sweep cell 15.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 10, obstacle_count = 30, n_uavs = 3, n_targets = 2, n_obstacles = 30.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c15-110000
description: Draw 110000 of family clutter.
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
  position: [37.009, 10.659, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 10.0}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [4.55, 35.496, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 10.0}
obstacles:
- id: o001
  type: cylinder
  center: [22.501, 35.171]
  radius: 0.635
  height: 7.714
- id: o002
  type: cylinder
  center: [0.679, 34.322]
  radius: 0.564
  height: 8.748
- id: o003
  type: cylinder
  center: [30.846, 16.905]
  radius: 0.401
  height: 8.012
- id: o004
  type: cylinder
  center: [38.258, 6.996]
  radius: 0.984
  height: 7.462
- id: o005
  type: cylinder
  center: [18.876, 14.217]
  radius: 0.481
  height: 8.312
- id: o006
  type: cylinder
  center: [15.459, 23.257]
  radius: 0.578
  height: 7.368
- id: o007
  type: cylinder
  center: [6.383, 38.881]
  radius: 0.597
  height: 8.522
- id: o008
  type: cylinder
  center: [22.125, 6.326]
  radius: 0.942
  height: 8.93
- id: o009
  type: cylinder
  center: [27.335, 7.694]
  radius: 0.826
  height: 8.532
- id: o010
  type: cylinder
  center: [30.468, 28.862]
  radius: 0.415
  height: 8.38
- id: o011
  type: cylinder
  center: [12.114, 8.76]
  radius: 0.538
  height: 8.872
- id: o012
  type: cylinder
  center: [8.748, 17.043]
  radius: 0.941
  height: 7.524
- id: o013
  type: cylinder
  center: [29.682, 39.095]
  radius: 0.438
  height: 8.224
- id: o014
  type: cylinder
  center: [21.098, 25.698]
  radius: 0.906
  height: 7.1
- id: o015
  type: cylinder
  center: [29.992, 4.984]
  radius: 0.804
  height: 7.18
- id: o016
  type: cylinder
  center: [25.797, 28.929]
  radius: 0.805
  height: 8.204
- id: o017
  type: cylinder
  center: [1.237, 38.876]
  radius: 0.826
  height: 7.692
- id: o018
  type: cylinder
  center: [37.925, 30.581]
  radius: 0.601
  height: 7.224
- id: o019
  type: cylinder
  center: [23.323, 22.363]
  radius: 0.898
  height: 8.728
- id: o020
  type: cylinder
  center: [34.808, 23.002]
  radius: 0.823
  height: 7.606
- id: o021
  type: cylinder
  center: [38.938, 34.058]
  radius: 0.875
  height: 7.58
- id: o022
  type: cylinder
  center: [15.326, 38.307]
  radius: 0.868
  height: 7.37
- id: o023
  type: cylinder
  center: [37.668, 18.204]
  radius: 0.877
  height: 7.89
- id: o024
  type: cylinder
  center: [14.72, 14.84]
  radius: 0.862
  height: 7.994
- id: o025
  type: cylinder
  center: [25.465, 36.973]
  radius: 0.596
  height: 8.792
- id: o026
  type: cylinder
  center: [35.258, 35.373]
  radius: 0.926
  height: 7.472
- id: o027
  type: cylinder
  center: [33.124, 13.276]
  radius: 0.927
  height: 8.764
- id: o028
  type: cylinder
  center: [6.299, 22.251]
  radius: 0.653
  height: 7.964
- id: o029
  type: cylinder
  center: [6.33, 13.481]
  radius: 0.665
  height: 7.28
- id: o030
  type: cylinder
  center: [16.588, 9.591]
  radius: 0.798
  height: 8.388
