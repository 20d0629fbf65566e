# The slow case of the classical pipeline's decisions: 10 UAVs over a 100 m × 100 m arena with
# 8 obstacles, 8 targets whose reports are 4-9 m off with a 6 m sigma (so searches are wide and
# widened again and again), and a 150 s episode. `recon perf --only decisions`
# profiles it; decision CPU times of the MPC's rescue solves grew with exactly this mix.
name: slow_swarm
description: 10 UAVs, 8 poorly reported targets, a 100 m × 100 m arena with 8 obstacles, 150 s.

arena:
  x: [0.0, 100.0]
  y: [0.0, 100.0]
  z: [0.0, 10.0]
  cell_size: 1.0

timing:
  physics_dt: 0.005
  sensor_dt: 0.05
  decision_dt: 0.1
  log_dt: 0.1
  max_steps: 1500

uavs:
  airframe: airsim_generic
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
  start_jitter: 0.3
  cruise_altitude: 5.0
  cruise_speed: 5.0
  safety_distance: 1.0
  camera: {view_angle_deg: 8.0, mount: body}
  range_sensors: {count: 8, max_range: 10.0, noise_std: 0.0}

targets:
  - {id: depot_n, value_class: high, value: 10.0, position: [30.0, 88.0, 0.0], threat_radius: 4.0,
     report: {position: [36.0, 84.0, 0.0], sigma: 6.0}}
  - {id: depot_e, value_class: high, value: 10.0, position: [88.0, 62.0, 0.0], threat_radius: 4.0,
     report: {position: [82.0, 66.0, 0.0], sigma: 6.0}}
  - {id: car_1, value_class: low, value: 1.0, position: [50.0, 15.0, 0.0], threat_radius: 2.0,
     report: {position: [45.0, 20.0, 0.0], sigma: 6.0}}
  - {id: car_2, value_class: low, value: 1.0, position: [85.0, 18.0, 0.0], threat_radius: 2.0,
     report: {position: [80.0, 12.0, 0.0], sigma: 6.0}}
  - {id: car_3, value_class: low, value: 1.0, position: [15.0, 50.0, 0.0], threat_radius: 2.0,
     report: {position: [22.0, 54.0, 0.0], sigma: 6.0}}
  - {id: car_4, value_class: low, value: 1.0, position: [52.0, 52.0, 0.0], threat_radius: 2.0,
     report: {position: [46.0, 47.0, 0.0], sigma: 6.0}}
  - {id: car_5, value_class: low, value: 1.0, position: [65.0, 92.0, 0.0], threat_radius: 2.0,
     report: {position: [60.0, 86.0, 0.0], sigma: 6.0}}
  - {id: car_6, value_class: low, value: 1.0, position: [93.0, 93.0, 0.0], threat_radius: 2.0,
     report: {position: [87.0, 89.0, 0.0], sigma: 6.0}}

obstacles:
  - {id: b1, type: box, center: [30.0, 30.0, 4.0], size: [8.0, 8.0, 8.0], yaw_deg: 45.0}
  - {id: b2, type: box, center: [70.0, 38.0, 4.0], size: [12.0, 4.0, 8.0], yaw_deg: 0.0}
  - {id: b3, type: box, center: [40.0, 70.0, 4.0], size: [4.0, 14.0, 8.0], yaw_deg: 20.0}
  - {id: b4, type: box, center: [75.0, 78.0, 4.0], size: [6.0, 6.0, 8.0], yaw_deg: 0.0}
  - {id: c1, type: cylinder, center: [20.0, 70.0], radius: 3.0, height: 9.0}
  - {id: c2, type: cylinder, center: [60.0, 60.0], radius: 2.5, height: 9.0}
  - {id: c3, type: cylinder, center: [62.0, 25.0], radius: 2.0, height: 9.0}
  - {id: c4, type: cylinder, center: [88.0, 40.0], radius: 2.0, height: 9.0}
