# Draw 110018 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 25.4259, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 0.814595, threat_scale = 1.50826, moving_share = 0.5, target_speed = 0.695795, obstacle_fill = 0.006966, n_uavs = 5, n_targets = 2, n_obstacles = 2.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110018
description: Draw 110018 of family mixed.
arena:
  x: [0.0, 25.5]
  y: [0.0, 25.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 41.9
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 48.5
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 56.7
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 34.7
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 41.1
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
  position: [17.687, 8.001, 0.0]
  threat_radius: 2.262
  report: {position: null, sigma: 0.815, motion_known: false}
  motion:
    type: waypoints
    points:
    - [22.539, 11.53, 0.0]
    - [17.966, 7.646, 0.0]
    speed: 0.696
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [22.863, 7.896, 0.0]
  threat_radius: 1.508
  report: {position: null, sigma: 0.815}
obstacles:
- id: o001
  type: cylinder
  center: [21.936, 14.966]
  radius: 1.077
  height: 11.408
- id: o002
  type: cylinder
  center: [18.746, 18.821]
  radius: 0.832
  height: 8.776
