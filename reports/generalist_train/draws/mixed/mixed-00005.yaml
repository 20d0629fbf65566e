# Draw 5 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 56.0708, team_size = 3, target_count = 2, high_share = 0.5, report_sigma = 1.60728, threat_scale = 1.20434, moving_share = 0.5, target_speed = 0.155464, obstacle_fill = 0.062826, n_uavs = 3, n_targets = 2, n_obstacles = 33.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00005
description: Draw 5 of family mixed.
arena:
  x: [0.0, 56.0]
  y: [0.0, 56.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 4.0, 0.0]
    yaw_deg: 45.0
  - position: [6.0, 4.0, 0.0]
    yaw_deg: 47.5
  - position: [4.0, 6.0, 0.0]
    yaw_deg: 42.5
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
  position: [49.839, 26.11, 0.0]
  threat_radius: 1.807
  report: {position: null, sigma: 1.607}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [13.711, 18.168, 0.0]
  threat_radius: 1.204
  report: {position: null, sigma: 1.607, motion_known: false}
  motion:
    type: waypoints
    points:
    - [15.898, 23.755, 0.0]
    - [18.347, 29.233, 0.0]
    speed: 0.155
    loop: true
obstacles:
- id: o001
  type: box
  center: [47.093, 11.825, 4.939]
  size: [3.721, 2.782, 9.878]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [27.658, 39.898, 4.713]
  size: [3.341, 1.1, 9.426]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [50.813, 36.532, 5.508]
  size: [3.628, 1.261, 11.016]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [9.516, 33.929]
  radius: 1.212
  height: 9.268
- id: o005
  type: box
  center: [5.472, 45.269, 4.984]
  size: [2.532, 3.684, 9.968]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [32.115, 1.105]
  radius: 0.805
  height: 8.438
- id: o007
  type: cylinder
  center: [15.016, 30.756]
  radius: 0.615
  height: 8.692
- id: o008
  type: box
  center: [37.222, 32.761, 4.969]
  size: [1.543, 4.006, 9.938]
  yaw_deg: 0.0
- id: o009
  type: cylinder
  center: [51.093, 29.062]
  radius: 0.765
  height: 10.004
- id: o010
  type: box
  center: [26.851, 46.255, 5.703]
  size: [4.775, 1.552, 11.406]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [27.538, 23.651, 3.668]
  size: [3.915, 4.937, 7.336]
  yaw_deg: 0.0
- id: o012
  type: box
  center: [37.821, 7.417, 5.838]
  size: [1.045, 2.951, 11.676]
  yaw_deg: 0.0
- id: o013
  type: box
  center: [39.513, 22.364, 4.054]
  size: [4.376, 1.434, 8.108]
  yaw_deg: 0.0
- id: o014
  type: cylinder
  center: [12.012, 53.854]
  radius: 0.72
  height: 10.392
- id: o015
  type: box
  center: [19.056, 35.291, 4.911]
  size: [4.226, 4.256, 9.822]
  yaw_deg: 0.0
- id: o016
  type: cylinder
  center: [29.073, 5.501]
  radius: 1.278
  height: 11.94
- id: o017
  type: box
  center: [17.72, 5.543, 4.53]
  size: [1.713, 1.538, 9.06]
  yaw_deg: 0.0
- id: o018
  type: box
  center: [40.497, 41.198, 5.205]
  size: [1.947, 2.921, 10.41]
  yaw_deg: 0.0
- id: o019
  type: box
  center: [51.256, 3.311, 4.086]
  size: [4.982, 1.316, 8.172]
  yaw_deg: 0.0
- id: o020
  type: box
  center: [30.138, 30.402, 5.41]
  size: [2.415, 2.037, 10.82]
  yaw_deg: 0.0
- id: o021
  type: box
  center: [17.45, 14.871, 4.928]
  size: [1.859, 4.09, 9.856]
  yaw_deg: 0.0
- id: o022
  type: box
  center: [3.782, 34.504, 5.446]
  size: [3.582, 1.045, 10.892]
  yaw_deg: 0.0
- id: o023
  type: box
  center: [45.856, 51.824, 4.027]
  size: [2.02, 2.941, 8.054]
  yaw_deg: 0.0
- id: o024
  type: box
  center: [15.516, 43.449, 3.975]
  size: [2.205, 4.105, 7.95]
  yaw_deg: 0.0
- id: o025
  type: cylinder
  center: [21.635, 53.489]
  radius: 0.909
  height: 9.634
- id: o026
  type: cylinder
  center: [15.274, 9.771]
  radius: 1.151
  height: 8.89
- id: o027
  type: box
  center: [52.804, 21.142, 4.884]
  size: [1.88, 4.756, 9.768]
  yaw_deg: 0.0
- id: o028
  type: box
  center: [43.284, 34.047, 5.908]
  size: [1.941, 2.608, 11.816]
  yaw_deg: 0.0
- id: o029
  type: box
  center: [6.133, 26.971, 5.243]
  size: [3.719, 4.497, 10.486]
  yaw_deg: 0.0
- id: o030
  type: cylinder
  center: [21.66, 3.4]
  radius: 0.742
  height: 8.094
- id: o031
  type: cylinder
  center: [28.305, 51.878]
  radius: 0.731
  height: 10.616
- id: o032
  type: cylinder
  center: [32.385, 47.725]
  radius: 0.824
  height: 11.976
- id: o033
  type: cylinder
  center: [1.555, 49.997]
  radius: 1.122
  height: 8.708
