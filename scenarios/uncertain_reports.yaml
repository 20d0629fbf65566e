# Uncertain reports: the ground reports are poor (sigma 5-8 m) and drawn anew for every seed
# (report.position null → N(true position, sigma²) per horizontal axis, clipped to the arena).
# A method that flies straight to the report usually misses the 0.7 m footprint; it has to
# search around it. Longer episodes (50 s) leave time for that search. Sections not written
# here (reward, env, assignment) take the schema defaults (the paper's values).
name: uncertain_reports
description: 40 m × 40 m, 3 UAVs, 3 targets whose reports are drawn per seed with sigma 5-8 m.

arena:
  x: [0.0, 40.0]
  y: [0.0, 40.0]
  z: [0.0, 10.0]
  cell_size: 0.5

timing:
  physics_dt: 0.005
  sensor_dt: 0.05
  decision_dt: 0.1
  log_dt: 0.05
  max_steps: 500

uavs:
  airframe: airsim_generic
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 5.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3                  # per-seed take-off variation (±0.3 m per axis).
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.05}   # 5 cm range noise.

targets:
  - id: depot
    value_class: high
    value: 10.0
    position: [28.0, 30.0, 0.0]
    threat_radius: 3.0
    report: {position: null, sigma: 5.0}
  - id: truck
    value_class: low
    value: 1.0
    position: [32.0, 12.0, 0.0]
    threat_radius: 2.0
    report: {position: null, sigma: 6.0}
  - id: bike
    value_class: low
    value: 1.0
    position: [12.0, 34.0, 0.0]
    threat_radius: 1.0
    report: {position: null, sigma: 8.0}

obstacles:
  - {id: b1, type: box, center: [16.0, 18.0, 4.0], size: [4.0, 4.0, 8.0], yaw_deg: 20.0}
  - {id: c1, type: cylinder, center: [22.0, 8.0], radius: 1.5, height: 8.0}
