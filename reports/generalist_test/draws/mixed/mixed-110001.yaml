# Draw 110001 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 47.3171, team_size = 3, target_count = 3, high_share = 0.5, report_sigma = 2.26228, threat_scale = 0.614337, moving_share = 0, target_speed = 0.09152, obstacle_fill = 0.030522, n_uavs = 3, n_targets = 3, n_obstacles = 10.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110001
description: Draw 110001 of family mixed.
arena:
  x: [0.0, 47.5]
  y: [0.0, 47.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 48.1
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 41.9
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
  position: [11.305, 25.225, 0.0]
  threat_radius: 0.922
  report: {position: null, sigma: 2.262}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [32.772, 12.986, 0.0]
  threat_radius: 0.922
  report: {position: null, sigma: 2.262}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [15.613, 35.108, 0.0]
  threat_radius: 0.614
  report: {position: null, sigma: 2.262}
obstacles:
- id: o001
  type: box
  center: [18.258, 24.154, 4.7]
  size: [3.957, 3.778, 9.4]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [13.755, 43.68, 3.599]
  size: [2.858, 4.31, 7.198]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [7.568, 32.576, 5.464]
  size: [2.121, 4.835, 10.928]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [31.299, 42.42, 5.685]
  size: [4.606, 1.324, 11.37]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [1.668, 26.46]
  radius: 1.389
  height: 10.822
- id: o006
  type: box
  center: [16.873, 16.524, 4.693]
  size: [3.408, 2.549, 9.386]
  yaw_deg: 0.0
- id: o007
  type: cylinder
  center: [25.467, 45.257]
  radius: 0.572
  height: 11.546
- id: o008
  type: cylinder
  center: [10.241, 15.519]
  radius: 0.76
  height: 11.55
- id: o009
  type: cylinder
  center: [37.797, 23.544]
  radius: 0.831
  height: 11.292
- id: o010
  type: cylinder
  center: [33.452, 30.88]
  radius: 1.427
  height: 11.788
