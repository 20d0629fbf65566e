# Open field: no obstacles, 2 UAVs, 1 high-value target. Isolates search and assignment
# from obstacle avoidance. Sections not written here (reward, env, assignment) take the
# schema defaults, which are the paper's values (see scenarios/paper.yaml).
name: open_field
description: 40 m × 40 m without obstacles; 2 UAVs must both observe one high-value target.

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
  max_steps: 300       # 30 s: the target is 32 m away (6.4 s), the rest is for area search.

uavs:
  airframe: airsim_generic
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3    # ±0.3 m per axis and seed, so that seeds differ for a deterministic method.
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - id: post
    value_class: high       # needs both UAVs (required_uavs defaults to 2 for high value).
    value: 10.0
    position: [25.0, 26.0, 0.0]
    threat_radius: 3.0
    report: {position: null, sigma: 1.0}

obstacles: []
