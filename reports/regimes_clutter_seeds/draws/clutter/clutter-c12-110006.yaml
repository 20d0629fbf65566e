# Draw 110006 of family clutter (scenarios/families/clutter.yaml), sweep cell 12.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 0.5, obstacle_count = 30, n_uavs = 3, n_targets = 2, n_obstacles = 30.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c12-110006
description: Draw 110006 of family clutter.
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
  position: [28.499, 10.419, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 0.5}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [2.261, 28.832, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 0.5}
obstacles:
- id: o001
  type: cylinder
  center: [15.128, 32.766]
  radius: 0.491
  height: 8.414
- id: o002
  type: cylinder
  center: [35.771, 28.264]
  radius: 0.781
  height: 8.49
- id: o003
  type: cylinder
  center: [32.587, 20.229]
  radius: 0.536
  height: 7.998
- id: o004
  type: cylinder
  center: [37.644, 23.477]
  radius: 0.512
  height: 8.838
- id: o005
  type: cylinder
  center: [17.734, 8.599]
  radius: 0.824
  height: 8.25
- id: o006
  type: cylinder
  center: [37.657, 8.172]
  radius: 0.606
  height: 7.988
- id: o007
  type: cylinder
  center: [31.381, 12.622]
  radius: 0.495
  height: 7.836
- id: o008
  type: cylinder
  center: [32.779, 31.745]
  radius: 0.507
  height: 8.222
- id: o009
  type: cylinder
  center: [22.003, 12.965]
  radius: 0.578
  height: 7.41
- id: o010
  type: cylinder
  center: [7.27, 15.825]
  radius: 0.613
  height: 7.024
- id: o011
  type: cylinder
  center: [15.268, 3.063]
  radius: 0.556
  height: 8.692
- id: o012
  type: cylinder
  center: [3.62, 23.871]
  radius: 0.875
  height: 8.57
- id: o013
  type: cylinder
  center: [25.163, 22.069]
  radius: 0.929
  height: 8.986
- id: o014
  type: cylinder
  center: [30.344, 37.562]
  radius: 0.966
  height: 7.232
- id: o015
  type: cylinder
  center: [4.793, 30.866]
  radius: 0.505
  height: 7.096
- id: o016
  type: cylinder
  center: [11.787, 19.823]
  radius: 0.456
  height: 7.218
- id: o017
  type: cylinder
  center: [25.46, 17.157]
  radius: 0.869
  height: 8.37
- id: o018
  type: cylinder
  center: [22.3, 35.953]
  radius: 0.825
  height: 8.424
- id: o019
  type: cylinder
  center: [26.158, 33.394]
  radius: 0.769
  height: 7.218
- id: o020
  type: cylinder
  center: [20.138, 39.503]
  radius: 0.419
  height: 7.032
- id: o021
  type: cylinder
  center: [15.411, 36.632]
  radius: 0.808
  height: 7.918
- id: o022
  type: cylinder
  center: [11.906, 13.125]
  radius: 0.616
  height: 7.922
- id: o023
  type: cylinder
  center: [18.811, 18.738]
  radius: 0.689
  height: 7.464
- id: o024
  type: cylinder
  center: [20.668, 22.324]
  radius: 0.963
  height: 7.77
- id: o025
  type: cylinder
  center: [23.459, 29.141]
  radius: 0.751
  height: 8.24
- id: o026
  type: cylinder
  center: [7.211, 22.176]
  radius: 0.641
  height: 7.958
- id: o027
  type: cylinder
  center: [37.324, 33.592]
  radius: 0.401
  height: 7.576
- id: o028
  type: cylinder
  center: [34.974, 5.661]
  radius: 0.93
  height: 8.916
- id: o029
  type: cylinder
  center: [7.968, 12.548]
  radius: 0.502
  height: 7.778
- id: o030
  type: cylinder
  center: [10.57, 23.227]
  radius: 0.637
  height: 7.886
