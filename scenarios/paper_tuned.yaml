# Reward-tuned variant of paper.yaml for the learners (same arena, UAVs, target positions and
# obstacles). The paper leaves e1..e5, r_finish, r_priority, threat radii and the report
# accuracy open; with paper.yaml's choices no trained policy detects both targets
# (docs/learning.md). Every number changed from paper.yaml is marked "tuned:" with the reason.
# r_guide, r_speed and r_safe keep the paper's structure and numbers; only e1..e5 change.
# Measured: `recon train --method vdn --scenario scenarios/paper_tuned.yaml --episodes 2000
# --seed 0` → greedy evaluation (seeds 1000-1009) detects both targets without a collision in
# 8/10 episodes.
# The paper's experiment (Sec. 4.1): 3 UAVs take off together from one start area, find and
# observe 2 targets of different value (the high-value one needs 2 UAVs, the low-value one 1)
# in an arena with 3 obstacles, within 400 decision steps. Cruise 5 m/s at 5 m, camera 8°.
#
# The paper gives no arena size, layout, coordinates, threat radii, reward weights, decision
# period or physics step (PAPER.md §12). Every such number below is this file's choice and is
# explained next to it. Frame: ENU, metres, z up, ground at z = 0.
name: paper_tuned
description: >-
  Reward-tuned paper experiment (small guide/speed weights, flat r_finish 200 and flat
  r_priority 5, threat radii 1.5 m / 1 m, reports drawn with sigma 0.2 m, 0.3 m start jitter) in the paper's world:
  3 UAVs from the south-west corner, a high-value depot (2 UAVs), a low-value vehicle (1 UAV).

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
  start_jitter: 0.3          # tuned: ±0.3 m take-off jitter (the 2 m spacing allows it), so the
                             # 10 evaluation episodes differ.
  cruise_altitude: 5.0       # Table 2: cruise altitude 0-5 m; the top of the range.
  cruise_speed: 5.0          # Table 2.
  safety_distance: 1.0       # d_safe is not given: 1 m ≈ three airframe radii.
  camera:
    view_angle_deg: 8.0      # Table 2: σ = 8° → 0.70 m footprint at 5 m (Eq. 9).
    mount: body              # AirSim's default camera is fixed to the body (no gimbal).
  range_sensors:
    count: 8                 # the paper's "set of distance sensors": one every 45°.
    max_range: 10.0          # reach, m: 2 s of cruise, enough to steer around an obstacle.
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
    # tuned: 1.5 m (paper.yaml 3 m; the paper gives no radius). Leaving a 3 m zone takes up to
    # 6 steps at −1, more than the −5 of a crash, so a UAV that had found the depot learnt to
    # crash rather than fly out; 1.5 m takes ≤ 3 steps to leave.
    threat_radius: 1.5
    # Ground report before take-off: a fixed estimate 0.7 m off the true centre, with a
    # 1 m standard deviation (the paper says the centre is "estimated", not how well).
    # tuned: the report is drawn per seed around the true centre (sigma 0.2 m per axis), so
    # episodes differ and a straight pass over the report usually brings the target into
    # the 0.70 m footprint (the paper only says the centre is "estimated").
    report: {position: null, sigma: 0.2}
  # Low value (single vehicle): 1 UAV (Sec. 4.1.2: UAV1 goes to the low-value target).
  - id: vehicle
    value_class: low
    value: 1.0
    required_uavs: 1
    position: [30.0, 12.0, 0.0]       # 27 m from the start area, behind the cylinder c1.
    motion: {type: static}
    threat_radius: 1.0                # tuned: half of paper.yaml's 2 m, as the depot's.
    report: {position: null, sigma: 0.2}   # tuned: as the depot's report.

obstacles:
  # Three obstacles between the start area and the targets (Sec. 4.1.1), each on one of the
  # straight lines from the start to a target, 8 m tall (above the 5 m cruise altitude, so
  # the UAVs must fly around them, as in the paper's figures).
  - {id: b1, type: box, center: [15.0, 17.0, 4.0], size: [4.0, 4.0, 8.0], yaw_deg: 30.0}
  - {id: b2, type: box, center: [23.0, 25.0, 4.0], size: [2.0, 6.0, 8.0], yaw_deg: 0.0}
  - {id: c1, type: cylinder, center: [19.0, 9.0], radius: 1.5, height: 8.0}

reward:
  # e1..e5 are not given (Eq. 26). tuned: guide 0.02 (Eq. 28 peaks anywhere between the two
  # reports, so at weight 1 parking there beats detecting); speed 0.1 (per-step positives
  # must not outweigh finishing, which ends the episode); priority, safe, finish 1.
  weights: {safe: 1.0, priority: 1.0, speed: 0.1, guide: 0.02, finish: 1.0}
  collision_penalty: -5.0          # Eq. 31.
  out_of_bounds_penalty: -10.0     # Eq. 32.
  target_proximity_penalty: -1.0   # the text's −1 for coming too close to a target (threat zone).
  obstacle_distance: 1.0           # d_obstacle is not given: 1 m horizontal.
  teammate_distance_factor: 0.1    # Eq. 31: a teammate within 0.1·d_safe.
  target_distance: 1.0             # Eq. 31: a target within 1 m.
  speed_gain: 0.03                 # Eq. 29.
  backward_penalty: -0.1           # Eq. 29.
  guide_distance_scale: 10.0       # Eq. 28: the 10 in 1/(10·M).
  # tuned: 200 per detected target, flat: with the value share the low-value vehicle paid
  # 1/11 of the total, too little to be worth the detour; 200 dwarfs the per-step terms.
  finish_reward: 200.0
  finish_split: flat
  # tuned: 5 and flat (not scaled by value / max value), so that inside a threat zone (−1 per
  # step) flying at the report still pays (+5 − 1 per step) for both groups; at gain 1 the
  # pull and the penalty cancel for the depot, and the vehicle's 1/10-scaled pull (0.1) lost
  # (gain 3 flat: the low-value UAV parked 4 m short of the vehicle).
  priority_gain: 5.0
  priority_split: flat

env:
  coverage_window: 9               # 9 × 9 cells = 4.5 m × 4.5 m of coverage history around a UAV.
  lose_on_collision: true          # a crashed UAV is out of the episode.
  end_on_loss: false               # the rest of the team carries on.

assignment:
  cost: length                     # Eqs. 10-12: the cost is the out-and-back path length.
  objective: weighted              # maximise Σ value-weighted gain − λ·cost (Eq. 16).
  cost_weight: 0.01                # λ: 100 m of path costs as much as one unit of value.
