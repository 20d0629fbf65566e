# The quick suite: what `make quick` runs. Small enough to finish in under 5 minutes on a
# 2-core machine with --workers 2, training included.
name: quick
description: >-
  Quick suite: the paper's scenario and the tiny test world, scripted sweep baseline.
scenarios: [tiny, paper]
methods:
  - sweep
seeds: 3
keep_logs: 1
