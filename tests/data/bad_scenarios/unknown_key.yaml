# expect: uavs.camera.view_angle: unknown key 'view_angle' (did you mean 'view_angle_deg'?)
name: bad
arena: {x: [0.0, 20.0], y: [0.0, 20.0], z: [0.0, 8.0], cell_size: 0.5}
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 60}
uavs:
  starts: [{position: [2.0, 2.0, 0.0]}]
  camera: {view_angle: 8.0}
targets:
  - {id: car, value_class: low, value: 1.0, position: [10.0, 10.0, 0.0]}
