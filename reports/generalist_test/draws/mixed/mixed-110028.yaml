# Draw 110028 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 23.7926, team_size = 6, target_count = 4, high_share = 0.5, report_sigma = 1.09897, threat_scale = 1.23205, moving_share = 0.5, target_speed = 0.16892, obstacle_fill = 0.025319, n_uavs = 6, n_targets = 4, n_obstacles = 3.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110028
description: Draw 110028 of family mixed.
arena:
  x: [0.0, 24.0]
  y: [0.0, 24.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 41.6
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 48.8
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 58.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 33.7
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 40.6
  - position: [7.0, 6.0, 0.0]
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
  position: [18.957, 8.915, 0.0]
  threat_radius: 1.848
  report: {position: null, sigma: 1.099}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [16.572, 19.286, 0.0]
  threat_radius: 1.848
  report: {position: null, sigma: 1.099}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [17.954, 15.037, 0.0]
  threat_radius: 1.232
  report: {position: null, sigma: 1.099, motion_known: false}
  motion:
    type: waypoints
    points:
    - [21.604, 10.275, 0.0]
    - [19.67, 4.595, 0.0]
    speed: 0.169
    loop: true
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [11.993, 19.197, 0.0]
  threat_radius: 1.232
  report: {position: null, sigma: 1.099, motion_known: false}
  motion:
    type: waypoints
    points:
    - [16.167, 14.887, 0.0]
    - [17.257, 8.987, 0.0]
    speed: 0.169
    loop: true
obstacles:
- id: o001
  type: cylinder
  center: [7.094, 22.26]
  radius: 1.08
  height: 9.046
- id: o002
  type: box
  center: [21.372, 20.415, 5.911]
  size: [3.467, 1.975, 11.822]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [7.686, 15.412, 5.848]
  size: [4.096, 4.277, 11.696]
  yaw_deg: 0.0
