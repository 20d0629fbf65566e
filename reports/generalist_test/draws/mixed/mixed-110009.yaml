# Draw 110009 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 54.0854, team_size = 6, target_count = 2, high_share = 0.5, report_sigma = 0.415978, threat_scale = 1.04127, moving_share = 0.5, target_speed = 0.941414, obstacle_fill = 0.012175, n_uavs = 6, n_targets = 2, n_obstacles = 7.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110009
description: Draw 110009 of family mixed.
arena:
  x: [0.0, 54.0]
  y: [0.0, 54.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.8
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.3
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 49.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.7
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 46.4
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
  position: [8.564, 36.477, 0.0]
  threat_radius: 1.562
  report: {position: null, sigma: 0.416, motion_known: false}
  motion:
    type: waypoints
    points:
    - [3.276, 39.311, 0.0]
    - [3.789, 45.289, 0.0]
    speed: 0.941
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [38.139, 37.807, 0.0]
  threat_radius: 1.041
  report: {position: null, sigma: 0.416}
obstacles:
- id: o001
  type: cylinder
  center: [40.539, 45.374]
  radius: 1.036
  height: 9.46
- id: o002
  type: box
  center: [43.509, 38.107, 4.151]
  size: [1.489, 4.672, 8.302]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [36.471, 50.197, 4.439]
  size: [4.656, 3.483, 8.878]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [14.947, 10.096]
  radius: 0.787
  height: 10.482
- id: o005
  type: cylinder
  center: [40.289, 3.935]
  radius: 0.444
  height: 11.038
- id: o006
  type: cylinder
  center: [39.89, 10.12]
  radius: 1.386
  height: 11.972
- id: o007
  type: box
  center: [14.441, 29.887, 5.467]
  size: [1.72, 4.04, 10.934]
  yaw_deg: 0.0
