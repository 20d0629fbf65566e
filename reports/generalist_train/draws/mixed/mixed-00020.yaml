# Draw 20 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 24.7986, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 0.508641, threat_scale = 1.66088, moving_share = 0.5, target_speed = 0.955011, obstacle_fill = 0.018609, n_uavs = 5, n_targets = 2, n_obstacles = 2.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00020
description: Draw 20 of family mixed.
arena:
  x: [0.0, 25.0]
  y: [0.0, 25.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 41.8
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 48.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 57.1
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 34.4
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 40.9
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
  position: [19.522, 4.218, 0.0]
  threat_radius: 2.491
  report: {position: null, sigma: 0.509, motion_known: false}
  motion:
    type: waypoints
    points:
    - [16.4, 9.342, 0.0]
    - [21.268, 12.849, 0.0]
    speed: 0.955
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [18.44, 22.847, 0.0]
  threat_radius: 1.661
  report: {position: null, sigma: 0.509}
obstacles:
- id: o001
  type: cylinder
  center: [18.172, 18.635]
  radius: 0.613
  height: 10.94
- id: o002
  type: box
  center: [5.346, 18.382, 4.155]
  size: [3.478, 3.315, 8.31]
  yaw_deg: 0.0
