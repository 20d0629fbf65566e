# The paper experiment's on-policy learners on VDN's training budget: MAPPO and IPPO (paper
# preset: 10 epochs × 4 minibatches per update) on training seeds 0-4 at 2000 episodes, each
# flown bare and inside the safety filter (the shielded entries share the bare runs), beside
# VDN's five 2000-episode runs and the classical pipeline; every run scored on the 10 harness
# seeds that training never saw, the report taking a training run as the unit. VDN's runs are
# those of reports/paper_seeds (scenarios/suites/paper_seeds.yaml): the same train section,
# so a benchmark that finds them marked reuses them.
name: paper_seeds_onpolicy
description: >-
  The paper scenario: MAPPO and IPPO on training seeds 0-4 (2000 episodes, paper preset),
  bare and shielded, beside VDN's five runs and the classical pipeline, 10 harness seeds per
  run.
scenarios: [paper]
methods:
  - classical
  - {name: vdn, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: mappo, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: mappo-shield, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: ippo, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: ippo-shield, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
seeds: 10
keep_logs: 1
