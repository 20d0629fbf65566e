# A deliberately small scenario for fast tests: 2 UAVs, 1 low-value target 10 m away,
# 1 obstacle, 60 decision steps (6 s). Sections not written here (reward, env, assignment)
# take the schema defaults, which are the paper's values (see scenarios/paper.yaml).
name: tiny
description: Fast-test world, 20 m × 20 m, 2 UAVs, 1 target, 1 cylinder, 6 s episodes.

arena:
  x: [0.0, 20.0]
  y: [0.0, 20.0]
  z: [0.0, 8.0]        # low ceiling: 3 m above cruise is enough for a small world.
  cell_size: 0.5       # as in the paper scenario: 40 × 40 cells.

timing:
  physics_dt: 0.005
  sensor_dt: 0.05
  decision_dt: 0.1
  log_dt: 0.05
  max_steps: 60        # 6 s: 30 m of cruise, enough to reach the target and look around it.

uavs:
  airframe: airsim_generic
  starts:
    - {position: [2.0, 2.0, 0.0], yaw_deg: 45.0}
    - {position: [4.0, 2.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3    # ±0.3 m per axis and seed, so that seeds differ for a deterministic method.
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - id: car
    value_class: low
    value: 1.0
    position: [11.0, 9.0, 0.0]      # ~10.5 m from the start: 2 s of cruise.
    threat_radius: 1.0
    report: {position: null, sigma: 0.5}

obstacles:
  # One pole beside the straight line to the target, so the range sensors see something.
  - {id: pole, type: cylinder, center: [7.0, 4.0], radius: 0.5, height: 7.0}
