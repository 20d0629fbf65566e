# Team size (2-10 UAVs, targets in proportion). The swarm10 scenario's 60 m × 60 m arena
# and four obstacles, with a team of 2-10 UAVs on a 2 m grid in the south-west corner and
# two targets for every three UAVs (rounded; half of them high value, needing 2 UAVs), drawn
# anew at least 15 m from the start. It asks how the methods scale with the team: the
# assignment's cost, the learners' joint action space, and crowding at the start. Every
# target may patrol (moving_share 1), but at target_speed 0 none moves: the second regime
# map (reports/regimes/) sweeps team size against target speed.
name: team_size
description: 2-10 UAVs and two targets per three UAVs in the swarm10 arena.
base: swarm10
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  team_size: {integers: [2, 10]}
  targets_per_uav: 0.6667
  high_share: 0.5
  report_sigma: 1.0
  moving_share: 1.0
  target_speed: 0.0
team: {start_area: {x: [2.0, 10.0], y: [2.0, 8.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 15.0
  route_length: 6.0
  classes:
    high: {value: 10.0, required_uavs: 2, threat_radius: 3.0}
    low: {value: 1.0, required_uavs: 1, threat_radius: 2.0}
sweep:
  team_size: [2, 3, 5, 8]
  target_speed: [0.0, 0.5, 1.0, 2.0]
