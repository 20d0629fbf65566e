# Draw 110007 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 32.0165, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 2.98115, threat_scale = 1.05978, moving_share = 0, target_speed = 0.477914, obstacle_fill = 0.048381, n_uavs = 5, n_targets = 2, n_obstacles = 8.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110007
description: Draw 110007 of family mixed.
arena:
  x: [0.0, 32.0]
  y: [0.0, 32.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 42.7
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 47.5
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 53.1
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 37.6
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 42.3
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
  position: [18.097, 5.784, 0.0]
  threat_radius: 1.59
  report: {position: null, sigma: 2.981}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [22.262, 28.361, 0.0]
  threat_radius: 1.06
  report: {position: null, sigma: 2.981}
obstacles:
- id: o001
  type: box
  center: [25.147, 4.226, 4.867]
  size: [1.706, 2.875, 9.734]
  yaw_deg: 0.0
- id: o002
  type: cylinder
  center: [15.186, 17.864]
  radius: 1.488
  height: 7.798
- id: o003
  type: cylinder
  center: [2.831, 30.284]
  radius: 1.149
  height: 10.65
- id: o004
  type: box
  center: [27.235, 9.469, 4.852]
  size: [2.192, 2.593, 9.704]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [21.242, 25.037]
  radius: 0.442
  height: 11.556
- id: o006
  type: cylinder
  center: [14.088, 8.846]
  radius: 1.479
  height: 7.17
- id: o007
  type: box
  center: [25.326, 22.239, 4.883]
  size: [1.951, 1.279, 9.766]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [7.41, 25.317, 5.44]
  size: [4.551, 4.999, 10.88]
  yaw_deg: 0.0
