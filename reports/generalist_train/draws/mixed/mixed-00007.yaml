# Draw 7 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 39.5693, team_size = 6, target_count = 3, high_share = 0.5, report_sigma = 1.22851, threat_scale = 1.05935, moving_share = 0, target_speed = 0.456916, obstacle_fill = 0.01545, n_uavs = 6, n_targets = 3, n_obstacles = 7.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00007
description: Draw 7 of family mixed.
arena:
  x: [0.0, 39.5]
  y: [0.0, 39.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.2
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.9
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 51.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 39.4
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.0
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 47.2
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
  position: [26.312, 11.189, 0.0]
  threat_radius: 1.589
  report: {position: null, sigma: 1.229}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [23.801, 34.95, 0.0]
  threat_radius: 1.589
  report: {position: null, sigma: 1.229}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [6.528, 36.504, 0.0]
  threat_radius: 1.059
  report: {position: null, sigma: 1.229}
obstacles:
- id: o001
  type: box
  center: [17.014, 21.27, 4.742]
  size: [3.969, 2.118, 9.484]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [32.448, 31.994]
  radius: 1.069
  height: 9.85
- id: o003
  type: cylinder
  center: [5.167, 32.341]
  radius: 0.741
  height: 11.556
- id: o004
  type: box
  center: [27.8, 2.821, 3.974]
  size: [4.946, 1.123, 7.948]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [37.681, 25.811, 5.568]
  size: [1.292, 1.211, 11.136]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [1.318, 13.575]
  radius: 0.857
  height: 7.654
- id: o007
  type: cylinder
  center: [33.186, 25.689]
  radius: 1.462
  height: 9.912
