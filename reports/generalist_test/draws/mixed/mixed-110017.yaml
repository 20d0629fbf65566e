# Draw 110017 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 21.7063, team_size = 6, target_count = 1, high_share = 0.5, report_sigma = 2.72592, threat_scale = 0.912395, moving_share = 0, target_speed = 0.973273, obstacle_fill = 0.025585, n_uavs = 6, n_targets = 1, n_obstacles = 4.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110017
description: Draw 110017 of family mixed.
arena:
  x: [0.0, 21.5]
  y: [0.0, 21.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 41.1
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 49.6
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 60.9
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 31.5
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 39.6
  - position: [7.0, 6.0, 0.0]
    yaw_deg: 51.7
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
  position: [17.182, 17.425, 0.0]
  threat_radius: 1.369
  report: {position: null, sigma: 2.726}
obstacles:
- id: o001
  type: cylinder
  center: [20.018, 11.894]
  radius: 1.278
  height: 8.19
- id: o002
  type: cylinder
  center: [19.939, 18.532]
  radius: 0.469
  height: 11.262
- id: o003
  type: cylinder
  center: [10.485, 15.633]
  radius: 1.023
  height: 8.904
- id: o004
  type: box
  center: [17.41, 3.255, 3.762]
  size: [3.657, 4.301, 7.524]
  yaw_deg: 0.0
