# Draw 110007 of family team_size (scenarios/families/team_size.yaml), sweep cell 12.
# Drawn parameters: team_size = 8, targets_per_uav = 0.6667, high_share = 0.5, report_sigma = 1, moving_share = 1, target_speed = 0, n_uavs = 8, n_targets = 5, n_obstacles = 4.
# The same draw on every machine: recon generate FAMILY --draws N.
name: team_size-c12-110007
description: Draw 110007 of family team_size.
arena:
  x: [0.0, 60.0]
  y: [0.0, 60.0]
  z: [0.0, 10.0]
  cell_size: 0.5
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 600}
uavs:
  airframe: airsim_generic
  starts:
  - position: [4.0, 3.0, 0.0]
    yaw_deg: 46.1
  - position: [6.0, 3.0, 0.0]
    yaw_deg: 48.4
  - position: [8.0, 3.0, 0.0]
    yaw_deg: 50.8
  - position: [4.0, 5.0, 0.0]
    yaw_deg: 43.9
  - position: [6.0, 5.0, 0.0]
    yaw_deg: 46.2
  - position: [8.0, 5.0, 0.0]
    yaw_deg: 48.7
  - position: [4.0, 7.0, 0.0]
    yaw_deg: 41.5
  - position: [6.0, 7.0, 0.0]
    yaw_deg: 43.8
  start_jitter: 0.3
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}
obstacles:
- id: b1
  type: box
  center: [20.0, 20.0, 4.0]
  size: [5.0, 5.0, 8.0]
  yaw_deg: 45.0
- id: b2
  type: box
  center: [42.0, 24.0, 4.0]
  size: [8.0, 3.0, 8.0]
  yaw_deg: 0.0
- id: c1
  type: cylinder
  center: [24.0, 40.0]
  radius: 2.0
  height: 9.0
- id: c2
  type: cylinder
  center: [44.0, 46.0]
  radius: 1.5
  height: 9.0
targets:
- id: high00
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [37.729, 30.024, 0.0]
  threat_radius: 3.0
  report: {position: null, sigma: 1.0}
- id: high01
  value_class: high
  value: 10.0
  required_uavs: 2
  position: [2.562, 26.943, 0.0]
  threat_radius: 3.0
  report: {position: null, sigma: 1.0}
- id: low02
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [20.031, 25.46, 0.0]
  threat_radius: 2.0
  report: {position: null, sigma: 1.0}
- id: low03
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [30.491, 37.732, 0.0]
  threat_radius: 2.0
  report: {position: null, sigma: 1.0}
- id: low04
  value_class: low
  value: 1.0
  required_uavs: 1
  position: [16.602, 42.848, 0.0]
  threat_radius: 2.0
  report: {position: null, sigma: 1.0}
