# Narrow gap: a wall of boxes across the arena at y = 20 m with one 3 m gap; the UAVs start
# south of it and the targets lie north of it, so every path goes through the gap. The wall
# is 12 m tall, above the 10 m ceiling, so flying over it means leaving the arena. Sections
# not written here (reward, env, assignment) take the schema defaults (the paper's values).
name: narrow_gap
description: A wall at y = 20 m with a single 3 m gap at x 18-21 m; 3 UAVs, 2 targets beyond it.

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
  safety_distance: 1.0       # the 3 m gap fits the UAVs one at a time with room to spare.
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - id: bunker
    value_class: high
    value: 10.0
    position: [10.0, 32.0, 0.0]     # north-west: the path doubles back after the gap.
    threat_radius: 3.0
    report: {position: null, sigma: 1.0}
  - id: truck
    value_class: low
    value: 1.0
    position: [32.0, 30.0, 0.0]     # north-east.
    threat_radius: 2.0
    report: {position: null, sigma: 1.0}

obstacles:
  # Wall: x 0-18 m and x 21-40 m, 1 m thick; the gap is x 18-21 m. A UAV of 0.34 m radius
  # with a 1 m reward margin (reward.obstacle_distance) has 3 - 2·1 = 1 m of penalty-free gap.
  - {id: wall_w, type: box, center: [9.0, 20.0, 6.0], size: [18.0, 1.0, 12.0], yaw_deg: 0.0}
  - {id: wall_e, type: box, center: [30.5, 20.0, 6.0], size: [19.0, 1.0, 12.0], yaw_deg: 0.0}
  # A pillar south of the gap, so the approach is not a straight line either.
  - {id: pillar, type: cylinder, center: [16.0, 14.0], radius: 1.0, height: 12.0}
