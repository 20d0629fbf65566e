# Draw 8 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 57.3256, team_size = 5, target_count = 1, high_share = 0.5, report_sigma = 1.51668, threat_scale = 0.533649, moving_share = 0, target_speed = 0.167227, obstacle_fill = 0.01949, n_uavs = 5, n_targets = 1, n_obstacles = 9.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00008
description: Draw 8 of family mixed.
arena:
  x: [0.0, 57.5]
  y: [0.0, 57.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.9
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.2
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 48.7
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.5
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.8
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
  position: [41.28, 32.627, 0.0]
  threat_radius: 0.8
  report: {position: null, sigma: 1.517}
obstacles:
- id: o001
  type: box
  center: [20.195, 40.955, 5.312]
  size: [3.967, 4.692, 10.624]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [9.781, 42.211, 4.81]
  size: [3.845, 1.868, 9.62]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [52.37, 22.103, 4.418]
  size: [4.554, 2.198, 8.836]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [7.259, 47.736, 4.741]
  size: [1.792, 2.434, 9.482]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [28.997, 22.434]
  radius: 1.239
  height: 11.64
- id: o006
  type: cylinder
  center: [49.414, 44.956]
  radius: 0.774
  height: 7.094
- id: o007
  type: box
  center: [40.897, 13.694, 4.16]
  size: [2.983, 1.513, 8.32]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [15.817, 19.427, 5.306]
  size: [2.854, 3.464, 10.612]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [42.497, 56.118]
  radius: 1.212
  height: 8.488
