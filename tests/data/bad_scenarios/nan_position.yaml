# expect: uavs.starts[1].position[2]: value is NaN
name: bad
arena: {x: [0.0, 20.0], y: [0.0, 20.0], z: [0.0, 8.0], cell_size: 0.5}
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 60}
uavs:
  starts:
    - {position: [2.0, 2.0, 0.0]}
    - {position: [4.0, 2.0, .nan]}
targets:
  - {id: car, value_class: low, value: 1.0, position: [10.0, 10.0, 0.0]}
