# expect: targets[0].report.max_speed: 0.5 m/s is below the speed the target drives (1 m/s)
name: bad
arena: {x: [0.0, 20.0], y: [0.0, 20.0], z: [0.0, 8.0], cell_size: 0.5}
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 60}
uavs:
  starts: [{position: [2.0, 2.0, 0.0]}]
targets:
  # A declared speed bound must be honest: this car drives at 1 m/s.
  - id: car
    value_class: low
    value: 1.0
    position: [10.0, 10.0, 0.0]
    motion: {type: constant_velocity, velocity: [0.6, 0.8, 0.0]}
    report: {sigma: 1.0, max_speed: 0.5}
