# Swarm: 10 UAVs and 8 targets (2 high-value needing 2 UAVs each, 6 low-value needing 1),
# so the assignment uses every UAV exactly once. A 60 m × 60 m arena with 4 obstacles.
# Tests scaling of the learners, the assignment and the simulation. Sections not written
# here (reward, env, assignment) take the schema defaults (the paper's values).
name: swarm10
description: 10 UAVs, 8 targets (2 high, 6 low) spread over a 60 m × 60 m arena with 4 obstacles.

arena:
  x: [0.0, 60.0]
  y: [0.0, 60.0]
  z: [0.0, 10.0]
  cell_size: 0.5

timing:
  physics_dt: 0.005
  sensor_dt: 0.05
  decision_dt: 0.1
  log_dt: 0.05
  max_steps: 600       # 60 s: the farthest target is ~72 m away (14 s of cruise).

uavs:
  airframe: airsim_generic
  # A 4 × 3 block at 2 m spacing (twice the safety distance) in the south-west corner,
  # less its two far corners.
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [7.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [9.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 5.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 5.0, 0.0], yaw_deg: 45.0}
    - {position: [7.0, 5.0, 0.0], yaw_deg: 45.0}
    - {position: [9.0, 5.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 7.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 7.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3    # ±0.3 m per axis and seed, so that seeds differ for a deterministic method.
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - {id: depot_n, value_class: high, value: 10.0, position: [20.0, 52.0, 0.0], threat_radius: 3.0,
     report: {position: null, sigma: 1.0}}
  - {id: depot_e, value_class: high, value: 10.0, position: [52.0, 40.0, 0.0], threat_radius: 3.0,
     report: {position: null, sigma: 1.0}}
  - {id: car_1, value_class: low, value: 1.0, position: [30.0, 10.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}
  - {id: car_2, value_class: low, value: 1.0, position: [50.0, 12.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}
  - {id: car_3, value_class: low, value: 1.0, position: [12.0, 30.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}
  - {id: car_4, value_class: low, value: 1.0, position: [32.0, 32.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}
  - {id: car_5, value_class: low, value: 1.0, position: [40.0, 55.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}
  - {id: car_6, value_class: low, value: 1.0, position: [56.0, 56.0, 0.0], threat_radius: 1.5,
     report: {position: null, sigma: 1.0}}

obstacles:
  - {id: b1, type: box, center: [20.0, 20.0, 4.0], size: [5.0, 5.0, 8.0], yaw_deg: 45.0}
  - {id: b2, type: box, center: [42.0, 24.0, 4.0], size: [8.0, 3.0, 8.0], yaw_deg: 0.0}
  - {id: c1, type: cylinder, center: [24.0, 40.0], radius: 2.0, height: 9.0}
  - {id: c2, type: cylinder, center: [44.0, 46.0], radius: 1.5, height: 9.0}
