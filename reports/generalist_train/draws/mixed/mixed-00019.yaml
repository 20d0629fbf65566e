# Draw 19 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 48.5786, team_size = 3, target_count = 2, high_share = 0.5, report_sigma = 2.21651, threat_scale = 0.98915, moving_share = 0.5, target_speed = 0.402018, obstacle_fill = 0.019368, n_uavs = 3, n_targets = 2, n_obstacles = 6.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00019
description: Draw 19 of family mixed.
arena:
  x: [0.0, 48.5]
  y: [0.0, 48.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.0
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.0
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
  position: [24.305, 28.448, 0.0]
  threat_radius: 1.484
  report: {position: null, sigma: 2.217, motion_known: false}
  motion:
    type: waypoints
    points:
    - [20.961, 23.466, 0.0]
    - [26.912, 24.233, 0.0]
    speed: 0.402
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [34.354, 8.28, 0.0]
  threat_radius: 0.989
  report: {position: null, sigma: 2.217}
obstacles:
- id: o001
  type: box
  center: [15.475, 7.738, 5.755]
  size: [3.112, 2.6, 11.51]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [37.663, 33.159, 5.968]
  size: [4.913, 4.809, 11.936]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [10.267, 35.809]
  radius: 0.422
  height: 10.576
- id: o004
  type: cylinder
  center: [16.197, 20.937]
  radius: 0.925
  height: 10.726
- id: o005
  type: cylinder
  center: [38.667, 18.518]
  radius: 1.378
  height: 8.964
- id: o006
  type: box
  center: [21.242, 17.452, 3.86]
  size: [3.251, 4.803, 7.72]
  yaw_deg: 0.0
