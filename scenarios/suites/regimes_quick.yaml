# The regime maps of scenarios/suites/regimes.yaml with 2 draws per cell instead of 10 and
# without the generalist and the clutter-trained policy: a quick look (the intervals are
# wide). The committed reports/regimes/ is the 10-draw run (`recon bench --suite
# scenarios/suites/regimes.yaml --out DIR --workers 2`).
name: regimes_quick
description: >-
  Clutter × report error and team size × target speed, 2 test draws per cell, for the
  sweep, the classical pipeline and the shielded paper VDN policy.
scenarios: []                   # none: the worlds are the families' draws
families:
  - {family: clutter, draws: 2, split: test}
  - {family: team_size, draws: 2, split: test}
methods:
  - sweep
  - classical
  - {name: vdn-shield, label: vdn-shield-paper, checkpoint: reports/checkpoints/vdn_paper_seed0.pt}
seeds: 1
keep_logs: 0
