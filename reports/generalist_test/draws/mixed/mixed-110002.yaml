# Draw 110002 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 26.225, team_size = 5, target_count = 4, high_share = 0.5, report_sigma = 1.35395, threat_scale = 1.21268, moving_share = 0.5, target_speed = 0.214624, obstacle_fill = 0.058585, n_uavs = 5, n_targets = 4, n_obstacles = 8.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110002
description: Draw 110002 of family mixed.
arena:
  x: [0.0, 26.0]
  y: [0.0, 26.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 42.0
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 48.4
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 56.3
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 35.0
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 41.2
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
  position: [21.878, 9.312, 0.0]
  threat_radius: 1.819
  report: {position: null, sigma: 1.354, motion_known: false}
  motion:
    type: waypoints
    points:
    - [19.764, 14.927, 0.0]
    - [13.831, 15.824, 0.0]
    speed: 0.215
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [15.784, 13.439, 0.0]
  threat_radius: 1.819
  report: {position: null, sigma: 1.354}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [20.287, 17.987, 0.0]
  threat_radius: 1.213
  report: {position: null, sigma: 1.354}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [13.724, 18.084, 0.0]
  threat_radius: 1.213
  report: {position: null, sigma: 1.354, motion_known: false}
  motion:
    type: waypoints
    points:
    - [16.841, 12.957, 0.0]
    - [20.249, 17.895, 0.0]
    speed: 0.215
    loop: true
obstacles:
- id: o001
  type: box
  center: [7.228, 19.508, 3.632]
  size: [4.385, 1.96, 7.264]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [15.127, 24.605]
  radius: 1.379
  height: 10.486
- id: o003
  type: cylinder
  center: [24.416, 12.924]
  radius: 1.378
  height: 9.444
- id: o004
  type: cylinder
  center: [3.238, 13.494]
  radius: 0.975
  height: 10.4
- id: o005
  type: cylinder
  center: [13.972, 8.251]
  radius: 0.406
  height: 10.678
- id: o006
  type: cylinder
  center: [1.598, 23.98]
  radius: 1.35
  height: 11.156
- id: o007
  type: box
  center: [23.024, 3.998, 5.058]
  size: [2.843, 3.431, 10.116]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [14.785, 3.671, 4.57]
  size: [1.6, 2.783, 9.14]
  yaw_deg: 0.0
