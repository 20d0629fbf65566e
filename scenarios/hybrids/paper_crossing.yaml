# Hybrid variant of scenarios/paper.yaml (generated from it; tests/test_hybrid_scenarios.py
# checks that it equals paper.yaml apart from name, description and env.task_allocation).
# The env's fixed Eq. 23 split is the paper's literal one (the first two starts serve the
# depot), whose routes cross: a split the learners' task flags get wrong, and that the exact
# allocation of the assign-<learner> hybrids (docs/hybrids.md) replaces.
name: paper_crossing
description: >-
  Paper experiment with Eq. 23's first-n split: the UAVs starting at [3, 3] and [5, 3] are
  the depot pair, so the one starting at [3, 5] crosses their path to the vehicle.

arena:
  # 40 m × 40 m keeps both targets 28-35 m from the start: 6-8 s of cruise, well inside the
  # 40 s episode, leaving time for detours around obstacles and for area search.
  x: [0.0, 40.0]
  y: [0.0, 40.0]
  # 10 m ceiling: twice the cruise altitude, so a climb overshoot does not leave the arena.
  z: [0.0, 10.0]
  # 0.5 m cells: a little smaller than the 0.70 m camera footprint at 5 m (Eq. 9), so a
  # straight pass marks one cell-wide strip without skipping cells.
  cell_size: 0.5

timing:
  physics_dt: 0.005   # 200 Hz physics and flight control; AirSim's rigid body runs at 3 ms-10 ms.
  sensor_dt: 0.05     # 20 Hz camera, coverage, detection, collision checks: at 5 m/s a UAV moves
                      # 0.25 m per check, less than half the 0.70 m footprint, so no target is skipped.
  decision_dt: 0.1    # 10 Hz decisions: one of the 9 manoeuvres (Fig. 7) is held for 0.1 s.
  log_dt: 0.05        # 20 Hz episode log (enough to see the attitude oscillations of Sec. 4.1.2).
  max_steps: 400      # Table 1: max steps per episode → 40 s episodes.

uavs:
  airframe: airsim_generic   # AirSim's default quadrotor, as in the paper's AirSim arena.
  # One start area near the low-x low-y corner: r_speed (Eq. 29) penalises flying towards
  # −x −y, i.e. back towards the start. 2 m spacing is twice the safety distance. The UAVs
  # stand on the ground (z = 0) with zero velocity (Table 2) and face the arena's centre.
  starts:
    - {position: [3.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [5.0, 3.0, 0.0], yaw_deg: 45.0}
    - {position: [3.0, 5.0, 0.0], yaw_deg: 45.0}
  start_jitter: 0.3          # ±0.3 m per axis and seed (the 2 m spacing allows it), so that
                             # evaluation episodes differ and a policy cannot memorise one.
  cruise_altitude: 5.0       # Table 2: cruise altitude 0-5 m; the top of the range.
  cruise_speed: 5.0          # Table 2.
  safety_distance: 1.0       # d_safe is not given: 1 m ≈ three airframe radii.
  camera:
    view_angle_deg: 8.0      # Table 2: σ = 8° → 0.70 m footprint at 5 m (Eq. 9).
    mount: body              # AirSim's default camera is fixed to the body (no gimbal).
  range_sensors:
    count: 8                 # the paper's "set of distance sensors": one every 45°.
    max_range: 10.0          # reach, m: 2 s of cruise, enough to steer around an obstacle.
    sees_uavs: true          # distance sensors see the other UAVs too (their enclosing spheres).
    noise_std: 0.0           # the paper models no sensor noise.

targets:
  # High value (command post / depot): 2 UAVs must observe it (Sec. 4.1.2: UAV2 and UAV3 go
  # together to the high-value target). Value 10 vs 1: the paper only says "high" and "low".
  - id: depot
    value_class: high
    value: 10.0
    required_uavs: 2
    position: [27.0, 28.0, 0.0]       # 35 m from the start area, behind obstacles b1 and b2.
    motion: {type: static}            # the paper's targets do not move in the experiment.
    # Counter-reconnaissance zone (−1 per step inside): 1.5 m, so a UAV that has seen the
    # target leaves it within 3 steps. With 3 m, leaving took up to 6 steps, more than the
    # −5 of a crash, and trained UAVs crashed on purpose after a detection.
    threat_radius: 1.5
    # Ground report before take-off: drawn per seed around the true centre, 0.2 m standard
    # deviation per axis (the paper says the centre is "estimated", not how well), so a pass
    # straight over the report usually brings the target into the 0.70 m footprint.
    report: {position: null, sigma: 0.2}
  # Low value (single vehicle): 1 UAV (Sec. 4.1.2: UAV1 goes to the low-value target).
  - id: vehicle
    value_class: low
    value: 1.0
    required_uavs: 1
    position: [30.0, 12.0, 0.0]       # 27 m from the start area, behind the cylinder c1.
    motion: {type: static}
    threat_radius: 1.0                # a single vehicle: a smaller zone than the depot's.
    report: {position: null, sigma: 0.2}   # as the depot's report.

obstacles:
  # Three obstacles between the start area and the targets (Sec. 4.1.1), each on one of the
  # straight lines from the start to a target, 8 m tall (above the 5 m cruise altitude, so
  # the UAVs must fly around them, as in the paper's figures).
  - {id: b1, type: box, center: [15.0, 17.0, 4.0], size: [4.0, 4.0, 8.0], yaw_deg: 30.0}
  - {id: b2, type: box, center: [23.0, 25.0, 4.0], size: [2.0, 6.0, 8.0], yaw_deg: 0.0}
  - {id: c1, type: cylinder, center: [19.0, 9.0], radius: 1.5, height: 8.0}

reward:
  # e1..e5 are not given (Eq. 26). guide 0.02: Eq. 28 is largest anywhere between the two
  # reports, and at weight 1 hovering there (≈ 1 per UAV per step) paid more than detecting,
  # which ends the episode; speed 0.1 for the same reason; safe, priority, finish 1.
  weights: {safe: 1.0, priority: 1.0, speed: 0.1, guide: 0.02, finish: 1.0}
  collision_penalty: -5.0          # Eq. 31.
  out_of_bounds_penalty: -10.0     # Eq. 32.
  target_proximity_penalty: -1.0   # the text's −1 for coming too close to a target (threat zone).
  obstacle_distance: 1.0           # d_obstacle is not given: 1 m horizontal.
  # Eq. 31 says a teammate within 0.1·d_safe; with d_safe = 1 m that is 0.1 m, inside the
  # 0.68 m at which two airframes touch, so it could only fire after the crash. 1.0·d_safe
  # = 1 m warns a step before contact.
  teammate_distance_factor: 1.0
  target_distance: 1.0             # Eq. 31: a target within 1 m.
  speed_gain: 0.03                 # Eq. 29.
  backward_penalty: -0.1           # Eq. 29.
  guide_distance_scale: 10.0       # Eq. 28: the 10 in 1/(10·M).
  # r_finish is not given: 200 per detected target, the same for both (flat). With a value
  # share the low-value vehicle paid 1/11 of the total, too little to be worth the detour.
  finish_reward: 200.0
  finish_split: flat
  # r_priority is not defined (reward.py): progress towards the own group's nearest undetected
  # report, 5 per decision step flown straight at it, the same for both groups (flat), so
  # that inside a threat zone (−1 per step) the approach still pays. Progress is measured
  # along the shortest path that keeps obstacle_distance from the obstacles (geodesic): a
  # straight-line pull paid for cutting the corners of b1, b2 and c1, and UAVs crashed there.
  # Once a group's targets are detected it is pulled towards the others' (others), rather
  # than left with nothing to do near an obstacle. The path keeps 2 m from the obstacles
  # (priority_clearance): along a path at obstacle_distance (1 m, 0.66 m of air between
  # airframe and wall) an overshoot at 5 m/s hit the corners of c1 and b2.
  priority_gain: 5.0
  priority_split: flat
  priority_distance: geodesic
  priority_clearance: 2.0
  # Potential-based teammate separation (not in the paper): closing in on a teammate within
  # 3 m costs 20 per unit of (1 − d/3) as it happens, moving apart pays it back.
  separation_gain: 20.0
  separation_distance: 3.0
  priority_when_done: others

env:
  coverage_window: 9               # 9 × 9 cells = 4.5 m × 4.5 m of coverage history around a UAV.
  lose_on_collision: true          # a crashed UAV is out of the episode.
  end_on_loss: false               # the rest of the team carries on.
  # Eq. 23's groups as the paper writes them: the first two starts are the depot pair, so the
  # UAV starting at [3, 5] flies to the vehicle straight across the path of the one starting
  # at [3, 3] (paper.yaml uses the least-distance split, which has no crossing routes).
  task_allocation: order

assignment:
  cost: length                     # Eqs. 10-12: the cost is the out-and-back path length.
  objective: weighted              # maximise Σ value-weighted gain − λ·cost (Eq. 16).
  cost_weight: 0.01                # λ: 100 m of path costs as much as one unit of value.
