# expect: obstacles[0].radius: must be > 0, got -1.0
name: bad
arena: {x: [0.0, 20.0], y: [0.0, 20.0], z: [0.0, 8.0], cell_size: 0.5}
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 60}
uavs:
  starts: [{position: [2.0, 2.0, 0.0]}]
targets:
  - {id: car, value_class: low, value: 1.0, position: [10.0, 10.0, 0.0]}
obstacles:
  - {id: tree, type: cylinder, center: [15.0, 15.0], radius: -1.0, height: 5.0}
