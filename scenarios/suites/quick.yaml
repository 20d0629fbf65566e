# The quick suite: what `make quick` and the README's main command run. It trains VDN and
# QMIX briefly on each scenario (the "fast" learner preset, 200 episodes: a smoke-size
# budget, far below the paper's 2000) and then runs every method on 5 seeds; under 5 minutes
# on a 2-core machine with --workers 2, training and report included.
name: quick
description: >-
  Quick suite: the tiny test world, the paper's scenario and the threat-heavy scenario ×
  the scripted sweep, the classical pipeline (assign → plan → track), and VDN and QMIX
  trained for 200 episodes each on each scenario.
scenarios: [tiny, paper, threat_heavy]
methods:
  - sweep
  - classical
  - {name: vdn, train: {episodes: 200, seed: 0, options: {preset: fast}}}
  - {name: qmix, train: {episodes: 200, seed: 0, options: {preset: fast}}}
seeds: 5
keep_logs: 1
