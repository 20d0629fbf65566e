# Draw 110005 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 31.34, team_size = 3, target_count = 4, high_share = 0.5, report_sigma = 1.36159, threat_scale = 1.732, moving_share = 0, target_speed = 0.328059, obstacle_fill = 0.040195, n_uavs = 3, n_targets = 4, n_obstacles = 6.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110005
description: Draw 110005 of family mixed.
arena:
  x: [0.0, 31.5]
  y: [0.0, 31.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 50.3
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 39.7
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
  position: [10.049, 20.195, 0.0]
  threat_radius: 2.598
  report: {position: null, sigma: 1.362}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [16.056, 26.245, 0.0]
  threat_radius: 2.598
  report: {position: null, sigma: 1.362}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [24.724, 16.095, 0.0]
  threat_radius: 1.732
  report: {position: null, sigma: 1.362}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [27.348, 2.725, 0.0]
  threat_radius: 1.732
  report: {position: null, sigma: 1.362}
obstacles:
- id: o001
  type: cylinder
  center: [18.284, 9.162]
  radius: 0.679
  height: 8.224
- id: o002
  type: cylinder
  center: [10.576, 28.78]
  radius: 0.82
  height: 11.644
- id: o003
  type: box
  center: [14.349, 2.423, 5.731]
  size: [4.081, 1.768, 11.462]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [8.585, 24.907]
  radius: 1.17
  height: 10.86
- id: o005
  type: box
  center: [11.631, 14.531, 3.672]
  size: [2.979, 4.674, 7.344]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [28.156, 24.394, 5.866]
  size: [4.567, 3.733, 11.732]
  yaw_deg: 0.0
