# Draw 21 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 49.6576, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 0.836595, threat_scale = 1.96404, moving_share = 0, target_speed = 0.701632, obstacle_fill = 0.028663, n_uavs = 2, n_targets = 4, n_obstacles = 12.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00021
description: Draw 21 of family mixed.
arena:
  x: [0.0, 49.5]
  y: [0.0, 49.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.6
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.5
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
  position: [8.523, 36.472, 0.0]
  threat_radius: 2.946
  report: {position: null, sigma: 0.837}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [18.873, 6.728, 0.0]
  threat_radius: 2.946
  report: {position: null, sigma: 0.837}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [29.82, 10.055, 0.0]
  threat_radius: 1.964
  report: {position: null, sigma: 0.837}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [44.341, 22.207, 0.0]
  threat_radius: 1.964
  report: {position: null, sigma: 0.837}
obstacles:
- id: o001
  type: cylinder
  center: [26.309, 28.786]
  radius: 0.896
  height: 7.038
- id: o002
  type: box
  center: [41.13, 46.139, 5.138]
  size: [4.78, 3.483, 10.276]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [10.064, 41.372, 5.859]
  size: [3.42, 3.988, 11.718]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [29.667, 31.839]
  radius: 0.854
  height: 11.954
- id: o005
  type: box
  center: [21.789, 16.373, 4.623]
  size: [3.77, 4.882, 9.246]
  yaw_deg: 0.0
- id: o006
  type: cylinder
  center: [8.402, 18.492]
  radius: 1.022
  height: 9.636
- id: o007
  type: box
  center: [18.569, 27.257, 4.448]
  size: [1.058, 3.997, 8.896]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [10.412, 12.332]
  radius: 0.643
  height: 10.648
- id: o009
  type: cylinder
  center: [38.417, 10.932]
  radius: 0.492
  height: 8.42
- id: o010
  type: box
  center: [46.93, 26.95, 5.208]
  size: [4.169, 1.392, 10.416]
  yaw_deg: 0.0
- id: o011
  type: cylinder
  center: [33.144, 21.603]
  radius: 0.551
  height: 7.022
- id: o012
  type: box
  center: [17.933, 35.987, 4.288]
  size: [3.309, 2.336, 8.576]
  yaw_deg: 0.0
