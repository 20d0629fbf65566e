# Draw 1 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 41.1013, team_size = 2, target_count = 2, high_share = 0.5, report_sigma = 0.46874, threat_scale = 0.940565, moving_share = 0, target_speed = 0.763428, obstacle_fill = 0.041666, n_uavs = 2, n_targets = 2, n_obstacles = 17.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00001
description: Draw 1 of family mixed.
arena:
  x: [0.0, 41.0]
  y: [0.0, 41.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.2
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.9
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
  position: [31.26, 34.008, 0.0]
  threat_radius: 1.411
  report: {position: null, sigma: 0.469}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [32.093, 24.481, 0.0]
  threat_radius: 0.941
  report: {position: null, sigma: 0.469}
obstacles:
- id: o001
  type: box
  center: [12.617, 18.11, 4.148]
  size: [4.77, 1.444, 8.296]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [26.666, 14.079, 5.495]
  size: [4.14, 1.725, 10.99]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [34.926, 6.828]
  radius: 1.423
  height: 8.412
- id: o004
  type: cylinder
  center: [6.03, 16.909]
  radius: 0.491
  height: 7.92
- id: o005
  type: box
  center: [11.147, 29.929, 3.62]
  size: [3.774, 1.089, 7.24]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [38.122, 21.578, 3.953]
  size: [1.373, 3.49, 7.906]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [36.174, 34.734]
  radius: 0.454
  height: 10.4
- id: o008
  type: cylinder
  center: [8.773, 38.51]
  radius: 1.348
  height: 9.816
- id: o009
  type: box
  center: [25.923, 38.855, 5.518]
  size: [2.376, 2.069, 11.036]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [27.316, 34.095]
  radius: 0.687
  height: 7.866
- id: o011
  type: cylinder
  center: [3.929, 38.899]
  radius: 1.245
  height: 8.912
- id: o012
  type: box
  center: [5.126, 26.092, 4.848]
  size: [1.276, 2.363, 9.696]
  yaw_deg: 0.0
- id: o013
  type: cylinder
  center: [7.582, 33.853]
  radius: 0.947
  height: 8.444
- id: o014
  type: cylinder
  center: [3.016, 21.232]
  radius: 0.89
  height: 10.486
- id: o015
  type: cylinder
  center: [23.534, 32.023]
  radius: 1.353
  height: 10.688
- id: o016
  type: box
  center: [19.581, 6.826, 3.675]
  size: [1.172, 4.76, 7.35]
  yaw_deg: 0.0
- id: o017
  type: cylinder
  center: [22.076, 24.238]
  radius: 1.422
  height: 11.944
