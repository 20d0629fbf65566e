# Draw 110024 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 51.9371, team_size = 5, target_count = 4, high_share = 0.5, report_sigma = 0.45532, threat_scale = 1.32188, moving_share = 0, target_speed = 0.089128, obstacle_fill = 0.040695, n_uavs = 5, n_targets = 4, n_obstacles = 18.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110024
description: Draw 110024 of family mixed.
arena:
  x: [0.0, 52.0]
  y: [0.0, 52.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.7
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.3
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 49.2
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.0
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.6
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
  position: [4.372, 17.668, 0.0]
  threat_radius: 1.983
  report: {position: null, sigma: 0.455}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [22.522, 23.372, 0.0]
  threat_radius: 1.983
  report: {position: null, sigma: 0.455}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [29.102, 46.907, 0.0]
  threat_radius: 1.322
  report: {position: null, sigma: 0.455}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [20.866, 9.456, 0.0]
  threat_radius: 1.322
  report: {position: null, sigma: 0.455}
obstacles:
- id: o001
  type: box
  center: [8.462, 42.464, 4.938]
  size: [2.333, 2.257, 9.876]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [4.393, 21.577]
  radius: 0.966
  height: 9.584
- id: o003
  type: box
  center: [18.81, 46.986, 4.132]
  size: [2.036, 1.919, 8.264]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [35.908, 6.165, 3.818]
  size: [2.467, 1.821, 7.636]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [27.918, 21.578, 4.297]
  size: [1.339, 3.088, 8.594]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [42.002, 11.245, 5.91]
  size: [1.193, 3.095, 11.82]
  yaw_deg: 0.0
- id: o007
  type: box
  center: [39.552, 48.165, 5.5]
  size: [4.462, 2.167, 11.0]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [18.654, 24.154]
  radius: 0.619
  height: 10.1
- id: o009
  type: cylinder
  center: [49.288, 15.302]
  radius: 0.604
  height: 8.942
- id: o010
  type: box
  center: [36.633, 15.112, 5.126]
  size: [2.532, 3.056, 10.252]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [35.945, 37.494, 3.984]
  size: [4.336, 1.602, 7.968]
  yaw_deg: 0.0
- id: o012
  type: cylinder
  center: [48.234, 34.036]
  radius: 0.699
  height: 9.186
- id: o013
  type: cylinder
  center: [11.041, 18.98]
  radius: 0.553
  height: 7.204
- id: o014
  type: cylinder
  center: [47.285, 42.987]
  radius: 0.987
  height: 7.94
- id: o015
  type: box
  center: [46.717, 26.953, 4.903]
  size: [4.547, 4.312, 9.806]
  yaw_deg: 0.0
- id: o016
  type: cylinder
  center: [43.816, 1.326]
  radius: 1.285
  height: 7.922
- id: o017
  type: box
  center: [25.948, 40.405, 4.11]
  size: [3.946, 4.228, 8.22]
  yaw_deg: 0.0
- id: o018
  type: box
  center: [29.497, 4.59, 3.942]
  size: [4.443, 4.197, 7.884]
  yaw_deg: 0.0
