# Draw 110003 of family clutter (scenarios/families/clutter.yaml), sweep cell 12.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 0.5, obstacle_count = 30, n_uavs = 3, n_targets = 2, n_obstacles = 30.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c12-110003
description: Draw 110003 of family clutter.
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
  position: [30.316, 12.419, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 0.5}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [23.468, 32.642, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 0.5}
obstacles:
- id: o001
  type: cylinder
  center: [36.658, 20.048]
  radius: 0.817
  height: 7.296
- id: o002
  type: cylinder
  center: [19.483, 31.169]
  radius: 0.849
  height: 8.646
- id: o003
  type: cylinder
  center: [23.627, 12.637]
  radius: 0.442
  height: 7.1
- id: o004
  type: cylinder
  center: [11.661, 21.593]
  radius: 0.768
  height: 7.578
- id: o005
  type: cylinder
  center: [20.19, 36.677]
  radius: 0.99
  height: 8.79
- id: o006
  type: cylinder
  center: [1.953, 32.927]
  radius: 0.919
  height: 8.636
- id: o007
  type: cylinder
  center: [31.623, 17.773]
  radius: 0.713
  height: 7.676
- id: o008
  type: cylinder
  center: [15.67, 36.346]
  radius: 0.554
  height: 8.766
- id: o009
  type: cylinder
  center: [10.713, 29.726]
  radius: 0.576
  height: 8.2
- id: o010
  type: cylinder
  center: [36.543, 13.602]
  radius: 0.705
  height: 8.762
- id: o011
  type: cylinder
  center: [20.534, 6.29]
  radius: 0.884
  height: 8.62
- id: o012
  type: cylinder
  center: [31.357, 27.715]
  radius: 0.71
  height: 8.314
- id: o013
  type: cylinder
  center: [5.091, 37.253]
  radius: 0.893
  height: 8.374
- id: o014
  type: cylinder
  center: [28.163, 20.961]
  radius: 0.615
  height: 7.698
- id: o015
  type: cylinder
  center: [37.305, 9.112]
  radius: 0.762
  height: 8.254
- id: o016
  type: cylinder
  center: [5.746, 28.522]
  radius: 0.913
  height: 7.966
- id: o017
  type: cylinder
  center: [3.34, 14.792]
  radius: 0.725
  height: 7.296
- id: o018
  type: cylinder
  center: [15.407, 13.842]
  radius: 0.466
  height: 7.516
- id: o019
  type: cylinder
  center: [22.091, 20.903]
  radius: 0.452
  height: 7.962
- id: o020
  type: cylinder
  center: [26.283, 1.688]
  radius: 0.839
  height: 8.04
- id: o021
  type: cylinder
  center: [12.515, 15.773]
  radius: 0.486
  height: 8.772
- id: o022
  type: cylinder
  center: [13.902, 31.591]
  radius: 0.748
  height: 7.762
- id: o023
  type: cylinder
  center: [33.591, 11.799]
  radius: 0.582
  height: 7.83
- id: o024
  type: cylinder
  center: [8.171, 18.705]
  radius: 0.933
  height: 8.124
- id: o025
  type: cylinder
  center: [24.98, 4.975]
  radius: 0.697
  height: 8.562
- id: o026
  type: cylinder
  center: [18.52, 12.93]
  radius: 0.76
  height: 8.368
- id: o027
  type: cylinder
  center: [1.015, 23.907]
  radius: 0.808
  height: 7.774
- id: o028
  type: cylinder
  center: [30.558, 36.613]
  radius: 0.817
  height: 8.412
- id: o029
  type: cylinder
  center: [15.05, 1.199]
  radius: 0.897
  height: 8.13
- id: o030
  type: cylinder
  center: [38.874, 34.528]
  radius: 0.97
  height: 7.294
