# Urban (block size and street width). The urban scenario's 60 m × 60 m district and team
# (4 UAVs, 60 s episodes) rebuilt as a street grid: square blocks of 6-14 m between streets
# of 3.5-8 m, a random phase per draw, each building 8-18 m tall (above the 5 m cruise
# altitude). A block that would come within 5 m of the start area or 2 m of a target is
# left empty (a square). Three targets (one high, two low) are drawn anew in the streets,
# squares and courtyards. It asks how narrow the streets may get, and how large the blocks
# that hide a target, before the planner's detours or a learner's crashes decide.
name: urban
description: Street grids of 6-14 m blocks and 3.5-8 m streets; 4 UAVs, 3 targets.
base: urban
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  block_size: {uniform: [6.0, 14.0]}
  street_width: {uniform: [3.5, 8.0]}
  obstacle_height: {uniform: [8.0, 18.0]}
  report_sigma: 1.5                 # the urban scenario's reports
  target_count: 3
  high_share: 0.34
obstacles: {kind: street_grid, clear_start: 5.0, clear_target: 2.0}
team: {start_area: {x: [2.0, 6.0], y: [2.0, 6.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 15.0
  classes:
    high: {value: 10.0, required_uavs: 2, threat_radius: 4.0}
    low: {value: 1.0, required_uavs: 1, threat_radius: 2.0}
sweep:
  block_size: [6.0, 9.0, 12.0, 15.0]
  street_width: [3.5, 5.0, 6.5, 8.0]
