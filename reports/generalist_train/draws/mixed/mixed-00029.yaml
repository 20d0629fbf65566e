# Draw 29 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 21.4128, team_size = 4, target_count = 3, high_share = 0.5, report_sigma = 2.70643, threat_scale = 1.61678, moving_share = 0, target_speed = 0.926207, obstacle_fill = 0.041474, n_uavs = 4, n_targets = 3, n_obstacles = 4.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00029
description: Draw 29 of family mixed.
arena:
  x: [0.0, 21.5]
  y: [0.0, 21.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 54.9
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 35.1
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
  position: [10.093, 14.58, 0.0]
  threat_radius: 2.425
  report: {position: null, sigma: 2.706}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [15.127, 5.983, 0.0]
  threat_radius: 2.425
  report: {position: null, sigma: 2.706}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [17.78, 19.274, 0.0]
  threat_radius: 1.617
  report: {position: null, sigma: 2.706}
obstacles:
- id: o001
  type: box
  center: [3.985, 16.558, 5.192]
  size: [1.072, 3.0, 10.384]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [19.062, 8.956, 5.258]
  size: [1.857, 1.874, 10.516]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [14.843, 14.983, 5.178]
  size: [1.506, 4.995, 10.356]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [9.493, 19.478]
  radius: 1.27
  height: 9.634
