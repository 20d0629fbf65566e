# Draw 18 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 54.7069, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 0.705725, threat_scale = 1.88926, moving_share = 0, target_speed = 0.817383, obstacle_fill = 0.007598, n_uavs = 2, n_targets = 4, n_obstacles = 7.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00018
description: Draw 18 of family mixed.
arena:
  x: [0.0, 54.5]
  y: [0.0, 54.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.7
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.3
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
  position: [26.358, 29.693, 0.0]
  threat_radius: 2.834
  report: {position: null, sigma: 0.706}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [13.869, 28.01, 0.0]
  threat_radius: 2.834
  report: {position: null, sigma: 0.706}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [11.895, 14.824, 0.0]
  threat_radius: 1.889
  report: {position: null, sigma: 0.706}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [21.689, 15.256, 0.0]
  threat_radius: 1.889
  report: {position: null, sigma: 0.706}
obstacles:
- id: o001
  type: cylinder
  center: [34.369, 22.955]
  radius: 1.407
  height: 9.256
- id: o002
  type: cylinder
  center: [53.002, 19.395]
  radius: 1.208
  height: 7.146
- id: o003
  type: box
  center: [25.603, 51.668, 4.616]
  size: [1.01, 3.335, 9.232]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [9.177, 24.461]
  radius: 1.063
  height: 8.754
- id: o005
  type: cylinder
  center: [43.659, 48.888]
  radius: 0.536
  height: 8.992
- id: o006
  type: cylinder
  center: [17.268, 20.317]
  radius: 0.914
  height: 10.77
- id: o007
  type: box
  center: [49.578, 39.854, 3.596]
  size: [3.807, 1.993, 7.192]
  yaw_deg: 0.0
