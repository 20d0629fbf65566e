# Threat-heavy: three targets with large counter-reconnaissance zones (6-8 m radius) that
# overlap near the high-value target, so every approach crosses some threat. Tests how
# methods trade exposure (reward.target_proximity_penalty, the exposure metric) against
# detection. Sections not written here (reward, env, assignment) take the schema defaults.
name: threat_heavy
description: 40 m × 40 m, 3 UAVs, 3 targets whose 6-8 m threat zones overlap; 2 obstacles.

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
  max_steps: 400

uavs:
  airframe: airsim_generic
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 5.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3    # ±0.3 m per axis and seed, so that seeds differ for a deterministic method.
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - id: sam_site
    value_class: high
    value: 10.0
    position: [28.0, 28.0, 0.0]
    threat_radius: 8.0               # 8 m: the last 1.6 s of any approach is exposed.
    report: {position: null, sigma: 1.0}
  - id: radar
    value_class: low
    value: 2.0
    position: [32.0, 16.0, 0.0]      # 12.6 m from sam_site: the zones overlap by 1.4 m.
    threat_radius: 6.0
    report: {position: null, sigma: 1.0}
  - id: patrol_car
    value_class: low
    value: 1.0
    position: [14.0, 32.0, 0.0]      # 14.6 m from sam_site: a 0.6 m corridor between zones.
    threat_radius: 6.0
    report: {position: null, sigma: 1.0}

obstacles:
  - {id: b1, type: box, center: [18.0, 18.0, 4.0], size: [4.0, 4.0, 8.0], yaw_deg: 30.0}
  - {id: c1, type: cylinder, center: [24.0, 8.0], radius: 1.5, height: 8.0}
