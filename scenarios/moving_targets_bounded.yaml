# Moving targets with a declared speed bound: moving_targets.yaml with one more line of intel
# per target, `report.max_speed` (m/s): how fast it can drive, not where. The bounds here are
# the targets' own speeds (the tightest honest bound; a scenario check rejects a bound below
# the speed). A method may spread its belief within the bound; the routes stay unknown.
#
# Moving targets: a high-value convoy driving a loop, a low-value car at constant velocity
# (bouncing off the arena walls) and a low-value patrol driving a one-way route. Reports give
# the positions at take-off, so they age as the targets move. Speeds (0.5-1.2 m/s) are
# "slow" in the paper's sense: a quarter or less of the UAVs' 5 m/s cruise. Sections not
# written here (reward, env, assignment) take the schema defaults (the paper's values).
name: moving_targets_bounded
description: moving_targets with each target's speed bound declared (report.max_speed).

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
  - id: convoy
    value_class: high
    value: 10.0
    position: [26.0, 26.0, 0.0]
    # A 10 m × 8 m rectangle around the north-east obstacle, driven at 1 m/s (36 m lap, 36 s).
    motion:
      type: waypoints
      points: [[36.0, 26.0, 0.0], [36.0, 34.0, 0.0], [26.0, 34.0, 0.0]]
      speed: 1.0
      loop: true
    threat_radius: 3.0
    report: {position: null, sigma: 1.0, max_speed: 1.0}
  - id: car
    value_class: low
    value: 1.0
    position: [30.0, 10.0, 0.0]
    motion: {type: constant_velocity, velocity: [0.4, 0.3, 0.0]}   # 0.5 m/s towards north-east.
    threat_radius: 2.0
    report: {position: null, sigma: 1.0, max_speed: 0.5}
  - id: patrol
    value_class: low
    value: 1.0
    position: [8.0, 34.0, 0.0]
    # One way east along the north edge, then south: 24 m at 1.2 m/s, stops after 20 s.
    motion:
      type: waypoints
      points: [[20.0, 36.0, 0.0], [20.0, 24.0, 0.0]]
      speed: 1.2
      loop: false
    threat_radius: 2.0
    report: {position: null, sigma: 1.0, max_speed: 1.2}

obstacles:
  # Inside the convoy's loop: the convoy circles it.
  - {id: b1, type: box, center: [31.0, 30.0, 4.0], size: [4.0, 4.0, 8.0], yaw_deg: 0.0}
  # Between the start and the middle of the arena.
  - {id: c1, type: cylinder, center: [14.0, 14.0], radius: 1.5, height: 8.0}
