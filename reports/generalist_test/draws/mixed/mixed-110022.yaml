# Draw 110022 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 21.9018, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 0.623868, threat_scale = 0.604217, moving_share = 0.5, target_speed = 0.235459, obstacle_fill = 0.011046, n_uavs = 2, n_targets = 4, n_obstacles = 2.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110022
description: Draw 110022 of family mixed.
arena:
  x: [0.0, 22.0]
  y: [0.0, 22.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 40.6
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 50.2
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
  position: [14.9, 11.601, 0.0]
  threat_radius: 0.906
  report: {position: null, sigma: 0.624, motion_known: false}
  motion:
    type: waypoints
    points:
    - [14.695, 5.605, 0.0]
    - [19.776, 2.414, 0.0]
    speed: 0.235
    loop: true
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [11.754, 19.056, 0.0]
  threat_radius: 0.906
  report: {position: null, sigma: 0.624}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [7.507, 17.003, 0.0]
  threat_radius: 0.604
  report: {position: null, sigma: 0.624, motion_known: false}
  motion:
    type: waypoints
    points:
    - [9.765, 11.444, 0.0]
    - [5.798, 6.943, 0.0]
    speed: 0.235
    loop: true
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [18.888, 18.601, 0.0]
  threat_radius: 0.604
  report: {position: null, sigma: 0.624}
obstacles:
- id: o001
  type: cylinder
  center: [3.58, 20.575]
  radius: 1.118
  height: 7.122
- id: o002
  type: box
  center: [2.268, 15.898, 4.838]
  size: [2.449, 2.201, 9.676]
  yaw_deg: 0.0
