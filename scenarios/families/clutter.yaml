# Clutter (forest density). The paper's world (40 m × 40 m, 3 UAVs with 8 range beams, a
# high-value target that needs 2 UAVs and a low-value one that needs 1, 40 s episodes) with
# its three obstacles replaced by 0-40 tree trunks: vertical cylinders of 0.4-1.0 m radius,
# 7-9 m tall (above the 5 m cruise altitude, so every method must fly around them), at least
# 2 m apart, none within 5 m of the start area or 2 m of a target. The targets are drawn
# anew, at least 15 m from the start. It asks from what density on clutter decides the
# mission. The paper world's team, sensors and target count are kept so that a policy
# trained on the paper scenario has the shapes to fly every draw. The sweep (trees × report
# error) is the first regime map (reports/regimes/).
name: clutter
description: 0-40 trees between the start and two targets in the paper's 40 m arena.
base: paper
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  obstacle_count: {integers: [0, 40]}
  obstacle_radius: {uniform: [0.4, 1.0]}
  obstacle_height: {uniform: [7.0, 9.0]}
  report_sigma: 0.2                 # the paper scenario's reports
  target_count: 2
  high_share: 0.5
obstacles: {kind: cylinders, min_gap: 2.0, clear_start: 5.0, clear_target: 2.0}
team: {start_area: {x: [2.0, 6.0], y: [2.0, 6.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 15.0
  classes:                          # the paper scenario's two targets
    high: {value: 10.0, required_uavs: 2, threat_radius: 1.5}
    low: {value: 1.0, required_uavs: 1, threat_radius: 1.0}
sweep:
  obstacle_count: [0, 10, 20, 30]
  report_sigma: [0.5, 2.0, 5.0, 10.0]
