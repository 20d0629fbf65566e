# Draw 9 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 30.6684, team_size = 4, target_count = 2, high_share = 0.5, report_sigma = 1.99462, threat_scale = 1.9375, moving_share = 0.5, target_speed = 0.923032, obstacle_fill = 0.068903, n_uavs = 4, n_targets = 2, n_obstacles = 10.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00009
description: Draw 9 of family mixed.
arena:
  x: [0.0, 30.5]
  y: [0.0, 30.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 50.6
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 39.4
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
  position: [20.097, 20.422, 0.0]
  threat_radius: 2.906
  report: {position: null, sigma: 1.995, motion_known: false}
  motion:
    type: waypoints
    points:
    - [14.531, 22.662, 0.0]
    - [8.949, 20.461, 0.0]
    speed: 0.923
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [6.438, 27.08, 0.0]
  threat_radius: 1.938
  report: {position: null, sigma: 1.995}
obstacles:
- id: o001
  type: cylinder
  center: [23.429, 1.679]
  radius: 1.093
  height: 7.362
- id: o002
  type: cylinder
  center: [28.015, 21.6]
  radius: 0.917
  height: 7.21
- id: o003
  type: box
  center: [23.262, 25.042, 4.329]
  size: [1.807, 2.206, 8.658]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [23.098, 6.734, 5.819]
  size: [1.148, 2.737, 11.638]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [16.243, 8.539, 4.159]
  size: [3.059, 2.035, 8.318]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [3.676, 19.668]
  radius: 0.408
  height: 9.014
- id: o007
  type: cylinder
  center: [27.848, 16.196]
  radius: 1.234
  height: 8.278
- id: o008
  type: box
  center: [11.954, 27.328, 4.251]
  size: [3.656, 3.866, 8.502]
  yaw_deg: 0.0
- id: o009
  type: box
  center: [17.029, 14.619, 5.012]
  size: [3.413, 2.126, 10.024]
  yaw_deg: 0.0
- id: o010
  type: box
  center: [9.871, 15.125, 4.945]
  size: [4.63, 3.839, 9.89]
  yaw_deg: 0.0
