# The allocation hybrid where the env's fixed Eq. 23 split is poor: paper_crossing is the
# paper scenario with the paper's first-n split, whose routes cross. VDN learns on that
# split; assign-vdn trains with the exact allocation in the loop (docs/hybrids.md) and flies
# with it; vdn-shield flies VDN's policy inside the safety filter. Each is trained at the
# paper's budget and scored on 10 seeds that training never saw. The same comparison on
# the 10-UAV swarm is in the full suite (scenarios/suites/full.yaml).
name: hybrids
description: >-
  The paper scenario with a crossing fixed split: the classical pipeline, VDN on the split,
  VDN in the safety filter and VDN on the exact allocation (trained with it in the loop).
scenarios:
  - ../hybrids/paper_crossing.yaml
methods:
  - sweep
  - classical
  - {name: vdn, train: {episodes: 2000, seed: 0}}
  - {name: vdn-shield, train: {episodes: 2000, seed: 0}}
  - {name: assign-vdn, train: {episodes: 2000, seed: 0}}
seeds: 10
keep_logs: 1
