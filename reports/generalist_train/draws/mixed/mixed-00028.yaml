# Draw 28 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 34.5786, team_size = 2, target_count = 3, high_share = 0.5, report_sigma = 0.285982, threat_scale = 1.51043, moving_share = 0, target_speed = 0.21882, obstacle_fill = 0.028056, n_uavs = 2, n_targets = 3, n_obstacles = 10.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00028
description: Draw 28 of family mixed.
arena:
  x: [0.0, 34.5]
  y: [0.0, 34.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 42.8
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 47.4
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
  position: [22.659, 11.914, 0.0]
  threat_radius: 2.266
  report: {position: null, sigma: 0.286}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [31.643, 17.501, 0.0]
  threat_radius: 2.266
  report: {position: null, sigma: 0.286}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [7.31, 28.232, 0.0]
  threat_radius: 1.51
  report: {position: null, sigma: 0.286}
obstacles:
- id: o001
  type: cylinder
  center: [12.862, 20.79]
  radius: 0.58
  height: 10.444
- id: o002
  type: cylinder
  center: [21.068, 30.688]
  radius: 1.156
  height: 7.496
- id: o003
  type: cylinder
  center: [7.767, 19.226]
  radius: 0.579
  height: 9.894
- id: o004
  type: cylinder
  center: [18.88, 9.235]
  radius: 0.541
  height: 11.978
- id: o005
  type: box
  center: [25.697, 9.959, 5.36]
  size: [1.87, 2.286, 10.72]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [23.482, 18.974, 4.747]
  size: [2.947, 2.267, 9.494]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [0.952, 19.054]
  radius: 0.928
  height: 11.042
- id: o008
  type: box
  center: [12.872, 32.95, 5.014]
  size: [2.546, 1.318, 10.028]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [33.084, 9.419]
  radius: 1.315
  height: 8.986
- id: o010
  type: cylinder
  center: [7.202, 32.044]
  radius: 1.383
  height: 8.088
