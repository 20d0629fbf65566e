# Draw 110015 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 45.0192, team_size = 5, target_count = 4, high_share = 0.5, report_sigma = 2.37509, threat_scale = 1.41194, moving_share = 0, target_speed = 0.964163, obstacle_fill = 0.000215, n_uavs = 5, n_targets = 4, n_obstacles = 1.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110015
description: Draw 110015 of family mixed.
arena:
  x: [0.0, 45.0]
  y: [0.0, 45.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.5
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 50.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 40.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.3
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
  position: [11.37, 32.403, 0.0]
  threat_radius: 2.118
  report: {position: null, sigma: 2.375}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [33.56, 3.821, 0.0]
  threat_radius: 2.118
  report: {position: null, sigma: 2.375}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [42.994, 23.087, 0.0]
  threat_radius: 1.412
  report: {position: null, sigma: 2.375}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [9.364, 42.175, 0.0]
  threat_radius: 1.412
  report: {position: null, sigma: 2.375}
obstacles:
- id: o001
  type: box
  center: [27.052, 16.12, 5.869]
  size: [1.789, 1.635, 11.738]
  yaw_deg: 0.0
