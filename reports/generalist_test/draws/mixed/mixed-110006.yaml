# Draw 110006 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 25.0466, team_size = 4, target_count = 3, high_share = 0.5, report_sigma = 1.62138, threat_scale = 1.75808, moving_share = 0.5, target_speed = 0.719844, obstacle_fill = 0.057335, n_uavs = 4, n_targets = 3, n_obstacles = 8.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110006
description: Draw 110006 of family mixed.
arena:
  x: [0.0, 25.0]
  y: [0.0, 25.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 52.6
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 37.4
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
  position: [2.767, 20.322, 0.0]
  threat_radius: 2.637
  report: {position: null, sigma: 1.621, motion_known: false}
  motion:
    type: waypoints
    points:
    - [6.671, 15.766, 0.0]
    - [12.451, 17.376, 0.0]
    speed: 0.72
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [20.784, 3.442, 0.0]
  threat_radius: 2.637
  report: {position: null, sigma: 1.621}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [12.148, 21.655, 0.0]
  threat_radius: 1.758
  report: {position: null, sigma: 1.621, motion_known: false}
  motion:
    type: waypoints
    points:
    - [7.908, 17.41, 0.0]
    - [2.93, 14.06, 0.0]
    speed: 0.72
    loop: true
obstacles:
- id: o001
  type: box
  center: [18.516, 13.979, 3.895]
  size: [2.761, 1.097, 7.79]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [16.432, 7.394, 4.812]
  size: [3.532, 2.809, 9.624]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [23.121, 16.498]
  radius: 1.37
  height: 11.262
- id: o004
  type: cylinder
  center: [18.279, 22.976]
  radius: 1.445
  height: 7.148
- id: o005
  type: cylinder
  center: [13.254, 2.255]
  radius: 1.026
  height: 10.498
- id: o006
  type: cylinder
  center: [13.574, 14.288]
  radius: 1.117
  height: 11.046
- id: o007
  type: cylinder
  center: [7.382, 22.12]
  radius: 0.81
  height: 11.356
- id: o008
  type: cylinder
  center: [22.434, 9.858]
  radius: 0.826
  height: 10.316
