# Draw 13 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 43.2688, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 2.88283, threat_scale = 1.10329, moving_share = 0, target_speed = 0.20328, obstacle_fill = 0.039812, n_uavs = 2, n_targets = 4, n_obstacles = 11.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00013
description: Draw 13 of family mixed.
arena:
  x: [0.0, 43.5]
  y: [0.0, 43.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.3
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.8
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
  position: [11.922, 34.639, 0.0]
  threat_radius: 1.655
  report: {position: null, sigma: 2.883}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [15.462, 21.805, 0.0]
  threat_radius: 1.655
  report: {position: null, sigma: 2.883}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [3.762, 16.139, 0.0]
  threat_radius: 1.103
  report: {position: null, sigma: 2.883}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [14.855, 32.881, 0.0]
  threat_radius: 1.103
  report: {position: null, sigma: 2.883}
obstacles:
- id: o001
  type: cylinder
  center: [13.493, 2.01]
  radius: 0.616
  height: 8.984
- id: o002
  type: box
  center: [25.252, 34.157, 5.149]
  size: [2.766, 4.681, 10.298]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [11.788, 20.437]
  radius: 0.938
  height: 8.33
- id: o004
  type: box
  center: [19.1, 40.606, 3.608]
  size: [2.053, 1.972, 7.216]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [38.429, 36.785, 4.021]
  size: [2.629, 1.096, 8.042]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [34.588, 18.659]
  radius: 0.889
  height: 11.754
- id: o007
  type: cylinder
  center: [28.07, 21.52]
  radius: 1.013
  height: 10.34
- id: o008
  type: box
  center: [4.734, 33.515, 5.09]
  size: [2.688, 4.95, 10.18]
  yaw_deg: 0.0
- id: o009
  type: box
  center: [25.821, 1.401, 3.914]
  size: [2.598, 1.005, 7.828]
  yaw_deg: 0.0
- id: o010
  type: box
  center: [20.066, 7.3, 3.988]
  size: [4.681, 4.835, 7.976]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [25.967, 13.485, 4.774]
  size: [4.19, 2.633, 9.548]
  yaw_deg: 0.0
