# Draw 110010 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 56.4316, team_size = 5, target_count = 2, high_share = 0.5, report_sigma = 0.242454, threat_scale = 0.773012, moving_share = 0, target_speed = 0.589292, obstacle_fill = 0.058468, n_uavs = 5, n_targets = 2, n_obstacles = 28.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110010
description: Draw 110010 of family mixed.
arena:
  x: [0.0, 56.5]
  y: [0.0, 56.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [3.0, 4.0, 0.0]
    yaw_deg: 43.8
  - position: [5.0, 4.0, 0.0]
    yaw_deg: 46.2
  - position: [7.0, 4.0, 0.0]
    yaw_deg: 48.8
  - position: [3.0, 6.0, 0.0]
    yaw_deg: 41.4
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
  position: [46.552, 43.134, 0.0]
  threat_radius: 1.16
  report: {position: null, sigma: 0.242}
- id: low01
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [46.72, 53.198, 0.0]
  threat_radius: 0.773
  report: {position: null, sigma: 0.242}
obstacles:
- id: o001
  type: box
  center: [27.864, 23.315, 5.144]
  size: [3.49, 2.566, 10.288]
  yaw_deg: 0.0
- id: o002
  type: box
  center: [2.751, 19.87, 5.231]
  size: [2.285, 3.365, 10.462]
  yaw_deg: 0.0
- id: o003
  type: cylinder
  center: [5.083, 42.46]
  radius: 0.986
  height: 8.356
- id: o004
  type: box
  center: [37.306, 34.094, 5.025]
  size: [4.332, 4.349, 10.05]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [10.984, 33.205]
  radius: 1.337
  height: 8.69
- id: o006
  type: cylinder
  center: [22.076, 10.31]
  radius: 0.464
  height: 8.448
- id: o007
  type: box
  center: [34.77, 13.822, 4.659]
  size: [3.648, 3.927, 9.318]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [36.62, 48.196]
  radius: 1.391
  height: 10.67
- id: o009
  type: box
  center: [44.433, 10.887, 3.652]
  size: [4.284, 1.057, 7.304]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [18.107, 26.898]
  radius: 1.341
  height: 8.88
- id: o011
  type: cylinder
  center: [50.48, 39.84]
  radius: 0.633
  height: 10.542
- id: o012
  type: cylinder
  center: [17.669, 36.508]
  radius: 0.962
  height: 11.722
- id: o013
  type: box
  center: [41.892, 51.094, 4.04]
  size: [4.319, 2.655, 8.08]
  yaw_deg: 0.0
- id: o014
  type: box
  center: [49.554, 2.956, 3.962]
  size: [4.616, 2.581, 7.924]
  yaw_deg: 0.0
- id: o015
  type: cylinder
  center: [17.089, 48.156]
  radius: 1.045
  height: 9.2
- id: o016
  type: box
  center: [46.749, 21.383, 3.63]
  size: [3.422, 3.892, 7.26]
  yaw_deg: 0.0
- id: o017
  type: box
  center: [19.49, 43.26, 5.0]
  size: [3.099, 1.881, 10.0]
  yaw_deg: 0.0
- id: o018
  type: box
  center: [31.99, 6.203, 5.636]
  size: [1.294, 4.344, 11.272]
  yaw_deg: 0.0
- id: o019
  type: cylinder
  center: [10.496, 16.702]
  radius: 0.855
  height: 9.472
- id: o020
  type: cylinder
  center: [10.416, 24.998]
  radius: 0.606
  height: 9.012
- id: o021
  type: cylinder
  center: [29.013, 18.323]
  radius: 0.57
  height: 7.064
- id: o022
  type: box
  center: [11.875, 51.323, 4.887]
  size: [4.303, 1.971, 9.774]
  yaw_deg: 0.0
- id: o023
  type: box
  center: [53.255, 20.077, 5.076]
  size: [2.395, 1.336, 10.152]
  yaw_deg: 0.0
- id: o024
  type: box
  center: [37.4, 22.195, 3.802]
  size: [4.342, 4.246, 7.604]
  yaw_deg: 0.0
- id: o025
  type: box
  center: [53.35, 43.182, 5.798]
  size: [1.924, 2.782, 11.596]
  yaw_deg: 0.0
- id: o026
  type: box
  center: [11.975, 44.506, 4.806]
  size: [1.188, 1.159, 9.612]
  yaw_deg: 0.0
- id: o027
  type: box
  center: [30.073, 30.256, 5.297]
  size: [4.438, 1.539, 10.594]
  yaw_deg: 0.0
- id: o028
  type: box
  center: [24.218, 52.175, 5.38]
  size: [1.982, 4.632, 10.76]
  yaw_deg: 0.0
