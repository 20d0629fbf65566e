# The paper experiment's on-policy learner on several training seeds: MAPPO (paper preset:
# 10 epochs × 4 minibatches per update) on training seeds 2, 3 and 4, flown bare and inside
# the safety filter (mappo-shield shares mappo's runs), every run scored on the 10 harness
# seeds that training never saw; the report takes a training run as the unit. 800
# episodes: 40 % of the 2000 of VDN's five runs in reports/paper_seeds
# (scenarios/suites/paper_seeds.yaml), on the same harness seeds. Seeds 0 and 1 and VDN's
# budget are not run yet (reports/paper_seeds_onpolicy/README.md).
name: paper_seeds_onpolicy
description: >-
  The paper scenario: MAPPO on training seeds 2-4 (800 episodes, paper preset), bare and
  shielded, 10 harness seeds per run.
scenarios: [paper]
methods:
  - {name: mappo, train: {episodes: 800, seeds: [2, 3, 4]}}
  - {name: mappo-shield, train: {episodes: 800, seeds: [2, 3, 4]}}
seeds: 10
keep_logs: 1
