# Draw 25 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 30.79, team_size = 3, target_count = 4, high_share = 0.5, report_sigma = 1.59263, threat_scale = 1.57054, moving_share = 0, target_speed = 0.243084, obstacle_fill = 0.079548, n_uavs = 3, n_targets = 4, n_obstacles = 12.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00025
description: Draw 25 of family mixed.
arena:
  x: [0.0, 31.0]
  y: [0.0, 31.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 50.4
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 39.6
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
  position: [26.707, 7.143, 0.0]
  threat_radius: 2.356
  report: {position: null, sigma: 1.593}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [23.643, 20.687, 0.0]
  threat_radius: 2.356
  report: {position: null, sigma: 1.593}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [22.939, 12.449, 0.0]
  threat_radius: 1.571
  report: {position: null, sigma: 1.593}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [24.32, 26.551, 0.0]
  threat_radius: 1.571
  report: {position: null, sigma: 1.593}
obstacles:
- id: o001
  type: cylinder
  center: [9.472, 15.17]
  radius: 1.49
  height: 10.554
- id: o002
  type: cylinder
  center: [15.594, 21.261]
  radius: 1.327
  height: 10.458
- id: o003
  type: box
  center: [27.051, 16.929, 5.18]
  size: [2.596, 1.747, 10.36]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [3.109, 19.198, 4.993]
  size: [4.854, 2.44, 9.986]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [23.784, 3.777, 4.282]
  size: [1.012, 3.882, 8.564]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [13.632, 26.752]
  radius: 1.173
  height: 8.888
- id: o007
  type: box
  center: [15.824, 10.671, 5.829]
  size: [1.059, 3.28, 11.658]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [3.914, 27.212, 4.164]
  size: [4.711, 3.996, 8.328]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [18.216, 27.273]
  radius: 0.533
  height: 9.488
- id: o010
  type: box
  center: [21.653, 24.069, 3.582]
  size: [1.838, 2.047, 7.164]
  yaw_deg: 0.0
- id: o011
  type: cylinder
  center: [10.377, 21.884]
  radius: 1.134
  height: 7.856
- id: o012
  type: box
  center: [16.764, 2.906, 4.055]
  size: [4.013, 2.8, 8.11]
  yaw_deg: 0.0
