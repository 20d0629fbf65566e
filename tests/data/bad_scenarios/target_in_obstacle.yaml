# expect: targets[0].position: lies inside obstacle 'shed'
name: bad
arena: {x: [0.0, 20.0], y: [0.0, 20.0], z: [0.0, 8.0], cell_size: 0.5}
timing: {physics_dt: 0.005, sensor_dt: 0.05, decision_dt: 0.1, log_dt: 0.05, max_steps: 60}
uavs:
  starts: [{position: [2.0, 2.0, 0.0]}]
targets:
  - {id: car, value_class: low, value: 1.0, position: [11.5, 10.9, 0.0]}
obstacles:
  # A 4 m × 1 m box: unturned it would span x 8..12, y 9.5..10.5 and miss (11.5, 10.9);
  # turned by 30° its long side covers that point.
  - {id: shed, type: box, center: [10.0, 10.0, 1.5], size: [4.0, 1.0, 3.0], yaw_deg: 30.0}
