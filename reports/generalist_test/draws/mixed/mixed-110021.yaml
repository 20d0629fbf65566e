# Draw 110021 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 53.1662, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 0.354366, threat_scale = 1.70747, moving_share = 0, target_speed = 0.213773, obstacle_fill = 0.054799, n_uavs = 5, n_targets = 2, n_obstacles = 23.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110021
description: Draw 110021 of family mixed.
arena:
  x: [0.0, 53.0]
  y: [0.0, 53.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.8
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.3
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 49.1
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.1
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.6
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
  position: [3.116, 27.312, 0.0]
  threat_radius: 2.561
  report: {position: null, sigma: 0.354}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [8.712, 20.49, 0.0]
  threat_radius: 1.707
  report: {position: null, sigma: 0.354}
obstacles:
- id: o001
  type: cylinder
  center: [36.649, 44.97]
  radius: 1.354
  height: 7.314
- id: o002
  type: box
  center: [11.26, 27.853, 4.979]
  size: [4.696, 4.203, 9.958]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [39.583, 17.817, 4.577]
  size: [4.111, 1.274, 9.154]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [26.347, 8.051]
  radius: 1.403
  height: 8.498
- id: o005
  type: cylinder
  center: [21.079, 19.153]
  radius: 0.844
  height: 11.27
- id: o006
  type: box
  center: [50.271, 27.574, 5.178]
  size: [4.245, 1.552, 10.356]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [40.043, 33.741]
  radius: 1.475
  height: 10.066
- id: o008
  type: cylinder
  center: [42.567, 29.605]
  radius: 1.124
  height: 8.806
- id: o009
  type: box
  center: [24.889, 29.207, 5.216]
  size: [3.977, 1.202, 10.432]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [35.412, 32.951]
  radius: 0.406
  height: 9.236
- id: o011
  type: box
  center: [29.535, 44.037, 5.094]
  size: [4.524, 4.957, 10.188]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [4.304, 40.331, 4.527]
  size: [3.347, 1.514, 9.054]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [14.088, 12.884, 4.85]
  size: [2.449, 1.15, 9.7]
  yaw_deg: 0.0
- id: o014
  type: cylinder
  center: [4.982, 31.815]
  radius: 1.192
  height: 9.062
- id: o015
  type: box
  center: [47.725, 11.567, 5.613]
  size: [4.008, 3.976, 11.226]
  yaw_deg: 0.0
- id: o016
  type: box
  center: [3.312, 46.27, 5.135]
  size: [1.667, 3.612, 10.27]
  yaw_deg: 0.0
- id: o017
  type: cylinder
  center: [14.719, 39.272]
  radius: 0.871
  height: 7.856
- id: o018
  type: cylinder
  center: [15.731, 20.655]
  radius: 1.184
  height: 10.384
- id: o019
  type: cylinder
  center: [8.669, 38.493]
  radius: 0.671
  height: 9.824
- id: o020
  type: cylinder
  center: [29.297, 5.007]
  radius: 0.786
  height: 8.938
- id: o021
  type: cylinder
  center: [42.313, 7.245]
  radius: 1.441
  height: 7.59
- id: o022
  type: box
  center: [23.107, 39.763, 5.58]
  size: [1.721, 2.897, 11.16]
  yaw_deg: 0.0
- id: o023
  type: box
  center: [47.818, 47.84, 3.528]
  size: [4.973, 4.735, 7.056]
  yaw_deg: 0.0
