# Report uncertainty. The paper's world (3 UAVs, two targets, its three obstacles) with the
# targets drawn anew and their ground reports off by 0-10 m (the standard deviation per
# horizontal axis of the report drawn each seed; the paper scenario's is 0.2 m). A method
# that flies to the report finds the target only while the error stays within its camera's
# 0.7 m footprint; beyond it, search decides. It asks at what report error a method that
# trusts the briefing loses to one that searches.
name: report_uncertainty
description: The paper's world with target reports 0-10 m off.
base: paper
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  report_sigma: {uniform: [0.0, 10.0]}
  target_count: 2
  high_share: 0.5
team: {start_area: {x: [2.0, 6.0], y: [2.0, 6.0]}, spacing: 2.0}
targets:
  placement: drawn
  min_start_distance: 15.0
  classes:
    high: {value: 10.0, required_uavs: 2, threat_radius: 1.5}
    low: {value: 1.0, required_uavs: 1, threat_radius: 1.0}
sweep:
  report_sigma: [0.2, 1.0, 2.0, 5.0, 10.0]
