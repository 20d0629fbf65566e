# Draw 110005 of family clutter (scenarios/families/clutter.yaml), sweep cell 14.
# Drawn parameters: target_count = 2, high_share = 0.5, report_sigma = 5, obstacle_count = 30, n_uavs = 3, n_targets = 2, n_obstacles = 30.
# The same draw on every machine: recon generate FAMILY --draws N.
name: clutter-c14-110005
description: Draw 110005 of family clutter.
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
  position: [27.183, 13.761, 0.0]
  threat_radius: 1.5
  report: {position: null, sigma: 5.0}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [23.022, 11.893, 0.0]
  threat_radius: 1.0
  report: {position: null, sigma: 5.0}
obstacles:
- id: o001
  type: cylinder
  center: [36.449, 3.97]
  radius: 0.806
  height: 8.38
- id: o002
  type: cylinder
  center: [17.047, 29.859]
  radius: 0.82
  height: 8.528
- id: o003
  type: cylinder
  center: [27.554, 29.126]
  radius: 0.858
  height: 7.586
- id: o004
  type: cylinder
  center: [20.193, 38.845]
  radius: 0.44
  height: 7.628
- id: o005
  type: cylinder
  center: [20.568, 28.44]
  radius: 0.975
  height: 7.616
- id: o006
  type: cylinder
  center: [16.896, 24.674]
  radius: 0.709
  height: 7.738
- id: o007
  type: cylinder
  center: [36.885, 17.349]
  radius: 0.517
  height: 7.388
- id: o008
  type: cylinder
  center: [19.699, 22.532]
  radius: 0.686
  height: 8.422
- id: o009
  type: cylinder
  center: [7.975, 15.794]
  radius: 0.559
  height: 7.528
- id: o010
  type: cylinder
  center: [35.452, 36.204]
  radius: 0.964
  height: 7.046
- id: o011
  type: cylinder
  center: [3.403, 38.289]
  radius: 0.996
  height: 7.558
- id: o012
  type: cylinder
  center: [20.405, 5.803]
  radius: 0.579
  height: 8.224
- id: o013
  type: cylinder
  center: [13.287, 35.303]
  radius: 0.948
  height: 8.324
- id: o014
  type: cylinder
  center: [15.32, 1.369]
  radius: 0.632
  height: 8.986
- id: o015
  type: cylinder
  center: [22.737, 34.077]
  radius: 0.489
  height: 7.182
- id: o016
  type: cylinder
  center: [31.922, 16.363]
  radius: 0.809
  height: 8.516
- id: o017
  type: cylinder
  center: [25.222, 37.987]
  radius: 0.509
  height: 7.404
- id: o018
  type: cylinder
  center: [14.416, 14.956]
  radius: 0.436
  height: 7.602
- id: o019
  type: cylinder
  center: [0.924, 23.787]
  radius: 0.815
  height: 8.546
- id: o020
  type: cylinder
  center: [26.564, 9.104]
  radius: 0.964
  height: 7.158
- id: o021
  type: cylinder
  center: [35.795, 31.005]
  radius: 0.842
  height: 8.98
- id: o022
  type: cylinder
  center: [3.892, 29.354]
  radius: 0.591
  height: 7.706
- id: o023
  type: cylinder
  center: [35.623, 22.722]
  radius: 0.893
  height: 7.874
- id: o024
  type: cylinder
  center: [2.248, 16.859]
  radius: 0.621
  height: 8.08
- id: o025
  type: cylinder
  center: [5.711, 18.57]
  radius: 0.957
  height: 7.036
- id: o026
  type: cylinder
  center: [8.073, 36.545]
  radius: 0.865
  height: 7.97
- id: o027
  type: cylinder
  center: [13.35, 23.978]
  radius: 0.724
  height: 7.46
- id: o028
  type: cylinder
  center: [30.424, 31.541]
  radius: 0.794
  height: 7.81
- id: o029
  type: cylinder
  center: [30.24, 38.848]
  radius: 0.874
  height: 7.722
- id: o030
  type: cylinder
  center: [31.154, 20.582]
  radius: 0.422
  height: 7.426
