# Moving targets (share × speed). The paper's world with its two targets drawn anew, of which
# none, one or both patrol a looping route of two 6 m legs at 0.5-3 m/s (cruise is 5 m/s).
# The team is told only a report of each target's start, not its route (motion_known false),
# as in the moving_targets scenario. It asks how fast and how many moving targets it takes
# before a method that flies to the reports must search and follow instead.
name: moving_targets
description: The paper's world with 0-2 targets patrolling at 0.5-3 m/s.
base: paper
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  moving_share: {choice: [0.0, 0.5, 1.0]}
  target_speed: {uniform: [0.5, 3.0]}
  report_sigma: 0.5
  target_count: 2
  high_share: 0.5
team: {start_area: {x: [2.0, 6.0], y: [2.0, 6.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 15.0
  route_length: 6.0
  route_legs: 2
  motion_known: false
  classes:
    high: {value: 10.0, required_uavs: 2, threat_radius: 1.5}
    low: {value: 1.0, required_uavs: 1, threat_radius: 1.0}
sweep:
  moving_share: [0.0, 0.5, 1.0]
  target_speed: [0.5, 1.0, 2.0, 3.0]
