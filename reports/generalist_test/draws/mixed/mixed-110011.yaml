# Draw 110011 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 57.6173, team_size = 2, target_count = 3, high_share = 0.5, report_sigma = 0.482534, threat_scale = 0.763416, moving_share = 0, target_speed = 0.365164, obstacle_fill = 0.057378, n_uavs = 2, n_targets = 3, n_obstacles = 44.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-110011
description: Draw 110011 of family mixed.
arena:
  x: [0.0, 57.5]
  y: [0.0, 57.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.8
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.2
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
  position: [13.141, 13.818, 0.0]
  threat_radius: 1.145
  report: {position: null, sigma: 0.483}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [28.02, 31.114, 0.0]
  threat_radius: 1.145
  report: {position: null, sigma: 0.483}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [25.641, 36.5, 0.0]
  threat_radius: 0.763
  report: {position: null, sigma: 0.483}
obstacles:
- id: o001
  type: cylinder
  center: [6.461, 37.729]
  radius: 1.428
  height: 10.018
- id: o002
  type: cylinder
  center: [4.188, 55.551]
  radius: 0.554
  height: 8.408
- id: o003
  type: cylinder
  center: [9.782, 52.248]
  radius: 1.085
  height: 10.87
- id: o004
  type: box
  center: [4.65, 25.294, 4.626]
  size: [2.554, 1.787, 9.252]
  yaw_deg: 0.0
- id: o005
  type: cylinder
  center: [19.123, 21.035]
  radius: 0.533
  height: 8.284
- id: o006
  type: cylinder
  center: [6.255, 32.452]
  radius: 1.492
  height: 9.974
- id: o007
  type: box
  center: [15.042, 44.453, 4.258]
  size: [2.606, 2.91, 8.516]
  yaw_deg: 0.0
- id: o008
  type: box
  center: [22.782, 43.391, 4.006]
  size: [3.627, 1.537, 8.012]
  yaw_deg: 0.0
- id: o009
  type: box
  center: [35.548, 28.093, 5.173]
  size: [1.29, 3.671, 10.346]
  yaw_deg: 0.0
- id: o010
  type: cylinder
  center: [36.685, 7.064]
  radius: 1.217
  height: 8.376
- id: o011
  type: cylinder
  center: [1.444, 18.223]
  radius: 1.128
  height: 7.976
- id: o012
  type: box
  center: [35.611, 12.344, 4.974]
  size: [3.221, 1.828, 9.948]
  yaw_deg: 0.0
- id: o013
  type: cylinder
  center: [29.421, 44.916]
  radius: 1.315
  height: 10.802
- id: o014
  type: box
  center: [42.388, 23.813, 5.172]
  size: [3.316, 1.849, 10.344]
  yaw_deg: 0.0
- id: o015
  type: cylinder
  center: [12.814, 28.857]
  radius: 0.462
  height: 8.998
- id: o016
  type: cylinder
  center: [40.538, 5.109]
  radius: 0.694
  height: 8.252
- id: o017
  type: cylinder
  center: [18.89, 25.29]
  radius: 1.139
  height: 7.67
- id: o018
  type: box
  center: [24.982, 16.971, 4.967]
  size: [1.11, 4.702, 9.934]
  yaw_deg: 0.0
- id: o019
  type: box
  center: [41.318, 41.825, 4.731]
  size: [1.289, 3.676, 9.462]
  yaw_deg: 0.0
- id: o020
  type: cylinder
  center: [45.937, 15.617]
  radius: 1.364
  height: 8.084
- id: o021
  type: cylinder
  center: [44.743, 55.796]
  radius: 0.589
  height: 11.974
- id: o022
  type: cylinder
  center: [56.366, 36.894]
  radius: 1.009
  height: 7.264
- id: o023
  type: box
  center: [41.726, 12.272, 5.848]
  size: [1.218, 2.208, 11.696]
  yaw_deg: 0.0
- id: o024
  type: cylinder
  center: [56.21, 17.352]
  radius: 1.223
  height: 9.03
- id: o025
  type: cylinder
  center: [22.732, 52.557]
  radius: 0.598
  height: 9.998
- id: o026
  type: cylinder
  center: [45.246, 36.033]
  radius: 1.378
  height: 9.792
- id: o027
  type: cylinder
  center: [16.677, 29.897]
  radius: 0.617
  height: 7.948
- id: o028
  type: box
  center: [47.735, 6.878, 5.395]
  size: [4.023, 1.673, 10.79]
  yaw_deg: 0.0
- id: o029
  type: box
  center: [53.272, 23.62, 5.665]
  size: [3.447, 4.564, 11.33]
  yaw_deg: 0.0
- id: o030
  type: cylinder
  center: [29.266, 8.068]
  radius: 0.551
  height: 10.578
- id: o031
  type: box
  center: [39.211, 55.34, 5.006]
  size: [1.453, 1.554, 10.012]
  yaw_deg: 0.0
- id: o032
  type: box
  center: [1.932, 47.496, 3.587]
  size: [1.013, 1.248, 7.174]
  yaw_deg: 0.0
- id: o033
  type: cylinder
  center: [45.417, 51.061]
  radius: 1.035
  height: 9.486
- id: o034
  type: cylinder
  center: [9.376, 47.234]
  radius: 1.042
  height: 8.24
- id: o035
  type: cylinder
  center: [34.66, 41.324]
  radius: 0.523
  height: 8.738
- id: o036
  type: box
  center: [52.755, 43.341, 4.009]
  size: [3.947, 4.473, 8.018]
  yaw_deg: 0.0
- id: o037
  type: box
  center: [33.257, 53.117, 5.021]
  size: [2.126, 4.445, 10.042]
  yaw_deg: 0.0
- id: o038
  type: cylinder
  center: [37.758, 1.629]
  radius: 0.846
  height: 9.928
- id: o039
  type: cylinder
  center: [19.431, 37.705]
  radius: 0.976
  height: 11.866
- id: o040
  type: cylinder
  center: [55.97, 29.654]
  radius: 0.638
  height: 11.572
- id: o041
  type: box
  center: [45.662, 46.074, 5.857]
  size: [2.862, 1.214, 11.714]
  yaw_deg: 0.0
- id: o042
  type: cylinder
  center: [9.738, 24.072]
  radius: 0.773
  height: 11.81
- id: o043
  type: cylinder
  center: [17.568, 13.964]
  radius: 1.006
  height: 8.254
- id: o044
  type: box
  center: [19.513, 2.832, 4.708]
  size: [4.834, 2.875, 9.416]
  yaw_deg: 0.0
