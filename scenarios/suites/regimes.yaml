# The regime maps: when does each method win? Two family sweeps, 4 × 4 cells each: forest
# clutter (0-30 trees) against report error (0.5-10 m), and team size (2-8 UAVs, two
# targets per three) against target speed (0-2 m/s). 10 draws of the test split per cell,
# one episode each, for the blind sweep, the classical pipeline, and VDN inside the safety
# filter flying the shipped paper checkpoint where its shapes fit (3 UAVs and 2 targets:
# every clutter cell, the team-size-3 row), the same filter flying the generalist (one VDN
# policy trained over the mixed family, zero-shot here on every cell), and flying a VDN policy
# trained over the clutter family's train split (where its shapes fit, as the paper
# checkpoint's). The report's regime-map sections hold, per method, success with 95 %
# intervals in every cell and the winner map.
# Committed output: reports/regimes/.
name: regimes
description: >-
  Clutter × report error and team size × target speed, 10 test draws per cell, for the
  sweep, the classical pipeline, and the shielded paper, generalist and clutter-trained VDN
  policies.
scenarios: []                   # none: the worlds are the families' draws
families:
  - {family: clutter, draws: 10, split: test}
  - {family: team_size, draws: 10, split: test}
methods:
  - sweep
  - classical
  - {name: vdn-shield, label: vdn-shield-paper, checkpoint: reports/checkpoints/vdn_paper_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-clutter,
     checkpoint: reports/checkpoints/vdn_clutter_seed0.pt}
seeds: 1
keep_logs: 0
