# The paper experiment with five training seeds per learner: VDN, QMIX and IDQN, each
# trained for 2000 episodes with the paper's Table 1 settings on seeds 0-4, against the
# classical pipeline and the scripted sweep, every run scored on 10 harness seeds that
# training never saw. The report's aggregates and verdict take a training run as the unit.
name: paper_seeds
description: >-
  The paper scenario: VDN, QMIX and IDQN on five training seeds each (2000 episodes, paper
  preset), the classical pipeline and the scripted sweep, 10 harness seeds per run.
scenarios: [paper]
methods:
  - sweep
  - classical
  - {name: vdn, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: qmix, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
  - {name: idqn, train: {episodes: 2000, seeds: [0, 1, 2, 3, 4]}}
seeds: 10
keep_logs: 1
