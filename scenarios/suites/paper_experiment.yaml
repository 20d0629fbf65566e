# The paper's experiment (Sec. 4.1) as a benchmark: VDN and its comparison IDQN trained with
# the paper's Table 1 settings (preset "paper", 2000 episodes) on three seeds each, QMIX on
# one, against the classical pipeline and the scripted sweep, each scored on 10 seeds the
# training never saw. Each learned entry is evaluated with the network of its most successful
# greedy evaluation during training (policy_best.pt, docs/learning.md). About 30 minutes on a
# 2-core machine with --workers 2, most of it training; the committed output is reports/paper/.
name: paper_experiment
description: >-
  The paper scenario: VDN and IDQN (seeds 0, 1, 2) and QMIX (seed 0), each trained for 2000
  episodes with the paper preset, against the classical pipeline and the scripted sweep.
scenarios: [paper]
methods:
  - sweep
  - classical
  - {name: vdn, label: vdn-s0, train: {episodes: 2000, seed: 0}}
  - {name: vdn, label: vdn-s1, train: {episodes: 2000, seed: 1}}
  - {name: vdn, label: vdn-s2, train: {episodes: 2000, seed: 2}}
  - {name: idqn, label: idqn-s0, train: {episodes: 2000, seed: 0}}
  - {name: idqn, label: idqn-s1, train: {episodes: 2000, seed: 1}}
  - {name: idqn, label: idqn-s2, train: {episodes: 2000, seed: 2}}
  - {name: qmix, label: qmix-s0, train: {episodes: 2000, seed: 0}}
seeds: 10
keep_logs: 1
