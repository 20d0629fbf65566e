# Draw 22 of family mixed (scenarios/families/mixed.yaml).
# Drawn parameters: arena_size = 48.5871, team_size = 2, target_count = 4, high_share = 0.5, report_sigma = 1.53135, threat_scale = 0.619002, moving_share = 0, target_speed = 0.731434, obstacle_fill = 0.024422, n_uavs = 2, n_targets = 4, n_obstacles = 11.
# The same draw on every machine: recon generate FAMILY --draws N.
name: mixed-00022
description: Draw 22 of family mixed.
arena:
  x: [0.0, 48.5]
  y: [0.0, 48.5]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 400}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.5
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
  position: [9.628, 42.449, 0.0]
  threat_radius: 0.929
  report: {position: null, sigma: 1.531}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [21.39, 36.946, 0.0]
  threat_radius: 0.929
  report: {position: null, sigma: 1.531}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [38.864, 29.228, 0.0]
  threat_radius: 0.619
  report: {position: null, sigma: 1.531}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [41.631, 5.727, 0.0]
  threat_radius: 0.619
  report: {position: null, sigma: 1.531}
obstacles:
- id: o001
  type: cylinder
  center: [25.578, 12.879]
  radius: 1.252
  height: 9.966
- id: o002
  type: box
  center: [19.522, 23.291, 4.514]
  size: [2.424, 1.436, 9.028]
  yaw_deg: 0.0
- id: o003
  type: box
  center: [28.995, 33.285, 3.575]
  size: [2.382, 2.786, 7.15]
  yaw_deg: 0.0
- id: o004
  type: cylinder
  center: [5.337, 15.349]
  radius: 1.334
  height: 9.85
- id: o005
  type: cylinder
  center: [34.22, 32.049]
  radius: 1.175
  height: 11.094
- id: o006
  type: cylinder
  center: [13.797, 31.8]
  radius: 0.835
  height: 11.678
- id: o007
  type: box
  center: [17.08, 2.826, 5.457]
  size: [3.372, 2.18, 10.914]
  yaw_deg: 0.0
- id: o008
  type: cylinder
  center: [4.975, 44.971]
  radius: 1.281
  height: 8.152
- id: o009
  type: cylinder
  center: [4.374, 24.893]
  radius: 0.662
  height: 9.604
- id: o010
  type: box
  center: [28.087, 21.07, 4.889]
  size: [3.29, 4.25, 9.778]
  yaw_deg: 0.0
- id: o011
  type: box
  center: [14.986, 14.218, 4.213]
  size: [3.053, 2.942, 8.426]
  yaw_deg: 0.0
