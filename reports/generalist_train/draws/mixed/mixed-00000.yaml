# Draw 0 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 40.2306, team_size = 3, target_count = 2, high_share = 0.5, report_sigma = 2.71274, threat_scale = 1.14765, moving_share = 0.5, target_speed = 0.944472, obstacle_fill = 0.015296, n_uavs = 3, n_targets = 2, n_obstacles = 4.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00000
description: Draw 0 of family mixed.
arena:
  x: [0.0, 40.0]
  y: [0.0, 40.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.8
  - position: [4.0, 6.0, 0.0]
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
  position: [31.7, 6.696, 0.0]
  threat_radius: 1.721
  report: {position: null, sigma: 2.713}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [26.152, 32.278, 0.0]
  threat_radius: 1.148
  report: {position: null, sigma: 2.713, motion_known: false}
  motion:
    type: waypoints
    points:
    - [20.651, 29.882, 0.0]
    - [26.099, 27.368, 0.0]
    speed: 0.944
    loop: true
obstacles:
- id: o001
  type: cylinder
  center: [33.28, 10.9]
  radius: 1.214
  height: 7.602
- id: o002
  type: box
  center: [9.703, 28.871, 3.699]
  size: [3.281, 4.329, 7.398]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [26.674, 5.755]
  radius: 0.981
  height: 8.546
- id: o004
  type: cylinder
  center: [15.378, 25.68]
  radius: 1.138
  height: 7.688
