# The quick suite: what `make quick` and the README's main command run. It trains VDN and
# QMIX briefly on each scenario (the "fast" learner preset, 200 episodes: a smoke-size
# budget, far below the paper's 2000), adds the shipped 2000-episode VDN policy on the paper
# scenario it was trained for, and runs every method on 5 seeds: under 5 minutes on a
# 2-core machine with --workers 2, training and report included.
name: quick
description: >-
  Quick suite: the tiny test world, the paper's scenario and the threat-heavy scenario ×
  the scripted sweep, the classical pipeline (assign → plan → track), VDN and QMIX trained
  for 200 episodes on each scenario, and the shipped VDN policy trained for 2000 episodes
  on the paper scenario.
scenarios: [tiny, paper, threat_heavy]
methods:
  - sweep
  - classical
  - {name: vdn, train: {episodes: 200, seed: 0, options: {preset: fast}}}
  - {name: qmix, train: {episodes: 200, seed: 0, options: {preset: fast}}}
  - {name: vdn, label: vdn-2000, checkpoint: reports/checkpoints/vdn_paper_seed0.pt,
     scenarios: [paper]}
seeds: 5
keep_logs: 1
