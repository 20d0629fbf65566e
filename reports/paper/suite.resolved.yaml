name: paper_experiment
description: 'The paper scenario: VDN and IDQN (seeds 0, 1, 2) and QMIX (seed 0),
  each trained for 2000 episodes with the paper preset, against the classical pipeline
  and the scripted sweep.'
scenarios:
- scenarios/paper.yaml
methods:
- name: sweep
- name: classical
- name: vdn
  label: vdn-s0
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: vdn
  label: vdn-s1
  train:
    episodes: 2000
    seed: 1
    options: {}
- name: vdn
  label: vdn-s2
  train:
    episodes: 2000
    seed: 2
    options: {}
- name: idqn
  label: idqn-s0
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: idqn
  label: idqn-s1
  train:
    episodes: 2000
    seed: 1
    options: {}
- name: idqn
  label: idqn-s2
  train:
    episodes: 2000
    seed: 2
    options: {}
- name: qmix
  label: qmix-s0
  train:
    episodes: 2000
    seed: 0
    options: {}
seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
keep_logs: 1
