# Draw 110029 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 30.945, team_size = 3, target_count = 4, high_share = 0.5, report_sigma = 2.71596, threat_scale = 1.47955, moving_share = 0, target_speed = 0.428799, obstacle_fill = 0.066499, n_uavs = 3, n_targets = 4, n_obstacles = 8.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110029
description: Draw 110029 of family mixed.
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
  position: [12.052, 12.4, 0.0]
  threat_radius: 2.219
  report: {position: null, sigma: 2.716}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [22.553, 25.012, 0.0]
  threat_radius: 2.219
  report: {position: null, sigma: 2.716}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [28.988, 19.23, 0.0]
  threat_radius: 1.48
  report: {position: null, sigma: 2.716}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [25.655, 22.591, 0.0]
  threat_radius: 1.48
  report: {position: null, sigma: 2.716}
obstacles:
- id: o001
  type: box
  center: [25.612, 28.581, 5.469]
  size: [2.12, 3.123, 10.938]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [5.406, 16.245]
  radius: 0.412
  height: 10.566
- id: o003
  type: box
  center: [7.463, 22.522, 3.747]
  size: [4.847, 4.909, 7.494]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [15.318, 24.855, 5.576]
  size: [3.41, 3.041, 11.152]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [18.141, 7.428, 5.642]
  size: [3.219, 2.697, 11.284]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [14.848, 13.77, 4.646]
  size: [1.109, 1.755, 9.292]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [28.35, 4.802]
  radius: 1.465
  height: 9.402
- id: o008
  type: box
  center: [23.484, 12.965, 4.523]
  size: [4.095, 4.013, 9.046]
  yaw_deg: 0.0
