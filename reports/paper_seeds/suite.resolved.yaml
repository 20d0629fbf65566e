name: paper_seeds
description: 'The paper scenario: VDN, QMIX and IDQN on five training seeds each (2000
  episodes, paper preset), the classical pipeline and the scripted sweep, 10 harness
  seeds per run.'
scenarios:
- scenarios/paper.yaml
families: []
methods:
- name: sweep
- name: classical
- name: vdn
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: qmix
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: idqn
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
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
