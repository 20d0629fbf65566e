# Forest: 31 tree trunks (vertical cylinders, 0.4-1.0 m radius, 7-9 m tall: above the 5 m
# cruise altitude) on a jittered 5.6 m grid, at least 2 m apart, none within 5 m of the start
# area or within 2 m of a target. Tests range sensing and dense obstacle avoidance. The
# layout was drawn once (numpy default_rng(7)) and written out; it does not change per seed.
# Sections not written here (reward, env, assignment) take the schema defaults (the paper's).
name: forest
description: 40 m × 40 m with 31 trees; 3 UAVs, one high- and one low-value target among them.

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
  # 16 beams (every 22.5°): a 0.4 m trunk 5 m away spans ~9°, so 8 beams (45°) would miss it.
  range_sensors: {count: 16, max_range: 10.0, noise_std: 0.0}

targets:
  - id: camp
    value_class: high
    value: 10.0
    position: [30.0, 33.0, 0.0]
    threat_radius: 3.0
    report: {position: null, sigma: 1.0}
  - id: jeep
    value_class: low
    value: 1.0
    position: [34.0, 14.0, 0.0]
    threat_radius: 2.0
    report: {position: null, sigma: 1.0}

obstacles:
  - {id: t01, type: cylinder, center: [5.2, 11.0], radius: 0.9, height: 7.7}
  - {id: t02, type: cylinder, center: [4.5, 18.2], radius: 0.9, height: 8.0}
  - {id: t03, type: cylinder, center: [5.9, 22.2], radius: 0.6, height: 8.5}
  - {id: t04, type: cylinder, center: [5.3, 28.2], radius: 0.7, height: 8.8}
  - {id: t05, type: cylinder, center: [6.2, 35.5], radius: 0.9, height: 7.3}
  - {id: t06, type: cylinder, center: [12.0, 7.5], radius: 0.5, height: 8.9}
  - {id: t07, type: cylinder, center: [10.6, 11.9], radius: 0.4, height: 7.0}
  - {id: t08, type: cylinder, center: [10.2, 17.2], radius: 0.7, height: 8.5}
  - {id: t09, type: cylinder, center: [12.9, 23.2], radius: 0.7, height: 8.6}
  - {id: t10, type: cylinder, center: [11.6, 27.6], radius: 0.4, height: 7.3}
  - {id: t11, type: cylinder, center: [10.7, 34.6], radius: 0.5, height: 7.8}
  - {id: t12, type: cylinder, center: [16.8, 4.5], radius: 0.9, height: 8.6}
  - {id: t13, type: cylinder, center: [16.2, 10.9], radius: 0.9, height: 7.0}
  - {id: t14, type: cylinder, center: [17.2, 18.2], radius: 0.8, height: 8.3}
  - {id: t15, type: cylinder, center: [17.2, 29.5], radius: 0.6, height: 8.6}
  - {id: t16, type: cylinder, center: [17.5, 32.7], radius: 0.6, height: 8.0}
  - {id: t17, type: cylinder, center: [22.3, 5.0], radius: 0.9, height: 8.5}
  - {id: t18, type: cylinder, center: [22.4, 13.0], radius: 0.8, height: 7.5}
  - {id: t19, type: cylinder, center: [23.1, 17.6], radius: 0.8, height: 7.4}
  - {id: t20, type: cylinder, center: [21.8, 22.6], radius: 0.5, height: 7.7}
  - {id: t21, type: cylinder, center: [22.5, 27.2], radius: 1.0, height: 7.4}
  - {id: t22, type: cylinder, center: [21.9, 34.5], radius: 0.6, height: 7.7}
  - {id: t23, type: cylinder, center: [29.5, 6.5], radius: 0.5, height: 8.9}
  - {id: t24, type: cylinder, center: [29.4, 12.9], radius: 0.9, height: 8.1}
  - {id: t25, type: cylinder, center: [29.7, 23.0], radius: 0.5, height: 7.7}
  - {id: t26, type: cylinder, center: [29.6, 28.8], radius: 0.7, height: 7.5}
  - {id: t27, type: cylinder, center: [34.1, 11.1], radius: 0.9, height: 8.9}
  - {id: t28, type: cylinder, center: [32.6, 16.8], radius: 0.4, height: 7.9}
  - {id: t29, type: cylinder, center: [32.9, 24.2], radius: 0.8, height: 9.0}
  - {id: t30, type: cylinder, center: [33.8, 28.5], radius: 0.9, height: 8.0}
  - {id: t31, type: cylinder, center: [33.5, 34.3], radius: 0.8, height: 8.0}
