# Draw 110016 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 37.86, team_size = 4, target_count = 3, high_share = 0.5, report_sigma = 0.442335, threat_scale = 1.42749, moving_share = 0, target_speed = 0.463476, obstacle_fill = 0.048174, n_uavs = 4, n_targets = 3, n_obstacles = 13.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110016
description: Draw 110016 of family mixed.
arena:
  x: [0.0, 38.0]
  y: [0.0, 38.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 49.1
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 40.9
  - position: [6.0, 6.0, 0.0]
    yaw_deg: 45.0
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
  position: [23.034, 12.481, 0.0]
  threat_radius: 2.141
  report: {position: null, sigma: 0.442}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [26.941, 16.477, 0.0]
  threat_radius: 2.141
  report: {position: null, sigma: 0.442}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [8.728, 32.65, 0.0]
  threat_radius: 1.427
  report: {position: null, sigma: 0.442}
obstacles:
- id: o001
  type: cylinder
  center: [13.17, 12.33]
  radius: 0.661
  height: 11.646
- id: o002
  type: box
  center: [11.2, 27.915, 4.909]
  size: [1.991, 1.54, 9.818]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [15.995, 33.936]
  radius: 0.828
  height: 11.2
- id: o004
  type: box
  center: [5.795, 29.417, 4.592]
  size: [1.438, 3.966, 9.184]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [36.536, 30.368]
  radius: 0.773
  height: 7.946
- id: o006
  type: box
  center: [7.421, 21.707, 5.625]
  size: [3.038, 1.294, 11.25]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [28.132, 25.011]
  radius: 1.492
  height: 7.836
- id: o008
  type: box
  center: [16.872, 3.715, 5.557]
  size: [2.084, 4.031, 11.114]
  yaw_deg: 0.0
- id: o009
  type: box
  center: [19.154, 26.5, 5.928]
  size: [2.334, 3.88, 11.856]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [31.397, 10.547]
  radius: 1.427
  height: 10.004
- id: o011
  type: box
  center: [35.611, 17.575, 4.111]
  size: [2.179, 1.411, 8.222]
  yaw_deg: 0.0
- id: o012
  type: cylinder
  center: [24.801, 9.655]
  radius: 0.782
  height: 7.146
- id: o013
  type: box
  center: [17.081, 17.618, 5.595]
  size: [4.532, 4.898, 11.19]
  yaw_deg: 0.0
