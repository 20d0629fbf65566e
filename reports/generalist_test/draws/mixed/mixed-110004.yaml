# Draw 110004 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 58.7029, team_size = 4, target_count = 2, high_share = 0.5, report_sigma = 2.8687, threat_scale = 0.918527, moving_share = 0, target_speed = 0.848214, obstacle_fill = 0.029873, n_uavs = 4, n_targets = 2, n_obstacles = 25.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110004
description: Draw 110004 of family mixed.
arena:
  x: [0.0, 58.5]
  y: [0.0, 58.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 47.4
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.6
  - position: [6.0, 6.0, 0.0]
    yaw_deg: 45.0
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
  position: [7.959, 55.837, 0.0]
  threat_radius: 1.378
  report: {position: null, sigma: 2.869}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [14.34, 35.544, 0.0]
  threat_radius: 0.919
  report: {position: null, sigma: 2.869}
obstacles:
- id: o001
  type: box
  center: [44.428, 38.233, 5.969]
  size: [4.786, 2.556, 11.938]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [50.546, 51.556]
  radius: 1.414
  height: 11.32
- id: o003
  type: cylinder
  center: [19.015, 41.219]
  radius: 0.962
  height: 11.198
- id: o004
  type: cylinder
  center: [25.641, 7.353]
  radius: 1.22
  height: 8.706
- id: o005
  type: box
  center: [37.478, 8.051, 4.407]
  size: [4.691, 2.078, 8.814]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [42.827, 44.833, 3.528]
  size: [2.863, 1.499, 7.056]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [30.584, 55.836]
  radius: 1.491
  height: 8.208
- id: o008
  type: cylinder
  center: [23.081, 46.524]
  radius: 1.138
  height: 8.396
- id: o009
  type: box
  center: [46.909, 19.486, 5.66]
  size: [4.859, 1.077, 11.32]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [53.324, 38.647]
  radius: 1.014
  height: 10.732
- id: o011
  type: cylinder
  center: [6.836, 15.395]
  radius: 0.448
  height: 8.922
- id: o012
  type: cylinder
  center: [18.78, 22.934]
  radius: 0.49
  height: 8.644
- id: o013
  type: cylinder
  center: [27.893, 39.682]
  radius: 0.81
  height: 10.92
- id: o014
  type: box
  center: [23.402, 18.603, 4.909]
  size: [3.168, 2.564, 9.818]
  yaw_deg: 0.0
- id: o015
  type: box
  center: [2.745, 27.866, 5.744]
  size: [3.18, 2.57, 11.488]
  yaw_deg: 0.0
- id: o016
  type: cylinder
  center: [53.487, 3.625]
  radius: 0.462
  height: 10.3
- id: o017
  type: cylinder
  center: [16.23, 7.185]
  radius: 0.939
  height: 8.682
- id: o018
  type: cylinder
  center: [9.429, 44.552]
  radius: 1.04
  height: 9.686
- id: o019
  type: cylinder
  center: [45.453, 26.59]
  radius: 1.295
  height: 7.964
- id: o020
  type: cylinder
  center: [33.525, 29.736]
  radius: 0.441
  height: 8.154
- id: o021
  type: cylinder
  center: [16.964, 46.996]
  radius: 0.864
  height: 10.762
- id: o022
  type: cylinder
  center: [53.086, 19.055]
  radius: 0.629
  height: 8.044
- id: o023
  type: cylinder
  center: [25.032, 51.275]
  radius: 0.849
  height: 8.09
- id: o024
  type: cylinder
  center: [40.182, 30.757]
  radius: 1.06
  height: 10.826
- id: o025
  type: box
  center: [51.058, 28.94, 3.679]
  size: [1.15, 2.382, 7.358]
  yaw_deg: 0.0
