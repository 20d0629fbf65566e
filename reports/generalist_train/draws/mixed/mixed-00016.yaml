# Draw 16 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 37.2736, team_size = 2, target_count = 2, high_share = 0.5, report_sigma = 2.90658, threat_scale = 0.71226, moving_share = 0.5, target_speed = 0.009154, obstacle_fill = 0.02786, n_uavs = 2, n_targets = 2, n_obstacles = 7.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00016
description: Draw 16 of family mixed.
arena:
  x: [0.0, 37.5]
  y: [0.0, 37.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.0
  - position: [6.0, 5.0, 0.0]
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
  position: [14.924, 18.25, 0.0]
  threat_radius: 1.068
  report: {position: null, sigma: 2.907, motion_known: false}
  motion:
    type: waypoints
    points:
    - [16.246, 12.397, 0.0]
    - [22.137, 13.536, 0.0]
    speed: 0.009
    loop: true
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [35.172, 35.105, 0.0]
  threat_radius: 0.712
  report: {position: null, sigma: 2.907}
obstacles:
- id: o001
  type: cylinder
  center: [28.018, 15.159]
  radius: 0.628
  height: 10.146
- id: o002
  type: cylinder
  center: [1.473, 16.857]
  radius: 0.811
  height: 11.51
- id: o003
  type: box
  center: [5.151, 31.613, 5.108]
  size: [4.892, 2.334, 10.216]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [31.788, 29.942, 4.28]
  size: [3.121, 2.593, 8.56]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [22.83, 22.479, 4.26]
  size: [3.04, 4.224, 8.52]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [17.881, 36.125]
  radius: 0.975
  height: 9.322
- id: o007
  type: cylinder
  center: [32.117, 22.903]
  radius: 0.961
  height: 7.326
