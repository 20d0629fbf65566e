# Urban: a 60 m × 60 m district of 12 buildings (boxes turned by −25°..30° about the vertical)
# on a 12 m × 14 m block grid, 8-18 m tall (all above the 5 m cruise altitude), leaving streets
# at least 3.5 m wide. 4 UAVs, 3 targets in the streets and courtyards. Larger than the paper
# arena: 60 s episodes. Sections not written here (reward, env, assignment) take the schema
# defaults (the paper's values, see scenarios/paper.yaml).
name: urban
description: 60 m × 60 m district with 12 yawed buildings; 4 UAVs, 1 high- and 2 low-value targets.

arena:
  x: [0.0, 60.0]
  y: [0.0, 60.0]
  z: [0.0, 15.0]       # 15 m ceiling: taller buildings poke through it (obstacles may).
  cell_size: 0.5       # 120 × 120 cells.

timing:
  physics_dt: 0.005
  sensor_dt: 0.05
  decision_dt: 0.1
  log_dt: 0.05
  max_steps: 600       # 60 s: the farthest target is ~59 m away, with detours ~75 m (15 s).

uavs:
  airframe: airsim_generic
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 5.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 5.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3    # ±0.3 m per axis and seed, so that seeds differ for a deterministic method.
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 15.0, noise_std: 0.0}   # longer reach between blocks.

targets:
  - id: hq
    value_class: high
    value: 10.0
    position: [42.0, 49.0, 0.0]     # a courtyard behind the north-east blocks.
    threat_radius: 4.0
    report: {position: null, sigma: 1.5}
  - id: van
    value_class: low
    value: 1.0
    position: [30.0, 21.0, 0.0]     # a street crossing in the district's middle.
    threat_radius: 2.0
    report: {position: null, sigma: 1.5}
  - id: checkpoint
    value_class: low
    value: 2.0                      # a manned post: worth more than a single vehicle.
    position: [54.0, 8.0, 0.0]      # the south-east corner, in the open.
    threat_radius: 3.0
    report: {position: null, sigma: 1.5}

obstacles:
  - {id: blk_11, type: box, center: [12.0, 14.0, 5.0], size: [7.0, 5.0, 10.0], yaw_deg: 0.0}
  - {id: blk_21, type: box, center: [24.0, 14.0, 6.0], size: [6.0, 6.0, 12.0], yaw_deg: 20.0}
  - {id: blk_31, type: box, center: [36.0, 14.0, 4.0], size: [7.0, 4.0, 8.0], yaw_deg: -15.0}
  - {id: blk_41, type: box, center: [48.0, 14.0, 7.0], size: [6.0, 5.0, 14.0], yaw_deg: 10.0}
  - {id: blk_12, type: box, center: [12.0, 28.0, 9.0], size: [6.0, 7.0, 18.0], yaw_deg: 30.0}
  - {id: blk_22, type: box, center: [24.0, 28.0, 5.0], size: [7.0, 5.0, 10.0], yaw_deg: -25.0}
  - {id: blk_32, type: box, center: [36.0, 28.0, 6.0], size: [5.0, 7.0, 12.0], yaw_deg: 0.0}
  - {id: blk_42, type: box, center: [48.0, 28.0, 4.5], size: [7.0, 6.0, 9.0], yaw_deg: 15.0}
  - {id: blk_13, type: box, center: [12.0, 42.0, 6.0], size: [7.0, 6.0, 12.0], yaw_deg: -10.0}
  - {id: blk_23, type: box, center: [24.0, 42.0, 8.0], size: [6.0, 6.0, 16.0], yaw_deg: 25.0}
  - {id: blk_33, type: box, center: [36.0, 42.0, 5.0], size: [7.0, 5.0, 10.0], yaw_deg: 0.0}
  - {id: blk_43, type: box, center: [48.0, 42.0, 7.0], size: [6.0, 7.0, 14.0], yaw_deg: -20.0}
