# Draw 10 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 53.8043, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 1.60709, threat_scale = 1.44259, moving_share = 0, target_speed = 0.941214, obstacle_fill = 0.040897, n_uavs = 5, n_targets = 2, n_obstacles = 20.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00010
description: Draw 10 of family mixed.
arena:
  x: [0.0, 54.0]
  y: [0.0, 54.0]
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
    yaw_deg: 49.0
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.2
  - position: [5.0, 6.0, 0.0]
    yaw_deg: 43.7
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
  position: [25.943, 38.974, 0.0]
  threat_radius: 2.164
  report: {position: null, sigma: 1.607}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [51.913, 47.511, 0.0]
  threat_radius: 1.443
  report: {position: null, sigma: 1.607}
obstacles:
- id: o001
  type: box
  center: [19.065, 14.078, 4.405]
  size: [3.372, 1.572, 8.81]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [22.88, 32.601, 4.165]
  size: [3.041, 2.614, 8.33]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [15.184, 36.294, 4.813]
  size: [4.946, 2.316, 9.626]
  yaw_deg: 0.0
- id: o004
  type: box
  center: [3.116, 18.314, 4.922]
  size: [3.311, 3.997, 9.844]
  yaw_deg: 0.0
- id: o005
  type: box
  center: [31.385, 49.025, 5.368]
  size: [3.248, 3.251, 10.736]
  yaw_deg: 0.0
- id: o006
  type: box
  center: [40.471, 48.656, 5.084]
  size: [1.595, 4.36, 10.168]
  yaw_deg: 0.0
- id: o007
  type: box
  center: [45.943, 41.39, 5.803]
  size: [4.206, 3.647, 11.606]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [26.03, 6.298]
  radius: 0.787
  height: 9.614
- id: o009
  type: box
  center: [10.24, 40.158, 4.006]
  size: [2.298, 1.849, 8.012]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [33.781, 11.159]
  radius: 0.453
  height: 10.196
- id: o011
  type: cylinder
  center: [21.043, 40.829]
  radius: 1.415
  height: 11.468
- id: o012
  type: box
  center: [19.895, 48.825, 4.709]
  size: [1.837, 1.673, 9.418]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [13.389, 49.131, 3.697]
  size: [1.212, 3.016, 7.394]
  yaw_deg: 0.0
- id: o014
  type: cylinder
  center: [51.089, 15.703]
  radius: 0.994
  height: 10.342
- id: o015
  type: cylinder
  center: [45.374, 35.271]
  radius: 0.832
  height: 11.504
- id: o016
  type: cylinder
  center: [4.92, 36.355]
  radius: 1.492
  height: 8.342
- id: o017
  type: box
  center: [45.485, 25.614, 4.225]
  size: [4.433, 1.534, 8.45]
  yaw_deg: 0.0
- id: o018
  type: box
  center: [35.179, 23.602, 5.779]
  size: [3.211, 1.004, 11.558]
  yaw_deg: 0.0
- id: o019
  type: cylinder
  center: [30.546, 41.35]
  radius: 1.065
  height: 9.37
- id: o020
  type: cylinder
  center: [13.38, 13.903]
  radius: 1.48
  height: 11.376
